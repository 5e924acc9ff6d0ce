//! Hertz-Mindlin sphere DEM with rigid, moving triangle-mesh walls.
//!
//! Brash models crushed ice as spheres. This crate moves them (Newton's laws, seed eqs. 3-4)
//! under contact forces between spheres and with the propeller blades, gravity, buoyancy and
//! whatever external force a coupling adds (fluid forces), and records where and how hard the
//! ice hits each blade triangle.
//!
//! # Model and sources
//! - Contact: Hertz-Mindlin, seed (Wang et al.) eqs. 5-13: normal Hertz spring
//!   `K_n = 4/3 E* sqrt(R* d_n)` with damping `N_n = sqrt(5 K_n M*) N_ndamp`,
//!   `N_ndamp = -ln e / sqrt(pi^2 + ln^2 e)`; tangential Mindlin spring `K_t = 8 G* sqrt(R* d_n)`
//!   with history, damping `N_t = sqrt(5 K_t M*) N_tdamp` and the Coulomb cap
//!   `C_fs |K_n d_n|`; a constant-directional rolling torque `mu_r R* |K_n d_n|`.
//!   Walls have R = M = infinity. Effective moduli as in LIGGGHTS `gran_model_hertz`.
//! - End of contact ([`DampingModel`]): the default lets the small tensile damping force act,
//!   which reproduces the input restitution exactly (Antypov & Elliott 2011). Clipping
//!   `F_n >= 0` raises it (0.55 for 0.5); Thornton et al. (2013) damping fixes the clipped case.
//! - Contact properties per material pair, defaults from the seed's Table 5.
//! - Time step: Rayleigh time `pi R sqrt(rho/G)/(0.1631 nu + 0.8766)` and the Hertz contact
//!   time at the impact speed, times a safety factor (as LIGGGHTS `check/timestep/gran`).
//! - Integration: velocity Verlet for translation and rotation.
//! - Neighbours: cell grid (counting sort) and Verlet lists with a skin, O(N). Walls: parry
//!   `TriMesh` BVH queried in the wall's body frame.
//! - Forces are computed per pair in parallel (rayon, the default `rayon` feature) and summed
//!   in a fixed order, so results are identical for every thread count. On one thread the
//!   loops run inline and pair forces go straight into the particles (same order, same bits).
//!
//! Verified against Hertz theory and the Chung & Ooi (2011) benchmarks (see `tests/`).
//!
//! # Using it
//! - Build a [`MaterialTable`] (particle and wall materials; pair properties default to the
//!   seed's Table 5), a [`SimConfig`] (time step, [`Domain`] with periodic axes or exits,
//!   gravity, fluid density for buoyancy, skin, [`DampingModel`]), then a [`Simulation`].
//! - Add spheres ([`Simulation::add_sphere`]), walls ([`Simulation::add_wall`]) and injectors
//!   ([`Simulation::add_injector`]).
//! - Step with [`Simulation::step_with`] / [`Simulation::run_with`] and an
//!   [`ExternalForces`] hook (a closure `FnMut(time, &Particles, &mut forces, &mut torques)` or
//!   a type): it is called once per step after the contacts, with positions at the new time and
//!   half-step velocities, and writes one force and torque per particle slot. A CFD coupling
//!   reads [`Particles::positions`], [`Particles::velocities`], [`Particles::radii`] there.
//!   Slots change when particles leave; [`Particles::ids`] are permanent.
//! - A rotating wall: [`Wall::from_mesh`] (body-frame vertices and triangles) then
//!   [`Wall::with_motion`] with a [`WallMotion`] (axis point, angular velocity vector,
//!   translation velocity). Contacts are searched in the body frame; the wall surface velocity
//!   `v + omega x (x - c)` enters the relative velocity.
//! - Wall loads: [`Wall::loads`] gives [`WallLoads`]: per-triangle force of the last step and
//!   accumulated impulse (body frame, so a blade's pressure map is `impulse . normal / area /
//!   time` with [`Wall::triangle_normals`] and [`Wall::triangle_areas`]), total force and
//!   torque about the rotation centre (world frame), and every [`Impact`] (time, triangle,
//!   world and body position, normal speed). [`WallLoadLog`] writes the history as CSV;
//!   [`write_particles_vtp`] writes the particles for ParaView, and [`write_wall_vtp`] a wall
//!   at its current pose with each triangle's impulse and last-step force.
//! - Errors ([`DemError`]): bad input names the field and limit; a time step above
//!   `safety x min(Rayleigh, Hertz)` is refused at the first step; overlaps above
//!   `max_overlap_ratio` or speeds above `max_speed` stop the run as `Unstable`.
//!
//! # Example: a sphere dropped on a rotating blade-like plate, with a fluid-drag hook
//! ```
//! use dem_hertz::{
//!     Domain, Material, MaterialTable, SimConfig, Simulation, SphereSpec, Wall, WallMotion,
//! };
//!
//! let mut materials = MaterialTable::new();
//! let ice = materials.add_particle_material(Material::seed_ice())?;
//! let steel = materials.add_wall_material(Material::new(7850.0, 2.0e11, 0.3)?)?;
//! let domain = Domain::new([-0.2; 3], [0.2; 3], [false; 3])?;
//! let mut sim = Simulation::new(SimConfig::new(1e-6, domain), materials)?;
//!
//! // A flat "blade" in the plane x = 0, spinning about the x axis at 10 rad/s.
//! let blade = Wall::from_mesh(
//!     vec![[0.0, -0.01, 0.0], [0.0, 0.01, 0.0], [0.0, 0.01, 0.1], [0.0, -0.01, 0.1]],
//!     vec![[0, 1, 2], [0, 2, 3]],
//!     steel,
//! )?
//! .with_motion(WallMotion { angular_velocity: [10.0, 0.0, 0.0], ..Default::default() })?;
//! let blade_id = sim.add_wall(blade)?;
//!
//! sim.add_sphere(SphereSpec {
//!     radius: 2.5e-3,
//!     material: ice,
//!     position: [0.003, 0.0, 0.05],
//!     velocity: [-1.0, 0.0, 0.0],
//!     angular_velocity: [0.0; 3],
//! })?;
//!
//! // External per-particle forces (e.g. drag from a CFD solver): a closure or a type
//! // implementing `ExternalForces`. It gets the particle arrays and writes forces by slot.
//! let mut drag = |_t: f64, p: &dem_hertz::Particles, f: &mut [[f64; 3]], _tq: &mut [[f64; 3]]| {
//!     for (fi, v) in f.iter_mut().zip(p.velocities()) {
//!         for k in 0..3 {
//!             fi[k] = -1e-4 * v[k];
//!         }
//!     }
//! };
//! sim.run_with(1000, &mut drag)?;
//!
//! // Loads on the blade: per triangle (body frame) and in total.
//! let loads = sim.walls()[blade_id].loads();
//! assert_eq!(loads.impact_count, 1);
//! let impulse_x: f64 = loads.triangle_impulse.iter().map(|j| j[0]).sum();
//! assert!(impulse_x < 0.0); // the sphere pushed the blade towards -x
//! # Ok::<(), dem_hertz::DemError>(())
//! ```
#![warn(missing_docs)]

mod contact;
mod error;
pub mod impact;
mod injector;
mod material;
mod math;
mod neighbor;
mod output;
#[cfg(feature = "rayon")]
mod par;
mod particles;
pub mod scenes;
mod sim;
mod wall;

pub use contact::HertzImpact;
pub use error::{DemError, Result};
pub use injector::Injector;
pub use material::{
    ContactParams, DampingModel, Material, MaterialRole, MaterialTable, seed_damping_ratio,
    thornton_damping_ratio,
};
pub use output::{
    WallLoadLog, WallLoadSample, write_particles_vtp, write_wall_vtp, write_wall_vtp_since,
};
pub use particles::{Particles, SphereSpec};
pub use sim::{Domain, ExternalForces, NoExternalForces, SimConfig, Simulation, TimeStepReport};
pub use wall::{Impact, Wall, WallLoads, WallMotion};
