//! Tier 1 (vortex-lattice lifting surface) against the B-series regression and the seed.

use cfd_core::bseries::BSeries;
use cfd_core::potential::section::{
    SectionPolar, WAGENINGEN_CAMBER_EFFECTIVENESS, WAGENINGEN_POLAR, zero_lift_angle,
};
use cfd_core::potential::{Conditions, Side, vlm};

use crate::common::{bseries_blade, j_range, rms, scaled_errors_by, within};

/// Coarse lattice so the 48-point sweep stays within a few seconds.
fn coarse() -> vlm::VlmSettings {
    vlm::VlmSettings {
        spanwise: 10,
        chordwise: 6,
        wake_turns: 6.0,
        wake_steps_per_turn: 24,
        ..Default::default()
    }
}

#[test]
fn b4_40_55_70_against_the_regression() {
    // The acceptance targets (KT 5 %, 10KQ 7 %) are NOT met over the whole range: the lifting
    // surface with thin-aerofoil camber over-predicts the lightly loaded end (KT -> 0), where
    // the B-series' thick flat-faced sections lose camber effect to viscosity
    // (docs/openwater-accuracy.md has the full table). Pinned here, on this coarse 10 x 6
    // lattice, the measured envelope with margin: up to 0.5 J(KT=0) relative errors below
    // 15 % (KT) and 30 % (10KQ; worst -25.2 % at B4-70 P/D 1.2 J 0.1, the heaviest loading,
    // where the prescribed wake lacks contraction); beyond, where KT -> 0 makes relative errors meaningless,
    // absolute errors below 0.04 in KT and 0.08 in 10KQ.
    let mut failures = Vec::new();
    for ear in [0.40, 0.55, 0.70] {
        for pd in [0.6, 0.8, 1.0, 1.2] {
            let blade = bseries_blade(4, ear, pd);
            let reference = BSeries::new(4, ear, pd).unwrap();
            let j0 = reference.j_zero_thrust().unwrap();
            for j in j_range(j0, 4) {
                let r = vlm::solve(&blade, &Conditions::new(j, 10.0).unwrap(), &coarse()).unwrap();
                let b = reference.point(j);
                let (ekt, ekq) = (r.point.kt / b.kt - 1.0, r.point.kq / b.kq - 1.0);
                let (dkt, dkq) = (r.point.kt - b.kt, 10.0 * (r.point.kq - b.kq));
                let line = format!(
                    "B4-{:.0} P/D {pd} J {j:.3}: KT {:+.1} % ({dkt:+.4}), 10KQ {:+.1} % ({dkq:+.4})",
                    ear * 100.0,
                    100.0 * ekt,
                    100.0 * ekq
                );
                eprintln!("{line}");
                let ok = if j <= 0.5 * j0 {
                    ekt.abs() < 0.15 && ekq.abs() < 0.30
                } else {
                    dkt.abs() < 0.04 && dkq.abs() < 0.08
                };
                if !ok {
                    failures.push(line);
                }
            }
        }
    }
    assert!(failures.is_empty(), "outside the envelope: {failures:#?}");
}

#[test]
fn lattice_refinement_converges() {
    // Observed order of KT under halving of both spacings (M x N = 7x4, 14x8, 28x16).
    // The discrete lattice with a tip inset converges slowly and not always monotonically;
    // pinned: the finest change is below 3 % of KT (measured about 1 %), order printed.
    let blade = bseries_blade(4, 0.55, 1.0);
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let kt = |m, n| {
        vlm::solve(
            &blade,
            &cond,
            &vlm::VlmSettings {
                spanwise: m,
                chordwise: n,
                ..coarse()
            },
        )
        .unwrap()
        .point
        .kt
    };
    let (a, b, c) = (kt(7, 4), kt(14, 8), kt(28, 16));
    let order = ((a - b) / (b - c)).abs().log2();
    eprintln!("KT {a:.5} {b:.5} {c:.5}: observed order {order:.2}");
    assert!(((b - c) / c).abs() < 0.03, "finest change {}", (b - c) / c);
}

