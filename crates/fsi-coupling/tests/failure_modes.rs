//! Pushed past their limits, the models return clear errors, never NaN.

use crate::reference::{rel, value};
use fsi_coupling::CouplingError;
use fsi_coupling::drag::DragModel;
use fsi_coupling::forces::{DragTreatment, Fluid, Sphere, explicit_drag_limit};
use fsi_coupling::single::{SingleSphereConfig, run_single_sphere};

fn settling(treatment: DragTreatment, dt: f64) -> SingleSphereConfig {
    let s = |k| value("settling_sphere_cfdem", k);
    let fluid = Fluid::new(
        s("fluid_density"),
        s("kinematic_viscosity") * s("fluid_density"),
    )
    .unwrap();
    let mut cfg = SingleSphereConfig::new(s("diameter_m"), s("particle_density"), fluid).unwrap();
    cfg.forces.drag.model = DragModel::SchillerNaumann;
    cfg.forces.added_mass_coefficient = 0.0;
    cfg.forces.drag_treatment = treatment;
    cfg.dt = dt;
    cfg
}

#[test]
fn coupling_step_beyond_the_explicit_drag_limit() {
    let cfg = settling(DragTreatment::Explicit, 1.0);
    let sphere = cfg.sphere;
    let beta = 3.0 * std::f64::consts::PI * cfg.fluid.viscosity * sphere.diameter;
    let limit = explicit_drag_limit(sphere.mass(), beta);
    let dt = 5.0 * limit;
    // Explicit: detected as an instability, with the limit in the message.
    let err = run_single_sphere(&settling(DragTreatment::Explicit, dt)).unwrap_err();
    match &err {
        CouplingError::Instability { reason, .. } => {
            assert!(reason.contains("explicit drag limit"), "{reason}")
        }
        other => panic!("expected an instability, got {other:?}"),
    }
    // Semi-implicit at the same step: stable and on the reference terminal velocity.
    let run = run_single_sphere(&settling(DragTreatment::SemiImplicit, dt)).unwrap();
    assert!(run.steady);
    let reference = value("settling_sphere_cfdem", "terminal_velocity");
    assert!(
        rel(run.terminal_velocity, reference) < 1e-3,
        "{} vs {reference}",
        run.terminal_velocity
    );
    // Below the limit the explicit scheme is fine too.
    let run = run_single_sphere(&settling(DragTreatment::Explicit, 0.1 * limit)).unwrap();
    assert!(rel(run.terminal_velocity, reference) < 1e-3);
}

#[test]
fn nonsense_inputs_name_the_field() {
    let err = Sphere::new(f64::NAN, 920.0).unwrap_err().to_string();
    assert!(err.contains("diameter") && err.contains("NaN"), "{err}");
    let err = Fluid::new(1000.0, -1.0).unwrap_err().to_string();
    assert!(err.contains("viscosity") && err.contains("> 0"), "{err}");
    let mut cfg = SingleSphereConfig::new(0.005, 920.0, Fluid::water()).unwrap();
    cfg.dt = 0.0;
    assert!(
        run_single_sphere(&cfg)
            .unwrap_err()
            .to_string()
            .contains("dt")
    );
}
