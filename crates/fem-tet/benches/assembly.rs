//! Assembly and factorisation of the TET10 cantilever stiffness, and one solve with its
//! stress recovery on the factored system, at about 20k, 100k and 300k DOF (box meshes [11n, n, n], n = 4, 7, 10), with the size and memory of the
//! Cholesky factor and the peak RSS of each set-up printed for every size a run benchmarks,
//! for the default solver options (nested dissection, precision by factor size) and for AMD
//! with a double-precision factor. Criterion then times the default set-up and the solve; at 300k DOF only the full set-up (each
//! sample takes several seconds on 2 cores). `FEM_BENCH_QUICK=1` skips the 300k point.
//!
//! `cargo bench -p fem-tet --bench assembly -- --warm-up-time 1 --measurement-time 3`

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use fem_tet::{
    Dirichlet, ElementOrder, FactorPrecision, Load, Material, OrderingMethod, SolverOptions,
    StaticAnalysis, TetMesh, generate,
};

/// Peak resident set size since the last [`reset_peak_rss`] \[MiB\].
fn peak_rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|kb| kb.parse::<f64>().ok())
        .map_or(f64::NAN, |kb| kb / 1024.0)
}

/// Resets the kernel's peak-RSS mark to the current RSS (Linux `clear_refs` value 5).
fn reset_peak_rss() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

fn report(mesh: &TetMesh, options: SolverOptions, label: &str) {
    let nab = Material::new(117.6e9, 0.34, 7600.0).unwrap();
    reset_peak_rss();
    let before = peak_rss_mib();
    let analysis =
        StaticAnalysis::with_options(mesh, nab, &[Dirichlet::fixed("x0")], options).unwrap();
    let st = analysis.stats();
    eprintln!(
        "{} DOF, {label} ({:?}): pattern+ordering {:.3} s, assembly {:.3} s, symbolic {:.3} s, numeric factor {:.3} s; K nnz {} ({:.1} MiB), L nnz {} ({:.1} MiB); peak RSS {:.0} MiB (mesh and earlier data {:.0} MiB)",
        st.dofs,
        st.precision,
        st.pattern_s,
        st.assembly_s,
        st.symbolic_s,
        st.factor_s,
        st.matrix_nnz,
        st.matrix_nnz as f64 * 12.0 / 1048576.0,
        st.factor_nnz,
        st.factor_bytes as f64 / 1048576.0,
        peak_rss_mib(),
        before
    );
}

fn bench(c: &mut Criterion) {
    let mut sizes = vec![4, 7];
    if !std::env::var("FEM_BENCH_QUICK").is_ok_and(|v| v == "1") {
        sizes.push(10);
    }
    let nab = Material::new(117.6e9, 0.34, 7600.0).unwrap();
    let stiffer = Material::new(120e9, 0.34, 7600.0).unwrap();
    let bcs = [Dirichlet::fixed("x0")];
    let mut group = c.benchmark_group("tet10_cantilever");
    group.sample_size(10);
    for n in sizes {
        let mesh =
            generate::box_mesh([1.0, 0.1, 0.1], [11 * n, n, n], ElementOrder::Quadratic).unwrap();
        let dofs = 3 * mesh.num_nodes();
        // Printed from inside the benchmark, so a filter that leaves this size out skips it.
        let mut reported = false;
        group.bench_with_input(
            BenchmarkId::new("assemble_and_factor", dofs),
            &mesh,
            |b, mesh| {
                if !std::mem::replace(&mut reported, true) {
                    report(mesh, SolverOptions::default(), "default");
                    report(
                        mesh,
                        SolverOptions {
                            ordering: OrderingMethod::Amd,
                            precision: FactorPrecision::Double,
                        },
                        "AMD",
                    );
                }
                b.iter(|| {
                    StaticAnalysis::new(mesh, nab, &bcs)
                        .unwrap()
                        .stats()
                        .factor_nnz
                })
            },
        );
        if n < 10 {
            // One load set on the factored system: the load vector, the two triangular
            // solves, the reactions and the stress recovery (what each UR I3 case and each
            // critical instant costs once the blade is factored).
            let analysis = StaticAnalysis::new(&mesh, nab, &bcs).unwrap();
            let tip = [Load::Traction {
                group: "x1".into(),
                traction: [0.0, 0.0, -1e5],
            }];
            group.bench_with_input(BenchmarkId::new("solve_and_recover", dofs), &(), |b, _| {
                b.iter(|| analysis.solve(&tip).unwrap().max_displacement().0)
            });
            let mut analysis = analysis;
            group.bench_with_input(
                BenchmarkId::new("reassemble_and_refactor_reusing_symbolic", dofs),
                &(),
                |b, _| b.iter(|| analysis.update_material(stiffer).unwrap()),
            );
        }
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