#[test]
fn flat_plates_of_the_bseries_outline_converge_at_first_order() {
    // Without camber and thickness only the planform, the helicoidal lattice and its wake
    // remain. Refining strips and chordwise elements together (7x4, 14x8, 28x16; 72 wake
    // segments per turn, which converge the wake), KT converges at about first order
    // (measured 0.23022 / 0.22675 / 0.22470, order 0.76; 0.96 from 14x8 to 56x32), the free
    // root edge and the tip moving most. Pinned: order 0.5 to 1.5, finest change below 1.5 %.
    let mut blade = bseries_blade(4, 0.55, 1.0);
    for s in &mut blade.sections {
        s.camber.iter_mut().for_each(|f| *f = 0.0);
        s.thickness.iter_mut().for_each(|f| *f = 0.0);
    }
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let kt = |m, n| {
        let s = vlm::VlmSettings {
            wake_steps_per_turn: 72,
            wake_turns: 4.0,
            ..vlm::VlmSettings::with_panels(m, n)
        };
        vlm::solve(&blade, &cond, &s).unwrap().inviscid.kt
    };
    let (a, b, c) = (kt(7, 4), kt(14, 8), kt(28, 16));
    let order = ((a - b) / (b - c)).log2();
    eprintln!("flat plates: KT {a:.5} {b:.5} {c:.5}, observed order {order:.2}");
    assert!(a > b && b > c, "not monotone: {a} {b} {c}");
    assert!((0.5..1.5).contains(&order), "order {order}");
    assert!((b / c - 1.0).abs() < 0.015);
}

#[test]
fn with_the_hub_image_the_root_circulation_converges() {
    // Without a hub the circulation must vanish at the root, so the root strip's value falls
    // as the strips narrow (measured 0.0356 / 0.0261 / 0.0189 m^2/s on 7x4 / 14x8 / 28x16).
    // The hub's image carries the root vortex away, and the root strip's circulation tends
    // to a finite value (measured 0.0433 / 0.0404 / 0.0390).
    let blade = bseries_blade(4, 0.55, 1.0);
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let root = |hub_image, m, n| {
        let s = vlm::VlmSettings {
            hub_image,
            ..vlm::VlmSettings::with_panels(m, n)
        };
        vlm::solve(&blade, &cond, &s).unwrap().radial[0].circulation
    };
    let with: Vec<f64> = [(7, 4), (14, 8), (28, 16)]
        .iter()
        .map(|&(m, n)| root(true, m, n))
        .collect();
    let (coarse_without, fine_without) = (root(false, 14, 8), root(false, 28, 16));
    eprintln!("root circulation with the hub {with:?}, without {coarse_without} {fine_without}");
    assert!(with[0] > with[1] && with[1] > with[2]);
    assert!((with[2] / with[1] - 1.0).abs() < 0.1);
    assert!(fine_without < 0.8 * coarse_without);
    assert!(with[2] > 1.5 * fine_without);
}

#[test]
fn pressure_field_has_suction_on_the_back_and_integrates_to_thrust_sign() {
    let blade = bseries_blade(4, 0.55, 1.0);
    let r = vlm::solve(&blade, &Conditions::new(0.5, 10.0).unwrap(), &coarse()).unwrap();
    let p = &r.pressure;
    assert!(p.face.iter().chain(&p.back).all(|v| v.is_finite()));
    // At 0.7 R mid-chord the back is below and the face above the back pressure.
    let (face, back) = (p.at(0.7, 0.5, Side::Face), p.at(0.7, 0.5, Side::Back));
    assert!(back < 0.0 && face > back, "face {face} back {back}");
    // Radial loads: circulation positive over the blade, thrust per length positive.
    assert!(
        r.radial
            .iter()
            .all(|l| l.circulation > 0.0 && l.thrust_per_length > 0.0)
    );
}

#[test]
fn seed_surrogate_against_table_6_is_reported() {
    // The seed's P1489R offsets are not public: the surrogate is B4-60 at P/D 0.8 (where the
    // regression matches Table 6 best). No pass mark; this pins only that the
    // comparison runs and stays within a factor 1.5 of the seed's KT at J 0.3..0.5.
    let blade = bseries_blade(4, 0.60, 0.8);
    let table6 = [
        (0.3, 0.2586, 0.3451),
        (0.4, 0.212, 0.2928),
        (0.5, 0.1658, 0.2404),
    ];
    for (j, kt, kq10) in table6 {
        let r = vlm::solve(&blade, &Conditions::new(j, 10.0).unwrap(), &coarse()).unwrap();
        eprintln!(
            "J {j}: KT {:.4} (seed {kt}), 10KQ {:.4} (seed {kq10})",
            r.point.kt,
            10.0 * r.point.kq
        );
        assert!((r.point.kt / kt - 1.0).abs() < 0.5);
    }
}

