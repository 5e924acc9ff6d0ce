//! The error type of the propeller hydrodynamics modules.

use thiserror::Error;

/// Why a propeller hydrodynamics computation refused its input or stopped.
///
/// Every variant names the offending field and the limit it broke.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HydroError {
    /// A scalar input is NaN, infinite or outside its valid range.
    #[error("{field} = {value} is outside the valid range {limit}")]
    OutOfRange {
        /// Name of the input field.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The valid range, in words.
        limit: &'static str,
    },
    /// A list input is too short or its entries do not agree.
    #[error("{field}: {reason}")]
    BadTable {
        /// Name of the input list.
        field: &'static str,
        /// What is wrong with it.
        reason: String,
    },
    /// The iteration did not reach its tolerance.
    #[error("{what} did not converge in {iterations} iterations (residual {residual:.3e})")]
    NotConverged {
        /// What was iterated.
        what: &'static str,
        /// Iterations used.
        iterations: usize,
        /// Last residual.
        residual: f64,
    },
    /// The operating point lies outside what the model can represent.
    #[error("{reason}")]
    OutsideModel {
        /// Why the model does not apply, and what limit was crossed.
        reason: String,
    },
    /// The discretised problem produced a non-finite or singular result.
    #[error("numerical breakdown in {stage}: {reason}")]
    Breakdown {
        /// Where it happened.
        stage: &'static str,
        /// What was detected.
        reason: String,
    },
}

/// Returns `Ok(value)` if `value` is finite and lies in `[min, max]`, else an
/// [`HydroError::OutOfRange`] naming `field` and `limit`.
pub(crate) fn check_range(
    field: &'static str,
    value: f64,
    min: f64,
    max: f64,
    limit: &'static str,
) -> Result<f64, HydroError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(value)
    } else {
        Err(HydroError::OutOfRange {
            field,
            value,
            limit,
        })
    }
}
