//! Blade strength: safety factor, simplified root stress, Fex, edge and tip thickness
//! (UR I3 2007, I3.4.4.5, I3.6.3, I3.6.5). Reference numbers from an independent script;
//! tolerance 1e-12 relative (same closed forms).

use crate::rel;
use uri3_rules::{
    Edge, EdgeCheck, EdgeThickness, Edition, IceClass, Material, RootSection, StressCheck,
    TipThickness,
};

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

/// A tapered blade: chord 0.8 m at the root to 0.4 m at 0.975R, edges 12 mm plus 0.4 times
/// the distance from the edge (a wedge), the tip 25 mm thick.
fn tapered_check(trailing: bool, scale: f64) -> uri3_rules::Result<EdgeCheck> {
    EdgeCheck::measure(
        ED,
        IceClass::PC5,
        364.04,
        &[0.3, 0.5, 0.7, 0.9, 0.975],
        trailing,
        |r| 0.8 - 0.4 * (r - 0.3) / 0.675,
        |_, _, x| scale * (0.012 + 0.4 * x),
        TipThickness {
            r_over_r: 0.99,
            thickness_m: scale * 0.025,
        },
    )
}

#[test]
fn edge_check_reads_each_station_at_its_own_chord() {
    let check = tapered_check(true, 1.0).unwrap();
    assert_eq!(check.leading.len(), 5);
    assert_eq!(check.trailing.len(), 5);
    let factor = 1.1 * (48.0_f64 / 364.04).sqrt();
    for s in &check.leading {
        let c = 0.8 - 0.4 * (s.r_over_r - 0.3) / 0.675;
        assert!(
            rel(s.requirement.x_m, 0.025 * c) < TOL,
            "x at r/R {}",
            s.r_over_r
        );
        let t_min = 0.025 * c * 3.5 * factor;
        assert!(rel(s.requirement.t_min_m, t_min) < TOL);
        let actual = 0.012 + 0.4 * 0.025 * c;
        assert!(rel(s.ratio, actual / t_min) < TOL);
    }
    // Trailing edge: S 2.5 instead of 3.5 at the same x.
    for (le, te) in check.leading.iter().zip(&check.trailing) {
        assert!(rel(te.requirement.t_min_m / le.requirement.t_min_m, 2.5 / 3.5) < TOL);
    }
    // Tip: x from the 0.975R chord (0.4 m), S 5: 10 mm x 5 x 0.3994 = 19.97 mm < 25 mm.
    assert!(rel(check.tip.requirement.t_min_m, 0.010 * 5.0 * factor) < TOL);
    assert!(check.tip.passes());
    // The wedge's 12 mm offset makes the leading edge weakest where its chord is longest.
    let g = check.governing();
    assert_eq!(g.requirement.edge, Edge::Leading);
    assert_eq!(g.r_over_r, 0.3);
    assert!(!g.passes() && !check.passes());
    assert_eq!(check.governing_of(Edge::Tip), Some(&check.tip));
}

#[test]
fn edge_check_without_the_trailing_edge_leaves_it_out() {
    let check = tapered_check(false, 1.0).unwrap();
    assert!(check.trailing.is_empty());
    assert!(check.governing_of(Edge::Trailing).is_none());
    assert_eq!(check.stations().count(), 6);
}

#[test]
fn edge_check_refuses_bad_measurements_by_name() {
    let field = |e: uri3_rules::Uri3Error| match e {
        uri3_rules::Uri3Error::NotFinite { field, .. }
        | uri3_rules::Uri3Error::OutOfRange { field, .. } => field,
        other => panic!("unexpected {other}"),
    };
    let nan = EdgeCheck::measure(
        ED,
        IceClass::PC5,
        364.04,
        &[0.5],
        true,
        |_| 1.0,
        |_, _, _| f64::NAN,
        TipThickness {
            r_over_r: 0.99,
            thickness_m: 0.02,
        },
    );
    assert_eq!(field(nan.unwrap_err()), "thickness_m");
    let outside = |stations: &[f64], tip_r: f64, chord: f64| {
        EdgeCheck::measure(
            ED,
            IceClass::PC5,
            364.04,
            stations,
            true,
            |_| chord,
            |_, _, _| 0.02,
            TipThickness {
                r_over_r: tip_r,
                thickness_m: 0.02,
            },
        )
        .unwrap_err()
    };
    assert_eq!(field(outside(&[0.99], 0.99, 1.0)), "station r_over_r");
    assert_eq!(field(outside(&[0.0], 0.99, 1.0)), "station r_over_r");
    assert_eq!(field(outside(&[0.5], 0.9, 1.0)), "tip r_over_r");
    assert_eq!(field(outside(&[0.5], 0.99, -1.0)), "chord_m");
}

proptest::proptest! {
    /// The requirement does not depend on the thickness, so scaling the blade's thickness
    /// scales every ratio by the same factor.
    #[test]
    fn edge_ratios_scale_with_the_thickness(scale in 0.1_f64..10.0) {
        let one = tapered_check(true, 1.0).unwrap();
        let scaled = tapered_check(true, scale).unwrap();
        for (a, b) in one.stations().zip(scaled.stations()) {
            proptest::prop_assert!(rel(b.ratio, scale * a.ratio) < 1e-12);
            proptest::prop_assert_eq!(a.requirement, b.requirement);
        }
    }
}