#[test]
fn tip_strips_of_a_fast_closing_blade_carry_smooth_loads() {
    // The seed surrogate's chord closes fast near the tip. With control points off their
    // panels the two outer strips' chordwise circulation changed sign from element to
    // element: bollard face/back pressure reached -794 kPa (33 times the tip's dynamic
    // pressure) and the tip strip's inflow angle 1.12 rad. Pinned: every pressure within
    // 3 tip dynamic pressures (measured about 1), every strip's circulation positive, and
    // from 0.5 R out the inflow angle between the undisturbed angle and the pitch angle
    // plus 0.1 rad (a cambered section lifts up to its zero-lift angle, a few degrees,
    // beyond the pitch angle; measured at most 0.012 rad beyond it at the tip).
    let blade = surrogate();
    for j in [0.0, 0.5] {
        let cond = Conditions::new(j, 10.0).unwrap();
        let r = vlm::solve(&blade, &cond, &vlm::VlmSettings::with_panels(10, 12)).unwrap();
        let (v_a, tip) = (
            j * 10.0 * blade.diameter,
            std::f64::consts::PI * 10.0 * blade.diameter,
        );
        let q_tip = 0.5 * cond.density * (v_a * v_a + tip * tip);
        // At the control points; the leading-edge stations ahead of them carry the nose's
        // suction peak (leading_edge_suction_converges_with_the_chordwise_count).
        let p = &r.pressure;
        let columns = p.chord_fractions.len();
        let worst = p
            .face
            .chunks_exact(columns)
            .chain(p.back.chunks_exact(columns))
            .flat_map(|row| &row[columns - 12..])
            .fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(
            worst < 3.0 * q_tip,
            "J {j}: |p| {worst} Pa against q_tip {q_tip} Pa"
        );
        for l in &r.radial {
            let x = l.r_over_r;
            let phi = (blade.at(x).pitch_over_d / (std::f64::consts::PI * x)).atan();
            let beta = (j / (std::f64::consts::PI * x)).atan();
            assert!(
                x < 0.5 || (l.beta_i >= beta - 1e-9 && l.beta_i <= phi + 0.1),
                "J {j} r/R {x:.3}: beta_i {} outside [{beta}, {phi} + 0.1]",
                l.beta_i
            );
            assert!(l.circulation > 0.0, "J {j} r/R {x:.3}: {}", l.circulation);
        }
    }
}

/// Errors of tier 1 (default lattice) against the regression at its own Reynolds number 2e6
/// (n chosen per J), scaled by the acceptance tolerances: (KT error / 5 %, 10KQ error / 7 %) at 5
/// J from 0.1 to 0.9 J(KT=0) for each P/D 0.6..1.2 of B4-`ear`.
fn scaled_errors(ear: f64, camber_effectiveness: f64) -> Vec<(f64, f64)> {
    scaled_errors_with(ear, camber_effectiveness, &vlm::VlmSettings::default())
}

/// As [`scaled_errors`], with the given tier-1 settings.
fn scaled_errors_with(
    ear: f64,
    camber_effectiveness: f64,
    settings: &vlm::VlmSettings,
) -> Vec<(f64, f64)> {
    scaled_errors_by(ear, camber_effectiveness, &|blade, cond| {
        vlm::solve(blade, cond, settings).unwrap().point
    })
}

