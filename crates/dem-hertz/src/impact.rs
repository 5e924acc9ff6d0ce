//! Single-impact experiments: one sphere against a rigid plane or against a second sphere.
//!
//! This is the set-up of the Chung & Ooi (2011) benchmarks. The contact normal is `+z`; the
//! impacting sphere moves with `speed (sin angle, 0, -cos angle)` and spins about `+y`.

use crate::contact::HertzImpact;
use crate::error::{DemError, Result, finite, in_range, non_negative, positive};
use crate::material::{ContactParams, DampingModel, Material, MaterialTable};
use crate::particles::SphereSpec;
use crate::sim::{Domain, SimConfig, Simulation};
use crate::wall::Wall;
use serde::{Deserialize, Serialize};

/// What the sphere hits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Target {
    /// A rigid plane (E = infinity) at z = 0.
    Wall,
    /// A second sphere centred at the origin.
    Sphere {
        /// Radius \[m\].
        radius: f64,
        /// Material.
        material: Material,
        /// Initial velocity [m/s].
        velocity: [f64; 3],
        /// Initial angular velocity [rad/s].
        angular_velocity: [f64; 3],
    },
}

/// Inputs of one impact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ImpactCase {
    /// Radius of the impacting sphere \[m\].
    pub radius: f64,
    /// Its material.
    pub material: Material,
    /// What it hits.
    pub target: Target,
    /// Impact speed [m/s].
    pub speed: f64,
    /// Angle between the velocity and the inward normal \[deg\] (0 = head-on).
    pub angle_deg: f64,
    /// Spin about +y [rad/s].
    pub spin: f64,
    /// Contact coefficients.
    pub contact: ContactParams,
    /// End-of-contact damping treatment.
    pub damping: DampingModel,
    /// Time steps per Hertz contact time (sets dt).
    pub steps_per_contact: f64,
}

impl ImpactCase {
    /// A head-on impact on a rigid wall with the default damping and 1000 steps per contact.
    pub fn on_wall(radius: f64, material: Material, speed: f64, contact: ContactParams) -> Self {
        Self {
            radius,
            material,
            target: Target::Wall,
            speed,
            angle_deg: 0.0,
            spin: 0.0,
            contact,
            damping: DampingModel::default(),
            steps_per_contact: 1000.0,
        }
    }

    /// The Hertz solution for the normal part of this impact.
    pub fn hertz(&self) -> HertzImpact {
        let m1 = self.material.density * 4.0 / 3.0 * std::f64::consts::PI * self.radius.powi(3);
        let c1 = (1.0 - self.material.poisson.powi(2)) / self.material.young;
        let vn1 = self.speed * self.angle_deg.to_radians().cos();
        match self.target {
            Target::Wall => HertzImpact::new(m1, self.radius, 1.0 / c1, vn1),
            Target::Sphere {
                radius,
                material,
                velocity,
                ..
            } => {
                let m2 = material.density * 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
                let c2 = (1.0 - material.poisson.powi(2)) / material.young;
                HertzImpact::new(
                    m1 * m2 / (m1 + m2),
                    self.radius * radius / (self.radius + radius),
                    1.0 / (c1 + c2),
                    vn1 + velocity[2],
                )
            }
        }
    }
}

/// Measured outcome of one impact.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ImpactOutcome {
    /// Duration of the contact (overlap > 0), zero crossings interpolated \[s\].
    pub contact_time_s: f64,
    /// Largest normal contact force \[N\].
    pub max_force_n: f64,
    /// Largest overlap \[m\].
    pub max_overlap_m: f64,
    /// Normal restitution -v_n'/v_n of the relative centre velocity.
    pub restitution_normal: f64,
    /// Tangential restitution v_t'/v_t of the impacting sphere's centre (NaN if v_t = 0).
    pub tangential_restitution: f64,
    /// Rebound angle of the contact point, atan(v_ct' / v_n') \[deg\].
    pub rebound_angle_deg: f64,
    /// Spin of the impacting sphere about +y after the impact [rad/s].
    pub angular_velocity_rad_s: f64,
    /// Tangential velocity of the contact point before the impact [m/s].
    pub contact_point_tangential_in: f64,
    /// Tangential velocity of the contact point after the impact [m/s].
    pub contact_point_tangential_out: f64,
    /// Velocity of the impacting sphere after the impact [m/s].
    pub velocity_out: [f64; 3],
    /// Velocity of the target sphere after the impact (zero for a wall) [m/s].
    pub target_velocity_out: [f64; 3],
    /// Spin of the target sphere about +y after the impact [rad/s].
    pub target_angular_velocity_rad_s: f64,
    /// Total kinetic energy before and after \[J\].
    pub kinetic_energy: [f64; 2],
    /// Time step used \[s\].
    pub dt_s: f64,
    /// Steps taken.
    pub steps: u64,
}

