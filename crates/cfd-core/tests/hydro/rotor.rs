//! Tier 2 actuator line: force conservation of the spreading, kinematic symmetry, and
//! consistency of the calibration with tier 1.

use cfd_core::fv::{Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid};
use cfd_core::potential::{Conditions, HydroError, vlm};
use cfd_core::rotor::{ActuatorLine, TrimTarget};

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
    let kq = f.torque / (cond.density * n * n * blade.diameter.powi(5));
    eprintln!(
        "actuator line KT {kt:.4} vs tier 1 {:.4}, 10KQ {:.4} vs {:.4}",
        t1.point.kt,
        10.0 * kq,
        10.0 * t1.point.kq
    );
    assert!(
        (kt / t1.point.kt - 1.0).abs() < 0.08,
        "{kt} vs {}",
        t1.point.kt
    );
    assert_eq!(f.per_blade.len(), 4);
}

/// Inflow that gives every strip of `line` a relative velocity of the magnitude
/// omega r / cos(angle(strip)) at the angle `angle(strip) + offset`: the relative velocity
/// turned by `offset` at constant speed, as a missing induced velocity normal to it turns it.
fn inflow_with_angle(
    line: &ActuatorLine,
    rps: f64,
    angle: impl Fn(usize) -> f64,
    offset: f64,
) -> impl FnMut([f64; 3]) -> Result<[f64; 3], HydroError> {
    let omega = 2.0 * std::f64::consts::PI * rps;
    let radius = 0.5 * line.diameter;
    let radii: Vec<f64> = line.strips.iter().map(|s| s.r_over_r).collect();
    let angles: Vec<f64> = (0..radii.len()).map(angle).collect();
    move |p| {
        let r = (p[1] * p[1] + p[2] * p[2]).sqrt();
        let k = (0..radii.len())
            .min_by(|&a, &b| {
                (radii[a] * radius - r)
                    .abs()
                    .total_cmp(&(radii[b] * radius - r).abs())
            })
            .unwrap_or(0);
        let speed = omega * r / angles[k].cos();
        let beta = angles[k] + offset;
        // Swirl u_t along e_theta = (0, z / r, -y / r): omega r - u_t = W cos(beta).
        let u_t = omega * r - speed * beta.cos();
        Ok([speed * beta.sin(), u_t * p[2] / r, -u_t * p[1] / r])
    }
}

#[test]
fn trimming_the_force_gives_tier_1_loads_whatever_induction_the_line_misses() {
    // The smeared line's symptom, imposed: every strip samples a relative velocity turned
    // 2 or 4 degrees flatter than the one its tier-1 force direction needs. Trimmed on
    // circulation, the line keeps tier 1's circulation but tilts its lift toward thrust, so
    // the torque falls with the missing angle; trimmed on the force, it carries tier 1's
    // strip forces either way. Measured (16 strips on the 10 x 6 lattice's loads): 10KQ
    // -4.5 % / -12.6 % from tier 1 on circulation; on the force KT -0.06 % and 10KQ +0.13 %
    // for both angles (the force targets are tier 1's loads averaged over each strip's span,
    // which add up to its totals; interpolated at the strip midpoints they gave +3.1 / +3.3 %).
    let blade = bseries_blade(4, 0.55, 1.0);
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let t1 = vlm::solve(&blade, &cond, &vlm::VlmSettings::with_panels(10, 6)).unwrap();
    let base = ActuatorLine::calibrated(&blade, 16, [0.0; 3], &t1, &cond).unwrap();
    let target = |k: usize| base.strips[k].target_inflow_angle.unwrap();
    let (rho, nu, n, d) = (cond.density, cond.viscosity, cond.rps, blade.diameter);
    let trimmed = |trim_target: TrimTarget, deficit_deg: f64| {
        let mut line = base.clone();
        line.trim_target = trim_target;
        let deficit = -deficit_deg.to_radians();
        for _ in 0..80 {
            let f = line
                .forces(
                    0.0,
                    n,
                    rho,
                    nu,
                    inflow_with_angle(&base, n, target, deficit),
                )
                .unwrap();
            line.trim(&f, 0.5).unwrap();
        }
        let f = line
            .forces(
                0.0,
                n,
                rho,
                nu,
                inflow_with_angle(&base, n, target, deficit),
            )
            .unwrap();
        let kt = f.thrust / (rho * n * n * d.powi(4));
        let kq = f.torque / (rho * n * n * d.powi(5));
        (kt / t1.point.kt - 1.0, kq / t1.point.kq - 1.0)
    };
    let (c2, c4) = (
        trimmed(TrimTarget::Circulation, 2.0),
        trimmed(TrimTarget::Circulation, 4.0),
    );
    let (f2, f4) = (
        trimmed(TrimTarget::Force, 2.0),
        trimmed(TrimTarget::Force, 4.0),
    );
    eprintln!(
        "KQ error: circulation {:+.2} / {:+.2} %, force {:+.2} / {:+.2} %; KT error on the force {:+.2} / {:+.2} %",
        100.0 * c2.1,
        100.0 * c4.1,
        100.0 * f2.1,
        100.0 * f4.1,
        100.0 * f2.0,
        100.0 * f4.0
    );
    assert!(
        c4.1 < c2.1 - 0.03,
        "the circulation trim loses torque with the angle"
    );
    for (kt, kq) in [f2, f4] {
        assert!(
            kt.abs() < 0.01 && kq.abs() < 0.01,
            "KT {kt:+.4}, KQ {kq:+.4}"
        );
    }
    assert!((f2.0 - f4.0).abs() < 1e-3 && (f2.1 - f4.1).abs() < 1e-3);
}