#[test]
fn camber_effectiveness_scales_the_zero_lift_angle_and_nothing_else() {
    let blade = bseries_blade(4, 0.55, 1.0);
    let scaled = blade.clone().with_camber_effectiveness(0.75).unwrap();
    for (a, b) in blade.sections.iter().zip(&scaled.sections) {
        let (za, zb) = (
            zero_lift_angle(&blade.chord_fractions, &a.camber),
            zero_lift_angle(&blade.chord_fractions, &b.camber),
        );
        assert!(
            (zb - 0.75 * za).abs() <= 1e-12 * za.abs().max(1e-3),
            "{za} {zb}"
        );
        assert_eq!(a.thickness, b.thickness);
        assert_eq!(a.pitch_over_d, b.pitch_over_d);
    }
    for bad in [0.0, -0.5, 2.0, f64::NAN] {
        let err = blade.clone().with_camber_effectiveness(bad).unwrap_err();
        assert!(err.to_string().contains("camber_effectiveness"), "{err}");
    }
}

#[test]
fn wageningen_camber_effectiveness_is_the_optimum_of_its_fit() {
    // The constant's stated fit: B4-55, 20 points, rms of the scaled errors. Measured 3.21 at
    // 1 (thin-aerofoil camber), 1.20 / 1.14 / 1.19 at 0.72 / 0.75 / 0.78.
    let eta = WAGENINGEN_CAMBER_EFFECTIVENESS;
    let score = |e: f64| rms(&scaled_errors(0.55, e));
    let (lo, at, hi, none) = (score(eta - 0.03), score(eta), score(eta + 0.03), score(1.0));
    eprintln!("B4-55 rms: {lo:.3} / {at:.3} / {hi:.3}, uncalibrated {none:.3}");
    assert!(at < lo && at < hi, "{lo} {at} {hi}");
    assert!(at < 0.45 * none, "{at} against {none}");
}

#[test]
fn camber_effectiveness_holds_on_propellers_outside_its_fit() {
    // B4-40 and B4-70 (40 points the fit did not see). Measured: rms of the scaled errors
    // 1.41 against 3.84 uncalibrated; KT within 5 % at 23 of 40 points (14 uncalibrated),
    // 10KQ within 7 % at 22 (15). What stays: 10KQ 13 to 29 % low at the heaviest loading
    // (J 0.1, P/D >= 1), the model's, not the calibration's (docs/hydrodynamics.md).
    let eta = WAGENINGEN_CAMBER_EFFECTIVENESS;
    let held_out = |e: f64| [scaled_errors(0.40, e), scaled_errors(0.70, e)].concat();
    let (ratio, (kt, kq), (kt0, kq0)) = compare_held_out(&held_out(eta), &held_out(1.0));
    assert!(ratio < 0.5);
    assert!(kt >= 20 && kt > kt0 && kq >= 20 && kq > kq0);
}

/// Scaled errors of a calibrated model against a baseline on the same held-out points:
/// printed, and returned as the rms ratio and the counts within tolerance of each.
fn compare_held_out(
    with: &[(f64, f64)],
    without: &[(f64, f64)],
) -> (f64, (usize, usize), (usize, usize)) {
    let ((kt, kq), (kt0, kq0)) = (within(with), within(without));
    eprintln!(
        "held out: rms {:.3} (baseline {:.3}); KT {kt}/{n} ({kt0}), 10KQ {kq}/{n} ({kq0})",
        rms(with),
        rms(without),
        n = with.len()
    );
    (rms(with) / rms(without), (kt, kq), (kt0, kq0))
}

/// The B-series calibration with a section lift slope `a` (drag factor and camber
/// effectiveness as fitted).
fn wageningen_with_slope(a: f64) -> vlm::VlmSettings {
    vlm::VlmSettings {
        polar: SectionPolar {
            lift_slope_factor: a,
            ..WAGENINGEN_POLAR
        },
        ..vlm::VlmSettings::wageningen()
    }
}

#[test]
fn wageningen_polar_is_a_minimum_of_its_fit_in_the_lift_slope() {
    // The polar's stated fit: B4-55, 20 points, aligned wake, camber effectiveness 0.75.
    // Measured rms of the scaled errors 0.910 / 0.843 / 0.878 at slopes 0.74 / 0.78 / 0.82.
    let a = WAGENINGEN_POLAR.lift_slope_factor;
    let score = |a: f64| {
        rms(&scaled_errors_with(
            0.55,
            WAGENINGEN_CAMBER_EFFECTIVENESS,
            &wageningen_with_slope(a),
        ))
    };
    let (lo, at, hi) = (score(a - 0.04), score(a), score(a + 0.04));
    eprintln!("B4-55 rms: {lo:.3} / {at:.3} / {hi:.3}");
    assert!(at < lo && at < hi, "{lo} {at} {hi}");
    assert!(at < 0.9, "{at}: the fit gave 0.843");
}

