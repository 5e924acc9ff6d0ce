//! The shipped propeller files read, validate and match their generators.

use propeller_geom::Propeller;

fn data(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/propellers")
        .join(name)
}

/// b4-60.toml is the B-series B4-60 at P/D 0.9 (the seed's nominal geometry): same EAR,
/// same pitch and thickness at 0.7R as the generator.
#[test]
fn b4_60_file_matches_generator() {
    let f = Propeller::from_file(data("b4-60.toml")).unwrap();
    let g = Propeller::wageningen_b(4, 0.60, 0.90, 0.22).unwrap();
    assert!((f.expanded_area_ratio() / g.expanded_area_ratio() - 1.0).abs() < 1e-5);
    assert!((f.pitch(0.7) - g.pitch(0.7)).abs() < 1e-8);
    assert!((f.thickness_max(0.7) - g.thickness_max(0.7)).abs() < 1e-8);
}

/// The surrogate: D 0.22 m, Z 4, EAR 0.6 within 1 %, P/D 0.80.
#[test]
fn surrogate_file_is_b4_60_at_pd_080() {
    let f = Propeller::from_file(data("p1489r-surrogate.toml")).unwrap();
    assert_eq!(f.blades(), 4);
    assert!((f.diameter() - 0.22).abs() < 1e-12);
    assert!((f.expanded_area_ratio() / 0.6 - 1.0).abs() < 0.01);
    assert!((f.pitch(0.7) / f.diameter() - 0.80).abs() < 1e-9);
}
