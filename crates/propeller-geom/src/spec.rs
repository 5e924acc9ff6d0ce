//! Propeller specifications on the command line: a file path or `b-series:Z:EAR:PD:D`.

use crate::error::GeomError;
use crate::propeller::Propeller;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use std::str::FromStr;

/// Where a propeller comes from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum PropellerSpec {
    /// A Wageningen B-series propeller, `b-series:Z:EAR:PD:D`, e.g.
    /// `b-series:4:0.60:0.80:0.22`.
    BSeries {
        /// Number of blades Z.
        blades: u32,
        /// Expanded area ratio.
        ear: f64,
        /// Pitch ratio P/D.
        pitch_ratio: f64,
        /// Diameter in m.
        diameter_m: f64,
    },
    /// A TOML or JSON offset file.
    File(PathBuf),
}

const BSERIES_PREFIX: &str = "b-series:";

impl FromStr for PropellerSpec {
    type Err = GeomError;

    fn from_str(spec: &str) -> Result<Self, GeomError> {
        let Some(rest) = spec.strip_prefix(BSERIES_PREFIX) else {
            if spec.trim().is_empty() {
                return Err(spec_error(
                    spec,
                    "empty: give a file path or b-series:Z:EAR:PD:D",
                ));
            }
            return Ok(PropellerSpec::File(PathBuf::from(spec)));
        };
        let parts: Vec<&str> = rest.split(':').collect();
        if parts.len() != 4 {
            return Err(spec_error(
                spec,
                format!(
                    "expected 4 fields Z:EAR:PD:D after `b-series:`, got {}",
                    parts.len()
                ),
            ));
        }
        let blades = parts[0].trim().parse::<u32>().map_err(|_| {
            spec_error(
                spec,
                format!("field Z (blades): `{}` is not a whole number", parts[0]),
            )
        })?;
        let number = |i: usize, name: &str| -> Result<f64, GeomError> {
            parts[i]
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    spec_error(
                        spec,
                        format!("field {name}: `{}` is not a number", parts[i]),
                    )
                })
        };
        Ok(PropellerSpec::BSeries {
            blades,
            ear: number(1, "EAR")?,
            pitch_ratio: number(2, "PD (pitch ratio)")?,
            diameter_m: number(3, "D (diameter, m)")?,
        })
    }
}

fn spec_error(spec: &str, reason: impl Into<String>) -> GeomError {
    GeomError::Spec {
        spec: spec.to_string(),
        reason: reason.into(),
    }
}

impl PropellerSpec {
    /// Builds the propeller: generates the B-series or reads the file.
    pub fn build(&self) -> Result<Propeller, GeomError> {
        match self {
            PropellerSpec::BSeries {
                blades,
                ear,
                pitch_ratio,
                diameter_m,
            } => Propeller::wageningen_b(*blades, *ear, *pitch_ratio, *diameter_m),
            PropellerSpec::File(path) => Propeller::from_file(path),
        }
    }
}

impl Propeller {
    /// A propeller from a specification string: a TOML/JSON path or `b-series:Z:EAR:PD:D`.
    pub fn from_spec(spec: &str) -> Result<Propeller, GeomError> {
        spec.parse::<PropellerSpec>()?.build()
    }
}
