//! Flow solvers of Brash: the volume-averaged incompressible flow around the propeller and
//! the ice (finite volumes, [`fv`]), and the propeller's potential-flow hydrodynamics.
//!
//! # Finite-volume flow ([`fv`])
//!
//! The fluid half of the seed's CFD-DEM (Norouzi et al. 2016, seed eqs. 1-2):
//!
//! ```text
//! d(eps_f)/dt + div(eps_f u) = 0                                                   (1)
//! d(eps_f u)/dt + div(eps_f u u) = -eps_f grad p / rho - F / rho
//!                                  + div(eps_f nu_eff (grad u + grad u^T)) + eps_f g  (2)
//! ```
//!
//! on a uniform staggered (MAC) Cartesian grid, advanced by a fractional-step projection
//! with SSP Runge-Kutta (RK2 or RK3) stages, central or TVD/QUICK-limited convection, and
//! a multigrid-preconditioned CG pressure solve. `F` is the momentum-source field that the
//! actuator line and the particle coupling fill ([`FlowSolver::add_source`],
//! [`FlowSolver::add_point_force`]); `eps_f` is set per step
//! ([`FlowSolver::set_fluid_fraction`]). With `eps_f = 1` the scheme is exactly the
//! incompressible Navier-Stokes projection method. Verified against Ghia et al. (1982),
//! the Taylor-Green vortex and plane Poiseuille flow (`tests/`, `docs/cfd-core.md`).
//!
//! Turbulence: the seed ran SST k-omega RANS on a 3.9 M-cell overset mesh. This solver
//! is laminar by default with a Smagorinsky LES option instead: unresolved CFD-DEM needs
//! fluid cells larger than the ice spheres, so the grid is coarse and the rotor is an
//! actuator line; a RANS closure would add two transport equations and wall functions
//! whose calibration does not carry over to body-force rotors in particle-laden flow,
//! while the unsteady blade-passage and ice-wake structures the coupling needs are
//! resolved (or filtered by LES) directly.
//!
//! ```
//! use cfd_core::{Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid};
//!
//! // A 2D lid-driven cavity (one periodic cell in z) at Re = 100.
//! let n = 16;
//! let grid = Grid::new([n, n, 1], [0.0; 3], [1.0, 1.0, 1.0 / n as f64])?;
//! let lid = BoundaryCondition::MovingWall { velocity: [1.0, 0.0, 0.0] };
//! let bcs = Boundaries::all(BoundaryCondition::NoSlip)
//!     .with_axis(1, BoundaryCondition::NoSlip, lid)
//!     .with_axis(2, BoundaryCondition::Periodic, BoundaryCondition::Periodic);
//! let cfg = FlowConfig { density: 1.0, viscosity: 0.01, ..FlowConfig::default() };
//! let mut flow = FlowSolver::new(grid, bcs, cfg)?;
//! for _ in 0..20 {
//!     let report = flow.step_adaptive()?;
//!     // The pressure solve stops at 1e-6 of the initial residual (about 16 1/s here).
//!     assert!(report.max_divergence < 1e-4);
//! }
//! let u = flow.velocity_at([0.5, 0.9, 0.0])?;
//! assert!(u[0] > 0.0); // the lid drags the fluid below it along
//! # Ok::<(), cfd_core::FlowError>(())
//! ```
//!
//! # Propeller hydrodynamics
//!
//! Open-water thrust, torque and blade pressures of the propeller, in tiers of rising cost,
//! all reading one radial blade description ([`potential::BladeDescription`], Kerwin's
//! helicoidal lifting-surface geometry, Kerwin & Lee 1978) and reporting
//! [`potential::HydroError`]s that name the field and its limit:
//!
//! - [`bseries`]: the Wageningen B-series regression, KT and KQ polynomials of Oosterveld &
//!   van Oossanen (1975) at Rn = 2e6 with their Reynolds-number correction, the reference
//!   the tiers are measured against.
//! - [`bem`], tier 0: blade-element momentum theory in milliseconds. Annular momentum with
//!   Prandtl's tip loss (Glauert 1935; Carlton, Marine Propellers and Propulsion, 8.3),
//!   thin-aerofoil section lift and ITTC-57 friction drag with Hoerner's form factor. It
//!   over-predicts KT on wide marine blades (2D lift).
//! - [`potential`], tier 1: steady potential flow by a vortex-lattice lifting surface with
//!   thickness sources (PUF-2 / MPUF-3A style, Kerwin & Lee 1978), giving KT, KQ, the radial
//!   circulation and loads, and the face and back pressure the FEM loads need
//!   ([`potential::PressureField`], its leading edge corrected by Lighthill's rule in
//!   [`potential::leading_edge`] and floored at the vapour pressure by
//!   [`potential::PressureField::apply_cavitation_floor`]); [`potential::section`] holds the
//!   zero-lift angle (Abbott & von Doenhoff 1959) and the section drag shared by all tiers.
//! - [`rotor`], tier 2: the blades as rotating actuator lines (Sorensen & Shen 2002) that
//!   put body forces into the flow solver above, calibrated to tier 1's circulation, with
//!   the force spread by a Gaussian (Shives & Crawford 2013); actuator-disk momentum theory
//!   to check the slipstream ([`rotor::momentum`]), the open-water run
//!   ([`rotor::openwater`]) and thrust spectra at the blade-passing frequency
//!   ([`rotor::Spectrum`]).
//!
//! For the Wageningen B-series, tiers 0 and 1 have calibrated settings
//! ([`bem::BemSettings::wageningen`], [`potential::vlm::VlmSettings::wageningen`]); each
//! module's documentation gives the models, their sources and their known bias.
#![warn(missing_docs)]

pub mod bem;
pub mod bseries;
pub mod fv;
pub mod potential;
pub mod rotor;

pub use fv::{
    Boundaries, BoundaryCondition, ConvectionScheme, FlowConfig, FlowError, FlowSolver, Grid,
    InletProfile, Limiter, OutletKind, PoissonBoundary, PoissonConfig, PoissonSolver, PoissonStats,
    ProbeSample, Probes, StepReport, SubBox, TimeScheme, TimeStepControl, Turbulence,
};
