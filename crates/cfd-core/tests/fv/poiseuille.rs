//! Plane Poiseuille flow between no-slip walls, periodic along the flow, driven by a uniform
//! body force G (the momentum-source field): u(y) = G y (h - y) / (2 rho nu).

use cfd_core::{Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid};

#[test]
fn parabola_within_1e_3_on_32_cells() {
    let (n, h, nu, rho, g) = (32, 1.0, 0.1, 1.0, 0.8);
    let grid = Grid::new([1, n, 1], [0.0; 3], [h / n as f64, h, h / n as f64]).unwrap();
    let bcs = Boundaries::all(BoundaryCondition::Periodic).with_axis(
        1,
        BoundaryCondition::NoSlip,
        BoundaryCondition::NoSlip,
    );
    let cfg = FlowConfig {
        density: rho,
        viscosity: nu,
        ..FlowConfig::default()
    };
    let mut flow = FlowSolver::new(grid, bcs, cfg).unwrap();
    let exact = |y: f64| g * y * (h - y) / (2.0 * rho * nu);
    // Start from the exact profile; the run must hold it (and lose the start-up transient
    // of the discrete solution, which differs by O(h^2)).
    flow.set_velocity_with(|x| [exact(x[1]), 0.0, 0.0]).unwrap();
    for j in 0..n {
        flow.add_source([0, j, 0], [g, 0.0, 0.0]).unwrap();
    }
    let mut steady = false;
    for _ in 0..20_000 {
        let r = flow.step_adaptive().unwrap();
        if r.max_change_rate < 1e-9 {
            steady = true;
            break;
        }
    }
    assert!(steady, "no steady state");
    let u_max = exact(0.5 * h);
    for j in [0, 1, 2, n / 2] {
        let y = (j as f64 + 0.5) * h / n as f64;
        eprintln!(
            "j {j}: u {} exact {}",
            flow.face_velocity(0, [0, j, 0]),
            exact(y)
        );
    }
    let err = (0..n)
        .map(|j| {
            let y = (j as f64 + 0.5) * h / n as f64;
            (flow.face_velocity(0, [0, j, 0]) - exact(y)).abs() / u_max
        })
        .fold(0.0, f64::max);
    // The mirror-ghost wall condition shifts the discrete solution uniformly by
    // G dy^2 / (8 rho nu), i.e. (dy/h)^2 = 9.8e-4 of u_max on 32 cells.
    assert!(err < 1e-3, "max error / u_max = {err}");
    let predicted = (1.0 / n as f64).powi(2);
    assert!(
        (err / predicted - 1.0).abs() < 0.05,
        "error {err}, predicted wall shift {predicted}"
    );
}