#[test]
fn wageningen_polar_holds_on_propellers_outside_its_fit() {
    // B4-40 and B4-70, 40 points the fit did not see. Measured: rms 0.89 with the aligned wake
    // and the polar against 1.41 with the camber effectiveness alone; KT within 5 % at 29 of 40
    // (23), 10KQ within 7 % at 29 (22). The acceptance target, all 40, is not met: 10KQ stays 13
    // to 14 % low at P/D 1.2, J <= 0.36 on B4-70, and P/D 0.6 is up to 10 % high in KT.
    let eta = WAGENINGEN_CAMBER_EFFECTIVENESS;
    let calibrated = vlm::VlmSettings::wageningen();
    let held_out = |s: &vlm::VlmSettings| {
        [
            scaled_errors_with(0.40, eta, s),
            scaled_errors_with(0.70, eta, s),
        ]
        .concat()
    };
    let (ratio, (kt, kq), (kt0, kq0)) = compare_held_out(
        &held_out(&calibrated),
        &held_out(&vlm::VlmSettings::default()),
    );
    assert!(ratio < 0.7);
    assert!(kt >= 28 && kt > kt0 && kq >= 28 && kq > kq0);
}

#[test]
fn the_aligned_wake_converges_from_bollard_to_light_loading() {
    // B4-70 P/D 1.2, the heaviest loading of the table, and its bollard point: full steps
    // converge (measured 5 and 7 re-alignments), and at light loading in 3.
    let blade = bseries_blade(4, 0.70, 1.2)
        .with_camber_effectiveness(WAGENINGEN_CAMBER_EFFECTIVENESS)
        .unwrap();
    for j in [0.0, 0.1, 1.1] {
        let r = vlm::solve(
            &blade,
            &Conditions::new(j, 10.0).unwrap(),
            &vlm::VlmSettings::wageningen(),
        )
        .unwrap();
        eprintln!(
            "J {j}: {} re-alignments, last change {:.2e} rad",
            r.wake_iterations, r.wake_change
        );
        assert!(
            r.wake_change < 1e-4 && r.wake_iterations <= 12,
            "J {j}: {r:?}",
            r = (r.wake_iterations, r.wake_change)
        );
        assert!(r.point.kt.is_finite() && r.point.kq.is_finite());
    }
}

#[test]
fn the_polar_acts_as_stated() {
    let blade = bseries_blade(4, 0.55, 1.0);
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let solve = |polar| vlm::solve(&blade, &cond, &vlm::VlmSettings { polar, ..coarse() }).unwrap();
    let thin = solve(SectionPolar::default());
    // Half the lift slope: every strip's circulation falls, by less than half, since the
    // trailing vortices' downwash falls with it (lifting-line theory).
    let half = solve(SectionPolar {
        lift_slope_factor: 0.5,
        lift_drag_factor: 0.0,
    });
    for (a, b) in thin.radial.iter().zip(&half.radial) {
        let ratio = b.circulation / a.circulation;
        assert!(ratio > 0.5 && ratio < 1.0, "r/R {:.3}: {ratio}", a.r_over_r);
    }
    // Lift-dependent drag: the same inviscid solution, less thrust, more torque.
    let draggy = solve(SectionPolar {
        lift_slope_factor: 1.0,
        lift_drag_factor: 0.2,
    });
    assert_eq!(draggy.inviscid.kt, thin.inviscid.kt);
    assert_eq!(draggy.inviscid.kq, thin.inviscid.kq);
    assert!(draggy.point.kt < thin.point.kt && draggy.point.kq > thin.point.kq);
    // Bad factors and relaxations are refused by name.
    for (polar, field) in [
        (
            SectionPolar {
                lift_slope_factor: f64::NAN,
                lift_drag_factor: 0.0,
            },
            "lift_slope_factor",
        ),
        (
            SectionPolar {
                lift_slope_factor: 0.0,
                lift_drag_factor: 0.0,
            },
            "lift_slope_factor",
        ),
        (
            SectionPolar {
                lift_slope_factor: 1.0,
                lift_drag_factor: -0.1,
            },
            "lift_drag_factor",
        ),
    ] {
        let err = vlm::solve(&blade, &cond, &vlm::VlmSettings { polar, ..coarse() }).unwrap_err();
        assert!(err.to_string().contains(field), "{err}");
    }
    for w in [0.0, 1.5, f64::NAN] {
        let s = vlm::VlmSettings {
            wake_iterations: 3,
            wake_relaxation: w,
            ..coarse()
        };
        let err = vlm::solve(&blade, &cond, &s).unwrap_err();
        assert!(err.to_string().contains("wake_relaxation"), "{err}");
    }
}

