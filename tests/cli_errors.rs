//! The `brash` binary on bad input: each error names the option as the user wrote it and
//! its limit, options a tier does not use are refused, a failing J of an open-water sweep
//! does not lose the others, `--json` carries `wall_time_s`, and negative numbers reach the
//! range checks instead of being read as flags.

use std::path::PathBuf;
use std::process::{Command, Output};

const BSERIES: &str = "b-series:4:0.55:1.0:0.25";

fn brash(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_brash"))
        .args(args)
        .output()
        .expect("the brash binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Runs `args`, expects exit status 1 and returns the error text.
fn error_of(args: &[&str]) -> String {
    let o = brash(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
    err
}

/// Runs `args`, expects success and parses standard output as JSON.
fn json_of(args: &[&str]) -> serde_json::Value {
    let o = brash(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("--json prints valid JSON")
}

/// A file in the temporary directory, unique to this test process.
fn temp_file(name: &str, contents: &str) -> PathBuf {
    let path = std::env::temp_dir().join(format!("brash-cli-{}-{name}", std::process::id()));
    std::fs::write(&path, contents).unwrap();
    path
}

const URI3: [&str; 11] = [
    "uri3",
    "--class",
    "PC5",
    "--diameter",
    "4",
    "--hub-ratio",
    "0.3",
    "--ear",
    "0.6",
    "--blades",
    "4",
];

/// `brash uri3` with the plain numbers of a PC5 propeller and `extra`.
fn uri3<'a>(extra: &[&'a str]) -> Vec<&'a str> {
    let mut v = URI3.to_vec();
    v.extend_from_slice(extra);
    v
}

fn beam_mesh() -> String {
    concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/crates/fem-tet/tests/data/beam_small.msh"
    )
    .to_owned()
}

/// MSH 4.1 with three nodes; `elements` is the `$Elements` section's body.
fn msh(elements: &str) -> String {
    format!(
        "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n\
         0 1 0\n$EndNodes\n$Elements\n{elements}$EndElements\n"
    )
}

// 1. Errors name the option.

#[test]
fn geom_resolution_out_of_range_names_the_option_and_the_limit() {
    let vtu = std::env::temp_dir().join(format!("brash-cli-{}-r.vtu", std::process::id()));
    let vtu = vtu.to_str().unwrap();
    let err = error_of(&["geom", BSERIES, "--vtk", vtu, "--resolution", "1"]);
    assert!(err.contains("--resolution 1"), "{err}");
    assert!(err.contains("[4, 2000]"), "{err}");
    assert!(!err.contains("error: span:"), "{err}");
    let err = error_of(&["geom", BSERIES, "--vtk", vtu, "--resolution", "3"]);
    assert!(
        err.contains("--resolution 3") && err.contains("[4, 2000]"),
        "{err}"
    );
}

#[test]
fn geom_resolution_without_an_export_is_refused() {
    let err = brash(&["geom", BSERIES, "--resolution", "8"]);
    assert_eq!(err.status.code(), Some(2));
    assert!(stderr(&err).contains("--stl"), "{}", stderr(&err));
}

#[test]
fn uri3_input_errors_name_the_options() {
    let err = error_of(&uri3(&["--rps", "0"]));
    assert!(err.contains("--rps 0") && err.contains("> 0"), "{err}");
    assert!(!err.contains("nominal_rps"), "{err}");
    let root = |r: &str, c: &str, t: &str| {
        error_of(&uri3(&[
            "--rps",
            "2.5",
            "--root-r-over-r",
            r,
            "--root-chord",
            c,
            "--root-thickness",
            t,
        ]))
    };
    let err = root("0.35", "0", "0.1");
    assert!(
        err.contains("--root-chord 0") && err.contains("> 0"),
        "{err}"
    );
    assert!(!err.contains("chord_m"), "{err}");
    let err = root("0.6", "1", "0.1");
    assert!(
        err.contains("--root-r-over-r 0.6") && err.contains("< 0.5"),
        "{err}"
    );
    assert!(!err.contains("r_over_r ="), "{err}");
    let err = root("0.35", "0.5", "0.6");
    assert!(
        err.contains("--root-thickness 0.6") && err.contains("below --root-chord 0.5"),
        "{err}"
    );
}

#[test]
fn uri3_root_section_of_a_propeller_names_the_option() {
    let err = error_of(&[
        "uri3",
        "--class",
        "PC5",
        "--rps",
        "2",
        "--propeller",
        BSERIES,
        "--root-r-over-r",
        "0.6",
    ]);
    assert!(err.contains("--root-r-over-r 0.6"), "{err}");
}

#[test]
fn fem_mesh_without_tetrahedra_names_the_option_and_the_file() {
    let triangles = temp_file("tri.msh", &msh("1 1 1 1\n2 1 2 1\n1 1 2 3\n"));
    let empty_tets = temp_file("tet0.msh", &msh("2 1 1 1\n2 1 2 1\n1 1 2 3\n3 1 4 0\n"));
    for path in [&triangles, &empty_tets] {
        let p = path.to_str().unwrap();
        let err = error_of(&[
            "fem",
            "--mesh",
            p,
            "--young",
            "2e11",
            "--poisson",
            "0.3",
            "--fix",
            "root",
        ]);
        assert!(err.contains(&format!("--mesh {p}")), "{err}");
        assert!(err.contains("no tetrahedra"), "{err}");
        assert!(!err.contains("connectivity length"), "{err}");
        std::fs::remove_file(path).unwrap();
    }
}

