//! The facade's error: one variant per crate it drives, plus its own stages.

/// Anything that can stop a Brash run.
#[derive(Debug, thiserror::Error)]
pub enum BrashError {
    /// Bad scenario.
    #[error(transparent)]
    Scenario(#[from] crate::scenario::ScenarioError),
    /// Geometry failed.
    #[error("geometry: {0}")]
    Geometry(#[from] propeller_geom::GeomError),
    /// The rule check failed.
    #[error("UR I3: {0}")]
    Rules(#[from] uri3_rules::Uri3Error),
    /// The FEM failed.
    #[error("FEM: {0}")]
    Fem(#[from] fem_tet::FemError),
    /// Output could not be written.
    #[error(transparent)]
    Report(#[from] crate::report::ReportError),
    /// A stage could not run with these inputs.
    #[error("{stage}: {message}")]
    Stage {
        /// The stage.
        stage: &'static str,
        /// What went wrong.
        message: String,
    },
}

impl BrashError {
    /// A stage error.
    pub fn stage(stage: &'static str, message: impl Into<String>) -> Self {
        Self::Stage {
            stage,
            message: message.into(),
        }
    }
}