/// Runs one impact to separation.
pub fn run_impact(case: &ImpactCase) -> Result<ImpactOutcome> {
    positive("impact.radius", case.radius)?;
    positive("impact.speed", case.speed)?;
    in_range(
        "impact.angle_deg",
        case.angle_deg,
        0.0,
        89.9,
        "in [0, 89.9]",
    )?;
    finite("impact.spin", case.spin)?;
    positive("impact.steps_per_contact", case.steps_per_contact)?;
    non_negative("impact.contact.friction", case.contact.friction)?;
    let hertz = case.hertz();
    let dt = hertz.contact_time / case.steps_per_contact;
    let mut sim = build(case, dt)?;
    let (n_axis, r_sum) = match case.target {
        Target::Wall => (None, case.radius),
        Target::Sphere { radius, .. } => (Some(1), case.radius + radius),
    };
    let overlap = |sim: &Simulation| -> f64 {
        let x = sim.particles().positions();
        match n_axis {
            None => r_sum - x[0][2],
            Some(j) => r_sum - dist(x[0], x[j]),
        }
    };
    let ke0 = sim.particles().kinetic_energy();
    let (v_in, w_in) = (
        sim.particles().velocities().to_vec(),
        sim.particles().angular_velocities().to_vec(),
    );
    let mut prev = overlap(&sim);
    let (mut t_in, mut t_out) = (f64::NAN, f64::NAN);
    let (mut max_f, mut max_d) = (0.0f64, 0.0f64);
    let limit = (20.0 * case.steps_per_contact) as u64 + 10_000;
    while sim.steps() < limit {
        sim.step()?;
        let d = overlap(&sim);
        let t = sim.time();
        if prev <= 0.0 && d > 0.0 && t_in.is_nan() {
            t_in = t - dt * d / (d - prev);
        }
        if d > 0.0 {
            max_d = max_d.max(d);
            let f = sim.particles().forces()[0];
            let n = normal(&sim, n_axis);
            max_f = max_f.max(f[0] * n[0] + f[1] * n[1] + f[2] * n[2]);
        }
        if prev > 0.0 && d <= 0.0 {
            t_out = t - dt * d / (d - prev);
            break;
        }
        prev = d;
    }
    if t_out.is_nan() {
        return Err(DemError::Unstable {
            time: sim.time(),
            step: sim.steps(),
            reason: "the spheres did not separate".into(),
        });
    }
    // One more step so the final half kick has no contact force in it.
    sim.step()?;
    Ok(outcome(
        case,
        &sim,
        &v_in,
        &w_in,
        [ke0, 0.0],
        [t_in, t_out],
        max_f,
        max_d,
        dt,
    ))
}