#[test]
fn fem_material_and_group_errors_name_the_options() {
    let mesh = beam_mesh();
    let fem = |extra: &[&str]| {
        let mut args = vec!["fem", "--mesh", &mesh, "--fix", "root"];
        args.extend_from_slice(extra);
        error_of(&args)
    };
    let err = fem(&["--young", "2e11", "--poisson", "0.5"]);
    assert!(
        err.contains("--poisson 0.5") && err.contains("[0, 0.5)"),
        "{err}"
    );
    let err = fem(&["--young", "2e11", "--poisson", "0.3", "--fix", "clamp"]);
    assert!(err.contains("--fix clamp") && err.contains("root"), "{err}");
    let err = fem(&[
        "--young",
        "2e11",
        "--poisson",
        "0.3",
        "--pressure",
        "top=1e5",
    ]);
    assert!(err.contains("--pressure top"), "{err}");
}

// 2. Options the chosen tier or section does not use.

#[test]
fn openwater_refuses_the_options_of_another_tier() {
    let err = error_of(&["openwater", BSERIES, "--tier", "0", "--hub-image"]);
    assert!(
        err.contains("--hub-image") && err.contains("--tier 0"),
        "{err}"
    );
    assert!(err.contains("tier 1"), "{err}");
    let err = error_of(&["openwater", BSERIES, "--tier", "0", "--aligned-wake"]);
    assert!(
        err.contains("--aligned-wake") && err.contains("tier 1"),
        "{err}"
    );
    for option in [
        ["--cells-per-diameter", "3"],
        ["--revolutions", "4"],
        ["--trim-force", ""],
    ] {
        let mut args = vec!["openwater", BSERIES, "--tier", "1", option[0]];
        if !option[1].is_empty() {
            args.push(option[1]);
        }
        let err = error_of(&args);
        assert!(err.contains(option[0]) && err.contains("--tier 1"), "{err}");
        assert!(err.contains("tier 2"), "{err}");
    }
}

