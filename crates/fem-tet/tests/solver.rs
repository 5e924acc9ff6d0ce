//! Solver options: the nested-dissection and AMD orderings, double and mixed precision,
//! give the same solution; mixed precision holds a single-precision factor.

use fem_tet::{
    Dirichlet, ElementOrder, FactorPrecision, Load, Material, OrderingMethod, SolverOptions,
    StaticAnalysis, generate,
};

use crate::common::*;

fn tip_load() -> Load {
    Load::Traction {
        group: "x1".into(),
        traction: [0.0, 0.0, -P / 0.01],
    }
}

/// Every ordering and precision solves the 4.9k-DOF TET10 cantilever to the same tip
/// deflection and peak von Mises stress. Double-precision direct solves with two orderings
/// differ only by rounding, ~κ(K)·ε ≈ 1e-16·1e6; mixed precision iterates until the CG
/// residual is 1e-12 of the load, below the ~1e-10 true residual that rounding leaves in
/// either solve. 1e-9 relative bounds both.
#[test]
fn orderings_and_precisions_agree() {
    let mesh = cantilever_mesh([16, 3, 3], ElementOrder::Quadratic);
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let mut reference = None;
    for ordering in [OrderingMethod::Amd, OrderingMethod::NestedDissection] {
        for precision in [FactorPrecision::Double, FactorPrecision::Mixed] {
            let options = SolverOptions {
                ordering,
                precision,
            };
            let a = StaticAnalysis::with_options(&mesh, nab, &[Dirichlet::fixed("x0")], options)
                .unwrap();
            let st = a.stats();
            assert_eq!(st.ordering, ordering);
            assert_eq!(st.precision, precision);
            let bytes = if precision == FactorPrecision::Mixed {
                4
            } else {
                8
            };
            assert_eq!(st.factor_bytes, bytes * st.factor_nnz);
            let s = a.solve(&[tip_load()]).unwrap();
            let (w, vm) = (tip_w(&mesh, &s), s.max_von_mises().0);
            eprintln!(
                "{ordering:?} {precision:?}: {} DOF, L {} values, tip w {w:.10e} m, max σ_vM {vm:.10e} Pa",
                st.free_dofs, st.factor_nnz
            );
            assert!(s.equilibrium_error < 1e-9);
            let (w0, vm0) = *reference.get_or_insert((w, vm));
            assert!(rel(w, w0).abs() < 1e-9, "tip w {w} vs {w0}");
            assert!(rel(vm, vm0).abs() < 1e-9, "σ_vM {vm} vs {vm0}");
        }
    }
}

/// The default precision is chosen by factor size: a small model gets the direct
/// double-precision solve.
#[test]
fn auto_precision_is_double_for_small_factors() {
    let mesh = cantilever_mesh([8, 2, 2], ElementOrder::Quadratic);
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let a = StaticAnalysis::new(&mesh, nab, &[Dirichlet::fixed("x0")]).unwrap();
    assert!(a.stats().factor_nnz < fem_tet::statics::AUTO_MIXED_MIN_VALUES);
    assert_eq!(a.stats().precision, FactorPrecision::Double);
}

/// `DoubleUpTo(n)` holds the f64 factor up to n values and the f32 one above, with the
/// same answer either way.
#[test]
fn double_up_to_switches_at_its_factor_size() {
    let mesh = cantilever_mesh([8, 2, 2], ElementOrder::Quadratic);
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let analysis = |precision| {
        let options = SolverOptions {
            precision,
            ..Default::default()
        };
        StaticAnalysis::with_options(&mesh, nab, &[Dirichlet::fixed("x0")], options).unwrap()
    };
    let size = analysis(FactorPrecision::Double).stats().factor_nnz;
    let at = analysis(FactorPrecision::DoubleUpTo(size));
    let below = analysis(FactorPrecision::DoubleUpTo(size - 1));
    assert_eq!(at.stats().precision, FactorPrecision::Double);
    assert_eq!(below.stats().precision, FactorPrecision::Mixed);
    let (w_at, w_below) = (
        tip_w(&mesh, &at.solve(&[tip_load()]).unwrap()),
        tip_w(&mesh, &below.solve(&[tip_load()]).unwrap()),
    );
    assert!(rel(w_below, w_at).abs() < 1e-9, "{w_below} vs {w_at}");
}

/// Re-factoring for twice the Young's modulus (same ν) halves every displacement exactly
/// (K scales with E): the mixed-precision path reuses the symbolic analysis and still
/// solves to 1e-9.
#[test]
fn mixed_precision_refactor_scales_with_young_modulus() {
    let mesh = cantilever_mesh([12, 2, 2], ElementOrder::Quadratic);
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let options = SolverOptions {
        precision: FactorPrecision::Mixed,
        ..Default::default()
    };
    let mut a =
        StaticAnalysis::with_options(&mesh, nab, &[Dirichlet::fixed("x0")], options).unwrap();
    assert_eq!(a.stats().precision, FactorPrecision::Mixed);
    assert_eq!(a.stats().ordering, OrderingMethod::NestedDissection);
    let w1 = tip_w(&mesh, &a.solve(&[tip_load()]).unwrap());
    a.update_material(Material::new(2.0 * E_NAB, NU_NAB, 7600.0).unwrap())
        .unwrap();
    let w2 = tip_w(&mesh, &a.solve(&[tip_load()]).unwrap());
    assert!(rel(2.0 * w2, w1).abs() < 1e-9, "{w1} vs 2 × {w2}");
}

/// An ill-conditioned case: a 1 m cantilever of 0.01 m square section (L/h = 100, 60
/// TET10 cells along it). κ(K) ≈ λ_max/λ_min ≈ E h / (3 E I / L³) ≈ 6e8 / 0.3 ≈ 2e9, so
/// κ·2⁻²⁴ ≫ 1 and the f32 factor is a rough preconditioner; either solution carries a
/// forward error up to κ·ε₆₄ ≈ 2e-7 (measured difference 2e-8). Forced mixed precision
/// must agree with the f64 direct solve to 1e-6, through CG or through the fallback to the
/// f64 factor.
#[test]
fn mixed_precision_on_a_slender_beam_matches_double() {
    let mesh = generate::box_mesh([1.0, 0.01, 0.01], [60, 1, 1], ElementOrder::Quadratic).unwrap();
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let load = Load::Traction {
        group: "x1".into(),
        traction: [0.0, 0.0, -1e4],
    };
    let tip = |precision| {
        let options = SolverOptions {
            precision,
            ..Default::default()
        };
        let a =
            StaticAnalysis::with_options(&mesh, nab, &[Dirichlet::fixed("x0")], options).unwrap();
        let s = a.solve(std::slice::from_ref(&load)).unwrap();
        eprintln!(
            "slender beam, {precision:?} requested, {:?} held: max |u| {:.10e} m",
            a.stats().precision,
            s.max_displacement().0
        );
        s.max_displacement().0
    };
    let (double, mixed) = (tip(FactorPrecision::Double), tip(FactorPrecision::Mixed));
    assert!(rel(mixed, double).abs() < 1e-6, "{mixed} vs {double}");
}
