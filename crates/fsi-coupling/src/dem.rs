//! Adapter: a `dem-hertz` simulation (Hertz–Mindlin spheres, rotating rigid mesh walls) as the
//! coupling's [`ParticleBackend`].

use crate::backend::{FluidForceHook, ParticleBackend};
use crate::error::{CouplingError, Result};

/// A `dem_hertz::Simulation` driven by the coupling through its external-force hook.
///
/// The hook runs after the contact and body forces, so the non-fluid force of each particle
/// is known there and the virtual mass can be implicit (see [`crate::coupled`]). Velocity
/// Verlet applies each hook force half at the end of its step and half at the start of the
/// next; [`ParticleBackend::applied_fluid_impulse`] counts exactly those halves, so the
/// reaction returned to the fluid equals the impulse the particles received.
pub struct DemParticles {
    sim: dem_hertz::Simulation,
    impulse: Vec<[f64; 3]>,
    /// Hook force of the last call, half of which the next step's first kick applies.
    pending: Vec<[f64; 3]>,
    calls: Vec<Vec<[f64; 3]>>,
}

impl DemParticles {
    /// Wraps `sim`. Its own buoyancy must be off (`fluid_density = 0`): the coupling's
    /// pressure-gradient force already carries buoyancy (eq. 16).
    pub fn new(sim: dem_hertz::Simulation) -> Result<Self> {
        if sim.config().fluid_density != 0.0 {
            return Err(CouplingError::InvalidParameter {
                field: "dem config.fluid_density",
                value: sim.config().fluid_density,
                limit: "0 when coupled (buoyancy comes from the fluid pressure gradient)",
            });
        }
        Ok(Self {
            sim,
            impulse: Vec::new(),
            pending: Vec::new(),
            calls: Vec::new(),
        })
    }

    /// The DEM simulation (walls, loads, impacts).
    pub fn sim(&self) -> &dem_hertz::Simulation {
        &self.sim
    }

    /// The DEM simulation, mutable (add spheres, walls, injectors).
    pub fn sim_mut(&mut self) -> &mut dem_hertz::Simulation {
        &mut self.sim
    }
}

impl ParticleBackend for DemParticles {
    fn len(&self) -> usize {
        self.sim.particles().len()
    }
    fn positions(&self) -> &[[f64; 3]] {
        self.sim.particles().positions()
    }
    fn velocities(&self) -> &[[f64; 3]] {
        self.sim.particles().velocities()
    }
    fn diameter(&self, i: usize) -> f64 {
        2.0 * self.sim.particles().radii()[i]
    }
    fn density(&self, i: usize) -> f64 {
        let r = self.sim.particles().radii()[i];
        self.sim.particles().masses()[i] / (4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
    }
    fn time_step(&self) -> f64 {
        self.sim.config().dt
    }
    fn advance(&mut self, substeps: usize, hook: &mut FluidForceHook<'_>) -> Result<()> {
        let dt = self.sim.config().dt;
        let n = self.len();
        self.impulse.clear();
        self.impulse.resize(n, [0.0; 3]);
        self.pending.resize(n, [0.0; 3]);
        for _ in 0..substeps {
            let mut used = 0;
            let calls = &mut self.calls;
            let mut external = |_t: f64,
                                p: &dem_hertz::Particles,
                                force: &mut [[f64; 3]],
                                _torque: &mut [[f64; 3]]| {
                hook(dt, p.positions(), p.velocities(), p.forces(), force);
                if calls.len() <= used {
                    calls.push(Vec::new());
                }
                calls[used].clear();
                calls[used].extend_from_slice(force);
                used += 1;
            };
            self.sim
                .step_with(&mut external)
                .map_err(|e| CouplingError::Particles(e.to_string()))?;
            // A first step (or one after a change) computes forces twice: the first call
            // drives its opening half-kick instead of the pending force.
            let end = &self.calls[used - 1];
            let start = if used >= 2 {
                &self.calls[0]
            } else {
                &self.pending
            };
            for (i, (imp, e)) in self.impulse.iter_mut().zip(end.iter()).enumerate() {
                let s = start.get(i).copied().unwrap_or([0.0; 3]);
                for k in 0..3 {
                    imp[k] += 0.5 * dt * (s[k] + e[k]);
                }
            }
            self.pending.clone_from(end);
        }
        // Spheres released by an injector during the step felt no fluid force yet (their
        // fluid state is frozen at the next coupling step): their impulse is zero.
        self.impulse.resize(self.len(), [0.0; 3]);
        Ok(())
    }
    fn applied_fluid_impulse(&self) -> &[[f64; 3]] {
        &self.impulse
    }
    fn momentum(&self) -> [f64; 3] {
        self.sim.particles().momentum()
    }
}
