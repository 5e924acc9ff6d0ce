//! Finite-volume solver of the volume-averaged incompressible flow equations (seed eqs. 1-2)
//! on a uniform staggered Cartesian grid.
//!
//! Pieces: [`grid`] (box, MAC positions, sub-boxes), [`bc`] (per-face conditions),
//! [`config`] (schemes, limits, report), [`poisson`] (multigrid-preconditioned CG),
//! [`solver`] (fractional-step Runge-Kutta projection), [`output`] (probes, VTK) and
//! [`cavity`] (the Ghia et al. lid-driven cavity benchmark).

// Stencils index several per-axis arrays by the axis number; `!(x > 0.0)` rejects NaN on
// purpose.
#![allow(
    clippy::needless_range_loop,
    clippy::neg_cmp_op_on_partial_ord,
    clippy::collapsible_match
)]

pub mod bc;
pub mod cavity;
pub mod config;
pub mod error;
pub mod grid;
mod layout;
pub mod output;
pub mod poisson;
pub mod solver;

pub use bc::{Boundaries, BoundaryCondition, InletProfile, OutletKind};
pub use config::{
    ConvectionScheme, FlowConfig, Limiter, StepReport, TimeScheme, TimeStepControl, Turbulence,
};
pub use error::FlowError;
pub use grid::{Grid, SubBox};
pub use output::{ProbeSample, Probes};
pub use poisson::{PoissonBoundary, PoissonConfig, PoissonSolver, PoissonStats};
pub use solver::FlowSolver;
