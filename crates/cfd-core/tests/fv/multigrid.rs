//! The multigrid-preconditioned CG pressure solver: second-order accurate, and a number of
//! iterations that does not grow with N (so the cost is O(N)).

use cfd_core::{Grid, PoissonBoundary, PoissonConfig, PoissonSolver};
use std::f64::consts::PI;

fn solve(n: usize, faces: [[PoissonBoundary; 2]; 3]) -> (f64, usize) {
    let grid = Grid::new([n; 3], [0.0; 3], [1.0; 3]).unwrap();
    let mut solver = PoissonSolver::new(&grid, faces).unwrap();
    let exact = |x: [f64; 3]| (PI * x[0]).sin() * (PI * x[1]).sin() * (PI * x[2]).sin();
    let f: Vec<f64> = grid
        .whole()
        .iter()
        .map(|c| 3.0 * PI * PI * exact(grid.cell_centre(c)))
        .collect();
    let mut phi = vec![0.0; f.len()];
    let cfg = PoissonConfig {
        tolerance: 1e-9,
        relative_tolerance: 0.0,
        ..PoissonConfig::default()
    };
    let stats = solver.solve(&f, &mut phi, &cfg).unwrap();
    assert!(stats.residual <= 1e-9);
    let err = grid
        .whole()
        .iter()
        .map(|c| (phi[grid.cell_index(c)] - exact(grid.cell_centre(c))).abs())
        .fold(0.0, f64::max);
    (err, stats.iterations)
}

#[test]
fn dirichlet_poisson_is_second_order_with_bounded_iterations() {
    let faces = [[PoissonBoundary::Dirichlet; 2]; 3];
    let (e16, it16) = solve(16, faces);
    let (e32, it32) = solve(32, faces);
    let order = (e16 / e32).log2();
    eprintln!("Poisson errors {e16:e} {e32:e} order {order}, iterations {it16} {it32}");
    assert!((1.8..2.3).contains(&order), "order {order}");
    // Mesh-independent convergence: doubling N per axis (8x cells) adds at most 3 iterations.
    assert!(it32 <= it16 + 3, "iterations {it16} -> {it32}");
}

#[test]
fn periodic_neumann_mixture_converges() {
    let faces = [
        [PoissonBoundary::Periodic; 2],
        [PoissonBoundary::Neumann; 2],
        [PoissonBoundary::Neumann, PoissonBoundary::Dirichlet],
    ];
    let grid = Grid::new([16, 12, 10], [0.0; 3], [1.0, 2.0, 0.5]).unwrap();
    let mut solver = PoissonSolver::new(&grid, faces).unwrap();
    let f: Vec<f64> = grid
        .whole()
        .iter()
        .map(|c| grid.cell_centre(c)[1].sin())
        .collect();
    let mut phi = vec![0.0; f.len()];
    let cfg = PoissonConfig::default();
    let stats = solver.solve(&f, &mut phi, &cfg).unwrap();
    assert!(stats.iterations < 40, "{stats:?}");
}
