//! The crate's error type.

use thiserror::Error;

/// Everything that can go wrong when describing, reading or meshing a propeller.
#[derive(Debug, Error)]
pub enum GeomError {
    /// A field of a description (or an argument) is outside its limits.
    #[error("{field}: {reason}")]
    InvalidField {
        /// The field, e.g. `radial.chord_over_d[3]` or `blades`.
        field: String,
        /// What is wrong and the limit that was broken.
        reason: String,
    },
    /// An offset file could not be parsed (syntax, unknown key, wrong type).
    #[error("{format} offset file {path}: {message}")]
    Parse {
        /// `TOML` or `JSON`.
        format: &'static str,
        /// The file (or `<string>`).
        path: String,
        /// The parser's message, with the offending key or line.
        message: String,
    },
    /// A `b-series:Z:EAR:PD:D` (or path) propeller specification is malformed.
    #[error("propeller spec `{spec}`: {reason}")]
    Spec {
        /// The specification as given.
        spec: String,
        /// What is wrong, naming the field.
        reason: String,
    },
    /// A mesh cannot be built from the requested counts or this geometry.
    #[error("mesh: {0}")]
    Mesh(String),
    /// Reading or writing a file failed.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// Writing a VTK file failed.
    #[error("VTK export to {path}: {message}")]
    Vtk {
        /// The file.
        path: String,
        /// The writer's message.
        message: String,
    },
}

impl GeomError {
    /// Shorthand for [`GeomError::InvalidField`].
    pub(crate) fn field(field: impl Into<String>, reason: impl Into<String>) -> Self {
        GeomError::InvalidField {
            field: field.into(),
            reason: reason.into(),
        }
    }
}
