//! Scenario inputs the later stages cannot run are refused when the scenario is read, by
//! the field's name as written in the TOML and with its limit; the limits are pinned to
//! the solvers that impose them. One run checks that an open-water J tier 1 cannot solve is
//! listed under "Missing" while the rest of the run completes.

use brash::plan::{Plan, UnitCosts};
use brash::scenario::{
    CHORDWISE_PANELS, FEM_GRID_MIN, MESHER_MAX_CELLS, SEED_DEFAULT_TOML, SPANWISE_PANELS, Scenario,
    fem_grid_max,
};
use brash::workflow;
use cfd_core::potential::{BladeDescription, Conditions, vlm};
use propeller_geom::{SolidMeshOptions, TetOrder};

/// The seed scenario with `line` added under `[table]`.
fn seed_with(table: &str, line: &str) -> String {
    let header = format!("[{table}]\n");
    assert!(SEED_DEFAULT_TOML.contains(&header), "no {header}");
    SEED_DEFAULT_TOML.replacen(&header, &format!("{header}{line}\n"), 1)
}

/// The seed scenario with `from` replaced by `to` (which must occur once).
fn seed_replaced(from: &str, to: &str) -> String {
    assert_eq!(SEED_DEFAULT_TOML.matches(from).count(), 1, "{from}");
    SEED_DEFAULT_TOML.replace(from, to)
}

/// The parse error of `text`, which must be refused.
fn refused(text: &str) -> String {
    Scenario::from_toml_str(text)
        .expect_err("the scenario must be refused")
        .to_string()
}

fn seed_propeller() -> propeller_geom::Propeller {
    workflow::resolve_propeller(&Scenario::seed_default().propeller.spec).unwrap()
}

#[test]
fn fem_grid_whose_cell_product_overflows_is_refused_by_name() {
    // 2^32 x 2^32 wraps to 0 in unchecked 64-bit arithmetic, which is below any cap.
    let err = refused(&seed_with(
        "fidelity",
        "fem_grid = [4294967296, 4294967296, 1]",
    ));
    assert!(err.contains("fidelity.fem_grid"), "{err}");
    assert!(err.contains("at most 200000 cells"), "{err}");
}

#[test]
fn fem_grid_beyond_the_mesher_is_refused_at_parse_time() {
    // 1500 x 2 x 1 is only 3000 cells, but the mesher meshes at most 1000 cells of span.
    let err = refused(&seed_with("fidelity", "fem_grid = [1500, 2, 1]"));
    assert!(err.contains("fidelity.fem_grid"), "{err}");
    assert!(err.contains("span in 2..=666"), "{err}");
    for grid in ["[2, 667, 1]", "[2, 2, 67]", "[1, 2, 1]", "[2, 2, 0]"] {
        let err = refused(&seed_with("fidelity", &format!("fem_grid = {grid}")));
        assert!(err.contains("fidelity.fem_grid"), "{grid}: {err}");
    }
}

#[test]
fn fem_grid_limits_are_the_mesher_limits_at_the_mesh_studys_finest_scale() {
    // The largest grid the scenario takes parses ...
    let max = fem_grid_max();
    assert_eq!(max, [666, 666, 66]);
    for k in 0..3 {
        let mut grid = FEM_GRID_MIN;
        grid[k] = max[k];
        let text = seed_with("fidelity", &format!("fem_grid = {grid:?}"));
        assert!(Scenario::from_toml_str(&text).is_ok(), "{grid:?}");
    }
    // ... and the mesh study's finest mesh of it (scale 1.5) still meshes, while the
    // mesher refuses one cell beyond its limit on each axis, so the constants are its own.
    let prop = seed_propeller();
    let mesh = |grid: [usize; 3]| {
        prop.blade_solid_mesh(&SolidMeshOptions {
            span: grid[0],
            chord: grid[1],
            thickness: grid[2],
            order: TetOrder::Linear,
        })
    };
    for k in 0..3 {
        let mut finest = FEM_GRID_MIN;
        finest[k] = (max[k] as f64 * 1.5).round() as usize;
        assert!(mesh(finest).is_ok(), "{finest:?}");
        let mut beyond = FEM_GRID_MIN;
        beyond[k] = MESHER_MAX_CELLS[k] + 1;
        assert!(mesh(beyond).is_err(), "{beyond:?}");
    }
}

