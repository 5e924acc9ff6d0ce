//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong in the coupling layer.
///
/// Each variant names the offending field and the limit it broke, so a caller can report the
/// problem without reading the source.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CouplingError {
    /// A scalar input is NaN, infinite or outside its admissible range.
    #[error("invalid `{field}` = {value}: must be {limit}")]
    InvalidParameter {
        /// Name of the offending field.
        field: &'static str,
        /// The value that was given.
        value: f64,
        /// The admissible range, in words.
        limit: &'static str,
    },
    /// A drag-law name that the crate does not know.
    #[error(
        "unknown drag law `{0}`: expected one of hl, hl-sphere, schiller-naumann, ergun-wen-yu"
    )]
    UnknownDragLaw(String),
    /// An array has the wrong length.
    #[error("`{field}` has length {got}, expected {expected}")]
    SizeMismatch {
        /// Name of the offending array.
        field: &'static str,
        /// Length the caller passed.
        got: usize,
        /// Length required.
        expected: usize,
    },
    /// Unresolved coupling with particles at least as large as the fluid cell is unstable
    /// (the seed, section 3.1): it is refused unless the coarse coupling grid is enabled.
    #[error(
        "particle diameter {diameter} m >= fluid cell size {cell} m with the coarse coupling grid off; \
         enable `CoarseningPolicy::Auto` (coupling cells >= {min_cells_per_diameter} diameters)"
    )]
    ParticleLargerThanCell {
        /// Largest particle diameter (m).
        diameter: f64,
        /// Smallest fluid cell spacing (m).
        cell: f64,
        /// Coupling-cell size the automatic policy would use, in particle diameters.
        min_cells_per_diameter: f64,
    },
    /// A particle left the coupling grid of a non-periodic axis.
    #[error("particle {index} at {position:?} lies outside the coupling grid")]
    OutsideGrid {
        /// Index of the particle.
        index: usize,
        /// Its position (m).
        position: [f64; 3],
    },
    /// The run diverged: a velocity blew up or became NaN.
    #[error("coupling instability at t = {time} s: {reason}")]
    Instability {
        /// Simulated time at which it was detected (s).
        time: f64,
        /// What was detected and which limit was exceeded.
        reason: String,
    },
    /// The flow solver reported an error.
    #[error("flow solver: {0}")]
    Flow(String),
    /// The particle solver reported an error.
    #[error("particle solver: {0}")]
    Particles(String),
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, CouplingError>;

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(CouplingError::InvalidParameter {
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
        Err(CouplingError::InvalidParameter {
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
        Err(CouplingError::InvalidParameter {
            field,
            value,
            limit: "finite",
        })
    }
}

/// Checks every component of a vector is finite.
pub(crate) fn finite3(field: &'static str, v: [f64; 3]) -> Result<[f64; 3]> {
    for c in v {
        finite(field, c)?;
    }
    Ok(v)
}
