//! Cell updates per second of a full time step on 64^3 and 128^3, and the pressure solve
//! time against N (O(N) expected).
//!
//! `cargo bench -p cfd-core --bench flow -- --warm-up-time 1 --measurement-time 3`

use cfd_core::{
    Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid, OutletKind, PoissonBoundary,
    PoissonConfig, PoissonSolver,
};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use std::f64::consts::PI;

/// A 3D Taylor-Green vortex in a periodic box.
fn tg3d(n: usize) -> FlowSolver {
    let grid = Grid::new([n; 3], [0.0; 3], [2.0 * PI; 3]).unwrap();
    let cfg = FlowConfig {
        density: 1.0,
        viscosity: 1e-3,
        ..FlowConfig::default()
    };
    let mut flow =
        FlowSolver::new(grid, Boundaries::all(BoundaryCondition::Periodic), cfg).unwrap();
    flow.set_velocity_with(|x| {
        [
            x[0].sin() * x[1].cos() * x[2].cos(),
            -x[0].cos() * x[1].sin() * x[2].cos(),
            0.0,
        ]
    })
    .unwrap();
    flow
}

fn step(c: &mut Criterion) {
    let mut g = c.benchmark_group("step");
    g.sample_size(10);
    for n in [64, 128] {
        let mut flow = tg3d(n);
        let dt = flow.stable_dt();
        flow.step(dt).unwrap();
        g.throughput(Throughput::Elements((n * n * n) as u64));
        g.bench_with_input(BenchmarkId::new("rk3_central_cells", n), &n, |b, _| {
            b.iter(|| flow.step(dt).unwrap())
        });
    }
    g.finish();
}

/// A 64^3 box under gravity with a jet-like source, five faces open and the sixth an
/// outlet: the cost of the openings' total-pressure faces against zero-gradient outlets.
fn open_box(c: &mut Criterion) {
    let mut g = c.benchmark_group("open_box_64");
    g.sample_size(10);
    for (name, kind) in [
        ("zero_gradient", OutletKind::ZeroGradient),
        ("opening", OutletKind::Opening),
    ] {
        let grid = Grid::new([64; 3], [-0.5; 3], [1.0; 3]).unwrap();
        let open = BoundaryCondition::Outlet(kind);
        let bcs = Boundaries::all(open.clone()).with_axis(
            0,
            open,
            BoundaryCondition::Outlet(OutletKind::NoBackflow),
        );
        let cfg = FlowConfig {
            density: 1000.0,
            viscosity: 1e-6,
            gravity: [0.0, 0.0, -9.81],
            ..FlowConfig::default()
        };
        let mut flow = FlowSolver::new(grid, bcs, cfg).unwrap();
        for cell in flow.grid().whole().iter() {
            let x = flow.grid().cell_centre(cell);
            if x[0].abs() < 0.05 && x[1].hypot(x[2]) < 0.2 {
                flow.add_source(cell, [2000.0, 0.0, 0.0]).unwrap();
            }
        }
        for _ in 0..20 {
            flow.step(2e-3).unwrap();
        }
        g.bench_function(name, |b| b.iter(|| flow.step(2e-3).unwrap()));
    }
    g.finish();
}

fn poisson(c: &mut Criterion) {
    let mut g = c.benchmark_group("poisson");
    g.sample_size(10);
    for n in [16, 32, 64, 128] {
        let grid = Grid::new([n; 3], [0.0; 3], [1.0; 3]).unwrap();
        let faces = [
            [PoissonBoundary::Neumann; 2],
            [PoissonBoundary::Neumann; 2],
            [PoissonBoundary::Neumann, PoissonBoundary::Dirichlet],
        ];
        let mut solver = PoissonSolver::new(&grid, faces).unwrap();
        let f: Vec<f64> = grid
            .whole()
            .iter()
            .map(|c| {
                let x = grid.cell_centre(c);
                (PI * x[0]).cos() * (PI * x[1]).cos() * (PI * x[2]).sin()
            })
            .collect();
        let cfg = PoissonConfig {
            tolerance: 1e-8,
            relative_tolerance: 0.0,
            ..PoissonConfig::default()
        };
        let mut phi = vec![0.0; f.len()];
        g.throughput(Throughput::Elements((n * n * n) as u64));
        g.bench_with_input(BenchmarkId::new("mgpcg_from_zero_1e-8", n), &n, |b, _| {
            b.iter(|| {
                phi.iter_mut().for_each(|v| *v = 0.0);
                solver.solve(&f, &mut phi, &cfg).unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, step, open_box, poisson);
criterion_main!(benches);
