//! Loads `data/reference/fsi_coupling_verification.toml`.

use std::sync::OnceLock;

/// The parsed reference file.
pub fn reference() -> &'static toml::Table {
    static REF: OnceLock<toml::Table> = OnceLock::new();
    REF.get_or_init(|| {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../data/reference/fsi_coupling_verification.toml"
        );
        std::fs::read_to_string(path)
            .expect("reference file")
            .parse()
            .expect("valid TOML")
    })
}

/// A number at `section.key`.
pub fn value(section: &str, key: &str) -> f64 {
    let v = &reference()[section][key];
    v.as_float()
        .or_else(|| v.as_integer().map(|i| i as f64))
        .unwrap_or_else(|| panic!("{section}.{key}"))
}

/// A table of rows of numbers at `section.key`.
pub fn rows(section: &str, key: &str) -> Vec<Vec<f64>> {
    reference()[section][key]
        .as_array()
        .expect("array")
        .iter()
        .map(|r| {
            r.as_array()
                .expect("row")
                .iter()
                .map(|x| x.as_float().expect("number"))
                .collect()
        })
        .collect()
}

/// Relative error.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}
