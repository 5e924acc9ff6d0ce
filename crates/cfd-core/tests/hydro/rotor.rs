//! Tier 2 actuator line: force conservation of the spreading, kinematic symmetry, and
//! consistency of the calibration with tier 1.

use cfd_core::fv::{Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid};
use cfd_core::potential::{Conditions, HydroError, vlm};
use cfd_core::rotor::ActuatorLine;

use crate::common::bseries_blade;

#[test]
fn spread_forces_sum_to_the_line_forces_at_any_shaft_angle() {
    let blade = bseries_blade(4, 0.55, 1.0);
    let line = ActuatorLine::new(&blade, 12, [0.0; 3]).unwrap();
    let grid = Grid::new([20, 20, 20], [-0.25; 3], [0.5; 3]).unwrap();
    let mut cfg = FlowConfig::default();
    cfg.time_step.dt_max = 1e-3;
    let mut flow = FlowSolver::new(grid, Boundaries::all(BoundaryCondition::NoSlip), cfg).unwrap();
    flow.set_velocity_with(|_| [1.25, 0.0, 0.0]).unwrap();
    let mut thrusts = Vec::new();
    for psi in [0.0, 0.3, 1.1] {
        flow.clear_sources();
        let f = line.apply(&mut flow, psi, 10.0).unwrap();
        let mut sum = [0.0; 3];
        for idx in 0..grid.num_cells() {
            let s = flow.source(grid.cell_of_index(idx));
            for (acc, v) in sum.iter_mut().zip(s) {
                *acc += v * grid.cell_volume();
            }
        }
        let total: [f64; 3] =
            std::array::from_fn(|a| f.strips.iter().map(|s| s.force[a]).sum::<f64>());
        // Exact conservation up to round-off (normalised kernel).
        for (a, (s, t)) in sum.iter().zip(total).enumerate() {
            assert!(
                (s + t).abs() < 1e-9 * f.thrust.abs().max(1.0),
                "axis {a}: {sum:?} vs {total:?}"
            );
        }
        assert!(f.thrust > 0.0 && f.torque > 0.0);
        thrusts.push(f.thrust);
    }
    // Uniform axial inflow: the rotor load does not depend on the shaft angle.
    assert!(
        thrusts
            .windows(2)
            .all(|w| (w[0] - w[1]).abs() < 1e-9 * w[0])
    );
}

#[test]
fn calibrated_line_reproduces_tier_1_in_tier_1_inflow() {
    // In the inflow tier 1 computed (relative flow at beta_i, speed omega r / cos beta_i),
    // the calibrated strips carry tier 1's circulation, so the thrust matches tier 1 up to the
    // radial discretisation and the drag/Kutta-Joukowski details: pinned at 8 %.
    let blade = bseries_blade(4, 0.55, 1.0);
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let t1 = vlm::solve(&blade, &cond, &vlm::VlmSettings::with_panels(10, 6)).unwrap();
    let line = ActuatorLine::calibrated(&blade, 20, [0.0; 3], &t1, &cond).unwrap();
    let radii: Vec<f64> = t1.radial.iter().map(|l| l.r_over_r).collect();
    let omega = 2.0 * std::f64::consts::PI * cond.rps;
    let radius = 0.5 * blade.diameter;
    let f = line
        .forces(0.0, cond.rps, cond.density, cond.viscosity, |p| {
            let r = (p[1] * p[1] + p[2] * p[2]).sqrt();
            let x = r / radius;
            let k = radii.partition_point(|&v| v < x).min(radii.len() - 1);
            let beta = t1.radial
                [k.saturating_sub(usize::from(k > 0 && (radii[k] - x) > (x - radii[k - 1])))]
            .beta_i;
            Ok::<_, HydroError>([omega * r * beta.tan(), 0.0, 0.0])
        })
        .unwrap();
    let n = cond.rps;
    let kt = f.thrust / (cond.density * n * n * blade.diameter.powi(4));
    eprintln!("actuator line KT {kt:.4} vs tier 1 {:.4}", t1.point.kt);
    assert!(
        (kt / t1.point.kt - 1.0).abs() < 0.08,
        "{kt} vs {}",
        t1.point.kt
    );
    assert_eq!(f.per_blade.len(), 4);
}