/// The influence rows and the velocity evaluations run on rayon's threads; the sums stay in
/// their serial order, so one thread and the whole pool give the same result to the bit
/// (aligned wake, hub image and thickness on, so every parallel path is taken).
#[test]
fn the_result_does_not_depend_on_the_thread_count() {
    let blade = bseries_blade(4, 0.55, 1.0)
        .with_camber_effectiveness(WAGENINGEN_CAMBER_EFFECTIVENESS)
        .expect("calibrated blade");
    let cond = Conditions::new(0.4, 10.0).expect("conditions");
    let settings = vlm::VlmSettings {
        hub_image: true,
        wake_iterations: 4,
        ..coarse()
    };
    let solve = || vlm::solve(&blade, &cond, &settings).expect("vlm");
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .expect("one-thread pool")
        .install(solve);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(3)
        .build()
        .expect("three-thread pool")
        .install(solve);
    assert_eq!(one, pool);
    assert!(one.point.kt > 0.0 && one.wake_iterations > 0);
}

/// Open-water rows of data/reference/dtmb-4119-openwater.csv: (J, KT, 10KQ).
fn dtmb_4119_reference() -> Vec<(f64, f64, f64)> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/reference/dtmb-4119-openwater.csv"
    );
    std::fs::read_to_string(path)
        .expect("dtmb-4119-openwater.csv present")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("j,"))
        .map(|l| {
            let f: Vec<f64> = l.split(',').take(3).map(|v| v.parse().unwrap()).collect();
            (f[0], f[1], f[2])
        })
        .collect()
}

#[test]
fn dtmb_4119_matches_its_open_water_test_with_the_bseries_camber_effectiveness() {
    // A second benchmark, with thin NACA 66 / a = 0.8 sections instead of the B-series'
    // thick flat-faced ones: the aligned wake, thin-aerofoil lift slope (no polar) and the
    // camber effectiveness fitted on B4-55, so the propeller is out of sample. Measured on
    // 14 x 8 at n = 10 rps (Rn(0.7 R) about 1e6): KT +1.7 / -0.6 / +1.4 / -4.5 / +1.1 / +4.2 %,
    // 10KQ -4.5 / +0.9 / +5.4 / +6.4 / +5.0 / +4.0 % at J 0.5 / 0.7 / 0.833 / 0.9 / 1.0 / 1.1.
    // Tolerance: the acceptance 5 % (KT) and 7 % (10KQ) plus 0.005, the reading accuracy of the
    // digitised rows (which is 17 % of KT at J 1.1).
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/propellers/dtmb-4119.toml"
    );
    let prop = propeller_geom::Propeller::from_file(path).expect("DTMB 4119 geometry");
    let blade = cfd_core::potential::BladeDescription::from_propeller(&prop)
        .unwrap()
        .with_camber_effectiveness(WAGENINGEN_CAMBER_EFFECTIVENESS)
        .unwrap();
    let settings = vlm::VlmSettings::aligned_wake();
    for (j, kt, kq10) in dtmb_4119_reference() {
        let p = vlm::solve(&blade, &Conditions::new(j, 10.0).unwrap(), &settings)
            .unwrap()
            .point;
        let (dkt, dkq) = (p.kt - kt, 10.0 * p.kq - kq10);
        assert!(
            dkt.abs() <= 0.05 * kt + 0.005 && dkq.abs() <= 0.07 * kq10 + 0.005,
            "J {j}: KT {:.4} against {kt}, 10KQ {:.4} against {kq10}",
            p.kt,
            10.0 * p.kq
        );
    }
}

