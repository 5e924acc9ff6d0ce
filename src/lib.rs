//! # Brash
//!
//! Strength of ice-class propeller blades in crushed ("brash") ice flow, by the
//! superposition method of Wang et al.: propeller geometry, open-water hydrodynamics,
//! crushed-ice flow (CFD-DEM), blade pressure loads, finite-element stress of the blade
//! and the safety factor against the IACS UR I3 polar-class rules.
//!
//! This root package is the thin facade: it translates between the workspace crates,
//! runs the workflow, owns the scenario format and the command-line interface. The
//! physics lives in the crates it re-exports.
#![warn(missing_docs)]

pub mod blade;
pub mod cli;
pub mod error;
pub mod figures;
pub mod ice;
pub mod output;
pub mod plan;
pub mod report;
pub mod results;
pub mod rules;
pub mod scenario;
pub mod scene;
pub mod studies;
pub mod workflow;