#[test]
fn openwater_tier_out_of_range_is_refused_before_solving() {
    let o = brash(&["openwater", BSERIES, "--tier", "3"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--tier"), "{}", stderr(&o));
}

#[test]
fn uri3_root_section_inside_the_hub_names_both_options() {
    let err = error_of(&[
        "uri3",
        "--class",
        "PC5",
        "--diameter",
        "4",
        "--hub-ratio",
        "0.18",
        "--ear",
        "0.6",
        "--blades",
        "4",
        "--rps",
        "2.5",
        "--root-r-over-r",
        "0.1",
        "--root-chord",
        "1",
        "--root-thickness",
        "0.1",
    ]);
    assert!(err.contains("--root-r-over-r 0.1"), "{err}");
    assert!(err.contains("--hub-ratio 0.18"), "{err}");
    let err = error_of(&[
        "uri3",
        "--class",
        "PC5",
        "--rps",
        "2",
        "--propeller",
        BSERIES,
        "--root-r-over-r",
        "0.15",
    ]);
    assert!(
        err.contains("--root-r-over-r 0.15") && err.contains("--propeller"),
        "{err}"
    );
}

// 3. Each J of an open-water sweep on its own.

#[test]
fn openwater_keeps_the_j_that_succeed_and_names_the_j_that_fail() {
    // Tier 0 has no momentum solution at J 1.5 on this propeller (turbulent-wake state).
    let o = brash(&["openwater", BSERIES, "--tier", "0", "--j", "1.2,1.5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(
        text.lines().any(|l| l.trim_start().starts_with("1.200")),
        "{text}"
    );
    let failed: Vec<&str> = text.lines().filter(|l| l.starts_with("failed:")).collect();
    assert_eq!(failed.len(), 1, "{text}");
    assert!(failed[0].contains("J 1.5"), "{text}");

    let v = json_of(&[
        "openwater",
        BSERIES,
        "--tier",
        "0",
        "--j",
        "1.2,1.5",
        "--json",
    ]);
    assert_eq!(v["j"], serde_json::json!([1.2]));
    for key in ["kt", "kq", "eta"] {
        assert_eq!(v[key].as_array().unwrap().len(), 1, "{key}");
    }
    assert_eq!(v["reference"]["kt"].as_array().unwrap().len(), 1);
    let failed = v["failed"].as_array().unwrap();
    assert_eq!(failed.len(), 1);
    assert_eq!(failed[0]["j"], 1.5);
    assert!(failed[0]["error"].as_str().unwrap().starts_with("J 1.5: "));
}

#[test]
fn openwater_fails_only_when_every_j_fails() {
    let v = json_of(&[
        "openwater",
        BSERIES,
        "--tier",
        "0",
        "--j",
        "0.3,0.6",
        "--json",
    ]);
    assert_eq!(v["failed"], serde_json::json!([]));
    assert_eq!(v["kt"].as_array().unwrap().len(), 2);

    let o = brash(&[
        "openwater",
        BSERIES,
        "--tier",
        "0",
        "--j",
        "1.5,1.6",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(v["j"], serde_json::json!([]));
    let failed = v["failed"].as_array().unwrap();
    assert_eq!(failed.len(), 2);
    for (f, j) in failed.iter().zip(["J 1.5: ", "J 1.6: "]) {
        assert!(f["error"].as_str().unwrap().starts_with(j), "{f}");
    }
    assert!(stderr(&o).contains("every J failed"), "{}", stderr(&o));
}

#[test]
fn openwater_j_outside_the_model_fails_alone_naming_the_option() {
    let v = json_of(&[
        "openwater",
        BSERIES,
        "--tier",
        "0",
        "--j",
        "0.5,7",
        "--json",
    ]);
    assert_eq!(v["j"], serde_json::json!([0.5]));
    let error = v["failed"][0]["error"].as_str().unwrap();
    assert!(error.starts_with("J 7: --j 7"), "{error}");
    // A shaft speed out of range is every J's: one error, no sweep.
    let err = error_of(&["openwater", BSERIES, "--tier", "0", "--rps", "0"]);
    assert!(err.contains("--rps 0"), "{err}");
}

// 4. `wall_time_s` in --json, and no silent nulls.

#[test]
fn json_of_geom_uri3_and_fem_has_the_wall_time() {
    let wall = |v: &serde_json::Value| v["wall_time_s"].as_f64().expect("wall_time_s");
    let geom = json_of(&["geom", BSERIES, "--json"]);
    assert!(wall(&geom) >= 0.0 && geom["ear_computed"].as_f64().is_some());
    let rules = json_of(&uri3(&["--rps", "2.5", "--json"]));
    assert!(wall(&rules) >= 0.0 && rules["fb_kn"].as_f64().is_some());
    let mesh = beam_mesh();
    let fem = json_of(&[
        "fem",
        "--mesh",
        &mesh,
        "--young",
        "2e11",
        "--poisson",
        "0.3",
        "--fix",
        "root",
        "--pressure",
        "tip=1e5",
        "--json",
    ]);
    assert!(wall(&fem) >= fem["timings_s"]["assembly"].as_f64().unwrap());
    assert!(fem["max_von_mises_pa"].as_f64().unwrap() > 0.0);
}

#[test]
fn inputs_that_would_print_non_finite_numbers_are_refused_by_name() {
    let mesh = beam_mesh();
    let err = error_of(&[
        "fem",
        "--mesh",
        &mesh,
        "--young",
        "2e11",
        "--poisson",
        "0.3",
        "--fix",
        "root",
        "--pressure",
        "tip=nan",
        "--json",
    ]);
    assert!(err.contains("--pressure `tip=nan`"), "{err}");
    let err = error_of(&uri3(&["--rps", "2.5", "--bollard-rps", "inf", "--json"]));
    assert!(err.contains("--bollard-rps"), "{err}");
    let err = error_of(&[
        "openwater",
        BSERIES,
        "--tier",
        "0",
        "--j",
        "0.5,nan",
        "--json",
    ]);
    assert!(err.contains("--j NaN"), "{err}");
}

#[test]
fn uri3_of_a_propeller_checks_its_edge_and_tip_thickness() {
    let of_blade = |extra: &[&'static str]| {
        let mut v = vec![
            "uri3",
            "--class",
            "PC5",
            "--propeller",
            "b-series:4:0.60:0.80:3.19",
        ];
        v.extend_from_slice(&["--rps", "2.63"]);
        v.extend_from_slice(extra);
        v
    };
    let open = json_of(&of_blade(&["--json"]));
    let edges = &open["edge_thickness"];
    let leading = edges["leading"].as_array().expect("leading-edge stations");
    assert_eq!(leading.len(), 32);
    assert_eq!(edges["trailing"].as_array().map(Vec::len), Some(32));
    for s in leading {
        let t = s["actual_m"].as_f64().unwrap();
        let t_min = s["requirement"]["t_min_m"].as_f64().unwrap();
        assert!((s["ratio"].as_f64().unwrap() - t / t_min).abs() < 1e-12);
    }
    // An open-water B-series blade is far thinner at its edges than an ice-class one: near
    // the tip it has 2 mm where the rule asks 21 mm.
    let ratios = leading.iter().map(|s| s["ratio"].as_f64().unwrap());
    let worst = ratios.fold(f64::INFINITY, f64::min);
    assert!(worst < 0.2, "{worst}");
    let text = stdout(&brash(&of_blade(&[])));
    assert!(
        text.contains("leading edge") && text.contains("FAILS"),
        "{text}"
    );
    assert!(
        text.contains("edge and tip thickness (I3.6.5)   FAILS: 65 of 65 stations"),
        "{text}"
    );
    let plain = stdout(&brash(&uri3(&["--rps", "2.5"])));
    assert!(plain.contains("verdict: no blade check"), "{plain}");
    // A ducted propeller's trailing edge is not asked for.
    let ducted = json_of(&of_blade(&["--ducted", "--json"]));
    let trailing = ducted["edge_thickness"]["trailing"].as_array();
    assert_eq!(trailing.map(Vec::len), Some(0));
    // Without a geometry there is nothing to measure.
    let plain = json_of(&uri3(&["--rps", "2.5", "--json"]));
    assert!(plain["edge_thickness"].is_null());
    // No blade check was made, so nothing passes.
    assert!(plain["verdict"]["root_stress"].is_null());
    assert_eq!(plain["verdict"]["passes"], false);
}

/// The surrogate propeller file at full scale (D 3.19 m), its thickness times `factor`.
fn surrogate_at_full_scale(factor: f64) -> PathBuf {
    let text = std::fs::read_to_string("data/propellers/p1489r-surrogate.toml").unwrap();
    let scaled: Vec<String> = text
        .lines()
        .map(|line| match line.strip_prefix("thickness_over_d = [") {
            Some(rest) => {
                let values: Vec<String> = rest
                    .trim_end_matches(']')
                    .split(',')
                    .map(|v| format!("{}", factor * v.trim().parse::<f64>().unwrap()))
                    .collect();
                format!("thickness_over_d = [{}]", values.join(", "))
            }
            None => line.replace("diameter_m = 0.22", "diameter_m = 3.19"),
        })
        .collect();
    temp_file(&format!("surrogate-x{factor}.toml"), &scaled.join("\n"))
}

#[test]
fn uri3_fem_solves_each_load_case_on_the_blade_and_names_the_governing_one() {
    let fem_of = |file: &PathBuf, extra: &[&str]| {
        let path = file.to_str().unwrap();
        let mut v = vec![
            "uri3",
            "--class",
            "PC5",
            "--propeller",
            path,
            "--rps",
            "2.63",
        ];
        v.extend_from_slice(&["--fem", "--json"]);
        v.extend_from_slice(extra);
        json_of(&v)
    };
    let thin = surrogate_at_full_scale(1.0);
    let out = fem_of(&thin, &[]);
    let fem = &out["fem"];
    let cases = fem["cases"].as_array().expect("fem cases");
    assert_eq!(cases.len(), 5);
    let sigma_ref = out["sigma_ref_mpa"].as_f64().unwrap();
    let sf = |c: &serde_json::Value| c["safety_factor"].as_f64().unwrap();
    for c in cases {
        let peak = c["max_von_mises_mpa"].as_f64().unwrap();
        assert!((sf(c) - sigma_ref / peak).abs() < 1e-12 * sf(c));
        // Each peak says where it lies on the blade.
        let r = c["peak_at"]["r_over_r"].as_f64().unwrap();
        assert!((0.15..=1.0).contains(&r), "{r}");
        assert!(c["peak_at"]["surface"].is_string());
        assert!(c["equilibrium_residual"].as_f64().unwrap() < 1e-8);
    }
    let lowest = cases.iter().min_by(|a, b| sf(a).total_cmp(&sf(b))).unwrap();
    assert_eq!(fem["governing_case"], lowest["case"]);
    // The open-water B-series thickness fails the rule at full scale (SF 0.49, case 2) ...
    assert_eq!(fem["passes"], false);
    assert!(sf(lowest) < 0.8, "{}", sf(lowest));
    // ... where the FEM peak is near the rule's own beam estimate at the root section
    // (case 2 at the tip 737 MPa, the root case 5 677 MPa, against 597 MPa), ...
    let beam = fem["beam_root_stress_mpa"].as_f64().unwrap();
    let peak = lowest["max_von_mises_mpa"].as_f64().unwrap();
    assert!(
        (0.85..1.3).contains(&(peak / beam)),
        "{peak} against {beam}"
    );
    // ... and twice that thickness passes it (SF 2.18), while the edges, whose shape the
    // factor keeps, still fail I3.6.5.
    let thick = fem_of(&surrogate_at_full_scale(2.0), &[]);
    assert_eq!(thick["fem"]["passes"], true);
    assert_eq!(thick["verdict"]["fem_load_cases"], true);
    // It passes on the 1.5 times finer blade too (SF 2.06 against 2.18), where the thin
    // blade fails further (0.46 against 0.49): both verdicts hold with the mesh.
    assert_eq!(thick["verdict"]["fem_load_cases_finer_mesh"], true);
    assert_eq!(thick["verdict"]["passes"], false, "its edges fail");
    let ratios = thick["edge_thickness"]["leading"]
        .as_array()
        .unwrap()
        .iter();
    assert!(
        ratios
            .map(|s| s["ratio"].as_f64().unwrap())
            .any(|r| r < 1.0)
    );
    // The verdict: every check made, and whether all pass.
    let verdict = &out["verdict"];
    assert_eq!(verdict["fem_load_cases"], false);
    assert_eq!(verdict["fem_load_cases_finer_mesh"], false);
    assert_eq!(verdict["edge_thickness"], false);
    assert!(verdict["fatigue"].is_null());
    assert_eq!(verdict["passes"], false);
    // A ducted propeller has load cases 1, 3 and 5 only.
    let ducted = fem_of(&thin, &["--ducted"]);
    assert_eq!(ducted["fem"]["cases"].as_array().map(Vec::len), Some(3));
    // The spindle torque: the largest of the cases' torques about the spindle axis, at
    // least the rule's minimum.
    let torques = fem["spindle_torque_knm"].as_array().unwrap().iter();
    let largest = torques
        .map(|q| q.as_f64().unwrap().abs())
        .fold(0.0, f64::max);
    let q = &fem["spindle_torque"];
    assert_eq!(q["from_load_cases_knm"].as_f64(), Some(largest));
    let minimum = q["minimum_knm"].as_f64().unwrap();
    assert_eq!(q["qsmax_knm"].as_f64(), Some(largest.max(minimum)));
    // About a spindle axis through (x, y) the torques are M0 - x F_y + y F_x, from the
    // JSON's torques about the reference line and each case's resultant; with --no-mesh-check,
    // since the axis moves only the torque.
    let moved = fem_of(&thin, &["--no-mesh-check", "--spindle-axis", "0.3,-0.2"]);
    let moved_fem = &moved["fem"];
    assert_eq!(moved_fem["spindle_axis_m"], serde_json::json!([0.3, -0.2]));
    assert_eq!(fem["spindle_axis_m"], serde_json::json!([0.0, 0.0]));
    let about_axis: Vec<f64> = moved_fem["spindle_torque_knm"]
        .as_array()
        .unwrap()
        .iter()
        .zip(moved_fem["patch_force_kn"].as_array().unwrap())
        .map(|(m0, f)| {
            let f = |k: usize| f[k].as_f64().unwrap();
            m0.as_f64().unwrap() - 0.3 * f(1) - 0.2 * f(0)
        })
        .collect();
    let largest_moved = about_axis.iter().fold(0.0f64, |a, q| a.max(q.abs()));
    let from_cases = moved_fem["spindle_torque"]["from_load_cases_knm"]
        .as_f64()
        .unwrap();
    assert!(
        (from_cases - largest_moved).abs() < 1e-9 * largest_moved,
        "{from_cases} against {largest_moved}"
    );
    assert!(
        (largest_moved - largest).abs() > 0.01 * largest,
        "a 0.3 m axial shift moves the torque"
    );
    // The mesh check: the same five cases on the 1.5 times finer blade, unless skipped.
    assert_eq!(
        fem["mesh_check"]["finer_grid"],
        serde_json::json!([54, 15, 3])
    );
    assert_eq!(
        fem["mesh_check"]["finer_peak_mpa"].as_array().map(Vec::len),
        Some(5)
    );
    let skipped = fem_of(&thin, &["--no-mesh-check"]);
    assert!(skipped["fem"]["mesh_check"].is_null());
    assert!(skipped["verdict"]["fem_load_cases_finer_mesh"].is_null());
    // The fatigue amplitude of cases 1 and 3 in the root area, and the full check on it
    // when its four inputs are given: sigma_fat / sigma_eq against the required factor.
    let amplitude = &fem["fatigue"];
    assert_eq!(amplitude["backward_case"], 1);
    assert!(amplitude["r_over_r"].as_f64().unwrap() < 0.5);
    assert!(fem["fatigue_check"].is_null());
    let inputs = [
        "--sigma-exp",
        "100",
        "--sn-slope",
        "10",
        "--fatigue-reduction",
        "0.5",
        "--fatigue-sf",
        "1.5",
    ];
    let with_inputs = fem_of(&thin, &inputs);
    let check = with_inputs["fem"]["fatigue_check"].clone();
    // sigma_Exp 100 MPa is above the exemption limit (85.2 MPa for this PC5 blade), so the
    // fatigue requirement is met whatever the full check gives; at 80 MPa the check decides.
    let exemption = &with_inputs["fatigue_exemption"];
    assert_eq!(exemption["exempt"], true, "{exemption}");
    assert_eq!(with_inputs["verdict"]["fatigue"], true);
    let mut below = inputs;
    below[1] = "80";
    let not_exempt = fem_of(&thin, &below);
    assert_eq!(not_exempt["fatigue_exemption"]["exempt"], false);
    assert_eq!(
        not_exempt["verdict"]["fatigue"],
        not_exempt["fem"]["fatigue_check"]["passes"]
    );
    let (eq, fat) = (
        check["sigma_eq_mpa"].as_f64().unwrap(),
        check["sigma_fat_mpa"].as_f64().unwrap(),
    );
    assert_eq!(fat, 50.0);
    assert!((check["safety_factor"].as_f64().unwrap() - fat / eq).abs() < 1e-12);
    assert!(eq < amplitude["sigma_ice_max_mpa"].as_f64().unwrap());
    // --vtu writes every case's fields to one ParaView file.
    let vtu = std::env::temp_dir().join(format!("brash-cli-{}-uri3.vtu", std::process::id()));
    fem_of(&thin, &["--vtu", vtu.to_str().unwrap()]);
    let text = std::fs::read_to_string(&vtu).unwrap();
    for case in 1..=5 {
        assert!(text.contains(&format!("Name=\"case{case}_von_mises\"")));
    }
    // The model-scale file scaled to D 3.19 m is the full-scale blade.
    let model = "data/propellers/p1489r-surrogate.toml";
    let scaled = json_of(&[
        "uri3",
        "--class",
        "PC5",
        "--propeller",
        model,
        "--scale-to",
        "3.19",
        "--rps",
        "2.63",
        "--fem",
        "--json",
    ]);
    assert_eq!(scaled["fem"]["cases"], out["fem"]["cases"]);
    assert_eq!(
        scaled["edge_thickness"]["tip"]["ratio"],
        out["edge_thickness"]["tip"]["ratio"]
    );
    // Without --fem there is no FEM result.
    let plain = json_of(&[
        "uri3",
        "--class",
        "PC5",
        "--propeller",
        thin.to_str().unwrap(),
        "--rps",
        "2.63",
        "--json",
    ]);
    assert!(plain["fem"].is_null());
}

#[test]
fn uri3_fem_options_are_checked_by_name() {
    let err = error_of(&uri3(&["--rps", "2.5", "--fem"]));
    assert!(err.contains("--fem needs --propeller"), "{err}");
    let err = error_of(&uri3(&["--rps", "2.5", "--scale-to", "3"]));
    assert!(err.contains("--scale-to needs --propeller"), "{err}");
    let err = error_of(&uri3(&["--rps", "2.5", "--vtu", "x.vtu"]));
    assert!(err.contains("--vtu needs --fem"), "{err}");
    let err = error_of(&uri3(&["--rps", "2.5", "--fatigue-sf", "1.5"]));
    assert!(err.contains("--fatigue-sf needs --fem"), "{err}");
    let err = error_of(&uri3(&["--rps", "2.5", "--spindle-axis", "0,0"]));
    assert!(err.contains("--spindle-axis needs --fem"), "{err}");
    let with = |extra: &[&'static str]| {
        let mut v = vec![
            "uri3",
            "--class",
            "PC5",
            "--propeller",
            BSERIES,
            "--rps",
            "2.5",
            "--fem",
        ];
        v.extend_from_slice(extra);
        error_of(&v)
    };
    assert!(with(&["--fem-order", "3"]).contains("--fem-order 3: must be 1 or 2"));
    let negative = with(&["--scale-to", "-1"]);
    assert!(
        negative.contains("--scale-to -1") && negative.contains("> 0"),
        "{negative}"
    );
    assert!(with(&["--fem-grid", "12,10"]).contains("--fem-grid"));
    let zero = with(&["--fem-grid", "0,10,2"]);
    assert!(
        zero.contains("--fem-grid 0,10,2") && zero.contains("span"),
        "{zero}"
    );
    assert!(with(&["--young", "-1"]).contains("--young -1"));
    assert!(with(&["--poisson", "0.5"]).contains("--poisson 0.5"));
    // The B-series blade's D is 0.25 m: an axis 0.2 m off lies outside its disk.
    let outside = with(&["--spindle-axis", "0.2,0"]);
    assert!(
        outside.contains("--spindle-axis 0.2,0") && outside.contains("0.125 m"),
        "{outside}"
    );
    let three = with(&["--spindle-axis", "0,0,0"]);
    assert!(three.contains("expected two numbers"), "{three}");
    assert!(with(&["--spindle-axis", "NaN,0"]).contains("finite"));
    let partial = with(&["--sn-slope", "10", "--sigma-exp", "100"]);
    assert!(
        partial.contains("missing --fatigue-reduction, --fatigue-sf"),
        "{partial}"
    );
}

// 5. Rounded text.

#[test]
fn uri3_text_prints_the_geometry_rounded() {
    let o = brash(&[
        "uri3",
        "--class",
        "PC5",
        "--rps",
        "2.63",
        "--propeller",
        "b-series:4:0.60:0.90:3.19",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let header = stdout(&o).lines().next().unwrap().to_owned();
    assert!(
        header.contains("D 3.19 m, d/D 0.2, EAR 0.6, Z 4"),
        "{header}"
    );
}

// 6. Negative numbers given with a space.

#[test]
fn negative_numbers_after_a_space_reach_the_range_checks() {
    let mesh = beam_mesh();
    let err = error_of(&[
        "fem",
        "--mesh",
        &mesh,
        "--young",
        "-1",
        "--poisson",
        "0.3",
        "--fix",
        "root",
    ]);
    assert!(err.contains("--young -1") && err.contains("> 0"), "{err}");
    assert!(!err.contains("unexpected argument"), "{err}");
    let err = error_of(&uri3(&["--rps", "-2"]));
    assert!(err.contains("--rps -2"), "{err}");
    let err = error_of(&["openwater", BSERIES, "--tier", "0", "--rps", "-1"]);
    assert!(err.contains("--rps -1"), "{err}");
    let v = json_of(&[
        "openwater",
        BSERIES,
        "--tier",
        "0",
        "--j",
        "-0.1,0.5",
        "--json",
    ]);
    assert_eq!(v["j"], serde_json::json!([0.5]));
    assert!(
        v["failed"][0]["error"]
            .as_str()
            .unwrap()
            .starts_with("J -0.1: --j -0.1")
    );
    let err = brash(&[
        "fem",
        "--mesh",
        &mesh,
        "--young",
        "2e11",
        "--poisson",
        "0.3",
        "--fix",
        "root",
        "--probe",
        "-1,0,0",
    ]);
    assert!(stderr(&err).contains("--probe -1,0,0"), "{}", stderr(&err));
}

#[test]
fn plan_only_fails_when_a_step_cannot_be_sized() {
    // In range, but a 20 mm ice stream needs more than a full turn of arc: the run would
    // fail that stage, so the plan's exit status says so. The seed's own plan succeeds.
    let seed = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/data/scenarios/seed-default.toml"
    ))
    .unwrap();
    let bad = seed.replace("particle_diameter = 0.005", "particle_diameter = 0.02");
    assert_ne!(bad, seed);
    let path = std::env::temp_dir().join(format!("brash-plan-{}.toml", std::process::id()));
    std::fs::write(&path, bad).unwrap();
    let err = error_of(&["run", path.to_str().unwrap(), "--plan-only"]);
    assert!(
        err.contains("cannot size the step") && err.contains("full turn"),
        "{err}"
    );
    let _ = std::fs::remove_file(&path);
    let o = brash(&["run", "--plan-only"]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn openwater_help_states_the_flow_solvers_defaults() {
    // The help text spells out tier 2's defaults; they must stay those of the library.
    let help = stdout(&brash(&["openwater", "--help"]));
    let d = cfd_core::rotor::openwater::OpenWaterSettings::default();
    let flat = help.split_whitespace().collect::<Vec<_>>().join(" ");
    for n in [d.cells_per_diameter, d.revolutions] {
        assert!(
            flat.contains(&format!("the flow solver's, {n})")),
            "{n}: {flat}"
        );
    }
}

#[test]
fn run_frames_override_is_checked_and_reaches_the_plan() {
    let err = error_of(&["run", "--frames", "1001", "--plan-only"]);
    assert!(
        err.contains("--frames 1001") && err.contains("0..=1000"),
        "{err}"
    );
    let plan = json_of(&["run", "--frames", "40", "--plan-only", "--json"]);
    let steps = plan["steps"].as_array().expect("plan steps");
    assert!(
        steps.iter().any(|s| s["model"]
            .as_str()
            .is_some_and(|m| m.ends_with("; 40 ParaView frames per run"))),
        "{plan}"
    );
}

#[test]
fn run_realisations_override_is_checked_and_reaches_the_plan() {
    for n in ["0", "9"] {
        let err = error_of(&["run", "--realisations", n, "--plan-only"]);
        assert!(
            err.contains(&format!("--realisations {n}")) && err.contains("1..=8"),
            "{err}"
        );
    }
    let plan = json_of(&["run", "--realisations", "3", "--plan-only", "--json"]);
    let steps = plan["steps"].as_array().expect("plan steps");
    assert!(
        steps.iter().any(|s| s["model"]
            .as_str()
            .is_some_and(|m| m.contains("4 points x 3 runs"))),
        "{plan}"
    );
    // Without ice there is nothing to run again.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let seed = std::fs::read_to_string(root.join("data/scenarios/seed-default.toml")).unwrap();
    let dry = seed.replacen("[ice]\n", "[ice]\nenabled = false\n", 1);
    assert_ne!(dry, seed);
    let path = std::env::temp_dir().join(format!("brash-dry-{}.toml", std::process::id()));
    std::fs::write(&path, dry).unwrap();
    let err = error_of(&[
        "run",
        path.to_str().unwrap(),
        "--realisations",
        "2",
        "--plan-only",
    ]);
    assert!(err.contains("no ice"), "{err}");
    let _ = std::fs::remove_file(&path);
}

/// `brash run --json` on the small scene: the tables, each run (`realisations`, with
/// --realisations 2) and Table 7 as the mean of the runs (`ice_flow_table`), beside the
/// first run (`ice_flow`).
#[test]
fn run_json_gives_table_7_as_the_mean_of_the_runs() {
    let scenario = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/small.toml");
    let out = std::env::temp_dir().join(format!("brash-cli-run-{}", std::process::id()));
    let out_text = out.to_str().unwrap();
    let v = json_of(&[
        "run",
        scenario,
        "--realisations",
        "2",
        "--out",
        out_text,
        "--json",
    ]);
    std::fs::remove_dir_all(&out).ok();
    assert!(v["missing"].as_array().unwrap().is_empty(), "{v}");
    let runs = v["realisations"].as_array().unwrap();
    assert_eq!(runs.len(), 2);
    let first = &v["ice_flow"][0];
    let table = &v["ice_flow_table"][0];
    assert_eq!(first["kt"], runs[0]["kt"]);
    let kt = |r: &serde_json::Value| r["kt"].as_f64().unwrap();
    let mean = 0.5 * (kt(&runs[0]) + kt(&runs[1]));
    assert!(
        (kt(table) - mean).abs() < 1e-12 * mean,
        "{table} against {mean}"
    );
    assert!(v["wall_time_s"].as_f64().unwrap() > 0.0);
    // The verdict opens with the ice cases against the rule's 1.5.
    let verdict = v["verdict"].as_array().unwrap();
    assert_eq!(verdict[0]["check"], "crushed-ice flow (seed eq. 19)");
    assert_eq!(verdict[0]["passes"], true, "{verdict:?}");
    assert!(
        verdict.iter().any(|r| r["check"]
            .as_str()
            .unwrap()
            .ends_with("edge and tip thickness (I3.6.5)")),
        "{verdict:?}"
    );
}

/// Every numeric option of `brash uri3` and `brash openwater`, given NaN, ±infinity, a
/// negative, zero or a huge value: the command runs, or it exits with status 1 and an error
/// that names the option, and it never panics.
#[test]
fn every_numeric_option_out_of_range_is_refused_by_name_or_answered() {
    let propeller = "data/propellers/p1489r-surrogate.toml";
    // (command line before the option, option, a good value, command line after it)
    let uri3_base: Vec<&str> = uri3(&["--rps", "2.5"]);
    let uri3_fem = vec![
        "uri3",
        "--class",
        "PC5",
        "--propeller",
        propeller,
        "--scale-to",
        "3.19",
        "--rps",
        "2.63",
        "--fem",
        "--no-mesh-check",
    ];
    let openwater = vec!["openwater", BSERIES, "--j", "0.5"];
    let mesh = beam_mesh();
    let fem = vec![
        "fem",
        "--mesh",
        &mesh,
        "--fix",
        "root",
        "--young",
        "1e11",
        "--poisson",
        "0.3",
    ];
    let cases: Vec<(&Vec<&str>, &str)> = vec![
        (&uri3_base, "--diameter"),
        (&uri3_base, "--hub-ratio"),
        (&uri3_base, "--ear"),
        (&uri3_base, "--rps"),
        (&uri3_base, "--bollard-rps"),
        (&uri3_base, "--pitch-ratio-07"),
        (&uri3_base, "--chord-07"),
        (&uri3_base, "--sigma-exp"),
        (&uri3_fem, "--scale-to"),
        (&uri3_fem, "--young"),
        (&uri3_fem, "--poisson"),
        (&uri3_fem, "--root-r-over-r"),
        (&openwater, "--j"),
        (&openwater, "--rps"),
        (&openwater, "--camber-effectiveness"),
        (&fem, "--young"),
        (&fem, "--poisson"),
        (&fem, "--density"),
    ];
    for (base, option) in cases {
        for bad in ["NaN", "inf", "-inf", "-1", "0", "1e300"] {
            // The base line without the option (and its value) if it gives it already.
            let given = base.iter().position(|a| *a == option);
            let mut args: Vec<&str> = base
                .iter()
                .enumerate()
                .filter(|(i, _)| given.is_none_or(|k| *i != k && *i != k + 1))
                .map(|(_, a)| *a)
                .collect();
            if option == "--pitch-ratio-07" {
                args.extend(["--thickness-ratio-07", "0.04"]);
            }
            let value = format!("--{}={bad}", &option[2..]);
            args.push(&value);
            let o = brash(&args);
            let err = stderr(&o);
            assert!(!err.contains("panicked"), "{args:?}: {err}");
            match o.status.code() {
                Some(0) => {}
                Some(1) | Some(2) => assert!(
                    err.contains(option),
                    "{args:?}: the error does not name {option}: {err}"
                ),
                other => panic!("{args:?}: exit status {other:?}: {err}"),
            }
        }
    }
    // Each field of a B-series spec (blades, EAR, P/D, D) and a pressure's value.
    let names = [
        ["blades", "Z"],
        ["ear", "EAR"],
        ["pitch", "PD"],
        ["diameter", "D"],
    ];
    for k in 1..5 {
        for bad in ["NaN", "inf", "-1", "0", "1e300"] {
            let mut fields: Vec<&str> = BSERIES.split(':').collect();
            fields[k] = bad;
            let spec = fields.join(":");
            let o = brash(&["geom", &spec]);
            let err = stderr(&o);
            assert!(!err.contains("panicked"), "{spec}: {err}");
            assert!(
                o.status.success() || names[k - 1].iter().any(|n| err.contains(n)),
                "{spec}: the error does not name the field: {err}"
            );
            assert!(err.len() < 400, "{spec}: {err}");
            let pressure = format!("tip={bad}");
            let mut args = fem.clone();
            args.extend(["--pressure", &pressure]);
            let o = brash(&args);
            let err = stderr(&o);
            assert!(!err.contains("panicked"), "{args:?}: {err}");
            assert!(
                o.status.success() || err.contains("--pressure"),
                "{args:?}: the error does not name --pressure: {err}"
            );
        }
    }
}
