//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong in `fem-tet`: each variant names the offending field,
/// element or node and the limit it broke.
#[derive(Debug, Error)]
pub enum FemError {
    /// A scalar input is out of its admissible range.
    #[error("invalid `{field}` = {value}: must be {limit}")]
    InvalidParameter {
        /// Name of the field.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// The admissible range, in words.
        limit: &'static str,
    },
    /// The mesh arrays are inconsistent (wrong lengths, indices out of range).
    #[error("invalid mesh: {0}")]
    InvalidMesh(String),
    /// An element has negative volume or a non-positive Jacobian somewhere.
    #[error("element {element} is inverted (Jacobian determinant {det_j:.3e} <= 0)")]
    InvertedElement {
        /// Element index.
        element: usize,
        /// The smallest Jacobian determinant found.
        det_j: f64,
    },
    /// An element has (numerically) zero volume.
    #[error("element {element} has zero volume ({volume:.3e} m^3, limit {limit:.3e} m^3)")]
    ZeroVolumeElement {
        /// Element index.
        element: usize,
        /// Its volume.
        volume: f64,
        /// The smallest admissible volume for its size.
        limit: f64,
    },
    /// A face group, node set or physical group name is not defined on the mesh.
    #[error("unknown {kind} `{name}` (known: {known})")]
    UnknownName {
        /// What was looked up ("face group", "node set", ...).
        kind: &'static str,
        /// The name asked for.
        name: String,
        /// The names that exist.
        known: String,
    },
    /// The constraints leave rigid-body motions free: the stiffness is singular.
    #[error(
        "stiffness is singular: the constraints leave {free_modes} of 6 rigid-body modes free \
         in the part containing node {node} ({detail}); add Dirichlet conditions"
    )]
    Unconstrained {
        /// Number of rigid-body modes left free.
        free_modes: usize,
        /// A node of the unconstrained part.
        node: usize,
        /// Which modes (translations/rotations) are free.
        detail: String,
    },
    /// The Cholesky factorisation met a non-positive pivot.
    #[error(
        "stiffness is not positive definite: non-positive pivot at node {node}, component {component} (mechanism or missing constraint)"
    )]
    NotPositiveDefinite {
        /// Node of the pivot.
        node: usize,
        /// Displacement component (0 = x, 1 = y, 2 = z).
        component: usize,
    },
    /// The solve produced non-finite numbers or a large residual.
    #[error("linear solve failed: {0}")]
    SolveFailed(String),
    /// A time integration became unstable or was set up outside its stability limit.
    #[error("unstable time integration: {0}")]
    Unstable(String),
    /// An eigen iteration did not converge.
    #[error(
        "eigen iteration did not converge after {iterations} iterations (residual {residual:.3e}, tolerance {tolerance:.1e})"
    )]
    NotConverged {
        /// Iterations done.
        iterations: usize,
        /// Final relative residual of the worst wanted mode.
        residual: f64,
        /// Tolerance asked for.
        tolerance: f64,
    },
    /// A probe point lies outside every element.
    #[error("probe point ({0}, {1}, {2}) lies outside the mesh")]
    ProbeOutside(f64, f64, f64),
    /// A file could not be read or written.
    #[error("i/o error on `{path}`: {source}")]
    Io {
        /// File path.
        path: String,
        /// Underlying error.
        source: std::io::Error,
    },
    /// A mesh or result file has a format problem.
    #[error("format error in `{path}`: {message}")]
    Format {
        /// File path.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// The sparse factorisation ran out of memory or hit an index limit.
    #[error("sparse factorisation failed: {0}")]
    Factorisation(String),
}

/// Result alias of the crate.
pub type Result<T> = std::result::Result<T, FemError>;

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(FemError::InvalidParameter {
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
        Err(FemError::InvalidParameter {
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
        Err(FemError::InvalidParameter {
            field,
            value,
            limit: "finite",
        })
    }
}
