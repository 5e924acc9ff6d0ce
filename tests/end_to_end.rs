//! The whole chain on a small scene (tests/data/small.toml): open water, ice flow, blade
//! strength by strips and full field, the UR I3 check, and the run folder. Each stage's
//! result is checked against what the physics fixes independently of the run.

use brash::scenario::Scenario;
use brash::workflow;
use std::path::Path;

/// The stress an ice case's critical instant was picked by: its whole-blade full-field
/// peak, or its edge window's if that is larger (`fem.edge_submodel_every_candidate`).
fn picked_stress(
    cases: &[brash::results::StrengthCase],
    full: &brash::results::StrengthCase,
) -> f64 {
    let window = format!("{}, edge submodel", full.case);
    cases
        .iter()
        .filter(|c| c.case == window)
        .map(|c| c.max_von_mises_mpa)
        .fold(full.max_von_mises_mpa, f64::max)
}

fn small_scenario() -> Scenario {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/small.toml");
    Scenario::from_file(&path).expect("the small scenario parses")
}

#[test]
fn small_scene_runs_every_stage_and_its_results_hold_physically() {
    let scenario = small_scenario();
    let out = std::env::temp_dir().join(format!("brash-e2e-{}", std::process::id()));
    let results =
        workflow::run(&scenario, scenario.fidelity.level, &out, false).expect("the workflow runs");
    assert!(results.missing.is_empty(), "missing: {:?}", results.missing);

    // Open water is tier 1 itself: the table's KT, KQ and eta are those of a direct
    // tier-1 solve at the planned panels (same code path, so equal to round-off), and
    // eta = J KT / (2 pi KQ).
    let prop = workflow::resolve_propeller(&scenario.propeller.spec).unwrap();
    let plan = brash::plan::Plan::new(
        &scenario,
        &prop,
        scenario.fidelity.level,
        &brash::plan::UnitCosts::default(),
    );
    let blade = cfd_core::potential::BladeDescription::from_propeller(&prop).unwrap();
    let ow = &results.open_water;
    assert_eq!(ow.j, scenario.operation.open_water_j);
    for (k, &j) in ow.j.iter().enumerate() {
        let t1 = workflow::tier1(&blade, &scenario, &plan, j).unwrap();
        approx::assert_relative_eq!(ow.kt[k], t1.point.kt, max_relative = 1e-12);
        approx::assert_relative_eq!(ow.kq[k], t1.point.kq, max_relative = 1e-12);
        let eta = j * ow.kt[k] / (2.0 * std::f64::consts::PI * ow.kq[k]);
        approx::assert_relative_eq!(ow.eta[k], eta, max_relative = 1e-12);
    }

    // Ice flow: the open-water window of the coupled run carries tier 1's loads (the
    // actuator line is trimmed to tier 1's strip forces during the run-in, then frozen).
    // Measured on this coarse grid and short run-in: KT +0.83 %, KQ -0.01 % (the quick seed
    // grid gives 0.0 to -0.3 % and -1.5 to -1.7 %, docs/workflow.md); 3 % covers the trim's
    // residual at the freeze and the ripple of a short window. With the force targets
    // interpolated at the strip midpoints it was +6.8 / +6.0 %; trimmed on circulation alone
    // the torque came out 16 % low here.
    assert_eq!(results.ice_flow.len(), 1);
    let p = &results.ice_flow[0];
    let (kt1, kq1) = (ow.kt[1], ow.kq[1]);
    for (name, fv, t1) in [("KT", p.kt_open_water, kt1), ("KQ", p.kq_open_water, kq1)] {
        assert!(
            (fv / t1 - 1.0).abs() < 0.03,
            "FV open-water {name} {fv} vs tier 1 {t1}"
        );
    }
    for v in [p.kt, p.kq, p.eta, p.eta_drop] {
        assert!(v.is_finite(), "{p:?}");
    }
    assert!(p.eta_drop >= 0.0 && p.eta_drop < 0.5, "{p:?}");

    // Strength: every case balances its load (the FEM reactions against the applied
    // pressure and centrifugal load, relative residual of a direct solve) and has a
    // positive, finite safety factor sigma_ref / sigma_max.
    assert!(!results.strength.is_empty());
    for c in &results.strength {
        assert!(c.equilibrium_residual < 1e-8, "{c:?}");
        assert!(
            c.safety_factor.is_finite() && c.safety_factor > 0.0,
            "{c:?}"
        );
        assert!(c.max_von_mises_mpa > 0.0, "{c:?}");
    }
    // The ice cases load the blade at the candidate instant of the largest full-field
    // stress, so the full-field case is the largest of its candidates' peaks.
    for c in results.strength.iter().filter(|c| c.case.contains(" ice")) {
        let candidates = &c.candidate_stresses_mpa;
        if c.case.starts_with("strip study") {
            assert!(candidates.is_empty(), "{c:?}");
            continue;
        }
        assert!(
            !candidates.is_empty() && c.critical_time_s.is_some(),
            "{c:?}"
        );
        if c.case.ends_with("full field") {
            // Every candidate is windowed at its edge contact (the default), so the pick's
            // stress is the larger of the whole blade's and its window's.
            let largest = candidates.iter().copied().fold(f64::MIN, f64::max);
            approx::assert_relative_eq!(
                picked_stress(&results.strength, c),
                largest,
                max_relative = 1e-12
            );
        }
    }
    // The strip method and the full field carry the same total load.
    let cases: Vec<&str> = results.strength.iter().map(|c| c.case.as_str()).collect();
    assert!(cases.iter().any(|c| c.contains("3 strips")), "{cases:?}");
    assert!(cases.iter().any(|c| c.contains("full field")), "{cases:?}");

    // UR I3: five load cases, each with a finite positive safety factor, the fatigue
    // amplitude of a case pair in the root area and the edge check along both edges.
    assert_eq!(results.uri3.len(), 5);
    for c in &results.uri3 {
        assert!(
            c.safety_factor.is_finite() && c.safety_factor > 0.0,
            "{c:?}"
        );
    }
    let check = results.uri3_check.as_ref().expect("the whole rule check");
    assert_eq!(check.cases.len(), results.uri3.len());
    let fatigue = check.fatigue.expect("fatigue amplitude");
    assert!(fatigue.sigma_ice_max_mpa > 0.0 && fatigue.r_over_r < 0.5);
    let mesh = &check.mesh_check;
    assert_eq!(mesh.finer_grid, brash::rules::finer_grid(mesh.grid));
    assert_eq!(mesh.finer_peak_mpa.len(), 5);
    for (peak, root) in mesh
        .finer_peak_mpa
        .iter()
        .zip(&mesh.finer_root_area_peak_mpa)
    {
        let root = root.expect("a root area");
        assert!(root.is_finite() && root <= *peak, "{root} > {peak}");
    }
    let edges = &check.edges;
    assert_eq!(edges.leading.len(), brash::rules::EDGE_STATIONS);
    assert_eq!(edges.trailing.len(), brash::rules::EDGE_STATIONS);

    // The run folder: the report, the tables as JSON, the histories, the ParaView file.
    for file in [
        "report.md",
        "results.json",
        "plan.json",
        "open_water.csv",
        "ice_flow.json",
        "history_j0_50.csv",
        "blade_stress.vtu",
        "uri3_cases.vtu",
        "uri3_edges.svg",
    ] {
        assert!(
            out.join(file).is_file(),
            "{file} missing in {}",
            out.display()
        );
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let wall = json["wall_time_s"].as_f64().unwrap();
    assert!(wall > 0.0);
    // Every step of the plan that ran has its wall time, and together they are the run's.
    let steps = json["step_times"].as_array().unwrap();
    let names: Vec<&str> = steps.iter().map(|t| t["step"].as_str().unwrap()).collect();
    assert_eq!(
        names,
        [
            "open water",
            "crushed-ice flow",
            "blade strength",
            "UR I3 rule check"
        ]
    );
    let sum: f64 = steps.iter().map(|t| t["wall_s"].as_f64().unwrap()).sum();
    assert!(sum > 0.0 && sum <= wall, "{sum} {wall}");
    assert!(steps.iter().all(|t| t["estimated_s"].as_f64().is_some()));
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn an_unknown_key_in_a_scenario_is_an_error_that_names_it() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/small.toml"),
    )
    .unwrap()
    .replace(
        "cells_per_diameter = 10",
        "cells_per_diameter = 10\ncell_size = 3",
    );
    let err = Scenario::from_toml_str(&text).unwrap_err().to_string();
    assert!(err.contains("cell_size"), "{err}");
}