#[test]
fn panels_outside_the_lattice_limits_are_refused_by_name() {
    // The lattice needs three spanwise panels; two would stop the run at open water.
    let err = refused(&seed_with("fidelity", "panels = [2, 2]"));
    assert!(err.contains("fidelity.panels"), "{err}");
    assert!(err.contains("spanwise in 3..=80"), "{err}");
    let err = refused(&seed_with("fidelity", "panels = [41, 10]"));
    assert!(err.contains("chordwise in 2..=40"), "{err}");
    assert!(Scenario::from_toml_str(&seed_with("fidelity", "panels = [2, 3]")).is_ok());
}

#[test]
fn panel_limits_are_the_lattice_limits() {
    // The lattice solves at the smallest counts the scenario takes and refuses one below
    // or above, so the scenario's constants cannot drift from the solver's.
    let blade = BladeDescription::from_propeller(&seed_propeller()).unwrap();
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let solve = |spanwise, chordwise| {
        vlm::solve(
            &blade,
            &cond,
            &vlm::VlmSettings::with_panels(spanwise, chordwise),
        )
    };
    let ([c0, c1], [s0, _]) = (CHORDWISE_PANELS, SPANWISE_PANELS);
    assert!(solve(s0, c0).is_ok());
    assert!(solve(s0 - 1, c0).is_err());
    assert!(solve(s0, c0 - 1).is_err());
    assert!(solve(s0, c1 + 1).is_err());
}

