//! Blade strength: safety factor, simplified root stress, Fex, edge and tip thickness
//! (UR I3 2007, I3.4.4.5, I3.6.3, I3.6.5). Reference numbers from an independent script;
//! tolerance 1e-12 relative (same closed forms).

use crate::rel;
use uri3_rules::{Edge, EdgeThickness, Edition, IceClass, Material, RootSection, StressCheck};

const ED: Edition = Edition::Ur2007Corr1;
const TOL: f64 = 1e-12;
const FEX_KN: f64 = 653.776_066_495_297_5;

#[test]
fn safety_factor_against_1_5() {
    // The seed's SF for J = 0.6 in ice flow: 364 / 15.512 = 23.5 (section 4.4).
    let c = StressCheck::new(ED, 364.0, 15.512).unwrap();
    assert!((c.safety_factor - 23.466).abs() < 0.001);
    assert!(c.passes);
    assert!(rel(c.required_sigma_ref_mpa, 1.5 * 15.512) < TOL);
    let fail = StressCheck::new(ED, 364.0, 250.0).unwrap();
    assert!(!fail.passes);
    assert!(StressCheck::new(ED, 364.0, 0.0).is_err());
}

#[test]
fn simplified_root_stress() {
    // sigma_st = 1.6 (0.75 - 0.3) 1.595 * 1000 / (100 * 0.9 * 0.103^2).
    let s = RootSection::new(0.3, 0.9, 0.103).unwrap();
    let sigma = s.simplified_stress_mpa(ED, 1.595, 1000.0, None).unwrap();
    assert!(rel(sigma, 1_202.752_380_054_670_8) < TOL);
    let c2 = s
        .simplified_stress_mpa(ED, 1.595, 1000.0, Some(2.0))
        .unwrap();
    assert!(rel(c2, sigma * 2.0 / 1.6) < TOL);
    let outer = RootSection::new(0.5, 0.9, 0.1).unwrap();
    let e = outer
        .simplified_stress_mpa(ED, 1.595, 1000.0, None)
        .unwrap_err();
    assert!(e.to_string().contains("r_over_r") && e.to_string().contains("< 0.5"));
}

#[test]
fn blade_failure_load() {
    // Fex = 300 * 0.9 * 0.103^2 * 364.042 / (0.8 * 3.19 - 2 * 0.3 * 1.595).
    let s = RootSection::new(0.3, 0.9, 0.103).unwrap();
    let nab = Material::from_library("nab").unwrap();
    let fex = s
        .blade_failure_load_kn(ED, 3.19, nab.sigma_ref_fex_mpa(ED))
        .unwrap();
    assert!(rel(fex, FEX_KN) < TOL);
    let tip = RootSection::new(0.85, 0.5, 0.02).unwrap();
    assert!(
        tip.blade_failure_load_kn(ED, 3.19, 364.0).is_err(),
        "section outside 0.8R"
    );
    assert!(
        RootSection::new(0.3, 0.1, 0.2).is_err(),
        "thicker than the chord"
    );
}

#[test]
fn edge_and_tip_thickness() {
    let sigma_ref = 364.04;
    let le = EdgeThickness::required(ED, IceClass::PC5, Edge::Leading, 1.0, sigma_ref).unwrap();
    assert!(rel(le.x_m, 0.025) < TOL);
    assert!(rel(le.t_min_m, 0.034_949_969_736_369_22) < TOL);
    assert!(le.is_met_by(0.035) && !le.is_met_by(0.034));
    // Chord 2 m: x = 50 mm is capped at 45 mm.
    let te = EdgeThickness::required(ED, IceClass::PC5, Edge::Trailing, 2.0, sigma_ref).unwrap();
    assert!(rel(te.x_m, 0.045) < TOL);
    assert!(rel(te.t_min_m, 0.044_935_675_375_331_84) < TOL);
    // Tip: x from the 0.975R chord (0.5 m here), S = 5.
    let tip = EdgeThickness::required(ED, IceClass::PC5, Edge::Tip, 0.5, sigma_ref).unwrap();
    assert!(rel(tip.t_min_m, 0.024_964_264_097_406_583) < TOL);
    // Sice: PC1 (1.2) needs more than PC7 (1.0).
    let pc1 = EdgeThickness::required(ED, IceClass::PC1, Edge::Leading, 1.0, sigma_ref).unwrap();
    let pc7 = EdgeThickness::required(ED, IceClass::PC7, Edge::Leading, 1.0, sigma_ref).unwrap();
    assert!(rel(pc1.t_min_m / pc7.t_min_m, 1.2) < TOL);
    assert!(EdgeThickness::required(ED, IceClass::PC5, Edge::Leading, -1.0, sigma_ref).is_err());
}
