//! Mass conservation: the projection leaves every cell's continuity residual (seed eq. 1)
//! within the Poisson tolerance, with eps_f = 1 and with a prescribed moving eps_f(x, t).

use cfd_core::{
    Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid, OutletKind, PoissonConfig,
};

const TOL: f64 = 1e-9;

fn channel(n: [usize; 3]) -> FlowSolver {
    let grid = Grid::new(n, [0.0; 3], [2.0, 1.0, 1.0]).unwrap();
    let inlet = BoundaryCondition::InletProfile(cfd_core::InletProfile::new(|x, _t| {
        [16.0 * x[1] * (1.0 - x[1]) * x[2] * (1.0 - x[2]), 0.0, 0.0]
    }));
    let bcs = Boundaries::all(BoundaryCondition::NoSlip)
        .with_axis(
            0,
            inlet,
            BoundaryCondition::Outlet(OutletKind::ZeroGradient),
        )
        .with_axis(2, BoundaryCondition::FreeSlip, BoundaryCondition::NoSlip);
    let cfg = FlowConfig {
        density: 1.0,
        viscosity: 0.01,
        poisson: PoissonConfig {
            tolerance: TOL,
            relative_tolerance: 0.0,
            ..PoissonConfig::default()
        },
        ..FlowConfig::default()
    };
    FlowSolver::new(grid, bcs, cfg).unwrap()
}

fn max_residual(flow: &FlowSolver, eps_rate: impl Fn([usize; 3]) -> f64) -> f64 {
    flow.grid()
        .whole()
        .iter()
        .map(|c| (flow.mass_flux_divergence(c) + eps_rate(c)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn divergence_after_projection_within_tolerance_in_every_cell() {
    let mut flow = channel([16, 8, 8]);
    // A rough, far-from-solenoidal start.
    flow.set_velocity_with(|x| [(7.0 * x[0]).sin() + x[1], (3.0 * x[2]).cos(), x[0] * x[1]])
        .unwrap();
    assert!(max_residual(&flow, |_| 0.0) > 0.1);
    flow.project().unwrap();
    let r = max_residual(&flow, |_| 0.0);
    // Recomputed independently of the solver's own residual; 10x for rounding in the
    // face-flux sums.
    assert!(r < 10.0 * TOL, "max divergence {r}");
    for _ in 0..5 {
        let rep = flow.step_adaptive().unwrap();
        assert!(rep.max_divergence <= TOL);
        let r = max_residual(&flow, |_| 0.0);
        assert!(r < 10.0 * TOL, "max divergence {r} after a step");
    }
}

#[test]
fn prescribed_moving_fluid_fraction_satisfies_eq_1() {
    let mut flow = channel([16, 8, 8]);
    let eps_at = |x: [f64; 3], t: f64| {
        let c = [0.6 + 0.5 * t, 0.5, 0.5];
        let r2: f64 = (0..3).map(|a| (x[a] - c[a]).powi(2)).sum();
        1.0 - 0.4 * (-r2 / 0.04).exp()
    };
    flow.set_fluid_fraction_with(|x| eps_at(x, 0.0)).unwrap();
    flow.step(0.02).unwrap();
    let grid = *flow.grid();
    for _ in 0..6 {
        let dt = 0.02;
        let old: Vec<f64> = grid
            .whole()
            .iter()
            .map(|c| flow.fluid_fraction(c))
            .collect();
        let t1 = flow.time() + dt;
        flow.set_fluid_fraction_with(|x| eps_at(x, t1)).unwrap();
        let rep = flow.step(dt).unwrap();
        let r = max_residual(&flow, |c| {
            (flow.fluid_fraction(c) - old[grid.cell_index(c)]) / dt
        });
        // The d eps/dt term alone is O(1) 1/s here; the residual must be at the tolerance.
        let rate = grid
            .whole()
            .iter()
            .map(|c| ((flow.fluid_fraction(c) - old[grid.cell_index(c)]) / dt).abs())
            .fold(0.0, f64::max);
        assert!(
            rate > 0.2,
            "eps_f barely changes ({rate}), the test would be empty"
        );
        assert!(
            r < 10.0 * TOL,
            "continuity residual {r} (solver says {})",
            rep.max_divergence
        );
    }
}

#[test]
fn unit_fluid_fraction_reproduces_plain_navier_stokes_bitwise() {
    let mut plain = channel([8, 6, 4]);
    let mut ones = channel([8, 6, 4]);
    ones.set_fluid_fraction(&vec![1.0; 8 * 6 * 4]).unwrap();
    for _ in 0..3 {
        plain.step(0.01).unwrap();
        ones.step(0.01).unwrap();
    }
    for c in plain.grid().whole().iter() {
        assert_eq!(plain.cell_velocity(c), ones.cell_velocity(c));
        assert_eq!(plain.pressure(c), ones.pressure(c));
    }
}
