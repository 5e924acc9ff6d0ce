//! Failure modes: an unstable fixed dt (CFL 5) and bad inputs are errors, never NaN.

use cfd_core::{
    Boundaries, BoundaryCondition, FlowConfig, FlowError, FlowSolver, Grid, TimeStepControl,
};

fn periodic_box(n: usize) -> FlowSolver {
    let grid = Grid::new([n, n, n], [0.0; 3], [1.0; 3]).unwrap();
    let cfg = FlowConfig {
        density: 1.0,
        viscosity: 1e-4,
        ..FlowConfig::default()
    };
    FlowSolver::new(grid, Boundaries::all(BoundaryCondition::Periodic), cfg).unwrap()
}

#[test]
fn cfl_5_fixed_step_is_refused_with_the_courant_number() {
    let mut flow = periodic_box(16);
    flow.set_velocity_with(|x| [1.0 + 0.1 * (std::f64::consts::TAU * x[1]).sin(), 0.0, 0.0])
        .unwrap();
    let h = 1.0 / 16.0;
    let dt = 5.0 * h / 1.1; // Courant number 5 at the fastest cell
    match flow.step(dt) {
        Err(FlowError::UnstableTimeStep {
            number,
            value,
            limit,
            ..
        }) => {
            assert_eq!(number, "Courant number");
            assert!((value - 5.0).abs() < 0.05, "Courant {value}");
            assert!(limit < 2.0);
        }
        other => panic!("expected an unstable-step error, got {other:?}"),
    }
    // Nothing changed, nothing is NaN, and a stable step still works.
    assert_eq!(flow.time(), 0.0);
    assert!(
        flow.velocity_at([0.5; 3])
            .unwrap()
            .iter()
            .all(|v| v.is_finite())
    );
    assert!(flow.step_adaptive().is_ok());
}

#[test]
fn viscous_limit_is_refused_too() {
    let grid = Grid::new([8, 8, 8], [0.0; 3], [1.0; 3]).unwrap();
    let cfg = FlowConfig {
        density: 1.0,
        viscosity: 1.0,
        ..FlowConfig::default()
    };
    let mut flow = FlowSolver::new(grid, Boundaries::all(BoundaryCondition::NoSlip), cfg).unwrap();
    let err = flow.step(0.1).unwrap_err();
    assert!(
        matches!(
            err,
            FlowError::UnstableTimeStep {
                number: "viscous number",
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn bad_inputs_name_the_field() {
    let grid = Grid::new([4, 4, 4], [0.0; 3], [1.0; 3]).unwrap();
    let bcs = Boundaries::all(BoundaryCondition::NoSlip);
    let bad = FlowConfig {
        viscosity: f64::NAN,
        ..FlowConfig::default()
    };
    let e = FlowSolver::new(grid, bcs.clone(), bad).err().unwrap();
    assert!(e.to_string().contains("viscosity"), "{e}");
    let bad = FlowConfig {
        time_step: TimeStepControl {
            cfl: 3.0,
            ..TimeStepControl::default()
        },
        ..FlowConfig::default()
    };
    assert!(
        FlowSolver::new(grid, bcs.clone(), bad)
            .err()
            .unwrap()
            .to_string()
            .contains("cfl")
    );
    assert!(Grid::new([0, 4, 4], [0.0; 3], [1.0; 3]).is_err());
    assert!(
        Grid::new([4, 4, 4], [0.0; 3], [1.0, -1.0, 1.0])
            .err()
            .unwrap()
            .to_string()
            .contains("lengths")
    );
    let half_periodic =
        bcs.clone()
            .with_axis(0, BoundaryCondition::Periodic, BoundaryCondition::NoSlip);
    assert!(FlowSolver::new(grid, half_periodic, FlowConfig::default()).is_err());
    let mut flow = FlowSolver::new(grid, bcs, FlowConfig::default()).unwrap();
    let mut eps = vec![1.0; 64];
    eps[5] = 0.01;
    let e = flow.set_fluid_fraction(&eps).unwrap_err();
    assert!(
        matches!(
            e,
            FlowError::FluidFraction {
                cell: [1, 1, 0],
                ..
            }
        ),
        "{e}"
    );
    assert!(flow.add_source([0, 0, 0], [f64::NAN, 0.0, 0.0]).is_err());
    assert!(flow.velocity_at([2.0, 0.5, 0.5]).is_err());
    assert!(flow.step(-1.0).is_err());
}
