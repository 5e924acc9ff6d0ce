//! Failure modes: too large a time step, blow-up detection, bad input.

use dem_hertz::{DemError, Domain, Material, MaterialTable, SimConfig, Simulation, SphereSpec};

fn packed_pair(dt: f64, safety: f64) -> Simulation {
    let mut materials = MaterialTable::new();
    let ice = materials
        .add_particle_material(Material::seed_ice())
        .unwrap();
    let domain = Domain::new([-0.1; 3], [0.1; 3], [false; 3]).unwrap();
    let mut config = SimConfig::new(dt, domain);
    config.safety = safety;
    config.gravity = [0.0; 3];
    let mut sim = Simulation::new(config, materials).unwrap();
    for (z, v) in [(0.0, 2.0), (5.2e-3, -2.0)] {
        let spec = SphereSpec {
            radius: 2.5e-3,
            material: ice,
            position: [0.0, 0.0, z],
            velocity: [0.0, 0.0, v],
            angular_velocity: [0.0; 3],
        };
        sim.add_sphere(spec).unwrap();
    }
    sim
}

fn all_finite(sim: &Simulation) -> bool {
    let p = sim.particles();
    p.positions()
        .iter()
        .chain(p.velocities())
        .flatten()
        .all(|c| c.is_finite())
}

/// dt = 2 x critical is refused before any step, naming both steps; the state stays finite.
#[test]
fn twice_the_critical_step_is_an_error() {
    let probe = packed_pair(1e-9, 0.2);
    let critical = probe.time_step_report().critical;
    let mut sim = packed_pair(2.0 * critical, 0.2);
    let err = sim.step().unwrap_err();
    assert!(matches!(err, DemError::TimeStepTooLarge { .. }), "{err}");
    assert!(err.to_string().contains("critical"), "{err}");
    assert_eq!(sim.steps(), 0);
    assert!(all_finite(&sim));
}

/// With the check relaxed (safety 50) a step of several contact times makes the spheres
/// interpenetrate; the run stops with `Unstable` before any NaN reaches the state.
#[test]
fn blow_up_is_detected() {
    let probe = packed_pair(1e-9, 50.0);
    let r = probe.time_step_report();
    let mut sim = packed_pair(0.9 * r.critical, 50.0);
    let mut result = Ok(());
    for _ in 0..1000 {
        result = sim.step();
        if result.is_err() {
            break;
        }
    }
    let err = result.unwrap_err();
    assert!(matches!(err, DemError::Unstable { .. }), "{err}");
    assert!(all_finite(&sim));
}

/// Bad inputs name their field.
#[test]
fn invalid_inputs_name_the_field() {
    let err = Material::new(920.0, -1.0, 0.3).unwrap_err();
    assert!(err.to_string().contains("material.young"), "{err}");
    let err = Domain::new([0.0; 3], [1.0, 1.0, -1.0], [false; 3]).unwrap_err();
    assert!(err.to_string().contains("domain.max"), "{err}");
    let mut sim = packed_pair(1e-8, 0.2);
    let spec = SphereSpec {
        radius: f64::NAN,
        material: 0,
        position: [0.0; 3],
        velocity: [0.0; 3],
        angular_velocity: [0.0; 3],
    };
    assert!(
        sim.add_sphere(spec)
            .unwrap_err()
            .to_string()
            .contains("sphere.radius")
    );
    let spec = SphereSpec {
        radius: 1e-3,
        material: 7,
        ..spec
    };
    assert!(
        sim.add_sphere(spec)
            .unwrap_err()
            .to_string()
            .contains("sphere.material")
    );
}