#[test]
fn unknown_ice_class_is_refused_at_parse_time() {
    // The rule check runs last, after minutes of ice flow: a class UR I3 does not have
    // must be refused before that.
    let err = refused(&seed_replaced(r#"class = "PC5""#, r#"class = "PC9""#));
    assert!(err.contains("rules.class"), "{err}");
    assert!(err.contains("PC1 to PC7"), "{err}");
    // uri3-rules' own spellings are accepted.
    let text = seed_replaced(r#"class = "PC5""#, r#"class = "pc 5""#);
    assert!(Scenario::from_toml_str(&text).is_ok());
}

#[test]
fn unknown_material_is_refused_at_parse_time_with_the_known_names() {
    let err = refused(&seed_replaced(r#"name = "nab""#, r#"name = "unobtainium""#));
    assert!(err.contains("material.name"), "{err}");
    assert!(err.contains("nab"), "the library's names are listed: {err}");
}

#[test]
fn a_release_window_beyond_the_limit_is_refused_by_name() {
    // 1e9 s of release cannot be sized: the plan would have no cost to show.
    let err = refused(&seed_replaced(
        "window_s = [0.3, 0.42]",
        "window_s = [0.3, 1e9]",
    ));
    assert!(err.contains("ice.injector.window_s"), "{err}");
    assert!(err.contains("100 shaft revolutions"), "{err}");
    // 100 revolutions at 10 rps is 10 s: 99 pass, 101 do not.
    let ok = seed_replaced("window_s = [0.3, 0.42]", "window_s = [0.3, 10.2]");
    let ok = ok.replace("rate_per_s = 9600.0", "rate_per_s = 100.0");
    assert!(Scenario::from_toml_str(&ok).is_ok());
    let err = refused(&ok.replace("[0.3, 10.2]", "[0.3, 10.4]"));
    assert!(err.contains("ice.injector.window_s"), "{err}");
}

#[test]
fn a_release_asking_for_too_many_spheres_is_refused_by_name() {
    let err = refused(&seed_replaced("rate_per_s = 9600.0", "rate_per_s = 1.0e8"));
    assert!(err.contains("ice.injector.rate_per_s"), "{err}");
}

#[test]
fn a_shaft_speed_beyond_the_tip_speed_limit_is_refused_by_name() {
    let err = refused(&seed_replaced("rps = 10.0", "rps = 1e7"));
    assert!(err.contains("operation.rps"), "{err}");
    assert!(err.contains("tip speed"), "{err}");
    // D = 0.22 m: 148 m/s is reached at 214.1 rps.
    assert!(Scenario::from_toml_str(&seed_replaced("rps = 10.0", "rps = 214.0")).is_ok());
    assert!(Scenario::from_toml_str(&seed_replaced("rps = 10.0", "rps = 214.2")).is_err());
}

#[test]
fn a_particle_too_large_for_the_propeller_is_refused_by_name() {
    let err = refused(&seed_replaced(
        "particle_diameter = 0.005",
        "particle_diameter = 1.0",
    ));
    assert!(err.contains("ice.particle_diameter"), "{err}");
    assert!(err.contains("D / 9"), "{err}");
    // Without ice the particle is not used, so it is not checked either.
    let off = seed_with("ice", "enabled = false")
        .replace("particle_diameter = 0.005", "particle_diameter = 1.0");
    assert!(Scenario::from_toml_str(&off).is_ok());
}

#[test]
fn an_unbuildable_propeller_is_refused_by_name() {
    let err = refused(&seed_replaced(
        r#"spec = "builtin:p1489r-surrogate""#,
        r#"spec = "builtin:nothing""#,
    ));
    assert!(err.contains("propeller.spec"), "{err}");
}

#[test]
fn a_scene_that_cannot_be_sized_gets_no_estimate_instead_of_nan() {
    // Inside every field's range, but this ice stream needs more than a full turn of arc
    // at 20 % by volume: the plan says why and gives no number rather than NaN.
    let text = seed_replaced("particle_diameter = 0.005", "particle_diameter = 0.02");
    let scenario = Scenario::from_toml_str(&text).unwrap();
    let plan = Plan::new(
        &scenario,
        &seed_propeller(),
        scenario.fidelity.level,
        &UnitCosts::default(),
    );
    let ice = plan
        .steps
        .iter()
        .find(|s| s.step == "crushed-ice flow")
        .unwrap();
    assert_eq!(ice.estimated_s, None, "{}", ice.why);
    assert!(ice.why.contains("full turn"), "{}", ice.why);
    let text = plan.to_text();
    assert!(
        !text.contains("NaN") && !text.contains("est. inf"),
        "{text}"
    );
    assert!(plan.estimated_total_s.is_finite());
}

#[test]
fn the_plan_of_a_fast_shaft_has_finite_estimates() {
    // A full-scale tip speed (35 m/s at 50 rps on D 0.22 m) still sizes every ice-flow
    // point: the bollard block, the box and the step counts stay finite.
    let scenario = Scenario::from_toml_str(&seed_replaced("rps = 10.0", "rps = 50.0")).unwrap();
    let plan = Plan::new(
        &scenario,
        &seed_propeller(),
        scenario.fidelity.level,
        &UnitCosts::default(),
    );
    for s in &plan.steps {
        let t = s
            .estimated_s
            .unwrap_or_else(|| panic!("{}: {}", s.step, s.why));
        assert!(t.is_finite() && t >= 0.0, "{}: {t}", s.step);
    }
}

#[test]
fn an_open_water_j_tier_1_cannot_solve_is_missing_and_the_run_goes_on() {
    // J = 1.6 is inside the scenario's J range but beyond the lattice's angle of attack
    // on this blade. Ice off and a small FEM blade keep the run to seconds.
    let text = seed_with("ice", "enabled = false")
        .replace(
            "open_water_j = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]",
            "open_water_j = [0.1, 0.5, 1.6]",
        )
        .replace("ice_j = [0.4, 0.5, 0.6]", "ice_j = [0.5]")
        .replace("bollard = true", "bollard = false")
        .replace("[fidelity]\n", "[fidelity]\nfem_grid = [6, 5, 1]\n")
        .replace("vtk = true", "vtk = false");
    let scenario = Scenario::from_toml_str(&text).unwrap();
    let out = std::env::temp_dir().join(format!("brash-ow-missing-{}", std::process::id()));
    let results = workflow::run(&scenario, scenario.fidelity.level, &out, false)
        .expect("a J tier 1 cannot solve does not stop the run");
    assert_eq!(results.open_water.j, vec![0.1, 0.5]);
    let missing: Vec<&String> = results
        .missing
        .iter()
        .filter(|m| m.contains("J = 1.6"))
        .collect();
    assert_eq!(missing.len(), 1, "{:?}", results.missing);
    assert!(
        missing[0].starts_with("open water at J = 1.6"),
        "{missing:?}"
    );
    // The later stages ran on the J that tier 1 solved.
    assert!(!results.strength.is_empty());
    assert_eq!(results.uri3.len(), 5);
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    let after_missing = report.split("## Missing").nth(1).unwrap();
    assert!(after_missing.contains("open water at J = 1.6"), "{report}");
    assert!(report.contains("The scenario has no ice"), "{report}");
    let csv = std::fs::read_to_string(out.join("open_water.csv")).unwrap();
    assert_eq!(csv.lines().count(), 3, "header and two J: {csv}");
    std::fs::remove_dir_all(&out).ok();
}

#[test]
fn critical_candidates_outside_1_to_50_are_refused_by_name() {
    for n in [0, 51] {
        let err = refused(&seed_replaced(
            "critical_candidates = 6",
            &format!("critical_candidates = {n}"),
        ));
        assert!(err.contains("fem.critical_candidates"), "{n}: {err}");
        assert!(err.contains("1..=50"), "{n}: {err}");
    }
    let one = seed_replaced("critical_candidates = 6", "critical_candidates = 1");
    assert_eq!(
        Scenario::from_toml_str(&one)
            .unwrap()
            .fem
            .critical_candidates,
        1
    );
    // Left out, it defaults to 6.
    let text = SEED_DEFAULT_TOML.replace("critical_candidates = 6", "");
    assert_eq!(
        Scenario::from_toml_str(&text)
            .unwrap()
            .fem
            .critical_candidates,
        6
    );
}

#[test]
fn ice_realisations_outside_1_to_8_are_refused_by_name() {
    for n in [0, 9] {
        let err = refused(&seed_replaced(
            "realisations = 1",
            &format!("realisations = {n}"),
        ));
        assert!(err.contains("ice.realisations"), "{n}: {err}");
        assert!(err.contains("1..=8"), "{n}: {err}");
    }
    let three = seed_replaced("realisations = 1", "realisations = 3");
    let ice = Scenario::from_toml_str(&three).unwrap().ice.unwrap();
    assert_eq!(ice.realisations, 3);
    // Left out, a point runs once.
    let text = SEED_DEFAULT_TOML.replace("realisations = 1", "");
    let ice = Scenario::from_toml_str(&text).unwrap().ice.unwrap();
    assert_eq!(ice.realisations, 1);
}

#[test]
fn stiffness_and_density_beyond_any_solid_are_refused_by_name() {
    for (from, field) in [
        ("youngs_modulus = 117.6e9", "material.youngs_modulus"),
        ("density = 7600.0", "material.density"),
        ("youngs_modulus = 2.7e9", "ice.youngs_modulus"),
        ("density = 920.0", "ice.density"),
    ] {
        let key = from.split(" = ").next().unwrap();
        let err = refused(&seed_replaced(from, &format!("{key} = 1e300")));
        assert!(err.contains(field), "{err}");
        assert!(err.contains("above any solid"), "{err}");
    }
}

#[test]
fn output_frames_above_the_limit_are_refused_by_name() {
    let with_frames = |n: usize| seed_replaced("frames = 0", &format!("frames = {n}"));
    let s = Scenario::from_toml_str(&with_frames(25)).unwrap();
    assert_eq!(s.output.frames, 25);
    let err = refused(&with_frames(1001));
    assert!(err.contains("output.frames"), "{err}");
    assert!(err.contains("0..=1000"), "{err}");
    // Left out, no frames.
    let text = SEED_DEFAULT_TOML.replace("frames = 0", "");
    assert_eq!(Scenario::from_toml_str(&text).unwrap().output.frames, 0);
}

#[test]
fn rules_location_and_fatigue_data_parse_and_bad_values_are_refused_by_name() {
    let fatigue = "\n[rules.fatigue]\nsigma_exp_mpa = 120.0\nreduction_factor = 0.6\n\
                   sn_slope_m = 10.0\nrequired_sf = 1.5\n";
    let with = |location: &str, table: &str| {
        seed_replaced(
            "spindle_axis = [0.0, 0.0]",
            &format!("spindle_axis = [0.0, 0.0]\nlocation = {location}{table}"),
        )
    };
    let s = Scenario::from_toml_str(&with("\"wing_bow_first\"", fatigue)).unwrap();
    assert_eq!(
        s.rules.location,
        uri3_rules::PropellerLocation::WingBowFirst
    );
    let data = s.rules.fatigue.unwrap();
    assert_eq!((data.sigma_exp_mpa, data.sn_slope_m), (120.0, 10.0));
    let custom = Scenario::from_toml_str(&with("{ custom = 1.5 }", "")).unwrap();
    assert_eq!(
        custom.rules.location,
        uri3_rules::PropellerLocation::Custom(1.5)
    );
    // Left out: a centre propeller, and the fatigue amplitude alone.
    let plain = Scenario::seed_default();
    assert_eq!(
        plain.rules.location,
        uri3_rules::PropellerLocation::CentreBowFirst
    );
    assert!(plain.rules.fatigue.is_none());
    let err = refused(&with("{ custom = -1.0 }", ""));
    assert!(err.contains("rules.location.custom"), "{err}");
    let err = refused(&with(
        "\"centre_bow_first\"",
        &fatigue.replace("sn_slope_m = 10.0", "sn_slope_m = -10.0"),
    ));
    assert!(err.contains("rules.fatigue.sn_slope_m"), "{err}");
    assert!(refused(&with("\"aft\"", "")).contains("location"));
    let missing = fatigue.replace("required_sf = 1.5\n", "");
    assert!(refused(&with("\"centre_bow_first\"", &missing)).contains("required_sf"));
}

#[test]
fn a_spindle_axis_outside_the_disk_is_refused_by_name() {
    let with_axis = |axis: &str| {
        seed_replaced(
            "spindle_axis = [0.0, 0.0]",
            &format!("spindle_axis = {axis}"),
        )
    };
    let s = Scenario::from_toml_str(&with_axis("[0.1, -0.05]")).unwrap();
    assert_eq!(s.rules.spindle_axis, [0.1, -0.05]);
    // Left out, the reference line through the shaft centre.
    let text = SEED_DEFAULT_TOML.replace("spindle_axis = [0.0, 0.0]", "");
    assert_eq!(
        Scenario::from_toml_str(&text).unwrap().rules.spindle_axis,
        [0.0, 0.0]
    );
    // The seed's full-scale D is 3.19 m, so each component lies within 1.595 m.
    let err = refused(&with_axis("[0.0, 1.6]"));
    assert!(err.contains("rules.spindle_axis[1]"), "{err}");
    assert!(err.contains("1.595 m"), "{err}");
    let err = refused(&with_axis("[-2.0, 0.0]"));
    assert!(err.contains("rules.spindle_axis[0]"), "{err}");
    assert!(refused(&with_axis("[0.0]")).contains("spindle_axis"));
}

#[test]
fn rules_pitch_and_arrangement_parse_and_refuse_unknown_words_by_name() {
    let pitch = |word: &str| seed_replaced("pitch = \"fixed\"", &format!("pitch = \"{word}\""));
    let arrangement = |word: &str| {
        seed_replaced(
            "arrangement = \"open\"",
            &format!("arrangement = \"{word}\""),
        )
    };
    let cp = Scenario::from_toml_str(&pitch("controllable")).unwrap();
    assert_eq!(cp.rules.pitch, uri3_rules::PitchType::Controllable);
    let ducted = Scenario::from_toml_str(&arrangement("ducted")).unwrap();
    assert_eq!(ducted.rules.arrangement, uri3_rules::Arrangement::Ducted);
    let default = Scenario::seed_default();
    assert_eq!(default.rules.pitch, uri3_rules::PitchType::Fixed);
    assert_eq!(default.rules.arrangement, uri3_rules::Arrangement::Open);
    let err = refused(&pitch("variable"));
    assert!(err.contains("pitch") && err.contains("variable"), "{err}");
    let err = refused(&arrangement("nozzle"));
    assert!(
        err.contains("arrangement") && err.contains("nozzle"),
        "{err}"
    );
}

/// Every number of the seed scenario, replaced in turn by NaN, ±infinity, a negative, zero
/// and a huge value: the scenario is refused with an error that names the field, or it is
/// accepted and the planner sizes it, and nothing panics on the way.
#[test]
fn every_number_of_the_scenario_out_of_range_is_refused_by_name_or_planned() {
    let prop = seed_propeller();
    let lines: Vec<&str> = SEED_DEFAULT_TOML.lines().collect();
    let mut section = String::new();
    let mut tried = 0;
    for (k, line) in lines.iter().enumerate() {
        let code = line.split('#').next().unwrap_or("").trim();
        if code.starts_with('[') {
            section = code.trim_matches(|c| c == '[' || c == ']').to_string();
            continue;
        }
        let Some((key, value)) = code.split_once('=') else {
            continue;
        };
        let (key, value) = (key.trim(), value.trim());
        // A number, or a list of numbers (its first element replaced).
        let list = value.strip_prefix('[').and_then(|v| v.strip_suffix(']'));
        let first = list.map_or(value, |v| v.split(',').next().unwrap_or("").trim());
        if first.parse::<f64>().is_err() {
            continue;
        }
        for bad in ["nan", "inf", "-inf", "-1", "0", "1e300"] {
            let mut text: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
            text[k] = match list {
                Some(items) => {
                    let rest: Vec<&str> = items.split(',').skip(1).collect();
                    let mut all = vec![bad.to_string()];
                    all.extend(rest.iter().map(|r| r.trim().to_string()));
                    format!("{key} = [{}]", all.join(", "))
                }
                None => format!("{key} = {bad}"),
            };
            let text = text.join("\n");
            let field = format!("{section}.{key}");
            let outcome = std::panic::catch_unwind(|| match Scenario::from_toml_str(&text) {
                Err(e) => Err(e.to_string()),
                Ok(s) => {
                    let level = s.fidelity.level;
                    Ok(Plan::new(&s, &prop, level, &UnitCosts::default())
                        .steps
                        .len())
                }
            });
            match outcome {
                Err(_) => panic!("{field} = {bad} panicked"),
                Ok(Err(message)) => assert!(
                    message.contains(key),
                    "{field} = {bad}: the error does not name {key}: {message}"
                ),
                Ok(Ok(steps)) => assert!(steps > 0, "{field} = {bad}: an empty plan"),
            }
            tried += 1;
        }
    }
    // The seed scenario's numbers and lists of numbers.
    assert!(tried >= 6 * 25, "only {tried} substitutions");
}

/// `seed-full-scale.toml` is the Froude image of the seed's case at D 3.19 m: the propeller
/// scaled, the shaft speed over sqrt(lambda), the ice's size times lambda, its release rate
/// over and its window and the run-in times sqrt(lambda), and every other setting the same.
#[test]
fn the_full_scale_scenario_is_the_froude_image_of_the_seeds() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let full = Scenario::from_file(&root.join("data/scenarios/seed-full-scale.toml")).unwrap();
    let model = Scenario::seed_default();
    let lambda: f64 = 3.19 / 0.22;
    let (model_prop, full_prop) = (model.propeller().unwrap(), full.propeller().unwrap());
    assert_eq!(full_prop.diameter(), 3.19);
    approx::assert_relative_eq!(
        full_prop.chord(0.7) / full_prop.diameter(),
        model_prop.chord(0.7) / model_prop.diameter(),
        max_relative = 1e-12
    );
    // Rounded to 6 significant digits in the file.
    let close = |a: f64, b: f64| approx::assert_relative_eq!(a, b, max_relative = 1e-6);
    close(full.operation.rps, model.operation.rps / lambda.sqrt());
    let (fi, mi) = (full.ice.as_ref().unwrap(), model.ice.as_ref().unwrap());
    close(fi.particle_diameter, mi.particle_diameter * lambda);
    close(
        fi.injector.rate_per_s,
        mi.injector.rate_per_s / lambda.sqrt(),
    );
    for k in 0..2 {
        close(
            fi.injector.window_s[k],
            mi.injector.window_s[k] * lambda.sqrt(),
        );
    }
    let quick_run_in = brash::plan::Resolution::of(brash::scenario::Fidelity::Quick).run_in_s;
    close(
        full.fidelity.run_in_s.unwrap(),
        quick_run_in * lambda.sqrt(),
    );
    // The rest is the seed's: compare the two as TOML with the scaled fields put back.
    let mut back = full.clone();
    back.name = model.name.clone();
    back.description = model.description.clone();
    back.propeller.diameter_m = None;
    back.operation.rps = model.operation.rps;
    back.fidelity.run_in_s = None;
    if let Some(ice) = back.ice.as_mut() {
        ice.particle_diameter = mi.particle_diameter;
        ice.injector.rate_per_s = mi.injector.rate_per_s;
        ice.injector.window_s = mi.injector.window_s;
    }
    assert_eq!(
        toml::to_string(&back).unwrap(),
        toml::to_string(&model).unwrap()
    );
    // A diameter that is not a length is refused by name.
    for bad in ["-3.19", "0.0", "nan"] {
        let text = seed_replaced(
            "spec = \"builtin:p1489r-surrogate\"",
            &format!("spec = \"builtin:p1489r-surrogate\"\ndiameter_m = {bad}"),
        );
        assert!(refused(&text).contains("propeller.diameter_m"), "{bad}");
    }
}

/// `fidelity.edge_window` replaces the level's window: a valid one reaches the plan, one out
/// of range is refused by the field and the setting's name, an unknown key at parse time.
#[test]
fn an_edge_window_override_reaches_the_plan_and_bad_ones_are_named() {
    let wide = "edge_window = { half_span = 6.0, chord_extent = 6.0, finest_cell = 0.125, \
                coarsest_cell = 0.5, growth = 1.2, thickness_cells = 6 }";
    let scenario = Scenario::from_toml_str(&seed_with("fidelity", wide)).unwrap();
    let prop = seed_propeller();
    let plan = Plan::new(
        &scenario,
        &prop,
        scenario.fidelity.level,
        &UnitCosts::default(),
    );
    assert_eq!(plan.resolution.edge_window.half_span, 6.0);
    let err = refused(&seed_with(
        "fidelity",
        &wide.replace("growth = 1.2", "growth = 3.0"),
    ));
    assert!(err.contains("fidelity.edge_window"), "{err}");
    assert!(err.contains("growth"), "{err}");
    let err = refused(&seed_with("fidelity", &wide.replace("growth", "grow")));
    assert!(err.contains("grow"), "{err}");
}
