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
//!
//! The chain, with what each step reproduces of the seed: open water by the lifting-surface
//! tier (Table 6); the crushed-ice flow by the finite-volume flow with an actuator-line rotor
//! trimmed to that tier, Hertz–Mindlin ice and two-way coupling (Table 7, Figs. 9–19);
//! the superposed blade load (hydrodynamic pressure scaled by the strips' ice/open-water
//! ratio, DEM contact pressure, centrifugal load) on a TET10 blade by strips and as the full
//! field (Tables 8–9, eq. 19), the stresses at the thin edges re-solved on finer windows of
//! the blade ([`submodel`]); the UR I3 load cases at full scale on the same blade.
//!
//! ```
//! use brash::plan::{Plan, UnitCosts};
//! use brash::scenario::{Fidelity, Scenario};
//!
//! // The seed's case, embedded; plan it (what runs, why, and what it costs).
//! let scenario = Scenario::seed_default();
//! let prop = scenario.propeller()?;
//! let plan = Plan::new(&scenario, &prop, Fidelity::Quick, &UnitCosts::default());
//! assert!(plan.to_text().contains("crushed-ice flow"));
//! assert!(plan.estimated_total_s > 0.0);
//! // `workflow::run(&scenario, Fidelity::Quick, out_dir, true)` runs it and writes the
//! // run folder with `report.md`.
//! # Ok::<(), brash::error::BrashError>(())
//! ```
#![warn(missing_docs)]

pub mod blade;
pub mod cli;
pub mod error;
pub mod figures;
pub mod ice;
pub mod output;
mod paraview;
pub mod plan;
pub mod report;
pub mod results;
pub mod rules;
pub mod scenario;
pub mod scene;
pub mod studies;
pub mod submodel;
pub mod workflow;
