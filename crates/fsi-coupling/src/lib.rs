//! Two-way unresolved CFD-DEM coupling for ice particles in water.
//!
//! This crate models the fluid–solid interaction of the seed paper (sections 2.1.1–2.1.3):
//!
//! - **Forces on particles** ([`forces`], [`drag`]): drag `F_d = ½ C_D rho A |u - v| (u - v)`
//!   (eq. 14) with the Haider–Levenspiel `C_D` (eq. 15; general with sphericity — the default —
//!   or the sphere fit), Schiller–Naumann, Ergun–Wen–Yu, and an optional Di Felice voidage
//!   correction; the pressure-gradient force `-V_p grad p` with buoyancy (eq. 16); the virtual
//!   mass `C_a rho V_p (Du/Dt - dv/dt)` with `C_a = 0.5` (eq. 17), treated implicitly by
//!   moving it into the particle's mass. Drag is semi-implicit, so particle response times
//!   shorter than the coupling step stay stable. Fluid torque on the spheres is neglected
//!   (`T_f = 0` in eq. 4).
//! - **Void fraction** ([`voidfraction`], [`grid`]): particle volumes spread with a smooth
//!   kernel (divided sphere, cloud-in-cell or Gaussian) onto a coupling grid that clusters
//!   fluid cells to at least ~3 particle diameters (the seed's "cell cluster", section 3.1),
//!   bounded below by `eps_f >= 0.4`; `eps_f` and its rate of change enter eq. 1. Particles
//!   as large as a fluid cell without the coarse grid are refused.
//! - **Reaction**: the opposite of the interphase force goes back to the fluid as `F` in
//!   eq. 2 with the same stencils, so total momentum is conserved.
//! - **Interpolation** ([`interp`]): fluid velocity, pressure gradient and material derivative
//!   at the particles, trilinear on each staggered component.
//! - **Driver** ([`coupled`]): a `Simulation` over any [`backend::FlowBackend`] and
//!   [`backend::ParticleBackend`], with sub-cycling (fixed ratio or from the flow's stable step
//!   and the DEM's critical step), body forces for the rotor ([`coupled::BodyForce`]), output
//!   callbacks and a cost report per stage. Adapters: [`cfd::CfdFlow`] (`cfd-core` finite
//!   volumes) and [`dem::DemParticles`] (`dem-hertz` with its rotating mesh walls); built-in
//!   [`backend::StillFluid`], [`backend::UniformFlow`] and [`backend::PointParticles`].
//! - **Verification cases** ([`single`], [`bed`]): a sphere released in still water (rising
//!   ice, CFDEMcoupling settling sphere), the Ergun fixed bed and minimum fluidisation
//!   (references in `data/reference/fsi_coupling_verification.toml`).
//!
//! Sources: Haider & Levenspiel (1989) Powder Technol. 58, 63; Schiller & Naumann (1933);
//! Di Felice (1994) Int. J. Multiphase Flow 20, 153; Ergun (1952); Wen & Yu (1966);
//! Gidaspow (1994); CFDEMcoupling tutorials `settlingTestMPI` and `ErgunTestMPI`.
//!
//! # Example
//!
//! A 5 mm ice sphere rising in still water:
//!
//! ```
//! use fsi_coupling::forces::Fluid;
//! use fsi_coupling::single::{SingleSphereConfig, run_single_sphere};
//!
//! let cfg = SingleSphereConfig::new(0.005, 920.0, Fluid::water())?;
//! let run = run_single_sphere(&cfg)?;
//! assert!((run.terminal_velocity - 0.0927).abs() < 0.002);
//! assert!((run.initial_acceleration - 0.5527).abs() < 0.01);
//! # Ok::<(), fsi_coupling::CouplingError>(())
//! ```
#![warn(missing_docs)]

pub mod backend;
pub mod bed;
pub mod cfd;
pub mod coupled;
pub mod dem;
pub mod drag;
pub mod error;
pub mod forces;
pub mod grid;
pub mod interp;
pub mod single;
pub mod voidfraction;

pub use error::{CouplingError, Result};
