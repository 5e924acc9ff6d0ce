//! The coupled propeller-ice scene.
use crate::error::BrashError;
use crate::ice::IceFlowOutcome;
use crate::plan::Plan;
use crate::report::RunFolder;
use crate::scenario::Scenario;
use cfd_core::potential::vlm::VlmResult;
use propeller_geom::Propeller;

/// Builds and runs the coupled scene.
pub fn simulate(
    _scenario: &Scenario,
    _plan: &Plan,
    _prop: &Propeller,
    _tier1: &VlmResult,
    _j: f64,
    _folder: &RunFolder,
    _progress: bool,
) -> Result<IceFlowOutcome, BrashError> {
    Err(BrashError::stage(
        "ice flow",
        "the coupled scene is not available in this build",
    ))
}
