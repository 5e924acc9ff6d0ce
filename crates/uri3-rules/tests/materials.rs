//! The material library: the seed's NAB check figure and the data file kept beside it.

use crate::rel;
use uri3_rules::{Edition, LIBRARY, Material, Uri3Error};

const ED: Edition = Edition::Ur2007Corr1;

#[test]
fn seed_nab_gives_sigma_ref_364_04() {
    // Seed section 3.1 / Table 3: su 620.53, s0.2 193.05; 0.7 su = 434.371,
    // 0.6 s0.2 + 0.4 su = 364.042 -> 364.04 (the seed rounds to 364). Exact arithmetic, so
    // the tolerance only covers the two-decimal rounding of the check figure.
    let nab = Material::from_library("nab").unwrap();
    assert!((0.7 * nab.su_mpa - 434.37).abs() < 0.005);
    assert!((nab.sigma_ref_mpa(ED) - 364.04).abs() < 0.005);
    assert!((nab.sigma_ref_fex_mpa(ED) - 364.04).abs() < 0.005);
}

#[test]
fn sigma_ref_takes_the_smaller_term() {
    // High proof stress: 0.7 su governs.
    let m = Material::new("x", 750.0, 550.0).unwrap();
    assert!(rel(m.sigma_ref_mpa(ED), 525.0) < 1e-15);
    assert!(rel(m.sigma_ref_fex_mpa(ED), 630.0) < 1e-15);
}

#[test]
fn every_library_entry_resolves_by_key_and_alias() {
    for e in LIBRARY {
        let m = Material::from_library(e.key).unwrap();
        m.validate().unwrap();
        assert!(m.sigma_ref_mpa(ED) > 0.0);
        for a in e.aliases {
            assert_eq!(Material::from_library(a).unwrap().key, e.key);
        }
    }
    assert_eq!(Material::from_library("NAB").unwrap().key, "nab");
    assert!(matches!(
        Material::from_library("unobtainium"),
        Err(Uri3Error::UnknownMaterial { .. })
    ));
}

#[test]
fn data_file_matches_the_library() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/materials/propeller-materials.csv"
    );
    let text = std::fs::read_to_string(path).expect("data/materials/propeller-materials.csv");
    let rows: Vec<Vec<&str>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').map(str::trim).collect())
        .collect();
    assert_eq!(rows.len(), LIBRARY.len());
    for (row, e) in rows.iter().zip(LIBRARY) {
        assert_eq!(row[0], e.key);
        let su: f64 = row[2].parse().unwrap();
        let s02: f64 = row[3].parse().unwrap();
        let sigma_ref: f64 = row[4].parse().unwrap();
        assert_eq!((su, s02), (e.su_mpa, e.s02_mpa), "{}", e.key);
        let m = Material::from(&e);
        // The file states sigma_ref to two decimals.
        assert!((m.sigma_ref_mpa(ED) - sigma_ref).abs() < 0.005, "{}", e.key);
    }
}

#[test]
fn bad_material_values_name_the_field() {
    let e = Material::new("x", 400.0, 500.0).unwrap_err();
    assert!(e.to_string().contains("s02_mpa") && e.to_string().contains("<= su_mpa"));
    let e = Material::new("x", f64::NAN, 100.0).unwrap_err();
    assert!(e.to_string().contains("su_mpa"));
}
