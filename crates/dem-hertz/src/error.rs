//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong when building or running a DEM system.
///
/// Input errors name the offending field and the limit it broke; run-time errors say why the
/// run was stopped.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum DemError {
    /// A scalar input is NaN, infinite, or outside its admissible range.
    #[error("invalid `{field}` = {value}: must be {limit}")]
    InvalidInput {
        /// Name of the field, e.g. `material.young`.
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// The admissible range, in words.
        limit: &'static str,
    },
    /// An index (material, wall, triangle) points past the end of its table.
    #[error("`{field}` = {index} is out of range (only {len} defined)")]
    IndexOutOfRange {
        /// Name of the field holding the index.
        field: &'static str,
        /// The rejected index.
        index: usize,
        /// The length of the table.
        len: usize,
    },
    /// The triangle mesh of a wall could not be built.
    #[error("wall mesh rejected: {0}")]
    InvalidMesh(String),
    /// The requested time step exceeds the critical (stable) time step.
    #[error(
        "time step dt = {dt:e} s exceeds the critical step {critical:e} s \
         (= safety {safety} x min(Rayleigh {rayleigh:e} s, Hertz {hertz:e} s))"
    )]
    TimeStepTooLarge {
        /// The requested step.
        dt: f64,
        /// The largest admissible step.
        critical: f64,
        /// The Rayleigh time of the softest, smallest particle.
        rayleigh: f64,
        /// The Hertz contact time at the expected impact speed.
        hertz: f64,
        /// The safety factor applied.
        safety: f64,
    },
    /// The run became unstable and was stopped.
    #[error("run stopped at t = {time:e} s (step {step}): {reason}")]
    Unstable {
        /// Simulated time when the instability was detected.
        time: f64,
        /// Step counter at detection.
        step: u64,
        /// What was detected.
        reason: String,
    },
    /// Writing an output file failed.
    #[error("output to `{path}` failed: {message}")]
    Output {
        /// The file path.
        path: String,
        /// The underlying error message.
        message: String,
    },
}

/// Shorthand for results of this crate.
pub type Result<T> = std::result::Result<T, DemError>;

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(DemError::InvalidInput {
            field,
            value,
            limit: "finite and > 0",
        })
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(DemError::InvalidInput {
            field,
            value,
            limit: "finite and >= 0",
        })
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(DemError::InvalidInput {
            field,
            value,
            limit: "finite",
        })
    }
}

/// Checks that every component of a vector is finite.
pub(crate) fn finite3(field: &'static str, v: [f64; 3]) -> Result<[f64; 3]> {
    for c in v {
        finite(field, c)?;
    }
    Ok(v)
}

/// Checks that `value` lies in the closed range `[lo, hi]`.
pub(crate) fn in_range(
    field: &'static str,
    value: f64,
    lo: f64,
    hi: f64,
    limit: &'static str,
) -> Result<f64> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(DemError::InvalidInput {
            field,
            value,
            limit,
        })
    }
}