/// A left-handed propeller is solved as its right-handed twin (the mirror image in y): the
/// same description, so the same KT, KQ and pressures.
#[test]
fn a_left_handed_propeller_has_its_right_handed_twins_open_water_curve() {
    use cfd_core::potential::BladeDescription;
    use propeller_geom::{Propeller, Rotation};
    let right = Propeller::wageningen_b(4, 0.55, 1.0, 0.25).unwrap();
    let mut desc = right.description().clone();
    desc.rotation = Rotation::Left;
    let left = Propeller::new(desc).unwrap();
    let (bl, br) = (
        BladeDescription::from_propeller(&left).unwrap(),
        BladeDescription::from_propeller(&right).unwrap(),
    );
    assert_eq!(bl, br);
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let (l, r) = (
        vlm::solve(&bl, &cond, &coarse()).unwrap(),
        vlm::solve(&br, &cond, &coarse()).unwrap(),
    );
    assert_eq!((l.point.kt, l.point.kq), (r.point.kt, r.point.kq));
    assert!(r.point.kt > 0.1, "{}", r.point.kt);
}

/// The seed surrogate's blade description.
fn surrogate() -> cfd_core::potential::BladeDescription {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/propellers/p1489r-surrogate.toml"
    );
    let prop = propeller_geom::Propeller::from_file(path).unwrap();
    cfd_core::potential::BladeDescription::from_propeller(&prop).unwrap()
}

#[test]
fn leading_edge_suction_converges_with_the_chordwise_count() {
    // Bollard on the seed surrogate (12 strips), the heaviest leading-edge loading. Linear
    // theory's suction grows like 1 / sqrt(s) towards the edge: held constant ahead of the
    // first control point, as the table did before Lighthill's correction, the back
    // pressure at the edge follows the first control point (measured -7 kPa at 8 chordwise
    // elements, -27 kPa at 24, at 0.9 R). Corrected and tabulated at fixed stations it
    // converges: from 16 to 24 elements the nose suction at 0.7 / 0.9 R moves by 5.8 /
    // 7.8 % (-77.7 to -82.2, -281.6 to -303.6 kPa) and the pressure at 0.4 to 5 % of the
    // chord by 2 to 8 %. Pinned: 12 % and 10 %, and the nose within a factor 1.3 from 8
    // to 24 elements (it grows with the slowly converging leading-edge singularity).
    let blade = surrogate();
    let cond = Conditions::new(0.0, 10.0).unwrap();
    let field = |n: usize| {
        let s = vlm::VlmSettings::with_panels(12, n);
        vlm::solve(&blade, &cond, &s).unwrap().pressure
    };
    let (p8, p16, p24) = (field(8), field(16), field(24));
    for x in [0.7, 0.9] {
        let nose = [&p8, &p16, &p24].map(|p| p.at(x, 0.0, Side::Back));
        eprintln!("nose suction at r/R {x}: {nose:?} Pa");
        assert!(nose.iter().all(|v| v.is_finite() && *v < 0.0), "{nose:?}");
        assert!((nose[2] / nose[1] - 1.0).abs() < 0.12, "r/R {x}: {nose:?}");
        assert!(nose[2] / nose[0] < 1.3, "r/R {x}: {nose:?}");
        for s in [0.004, 0.016, 0.05] {
            let (a, b) = (p16.at(x, s, Side::Back), p24.at(x, s, Side::Back));
            assert!((b / a - 1.0).abs() < 0.1, "r/R {x} s {s}: {a} {b}");
        }
    }
    // Before the correction the edge took the first control point's value.
    let first = |p: &cfd_core::potential::PressureField, n: usize| {
        let s0 = p.chord_fractions[p.chord_fractions.len() - n];
        p.at(0.9, s0, Side::Back)
    };
    let (f8, f24) = (first(&p8, 8), first(&p24, 24));
    eprintln!("first control point at 0.9 R: {f8:.0} Pa (8), {f24:.0} Pa (24)");
    assert!(f24 < 3.0 * f8, "{f8} {f24}");
}
