//! Failure modes: windmilling, bollard, collapsed tip panels, bad input. Never NaN.

use cfd_core::bem;
use cfd_core::bseries::BSeries;
use cfd_core::potential::{Conditions, HydroError, vlm};

use crate::common::bseries_blade;

fn coarse() -> vlm::VlmSettings {
    vlm::VlmSettings {
        spanwise: 8,
        chordwise: 5,
        wake_turns: 5.0,
        wake_steps_per_turn: 24,
        ..Default::default()
    }
}

#[test]
fn windmilling_is_flagged_and_deep_windmilling_refused() {
    let blade = bseries_blade(4, 0.55, 0.8);
    let j0 = BSeries::new(4, 0.55, 0.8).unwrap().j_zero_thrust().unwrap();
    let r = vlm::solve(
        &blade,
        &Conditions::new(1.25 * j0, 10.0).unwrap(),
        &coarse(),
    )
    .unwrap();
    assert_eq!(r.regime, vlm::Regime::Windmilling);
    assert!(r.point.kt < 0.0 && r.point.kt.is_finite() && r.point.kq.is_finite());
    assert_eq!(r.point.eta, 0.0);
    let e = vlm::solve(&blade, &Conditions::new(2.5, 10.0).unwrap(), &coarse()).unwrap_err();
    assert!(
        matches!(e, HydroError::OutsideModel { .. }) && e.to_string().contains("-15 deg"),
        "{e}"
    );
    // Tier 0 either answers finitely or names the turbulent-wake state.
    match bem::solve(
        &blade,
        &Conditions::new(2.5, 10.0).unwrap(),
        &bem::BemSettings::default(),
    ) {
        Ok(b) => assert!(b.point.kt.is_finite() && b.point.kq.is_finite()),
        Err(e) => assert!(e.to_string().contains("windmilling"), "{e}"),
    }
}

#[test]
fn bollard_is_finite_with_its_known_over_prediction() {
    // At J = 0 the linear lifting surface has no separation and no wake contraction:
    // it over-predicts KT against the regression (documented in docs/openwater-accuracy.md).
    // Pinned: finite, flagged, and within +-40 % of the regression.
    let blade = bseries_blade(4, 0.55, 1.0);
    let r = vlm::solve(&blade, &Conditions::new(0.0, 10.0).unwrap(), &coarse()).unwrap();
    let b = BSeries::new(4, 0.55, 1.0).unwrap().point(0.0);
    assert_eq!(r.regime, vlm::Regime::Bollard);
    assert!(r.point.kt.is_finite() && r.point.kq.is_finite() && r.point.eta == 0.0);
    let bias = r.point.kt / b.kt - 1.0;
    eprintln!(
        "bollard KT {:.4} vs {:.4} ({:+.1} %), 10KQ {:.4} vs {:.4}",
        r.point.kt,
        b.kt,
        100.0 * bias,
        10.0 * r.point.kq,
        10.0 * b.kq
    );
    assert!(bias.abs() < 0.4, "{bias}");
    let t0 = bem::solve(
        &blade,
        &Conditions::new(0.0, 10.0).unwrap(),
        &bem::BemSettings::default(),
    )
    .unwrap();
    assert!(t0.point.kt.is_finite() && t0.point.kt > 0.0);
}

#[test]
fn collapsed_tip_panels_are_refused_by_name() {
    let mut blade = bseries_blade(4, 0.55, 1.0);
    for s in &mut blade.sections {
        if s.r_over_r > 0.85 {
            s.chord_over_d = 1e-6;
        }
    }
    let e = vlm::solve(&blade, &Conditions::new(0.5, 10.0).unwrap(), &coarse()).unwrap_err();
    assert!(e.to_string().contains("collapsed tip panel"), "{e}");
}

#[test]
fn bad_input_names_the_field() {
    let blade = bseries_blade(4, 0.55, 1.0);
    assert!(
        Conditions::new(f64::NAN, 10.0)
            .unwrap_err()
            .to_string()
            .contains("j =")
    );
    assert!(
        Conditions::new(0.5, -1.0)
            .unwrap_err()
            .to_string()
            .contains("rps")
    );
    let s = vlm::VlmSettings {
        spanwise: 1,
        ..coarse()
    };
    let c = Conditions::new(0.5, 10.0).unwrap();
    assert!(
        vlm::solve(&blade, &c, &s)
            .unwrap_err()
            .to_string()
            .contains("spanwise")
    );
    let mut bad = blade.clone();
    bad.sections[3].pitch_over_d = f64::INFINITY;
    assert!(
        vlm::solve(&bad, &c, &coarse())
            .unwrap_err()
            .to_string()
            .contains("pitch_over_d")
    );
}

#[test]
fn hub_image_without_a_hub_is_refused() {
    // A root at r/R = 0.02 has no hub to image: refused with the limit, not a NaN.
    let mut blade = bseries_blade(4, 0.55, 1.0);
    blade.hub_ratio = 0.02;
    blade.sections[0].r_over_r = 0.02;
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let s = vlm::VlmSettings {
        hub_image: true,
        ..coarse()
    };
    let e = vlm::solve(&blade, &cond, &s).unwrap_err();
    assert!(
        matches!(e, HydroError::OutsideModel { .. }) && e.to_string().contains("r/R >= 0.05"),
        "{e}"
    );
    let plain = vlm::solve(&blade, &cond, &coarse()).unwrap();
    assert!(plain.point.kt.is_finite());
}
