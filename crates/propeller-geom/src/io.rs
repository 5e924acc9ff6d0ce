//! Reading offset files (TOML or JSON) into a validated [`Propeller`].

use crate::description::PropellerDescription;
use crate::error::GeomError;
use crate::propeller::Propeller;
use std::path::Path;

impl Propeller {
    /// Parses and validates a TOML offset file's text. Unknown keys are rejected.
    pub fn from_toml_str(text: &str) -> Result<Propeller, GeomError> {
        parse_toml(text, "<string>")
    }

    /// Parses and validates a JSON offset file's text. Unknown keys are rejected.
    pub fn from_json_str(text: &str) -> Result<Propeller, GeomError> {
        parse_json(text, "<string>")
    }

    /// Reads an offset file: JSON if the name ends in `.json`, TOML otherwise.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Propeller, GeomError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|source| GeomError::Io {
            path: shown.clone(),
            source,
        })?;
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
        {
            parse_json(&text, &shown)
        } else {
            parse_toml(&text, &shown)
        }
    }

    /// The description as TOML text (what [`Propeller::from_toml_str`] reads back).
    pub fn to_toml_string(&self) -> String {
        toml::to_string(self.description()).unwrap_or_default()
    }
}

fn parse_toml(text: &str, path: &str) -> Result<Propeller, GeomError> {
    let desc: PropellerDescription = toml::from_str(text).map_err(|e| GeomError::Parse {
        format: "TOML",
        path: path.to_string(),
        message: e.to_string(),
    })?;
    Propeller::new(desc)
}

fn parse_json(text: &str, path: &str) -> Result<Propeller, GeomError> {
    let desc: PropellerDescription = serde_json::from_str(text).map_err(|e| {
        // serde_json names unknown and missing keys but not the key of a mistyped value:
        // quote the offending line so the field is visible.
        let line = text
            .lines()
            .nth(e.line().saturating_sub(1))
            .unwrap_or("")
            .trim();
        GeomError::Parse {
            format: "JSON",
            path: path.to_string(),
            message: format!("{e} (at `{line}`)"),
        }
    })?;
    Propeller::new(desc)
}