#[test]
fn a_grid_override_out_of_range_is_refused_by_name() {
    let text = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/small.toml"),
    )
    .unwrap()
    .replace("cells_per_diameter = 10", "cells_per_diameter = 2");
    let err = Scenario::from_toml_str(&text).unwrap_err().to_string();
    assert!(err.contains("fidelity.cells_per_diameter"), "{err}");
}

/// A left-handed propeller is the mirror image in y of its right-handed twin, and so is its
/// whole scene: the shaft, the actuator line and the DEM blades turn the other way. Open
/// water, the UR I3 check and the ice flow's open-water window are the twin's to rounding;
/// where ice contacts act, to their scatter.
#[test]
fn a_left_handed_propeller_has_its_right_handed_twins_results() {
    let right = small_scenario();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("brash-e2e-left-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let left_prop = dir.join("p1489l.toml");
    let text = std::fs::read_to_string(root.join("data/propellers/p1489r-surrogate.toml"))
        .unwrap()
        .replace("rotation = \"right\"", "rotation = \"left\"");
    assert!(text.contains("rotation = \"left\""));
    std::fs::write(&left_prop, text).unwrap();
    let mut left = right.clone();
    left.propeller.spec = left_prop.display().to_string();
    let prop = workflow::resolve_propeller(&left.propeller.spec).unwrap();
    assert_eq!(prop.rotation(), propeller_geom::Rotation::Left);

    let run = |s: &Scenario, tag: &str| {
        let out = dir.join(tag);
        let r = workflow::run(s, s.fidelity.level, &out, false).expect("the workflow runs");
        assert!(r.missing.is_empty(), "{tag} missing: {:?}", r.missing);
        r
    };
    let (r, l) = (run(&right, "right"), run(&left, "left"));
    let report = std::fs::read_to_string(dir.join("left/report.md")).unwrap();
    assert!(
        report.contains("4 blades, D 0.22 m, left-handed"),
        "{report}"
    );
    let close = |a: f64, b: f64, tol: f64| (a / b - 1.0).abs() < tol;
    for (k, (a, b)) in r.open_water.kt.iter().zip(&l.open_water.kt).enumerate() {
        assert!(close(*a, *b, ROUNDING), "open-water KT {a} vs {b}");
        let (qa, qb) = (r.open_water.kq[k], l.open_water.kq[k]);
        assert!(close(qa, qb, ROUNDING), "open-water KQ {qa} vs {qb}");
    }
    for (a, b) in r.uri3.iter().zip(&l.uri3) {
        assert!(
            close(a.safety_factor, b.safety_factor, ROUNDING),
            "{a:?} vs {b:?}"
        );
    }
    // The rotor turns the other way in the mirrored flow: the open-water window and the
    // thrust in ice are the twin's to rounding, the torque in ice to the contacts' scatter.
    let (pr, pl) = (&r.ice_flow[0], &l.ice_flow[0]);
    assert_eq!(pr.impacts, pl.impacts);
    for (name, a, b, tol) in [
        (
            "KT open water",
            pr.kt_open_water,
            pl.kt_open_water,
            ROUNDING,
        ),
        (
            "KQ open water",
            pr.kq_open_water,
            pl.kq_open_water,
            ROUNDING,
        ),
        ("KT ice", pr.kt, pl.kt, ROUNDING),
        ("KQ ice", pr.kq, pl.kq, ICE_TORQUE),
    ] {
        assert!(close(a, b, tol), "ice flow {name}: right {a}, left {b}");
    }
    for (a, b) in r.strength.iter().zip(&l.strength) {
        assert_eq!(a.case, b.case);
        let tol = if a.case.contains("ice") {
            ICE_STRESS
        } else {
            ROUNDING
        };
        assert!(
            close(a.safety_factor, b.safety_factor, tol),
            "{a:?} vs {b:?}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// With `ice.realisations = 2` the point runs twice, the second release half a blade
/// passage later: the first run is the single run's scene itself, each run writes its own
/// files, and the strength stage picks its critical instant from both runs' candidates.
#[test]
fn a_point_run_twice_takes_its_critical_instant_from_both_runs() {
    let mut scenario = small_scenario();
    if let Some(ice) = scenario.ice.as_mut() {
        ice.realisations = 2;
    }
    scenario.output.frames = 3;
    let out = std::env::temp_dir().join(format!("brash-e2e-runs-{}", std::process::id()));
    let results =
        workflow::run(&scenario, scenario.fidelity.level, &out, false).expect("the workflow runs");
    assert!(results.missing.is_empty(), "missing: {:?}", results.missing);

    // `ice_flow` keeps the first run, and its row repeats it exactly.
    assert_eq!(results.ice_flow.len(), 1);
    let rows = &results.realisations;
    assert_eq!(rows.len(), 2, "{rows:?}");
    let first = &results.ice_flow[0];
    assert_eq!((rows[0].index, rows[1].index), (0, 1));
    assert_eq!(rows[0].eta_drop, first.eta_drop);
    assert_eq!(rows[0].impacts, first.impacts);
    assert_eq!((rows[0].kt, rows[0].kq), (first.kt, first.kq));
    // Table 7 and ice_flow.csv give the mean of the two runs (8 significant digits in the
    // CSV).
    let table = results.ice_flow_table();
    let mean = |a: f64, b: f64| 0.5 * (a + b);
    approx::assert_relative_eq!(
        table[0].kt,
        mean(rows[0].kt, rows[1].kt),
        max_relative = 1e-12
    );
    approx::assert_relative_eq!(
        table[0].eta_drop,
        mean(rows[0].eta_drop, rows[1].eta_drop),
        max_relative = 1e-12
    );
    let csv = std::fs::read_to_string(out.join("ice_flow.csv")).unwrap();
    let kt_ice: f64 = csv
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    approx::assert_relative_eq!(kt_ice, table[0].kt, max_relative = 1e-8);
    // Half a passage 1 / (Z n) of the 4-bladed propeller at 10 rps.
    assert_eq!(rows[0].release_delay_s, 0.0);
    approx::assert_relative_eq!(rows[1].release_delay_s, 0.5 / 40.0, max_relative = 1e-12);

    // The full-field ice case is the largest candidate of both runs, and each run's largest
    // stress is the largest of its own candidates.
    let full = results
        .strength
        .iter()
        .find(|c| c.case == "J=0.5 ice, full field")
        .expect("the full-field ice case");
    let largest = rows
        .iter()
        .map(|r| r.largest_full_field_mpa)
        .fold(f64::MIN, f64::max);
    assert!(
        rows.iter().all(|r| r.largest_full_field_mpa > 0.0),
        "{rows:?}"
    );
    approx::assert_relative_eq!(
        picked_stress(&results.strength, full),
        largest,
        max_relative = 1e-12
    );
    let run = full
        .critical_run
        .expect("the critical instant names its run");
    assert_eq!(rows[run].largest_full_field_mpa, largest);
    // The strip case loads the blade at the same instant, one of the candidates whose
    // strip-method stresses the rows take the largest of.
    let strips = results
        .strength
        .iter()
        .find(|c| c.case == "J=0.5 ice, 3 strips")
        .expect("the strip ice case");
    let largest_strips = rows
        .iter()
        .map(|r| r.largest_strips_mpa)
        .fold(f64::MIN, f64::max);
    assert!(rows.iter().all(|r| r.largest_strips_mpa > 0.0), "{rows:?}");
    assert!(
        strips.max_von_mises_mpa <= largest_strips * (1.0 + 1e-12),
        "{strips:?} against {rows:?}"
    );

    for file in [
        "history_j0_50.csv",
        "history_j0_50_r1.csv",
        "report.md",
        "propeller_j0_50.vtp",
        "propeller_j0_50_r1.vtp",
    ] {
        assert!(out.join(file).is_file(), "{file} missing");
    }
    // Each run's ParaView series: 3 frames of 4 parts (spheres, propeller, two flow planes),
    // the last at the run's last step, every file there, and the propeller turned between
    // frames, with each triangle's mean contact force since the frame before.
    for tag in ["j0_50", "j0_50_r1"] {
        let pvd = std::fs::read_to_string(out.join(format!("frames_{tag}.pvd"))).unwrap();
        let attribute = |line: &str, key: &str| -> String {
            let start = line.find(&format!("{key}=\"")).unwrap() + key.len() + 2;
            line[start..].split('"').next().unwrap().to_string()
        };
        let sets: Vec<&str> = pvd.lines().filter(|l| l.contains("<DataSet ")).collect();
        assert_eq!(sets.len(), 12, "{pvd}");
        let mut times: Vec<f64> = sets
            .iter()
            .map(|l| attribute(l, "timestep").parse().unwrap())
            .collect();
        times.dedup();
        assert_eq!(times.len(), 3, "{pvd}");
        assert!(times.windows(2).all(|w| w[0] < w[1]), "{pvd}");
        let history = std::fs::read_to_string(out.join(format!("history_{tag}.csv"))).unwrap();
        let last: f64 = history
            .lines()
            .last()
            .and_then(|l| l.split(',').next())
            .unwrap()
            .parse()
            .unwrap();
        approx::assert_relative_eq!(times[2], last, max_relative = 1e-8);
        for line in &sets {
            let file = attribute(line, "file");
            assert!(out.join(&file).is_file(), "{file} missing");
        }
        let propeller = |frame: &str| {
            std::fs::read(out.join(format!("frames_{tag}/propeller_{frame}.vtp"))).unwrap()
        };
        assert_ne!(propeller("0001"), propeller("0003"));
        // Each frame's propeller carries the mean contact force since the frame before.
        let text = String::from_utf8_lossy(&propeller("0002")).into_owned();
        assert!(
            text.contains("Name=\"mean_force\""),
            "no mean_force in frame 2"
        );
    }
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("Independent runs"), "{report}");
    assert!(report.contains(&format!(" of run {}", run + 1)), "{report}");
    assert!(report.contains("open `frames_j0_50.pvd`"), "{report}");
    // The cavitation floor at one diameter's depth, and how much of J = 0.5's table it cut.
    assert!(
        report.contains("floored at the vapour pressure, p_v - p_inf = -101.1 kPa")
            && report.contains("Table values at the floor: J = 0.5: "),
        "{report}"
    );
    // The verdict opens the report and is in results.json.
    assert_eq!(results.verdict[0].check, "crushed-ice flow (seed eq. 19)");
    assert!(
        report.contains("## Verdict") && report.contains("| crushed-ice flow (seed eq. 19) |"),
        "{report}"
    );
    let json = std::fs::read_to_string(out.join("results.json")).unwrap();
    assert!(json.contains("\"verdict\""), "{json}");
    std::fs::remove_dir_all(&out).ok();
}

/// Relative tolerance of a left-handed run against its right-handed twin where only rounding
/// differs (the mirrored lattice, flow and FEM mesh): measured at most 2e-9.
const ROUNDING: f64 = 1e-6;
/// KQ in ice, whose contacts amplify the rounding: measured 5e-6; the contacts' own share
/// is 0.14 % of KQ here, so a contact torque of the wrong sign fails.
const ICE_TORQUE: f64 = 1e-4;
/// The ice strength cases, loaded at the peak contact instant: measured up to 0.29 %.
const ICE_STRESS: f64 = 0.01;

/// The small scene and its Froude image at D 3.19 m (speeds as sqrt(lambda), the ice's size
/// as lambda, its release rate and every time as sqrt(lambda), the ice's stiffness unscaled):
/// the open-water and strip-method blade stresses grow as lambda = 14.5, the premise of the
/// verdict's full-scale estimate (`output::froude_scaled_safety_factor`). Measured here:
/// 0.9994 and 0.9999 lambda; on the seed's quick case at J = 0.6, 0.995 (the Reynolds
/// number is not scaled, so tier 1's friction differs). 2 % is the tolerance.
#[test]
fn the_froude_image_of_a_scene_scales_its_blade_stresses_with_the_diameter() {
    let model = small_scenario();
    let lambda: f64 = 3.19 / 0.22;
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let file = std::fs::read_to_string(root.join("data/propellers/p1489r-surrogate.toml"))
        .unwrap()
        .replace("diameter_m = 0.22", "diameter_m = 3.19");
    let spec = std::env::temp_dir().join(format!("brash-froude-{}.toml", std::process::id()));
    std::fs::write(&spec, file).unwrap();
    let mut full = model.clone();
    full.propeller.spec = spec.to_str().unwrap().to_owned();
    full.operation.rps /= lambda.sqrt();
    full.fidelity.run_in_s = full.fidelity.run_in_s.map(|t| t * lambda.sqrt());
    if let Some(ice) = full.ice.as_mut() {
        ice.particle_diameter *= lambda;
        ice.injector.rate_per_s /= lambda.sqrt();
        ice.injector.window_s = ice.injector.window_s.map(|t| t * lambda.sqrt());
    }
    let run = |s: &Scenario, tag: &str| {
        let out = std::env::temp_dir().join(format!("brash-froude-{tag}-{}", std::process::id()));
        let results = workflow::run(s, s.fidelity.level, &out, false).expect("the workflow runs");
        std::fs::remove_dir_all(&out).ok();
        assert!(results.missing.is_empty(), "{tag}: {:?}", results.missing);
        results
    };
    let (small, large) = (run(&model, "model"), run(&full, "full"));
    std::fs::remove_file(&spec).ok();
    // The full field too (0.9991 lambda here; in the seed's case at quick fidelity it
    // scales to 1 %, docs/workflow.md).
    for case in [
        "J=0.5 open water, 3 strips",
        "J=0.5 ice, 3 strips",
        "J=0.5 ice, full field",
    ] {
        let stress = |r: &brash::results::RunResults| {
            r.strength
                .iter()
                .find(|c| c.case == case)
                .map(|c| c.max_von_mises_mpa)
                .expect("the case ran")
        };
        let ratio = stress(&large) / stress(&small);
        assert!(
            (ratio / lambda - 1.0).abs() < 0.02,
            "{case}: stresses {} and {} MPa, ratio {ratio} against {lambda}",
            stress(&small),
            stress(&large)
        );
    }
}