fn build(case: &ImpactCase, dt: f64) -> Result<Simulation> {
    let mut materials = MaterialTable::new();
    let m1 = materials.add_particle_material(case.material)?;
    let reach = 20.0
        * case.radius.max(match case.target {
            Target::Sphere { radius, .. } => radius,
            Target::Wall => 0.0,
        });
    let domain = Domain::new([-reach; 3], [reach; 3], [false; 3])?;
    let mut config = SimConfig::new(dt, domain);
    config.gravity = [0.0; 3];
    config.skin = 0.1 * case.radius;
    config.damping = case.damping;
    config.safety = 1.0;
    let (s, c) = case.angle_deg.to_radians().sin_cos();
    let v1 = [case.speed * s, 0.0, -case.speed * c];
    let gap = 1e-3 * case.radius;
    let z1;
    let mut target_spec = None;
    match case.target {
        Target::Wall => {
            let w = materials.add_wall_material(case.material)?;
            materials.set_contact(m1, w, case.contact)?;
            z1 = case.radius + gap;
            target_spec = Some(Err(w));
        }
        Target::Sphere {
            radius,
            material,
            velocity,
            angular_velocity,
        } => {
            let m2 = materials.add_particle_material(material)?;
            materials.set_contact(m1, m2, case.contact)?;
            materials.set_contact(m1, m1, case.contact)?;
            materials.set_contact(m2, m2, case.contact)?;
            z1 = case.radius + radius + gap;
            target_spec = target_spec.or(Some(Ok(SphereSpec {
                radius,
                material: m2,
                position: [0.0; 3],
                velocity,
                angular_velocity,
            })));
        }
    }
    let mut sim = Simulation::new(config, materials)?;
    sim.add_sphere(SphereSpec {
        radius: case.radius,
        material: m1,
        position: [0.0, 0.0, z1],
        velocity: v1,
        angular_velocity: [0.0, case.spin, 0.0],
    })?;
    match target_spec {
        Some(Ok(spec)) => {
            sim.add_sphere(spec)?;
        }
        Some(Err(w)) => {
            sim.add_wall(Wall::plane([0.0; 3], [0.0, 0.0, 1.0], 0.5 * reach, w)?)?;
        }
        None => {}
    }
    Ok(sim)
}

fn dist(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

fn normal(sim: &Simulation, n_axis: Option<usize>) -> [f64; 3] {
    let x = sim.particles().positions();
    match n_axis {
        None => [0.0, 0.0, 1.0],
        Some(j) => {
            let d = dist(x[0], x[j]);
            std::array::from_fn(|k| (x[0][k] - x[j][k]) / d)
        }
    }
}

#[allow(clippy::too_many_arguments)]
fn outcome(
    case: &ImpactCase,
    sim: &Simulation,
    v_in: &[[f64; 3]],
    w_in: &[[f64; 3]],
    mut ke: [f64; 2],
    times: [f64; 2],
    max_force: f64,
    max_overlap: f64,
    dt: f64,
) -> ImpactOutcome {
    let p = sim.particles();
    let (v, w) = (p.velocities(), p.angular_velocities());
    let two = p.len() > 1;
    let rel = |v: &[[f64; 3]], k: usize| if two { v[0][k] - v[1][k] } else { v[0][k] };
    let r = case.radius;
    // Contact point of sphere 1 at -r e_z: its tangential (x) velocity is v_x - r w_y; the
    // target's contact point sits at +r2 e_z: v_x + r2 w_y.
    let r2 = match case.target {
        Target::Sphere { radius, .. } => radius,
        Target::Wall => 0.0,
    };
    let contact_t = |v: &[[f64; 3]], w: &[[f64; 3]]| {
        let own = v[0][0] - r * w[0][1];
        if two {
            own - (v[1][0] + r2 * w[1][1])
        } else {
            own
        }
    };
    let vt_in = contact_t(v_in, w_in);
    let vt_out = contact_t(v, w);
    ke[1] = p.kinetic_energy();
    ImpactOutcome {
        contact_time_s: times[1] - times[0],
        max_force_n: max_force,
        max_overlap_m: max_overlap,
        restitution_normal: -rel(v, 2) / rel(v_in, 2),
        tangential_restitution: if v_in[0][0] != 0.0 {
            v[0][0] / v_in[0][0]
        } else {
            f64::NAN
        },
        rebound_angle_deg: (vt_out / rel(v, 2)).atan().to_degrees(),
        angular_velocity_rad_s: w[0][1],
        contact_point_tangential_in: vt_in,
        contact_point_tangential_out: vt_out,
        velocity_out: v[0],
        target_velocity_out: if two { v[1] } else { [0.0; 3] },
        target_angular_velocity_rad_s: if two { w[1][1] } else { 0.0 },
        kinetic_energy: ke,
        dt_s: dt,
        steps: sim.steps(),
    }
}
