//! Structure-of-arrays storage of the spheres.

use serde::{Deserialize, Serialize};

/// The spheres, stored as structure-of-arrays (one `Vec` per quantity, index = particle slot).
///
/// Slots are compacted (order kept) when particles leave the domain, so a slot index is only
/// valid until the next step; [`Particles::ids`] is the permanent identity of a particle.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Particles {
    pub(crate) id: Vec<u64>,
    pub(crate) radius: Vec<f64>,
    pub(crate) material: Vec<u32>,
    pub(crate) position: Vec<[f64; 3]>,
    pub(crate) velocity: Vec<[f64; 3]>,
    pub(crate) angular_velocity: Vec<[f64; 3]>,
    pub(crate) force: Vec<[f64; 3]>,
    pub(crate) torque: Vec<[f64; 3]>,
    pub(crate) mass: Vec<f64>,
    pub(crate) inv_mass: Vec<f64>,
    pub(crate) inv_inertia: Vec<f64>,
    pub(crate) next_id: u64,
}

/// One sphere to add: the initial state a caller chooses.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SphereSpec {
    /// Radius \[m\].
    pub radius: f64,
    /// Index into the material table.
    pub material: usize,
    /// Centre position \[m\].
    pub position: [f64; 3],
    /// Velocity [m/s].
    pub velocity: [f64; 3],
    /// Angular velocity [rad/s].
    pub angular_velocity: [f64; 3],
}

impl Particles {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.id.len()
    }

    /// Whether there is no particle.
    pub fn is_empty(&self) -> bool {
        self.id.is_empty()
    }

    /// Permanent identities, in slot order.
    pub fn ids(&self) -> &[u64] {
        &self.id
    }

    /// Radii \[m\].
    pub fn radii(&self) -> &[f64] {
        &self.radius
    }

    /// Material indices.
    pub fn materials(&self) -> &[u32] {
        &self.material
    }

    /// Centre positions \[m\].
    pub fn positions(&self) -> &[[f64; 3]] {
        &self.position
    }

    /// Velocities [m/s].
    pub fn velocities(&self) -> &[[f64; 3]] {
        &self.velocity
    }

    /// Angular velocities [rad/s].
    pub fn angular_velocities(&self) -> &[[f64; 3]] {
        &self.angular_velocity
    }

    /// Total force of the last step (contacts, external hook, gravity, buoyancy) \[N\].
    pub fn forces(&self) -> &[[f64; 3]] {
        &self.force
    }

    /// Total torque of the last step [N m].
    pub fn torques(&self) -> &[[f64; 3]] {
        &self.torque
    }

    /// Masses \[kg\].
    pub fn masses(&self) -> &[f64] {
        &self.mass
    }

    /// Mutable velocities, e.g. to impose a state between steps.
    pub fn velocities_mut(&mut self) -> &mut [[f64; 3]] {
        &mut self.velocity
    }

    /// Mutable angular velocities.
    pub fn angular_velocities_mut(&mut self) -> &mut [[f64; 3]] {
        &mut self.angular_velocity
    }

    /// Slot of the particle with identity `id`, if it still exists.
    pub fn slot_of(&self, id: u64) -> Option<usize> {
        // Ids are increasing in slot order (appended, compacted in order).
        self.id.binary_search(&id).ok()
    }

    /// Translational plus rotational kinetic energy \[J\], summed in slot order.
    pub fn kinetic_energy(&self) -> f64 {
        (0..self.len())
            .map(|i| {
                let v = self.velocity[i];
                let w = self.angular_velocity[i];
                0.5 * self.mass[i] * dot(v, v) + 0.5 * dot(w, w) / self.inv_inertia[i]
            })
            .sum()
    }

    /// Total linear momentum [kg m/s].
    pub fn momentum(&self) -> [f64; 3] {
        let mut p = [0.0; 3];
        for i in 0..self.len() {
            for (k, pk) in p.iter_mut().enumerate() {
                *pk += self.mass[i] * self.velocity[i][k];
            }
        }
        p
    }

    pub(crate) fn push(&mut self, s: &SphereSpec, density: f64) -> u64 {
        let mass = density * 4.0 / 3.0 * std::f64::consts::PI * s.radius.powi(3);
        let inertia = 0.4 * mass * s.radius * s.radius;
        let id = self.next_id;
        self.next_id += 1;
        self.id.push(id);
        self.radius.push(s.radius);
        self.material.push(s.material as u32);
        self.position.push(s.position);
        self.velocity.push(s.velocity);
        self.angular_velocity.push(s.angular_velocity);
        self.force.push([0.0; 3]);
        self.torque.push([0.0; 3]);
        self.mass.push(mass);
        self.inv_mass.push(1.0 / mass);
        self.inv_inertia.push(1.0 / inertia);
        id
    }

    /// Keeps the particles for which `keep\[slot\]` is true, in order.
    pub(crate) fn retain(&mut self, keep: &[bool]) {
        fn filter<T: Copy>(v: &mut Vec<T>, keep: &[bool]) {
            let mut k = 0;
            for i in 0..v.len() {
                if keep[i] {
                    v[k] = v[i];
                    k += 1;
                }
            }
            v.truncate(k);
        }
        filter(&mut self.id, keep);
        filter(&mut self.radius, keep);
        filter(&mut self.material, keep);
        filter(&mut self.position, keep);
        filter(&mut self.velocity, keep);
        filter(&mut self.angular_velocity, keep);
        filter(&mut self.force, keep);
        filter(&mut self.torque, keep);
        filter(&mut self.mass, keep);
        filter(&mut self.inv_mass, keep);
        filter(&mut self.inv_inertia, keep);
    }
}

#[inline]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
