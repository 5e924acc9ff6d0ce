//! What a run writes: the seed's tables side by side with Brash's, as JSON, CSV, SVG and
//! `report.md`, and the blade stress field as VTU for ParaView.

use crate::blade::BladeFem;
use crate::error::BrashError;
use crate::report::{Markdown, PlotLabels, RunFolder, Series};
use crate::results::{
    IceFlowPoint, OpenWater, RealisationRow, RunResults, StrengthCase, VerdictRow, mean_and_sd,
};
use crate::scenario::Scenario;
use crate::workflow::{LoadSet, OperatingLoads, superposed_pressure};
use fem_tet::StaticAnalysis;
use propeller_geom::{Propeller, Rotation};

/// The seed's numbers (`data/reference/seed-paper.toml`, copied from the paper's tables).
pub const SEED_PAPER_TOML: &str = include_str!("../data/reference/seed-paper.toml");

/// The propeller of the seed's tables: the P1489R, whose built-in surrogate this is.
pub const SEED_PROPELLER_SPEC: &str = "builtin:p1489r-surrogate";

/// Whether `scenario` is the case the seed's tables describe: the seed's propeller at the
/// seed's shaft speed (section 4.2). Only then does the report set the seed's numbers beside
/// this run's; for any other propeller or speed they would compare different things.
pub fn is_seed_case(scenario: &Scenario) -> bool {
    scenario.propeller.spec == SEED_PROPELLER_SPEC
        && scenario.propeller.diameter_m.is_none()
        && scenario.operation.rps == seed_tables().simulation.rotation_rps
}

/// The seed's tables used for comparison.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct SeedTables {
    /// Table 6.
    pub open_water: SeedOpenWater,
    /// Table 7.
    pub ice_flow: SeedIceFlow,
    /// Table 8.
    pub fem_mesh_study: SeedMeshStudy,
    /// Table 9.
    pub fem_strip_study: SeedStripStudy,
    /// Section 4.4: the safety factors of the 7-strip method.
    pub safety_factors: SeedSafetyFactors,
    /// Section 4.3: the bollard means in open water and in ice.
    pub bollard: SeedBollard,
    /// Section 4.2: the simulation settings.
    pub simulation: SeedSimulation,
}

/// Seed section 4.2: the simulation settings the tables were computed with.
#[derive(Debug, Clone, serde::Deserialize)]
pub struct SeedSimulation {
    /// Shaft speed, rev/s.
    pub rotation_rps: f64,
}

/// Seed section 4.3: mean thrust and torque at J = 0.
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(missing_docs)]
pub struct SeedBollard {
    pub thrust_ice_n: f64,
    pub thrust_ow_n: f64,
    pub torque_ice_nm: f64,
    pub torque_ow_nm: f64,
}

/// Seed section 4.4.
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(missing_docs)]
pub struct SeedSafetyFactors {
    pub j06_ice: SeedSafetyFactor,
    pub j0_ice: SeedSafetyFactor,
    pub j0_ow: SeedSafetyFactor,
}

/// One seed safety factor.
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(missing_docs)]
pub struct SeedSafetyFactor {
    pub stress_mpa: f64,
    pub sf: f64,
}

/// Seed Table 6.
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(non_snake_case, missing_docs)]
pub struct SeedOpenWater {
    pub J: Vec<f64>,
    pub KT: Vec<f64>,
    pub KQ10: Vec<f64>,
}

/// Seed Table 7.
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(non_snake_case, missing_docs)]
pub struct SeedIceFlow {
    pub J: Vec<f64>,
    pub KQ10_ow: Vec<f64>,
    pub KQ10_ice: Vec<f64>,
    pub KT_ow: Vec<f64>,
    pub KT_ice: Vec<f64>,
    pub eta_ow: Vec<f64>,
    pub eta_ice: Vec<f64>,
    pub eta_drop: Vec<f64>,
}

/// Seed Table 8.
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(missing_docs)]
pub struct SeedMeshStudy {
    pub elements: Vec<f64>,
    pub max_stress_mpa: Vec<f64>,
}

/// Seed Table 9.
#[derive(Debug, Clone, serde::Deserialize)]
#[allow(missing_docs)]
pub struct SeedStripStudy {
    pub strips: Vec<f64>,
    pub max_stress_mpa: Vec<f64>,
}

/// Parses the seed's tables.
pub fn seed_tables() -> SeedTables {
    toml::from_str(SEED_PAPER_TOML).expect("the embedded seed tables are valid TOML")
}

/// Writes `open_water.{json,csv,svg}`; the plot carries the seed's Table 6 when the
/// scenario is the seed's case ([`is_seed_case`]).
pub fn write_open_water(
    folder: &RunFolder,
    ow: &OpenWater,
    scenario: &Scenario,
) -> Result<(), BrashError> {
    folder.write_json("open_water.json", ow)?;
    let rows: Vec<Vec<f64>> = (0..ow.j.len())
        .map(|k| vec![ow.j[k], ow.kt[k], 10.0 * ow.kq[k], ow.eta[k]])
        .collect();
    folder.write_csv("open_water.csv", &["j", "kt", "10kq", "eta"], &rows)?;
    let zip = |x: &[f64], y: &[f64], s: f64| x.iter().zip(y).map(|(&a, &b)| (a, s * b)).collect();
    let mut series = vec![
        Series::line("KT (Brash)", zip(&ow.j, &ow.kt, 1.0)),
        Series::line("10KQ (Brash)", zip(&ow.j, &ow.kq, 10.0)),
        Series::line("eta (Brash)", zip(&ow.j, &ow.eta, 1.0)),
    ];
    if is_seed_case(scenario) {
        let seed = seed_tables().open_water;
        series.push(Series::markers(
            "KT (seed Table 6)",
            zip(&seed.J, &seed.KT, 1.0),
        ));
        series.push(Series::markers(
            "10KQ (seed Table 6)",
            zip(&seed.J, &seed.KQ10, 1.0),
        ));
    }
    let labels = PlotLabels {
        title: "Open water",
        x: "J",
        y: "KT, 10KQ, eta",
    };
    folder.line_plot("open_water.svg", &labels, &series)?;
    Ok(())
}

/// Writes `ice_flow.{json,csv}`: seed Table 7 as the report gives it
/// ([`RunResults::ice_flow_table`]).
pub fn write_ice_flow(folder: &RunFolder, points: &[IceFlowPoint]) -> Result<(), BrashError> {
    folder.write_json("ice_flow.json", &points)?;
    let rows: Vec<Vec<f64>> = points
        .iter()
        .map(|p| {
            vec![
                p.j,
                p.kt_open_water,
                p.kt,
                10.0 * p.kq_open_water,
                10.0 * p.kq,
                p.eta_open_water,
                p.eta,
                p.eta_drop,
                p.eta_drop_error,
            ]
        })
        .collect();
    let header = [
        "j",
        "kt_ow",
        "kt_ice",
        "10kq_ow",
        "10kq_ice",
        "eta_ow",
        "eta_ice",
        "eta_drop",
        "eta_drop_std_error",
    ];
    folder.write_csv("ice_flow.csv", &header, &rows)?;
    Ok(())
}

/// Writes the blade's von Mises field of the most loaded ice case (or the first open-water
/// case) as `blade_stress.vtu`.
pub fn write_blade_vtu(
    folder: &RunFolder,
    fem: &BladeFem,
    analysis: &StaticAnalysis<'_>,
    points: &[OperatingLoads],
    scenario: &Scenario,
) -> Result<(), BrashError> {
    let Some(p) = points.iter().max_by(|a, b| a.j.total_cmp(&b.j)) else {
        return Ok(());
    };
    let scale = |r: f64| p.ice.as_ref().map_or(1.0, |i| i.strip_scale(r));
    let set = LoadSet {
        name: String::new(),
        hydro: &p.tier1.pressure,
        strip_scale: p.ice.as_ref().map(|_| &scale as &dyn Fn(f64) -> f64),
        contact: p
            .ice
            .as_ref()
            .map(|i| i.contact_pressure_on(fem, scenario.contact_footprint_radius()))
            .unwrap_or_default(),
    };
    let pressure = blade_pressure(fem, &set, scenario.fem.strips);
    let loads = [
        fem.face_pressures(pressure),
        BladeFem::centrifugal(scenario.operation.rps),
    ];
    let sol = analysis.solve(&loads)?;
    fem_tet::io::write_vtu(folder.path("blade_stress.vtu"), &fem.mesh, Some(&sol))?;
    Ok(())
}

fn blade_pressure(fem: &BladeFem, set: &LoadSet<'_>, strips: usize) -> Vec<f64> {
    fem.strip_average(&superposed_pressure(fem, set), strips)
}

/// The propeller in one line: name, blades, hand, diameter.
fn propeller_line(prop: &Propeller) -> String {
    let hand = match prop.rotation() {
        Rotation::Right => "right-handed",
        Rotation::Left => {
            "left-handed (the open-water tiers solve its right-handed twin, the mirror image \
             in y; the ice flow turns the other way)"
        }
    };
    format!(
        "Propeller: {}, {} blades, D {} m, {hand}.",
        prop.description().name,
        prop.blades(),
        prop.diameter()
    )
}

/// The independent runs of each point (`ice.realisations` > 1) and their spread.
fn realisations_table(md: &mut Markdown, results: &RunResults, strips: usize) {
    let rows = &results.realisations;
    if rows.is_empty() {
        return;
    }
    md.heading("Independent runs");
    md.paragraph(
        "Each point ran several times, each run releasing the ice a fraction of a blade \
         passage later, so the runs meet the blades at evenly spread phases. Table 7 above and \
         the trend check below take the mean of the runs, and the strength stage its critical \
         instant from all runs.",
    );
    let table: Vec<Vec<String>> = rows
        .iter()
        .map(|r| {
            vec![
                f3(r.j),
                format!("{}", r.index + 1),
                format!("{:.2}", 1e3 * r.release_delay_s),
                eta_drop_cell(r.eta_drop, r.eta_drop_error),
                format!("{}", r.impacts),
                stress_cell(r.largest_full_field_mpa),
                stress_cell(r.largest_strips_mpa),
            ]
        })
        .collect();
    md.table(
        &[
            "J",
            "run",
            "release delay (ms)",
            "eta drop",
            "impacts",
            "largest full-field stress (MPa)",
            &format!("largest {strips}-strip stress (MPa)"),
        ],
        &table,
    );
    let mut js: Vec<f64> = rows.iter().map(|r| r.j).collect();
    js.dedup();
    let lines: Vec<String> = js
        .iter()
        .filter_map(|&j| {
            let of = |f: fn(&RealisationRow) -> f64| -> Vec<f64> {
                rows.iter().filter(|r| r.j == j).map(f).collect()
            };
            let drop = of(|r| 100.0 * r.eta_drop);
            let (dm, ds) = mean_and_sd(&drop);
            let runs = drop.len();
            // No eta drop at bollard, where eta is zero; no stress without the strength stage.
            let mut parts = Vec::new();
            if dm.is_finite() {
                parts.push(format!(
                    "eta drop {dm:.2} ± {:.2} % (mean ± standard error; standard deviation \
                     {ds:.2} %)",
                    ds / (runs as f64).sqrt(),
                ));
            }
            let full = of(|r| r.largest_full_field_mpa);
            let strip = of(|r| r.largest_strips_mpa);
            for (what, stress) in [("full-field", full), ("strip-method", strip)] {
                let (sm, ss) = mean_and_sd(&stress);
                if sm.is_finite() {
                    parts.push(format!(
                        "largest {what} stress {sm:.3} MPa mean, standard deviation {ss:.3} MPa \
                         ({:.0} %)",
                        100.0 * ss / sm
                    ));
                }
            }
            (!parts.is_empty()).then(|| format!("J = {j} ({runs} runs): {}", parts.join(", ")))
        })
        .collect();
    if !lines.is_empty() {
        md.paragraph(&format!("{}.", lines.join("; ")));
    }
}

/// How many runs the ice points had, as text ("3", or "2 to 3" when a run failed), when
/// they ran more than once (`ice.realisations` > 1).
fn runs_per_point(results: &RunResults) -> Option<String> {
    let rows = &results.realisations;
    let counts: Vec<usize> = rows
        .iter()
        .enumerate()
        .filter(|(k, r)| rows[..*k].iter().all(|q| q.j != r.j))
        .map(|(_, r)| rows.iter().filter(|q| q.j == r.j).count())
        .collect();
    let (low, high) = (counts.iter().min()?, counts.iter().max()?);
    match (low, high) {
        (_, 0 | 1) => None,
        (low, high) if low == high => Some(low.to_string()),
        (low, high) => Some(format!("{low} to {high}")),
    }
}

/// A stress in MPa, "-" where it is NaN (the strength stage did not run).
fn stress_cell(mpa: f64) -> String {
    match mpa.is_finite() {
        true => format!("{mpa:.3}"),
        false => "-".into(),
    }
}

/// An eta drop and its standard error in per cent, "- (bollard)" where eta is zero.
fn eta_drop_cell(drop: f64, error: f64) -> String {
    match drop.is_finite() {
        true => format!("{:.2} ± {:.2} %", 100.0 * drop, 100.0 * error),
        false => "- (bollard)".into(),
    }
}

/// Where a case's peak lies, for the report's tables ("-" if not known).
fn peak_place(case: &StrengthCase) -> String {
    case.peak_at.map_or("-".into(), |p| p.to_string())
}

/// Where tier 1's pressure at the strength stage's points reached the cavitation floor
/// ([`crate::workflow::cavitation_floor`]): the floor and, per J, how many table values it
/// raised (they sit exactly at it).
fn cavitation_floor_line(
    md: &mut Markdown,
    scenario: &Scenario,
    prop: &Propeller,
    points: &[OperatingLoads],
) {
    let Ok(floor) = crate::workflow::cavitation_floor(scenario, prop.diameter()) else {
        return;
    };
    let counts: Vec<String> = points
        .iter()
        .map(|p| {
            let field = &p.tier1.pressure;
            let at_floor = field
                .face
                .iter()
                .chain(&field.back)
                .filter(|&&v| v == floor);
            format!(
                "J = {}: {} of {}",
                p.j,
                at_floor.count(),
                field.face.len() + field.back.len()
            )
        })
        .collect();
    if counts.is_empty() {
        return;
    }
    md.paragraph(&format!(
        "Tier 1's blade pressure is floored at the vapour pressure, p_v - p_inf = {:.1} kPa \
         at the shaft's depth of {:.3} m (a sheet cavity; docs/hydrodynamics.md, \
         \"Cavitation floor\"). Table values at the floor: {}.",
        floor / 1e3,
        scenario.operation.shaft_depth_for(prop.diameter()),
        counts.join("; ")
    ));
}

/// Each step's measured wall time against the plan's estimate.
fn step_times(md: &mut Markdown, results: &RunResults) {
    if results.step_times.is_empty() {
        return;
    }
    let rows: Vec<Vec<String>> = results
        .step_times
        .iter()
        .map(|t| {
            vec![
                t.step.clone(),
                t.estimated_s.map_or("-".into(), |e| format!("{e:.1}")),
                format!("{:.1}", t.wall_s),
            ]
        })
        .collect();
    md.table(&["step", "estimated, s", "measured, s"], &rows);
    let windows = results.edge_windows.map_or(String::new(), |w| {
        format!(
            " The blade strength step solved {} edge windows on {} factorisations (a window \
             on a station met before reuses its factor).",
            w.solved, w.factorisations
        )
    });
    md.paragraph(&format!(
        "Whole run: {:.1} s.{windows}",
        results.wall_time_s
    ));
}

/// What the edge submodels made of the full-field cases ([`crate::submodel`]): each window,
/// its cells and peak against the whole blade's stress near its centre and its peak. Whole-blade
/// ice cases that peak at an edge ([`crate::submodel::is_edge_peak`]) without a submodel
/// (`fem.edge_submodel = false`) are named as lower bounds: under a contact on the thin
/// edge their stress rises with every refinement of the blade mesh (docs/workflow.md,
/// "Blade peak stress").
fn edge_contact_peaks(md: &mut Markdown, results: &RunResults) {
    let submodels: Vec<(&StrengthCase, &crate::submodel::SubmodelInfo)> = results
        .strength
        .iter()
        .filter_map(|c| Some((c, c.edge_submodel.as_ref()?)))
        .collect();
    let resolved: Vec<String> = submodels
        .iter()
        .map(|(s, info)| {
            let whole = s.case.trim_end_matches(", edge submodel");
            let crossing = if info.crossing_force_n > 0.0 {
                format!(
                    ", {:.3} N on contacts crossing its cuts left to the whole blade",
                    info.crossing_force_n
                )
            } else {
                String::new()
            };
            let governs = if s.max_von_mises_mpa > info.whole_blade_mpa {
                ", so the edge governs the case"
            } else {
                ""
            };
            let centre = match info.centre {
                crate::submodel::WindowCentre::Contact => "near the contact on the whole blade",
                crate::submodel::WindowCentre::EdgeStress => {
                    "at the edge on the whole blade (its largest edge stress outside any \
                     edge contact window's core)"
                }
            };
            let other = info.other_window_mpa.map_or(String::new(), |mpa| {
                format!("; its other window {mpa:.2} MPa")
            });
            format!(
                "{whole}: {:.2} MPa ({}) on a window of r/R {:.3}-{:.3}, chord {:.0}-{:.0} % \
                 ({} elements, {} contacts{crossing}), against {:.2} MPa {centre} \
                 (x{:.2}) and its peak of {:.2} MPa{governs}{other}",
                s.max_von_mises_mpa,
                s.peak_at.map_or("-".into(), |p| p.to_string()),
                info.r_over_r[0],
                info.r_over_r[1],
                100.0 * info.chord_fraction[0],
                100.0 * info.chord_fraction[1],
                info.elements,
                info.contacts,
                info.whole_blade_edge_mpa,
                s.max_von_mises_mpa / info.whole_blade_edge_mpa,
                info.whole_blade_mpa,
            )
        })
        .collect();
    if !resolved.is_empty() {
        md.paragraph(&format!(
            "Edge submodels (finer windows of the blade about the contact at an edge under \
             which the whole blade is most stressed and about its largest stress at an edge \
             outside that window's core, the larger of the two kept, the cuts held at the whole blade's \
             displacement, the stress read at least one footprint radius from the cuts; \
             docs/workflow.md, \"Edge submodel\"): {}.",
            resolved.join("; ")
        ));
    }
    let bounds: Vec<String> = results
        .strength
        .iter()
        .filter(|c| c.critical_time_s.is_some() && c.edge_submodel.is_none())
        .filter(|c| {
            let sub = format!("{}, edge submodel", c.case);
            !submodels.iter().any(|(s, _)| s.case == sub)
        })
        .filter_map(|c| {
            let at = c.peak_at.filter(crate::submodel::is_edge_peak)?;
            Some(format!("{} ({at})", c.case))
        })
        .collect();
    if !bounds.is_empty() {
        md.paragraph(&format!(
            "Peaks at an edge under ice contacts: {}. The stress under a contact on the thin \
             edge rises with every refinement of the blade mesh (docs/workflow.md, \"Blade \
             peak stress\"), so read these stresses as lower bounds (`fem.edge_submodel = \
             true` re-solves them on a finer window); the strip cases average the contact \
             and converge.",
            bounds.join("; ")
        ));
    }
}

/// Which instant each ice case loads the blade at, and the spread over its candidates.
fn critical_instants(md: &mut Markdown, results: &RunResults) {
    // One line per ice point: its strip and full-field cases share the instant.
    let mut points: Vec<(&str, &StrengthCase)> = Vec::new();
    for c in &results.strength {
        let name = c.case.split(',').next().unwrap_or(&c.case);
        if !c.candidate_stresses_mpa.is_empty() && !points.iter().any(|(n, _)| *n == name) {
            points.push((name, c));
        }
    }
    let lines: Vec<String> = points
        .iter()
        .filter_map(|(name, c)| {
            let s = &c.candidate_stresses_mpa;
            let lo = s.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = s.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let t = c.critical_time_s?;
            let run = c
                .critical_run
                .map_or(String::new(), |k| format!(" of run {}", k + 1));
            Some(match s.len() {
                1 => format!("{name}: t = {t:.4} s{run}, the only candidate ({hi:.3} MPa)"),
                n => format!(
                    "{name}: t = {t:.4} s{run}, the largest of {n} candidates' full-field peaks \
                     ({lo:.3} to {hi:.3} MPa)"
                ),
            })
        })
        .collect();
    if lines.is_empty() {
        return;
    }
    md.paragraph(&format!(
        "The ice cases load the blade at a critical instant: of the run's most loaded instants \
         (one per impact event, up to `fem.critical_candidates`), the one whose superposed load \
         gives the largest full-field stress. {}. Which contacts act at one instant is a detail \
         of a chaotic ice flow: the spread above is how much the choice of instant moves the \
         stress (docs/workflow.md, \"The ice stresses are one realisation\").",
        lines.join("; ")
    ));
}

fn f3(v: f64) -> String {
    format!("{v:.4}")
}

/// Per J: the spectrum peaks and the Z n lines, and the plots of the histories, the
/// spectrum, the blade-load histories and the impact map.
/// The spectra table and figures of each point's first run; with `runs` (several per
/// point) a pointer to the other runs' files; and the ParaView files of each run, with
/// `frames` (`output.frames`) its time series.
fn ice_flow_figures(
    md: &mut Markdown,
    points: &[IceFlowPoint],
    runs: Option<usize>,
    frames: usize,
) {
    let hz = |f: Option<f64>| f.map_or("-".to_string(), |f| format!("{f:.1}"));
    let line = |l: Option<cfd_core::rotor::SpectralLine>| match l {
        Some(l) if l.amplitude > 0.0 && l.background > 0.0 => {
            format!("{:.3} ({:.1}x)", l.amplitude, l.amplitude / l.background)
        }
        Some(l) if l.amplitude > 0.0 => format!("{:.3}", l.amplitude),
        _ => "-".to_string(),
    };
    let rows: Vec<Vec<String>> = points
        .iter()
        .map(|p| {
            vec![
                f3(p.j),
                format!("{:.1}", p.blade_passing_hz),
                hz(p.thrust_peak_hz),
                line(p.thrust_blade_passing),
                hz(p.contact_peak_hz),
                line(p.contact_blade_passing),
            ]
        })
        .collect();
    md.paragraph(&format!(
        "Spectra after the run-in (seed Fig. 13), Hann window. In the uniform inflow the \
         actuator-line rotor's hydrodynamic thrust is steady up to grid noise, so a Z n line \
         in the contact thrust, one blade after another crossing the ice stream, is the \
         seed's periodic loading. \"at Z n\" gives the line's amplitude and, in brackets, its \
         ratio to the median of the {} bins on each side: near 1 there is no line. A peak \
         in the lowest bins is the envelope of the ice passage, not blade passing; \"-\" \
         marks a signal that does not vary (no ice on the blades).",
        crate::results::BACKGROUND_BINS
    ));
    md.table(
        &[
            "J",
            "Z n (Hz)",
            "thrust peak (Hz)",
            "thrust at Z n (N)",
            "contact-thrust peak (Hz)",
            "contact thrust at Z n (N)",
        ],
        &rows,
    );
    if let (Some(n), Some(first)) = (runs, points.first()) {
        md.paragraph(&format!(
            "The spectra above and the figures below are each point's first run. Runs 2 to \
             {n} wrote theirs beside them, tagged `_r1` to `_r{}` (e.g. `thrust_{}_r1.svg`).",
            n - 1,
            crate::figures::tag(first.j)
        ));
    }
    if let Some(first) = points.first() {
        let tag = crate::figures::tag(first.j);
        let mut text = format!(
            "For ParaView, each run writes the scene at its most loaded instant: the spheres \
             (`particles_{tag}.vtp`), the propeller at its pose with each triangle's ice \
             impulse (`propeller_{tag}.vtp`) and the flow planes through the shaft \
             (`flow_{tag}_xz.vtr`, `flow_{tag}_yz.vtr`)."
        );
        if frames > 0 {
            text.push_str(&format!(
                " The same files at {frames} evenly spaced instants of each run are in \
                 `frames_{tag}/`; open `frames_{tag}.pvd` for the animation. There the \
                 propeller also carries each triangle's mean contact force since the frame \
                 before (`mean_force`, N)."
            ));
        }
        md.paragraph(&text);
    }
    for p in points {
        let tag = crate::figures::tag(p.j);
        md.paragraph(&format!("J = {}:", p.j));
        md.image("thrust", &format!("thrust_{tag}.svg"));
        md.image("spectrum", &format!("spectrum_{tag}.svg"));
        md.image("blade strip loads", &format!("blade_loads_{tag}.svg"));
        if p.impacts > 0 {
            md.image("impact map", &format!("impacts_{tag}.svg"));
        }
    }
}

/// The bollard point in ice, beside the seed's section 4.3 means when `seed` is given (eta
/// is 0 at J = 0, so the thrust and torque themselves are compared).
fn bollard_table(md: &mut Markdown, p: &IceFlowPoint, seed: Option<&SeedBollard>) {
    let change = |ice: f64, ow: f64| format!("{:+.2} %", 100.0 * (ice / ow - 1.0));
    // One row: label, ours (open water, ice, standard error of their ratio), the seed's.
    let row = |label: &str, ow: f64, ice: f64, error: f64, seed_means: Option<(f64, f64)>| {
        let mut row = vec![
            label.to_string(),
            format!("{ow:.3}"),
            format!("{ice:.3}"),
            format!("{} ± {:.2} %", change(ice, ow), 100.0 * error),
        ];
        if let Some((seed_ow, seed_ice)) = seed_means {
            row.push(format!("{seed_ow:.2} / {seed_ice:.2}"));
            row.push(change(seed_ice, seed_ow));
        }
        row
    };
    let rows = vec![
        row(
            "thrust (N)",
            p.shaft.thrust_open_water_n,
            p.shaft.thrust_n,
            p.shaft.thrust_change_error,
            seed.map(|s| (s.thrust_ow_n, s.thrust_ice_n)),
        ),
        row(
            "torque (N m)",
            p.shaft.torque_open_water_nm,
            p.shaft.torque_nm,
            p.shaft.torque_change_error,
            seed.map(|s| (s.torque_ow_nm, s.torque_ice_nm)),
        ),
    ];
    md.heading(if seed.is_some() {
        "Bollard in ice (seed section 4.3)"
    } else {
        "Bollard in ice"
    });
    md.paragraph(&format!(
        "J = 0, the ice released at rest all at once; {} impacts ({:.0} % face, {:.0} % LE), \
         {} / {} spheres released; {}.",
        p.impacts,
        100.0 * p.face_share,
        100.0 * p.leading_edge_share,
        p.particles_released,
        p.particles_requested,
        p.ice_at_end
    ));
    if p.impacts == 0 {
        md.paragraph(
            "No ice reached the blades, so the changes below are the bollard flow's own \
             development between the two windows, not an ice effect; their batch-means \
             errors assume a steady flow. At bollard the suction one diameter ahead of the \
             disk is weak (actuator-disk theory on the axis: 0.11 u_d) against the buoyant \
             rise of the ice (docs/workflow.md, Bollard in ice).",
        );
    }
    let mut header = vec!["", "open water", "ice", "change"];
    if seed.is_some() {
        header.extend(["seed ow / ice", "seed change"]);
    }
    md.table(&header, &rows);
}

/// The seed's three safety factors beside Brash's same cases (7 strips and full field).
fn safety_factor_table(md: &mut Markdown, results: &RunResults, seed: &SeedSafetyFactors) {
    let find = |name: &str| results.strength.iter().find(|c| c.case == name);
    let rows: Vec<Vec<String>> = [
        ("J = 0.6, ice", "J=0.6 ice", &seed.j06_ice),
        ("J = 0, ice", "J=0 ice", &seed.j0_ice),
        ("J = 0, open water", "J=0 open water", &seed.j0_ow),
    ]
    .iter()
    .map(|(label, key, s)| {
        let sf = |suffix: &str| {
            find(&format!("{key}, {suffix}")).map_or("-".to_string(), |c| {
                format!("{:.1} ({:.2} MPa)", c.safety_factor, c.max_von_mises_mpa)
            })
        };
        vec![
            label.to_string(),
            format!("{:.1} ({:.2} MPa)", s.sf, s.stress_mpa),
            sf("7 strips"),
            sf("full field"),
        ]
    })
    .collect();
    md.table(
        &[
            "case",
            "seed SF (7 strips)",
            "Brash SF, 7 strips",
            "Brash SF, full field",
        ],
        &rows,
    );
}

/// Whether the eta drop grows with J, judged against its standard errors: each step up
/// the J list must rise by more than twice the combined standard error to count; a step
/// that falls by as much contradicts the trend; anything else is within the noise.
fn drop_trend(ice: &[&IceFlowPoint]) -> &'static str {
    if ice.len() < 2 {
        return "needs two J or more";
    }
    let steps: Vec<(f64, f64)> = ice
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            (
                b.eta_drop - a.eta_drop,
                a.eta_drop_error.hypot(b.eta_drop_error),
            )
        })
        .collect();
    if steps.iter().any(|(_, e)| !e.is_finite()) {
        let grows = steps.iter().all(|(d, _)| *d > 0.0);
        return if grows {
            "reproduced (no error estimate)"
        } else {
            "not reproduced (no error estimate)"
        };
    }
    if steps.iter().all(|(d, e)| *d > 2.0 * e) {
        "reproduced"
    } else if steps.iter().any(|(d, e)| *d < -2.0 * e) {
        "not reproduced: the drop falls with J by more than twice its standard error"
    } else {
        "not resolved: the differences lie within twice their standard errors"
    }
}

/// The seed's growth of the eta drop from the lowest to the highest of this run's J (both
/// in the seed's Table 7) against this run's, in this run's standard errors: the evidence
/// for or against the seed's trend when this run's own steps are within the noise.
fn seed_growth_against(ice: &[&IceFlowPoint], seed: &SeedIceFlow) -> Option<String> {
    let (first, last) = (ice.first()?, ice.last()?);
    let at = |j: f64| {
        let k = seed.J.iter().position(|&s| (s - j).abs() < 1e-9)?;
        seed.eta_drop.get(k).copied()
    };
    let seed_growth = at(last.j)? - at(first.j)?;
    let ours = last.eta_drop - first.eta_drop;
    let error = first.eta_drop_error.hypot(last.eta_drop_error);
    if error.is_nan() || error <= 0.0 || first.j == last.j {
        return None;
    }
    let apart = (seed_growth - ours).abs() / error;
    Some(format!(
        "from J = {} to {} the seed's drop grows by {:+.2} points, this run's by {:+.2} ± {:.2}: {apart:.1} standard errors apart{}",
        first.j,
        last.j,
        100.0 * seed_growth,
        100.0 * ours,
        100.0 * error,
        if apart > 2.0 {
            ", so this run contradicts the seed's growth"
        } else {
            ", so this run cannot tell"
        }
    ))
}

/// The seed's three trends, each checked on this run's numbers; with `seed` (the seed's
/// case) also against the seed's own growth of the eta drop.
fn trends(md: &mut Markdown, results: &RunResults, seed: Option<&SeedIceFlow>) {
    md.heading("The seed's trends, checked");
    let mut points: Vec<IceFlowPoint> = results
        .ice_flow_table()
        .into_iter()
        .filter(|p| p.j > 0.0)
        .collect();
    points.sort_by(|a, b| a.j.total_cmp(&b.j));
    let ice: Vec<&IceFlowPoint> = points.iter().collect();
    if ice.is_empty() {
        md.paragraph("No ice-flow point ran: no trend can be checked.");
        return;
    }
    let drops: Vec<String> = ice
        .iter()
        .map(|p| {
            format!(
                "{:.2} ± {:.2} % at J = {}",
                100.0 * p.eta_drop,
                100.0 * p.eta_drop_error,
                p.j
            )
        })
        .collect();
    let drops_text = match runs_per_point(results) {
        None => drops.join("; "),
        Some(n) => format!("mean of {n} runs: {}", drops.join("; ")),
    };
    let drop_trend = drop_trend(&ice);
    let seed_growth = seed.and_then(|s| seed_growth_against(&ice, s));
    let kq_up_kt_down: Vec<String> = ice
        .iter()
        .map(|p| {
            let (dkt, dkq) = (p.kt / p.kt_open_water - 1.0, p.kq / p.kq_open_water - 1.0);
            format!(
                "J = {}: KT {:+.2} % (contact {:+.2}, flow {:+.2}), KQ {:+.2} % (contact \
                 {:+.2}, flow {:+.2})",
                p.j,
                100.0 * dkt,
                100.0 * p.kt_contact_change,
                100.0 * (dkt - p.kt_contact_change),
                100.0 * dkq,
                100.0 * p.kq_contact_change,
                100.0 * (dkq - p.kq_contact_change)
            )
        })
        .collect();
    let both = ice
        .iter()
        .all(|p| p.kt < p.kt_open_water && p.kq > p.kq_open_water);
    let impacts: usize = ice.iter().map(|p| p.impacts).sum();
    let share = |f: fn(&IceFlowPoint) -> f64| {
        ice.iter().map(|p| f(p) * p.impacts as f64).sum::<f64>() / impacts.max(1) as f64
    };
    let (face, le) = (share(|p| p.face_share), share(|p| p.leading_edge_share));
    let verdict = |ok: bool| if ok { "reproduced" } else { "not reproduced" };
    let released: usize = ice.iter().map(|p| p.particles_released).sum();
    let requested: usize = ice.iter().map(|p| p.particles_requested).sum();
    md.table(
        &["seed trend", "this run", "verdict"],
        &[
            vec![
                "the eta drop grows with J".into(),
                drops_text,
                match &seed_growth {
                    Some(g) => format!("{drop_trend}; {g}"),
                    None => drop_trend.into(),
                },
            ],
            vec![
                "in ice, KQ rises and KT falls".into(),
                kq_up_kt_down.join("; "),
                verdict(both).into(),
            ],
            vec![
                "impacts concentrate on the pressure side near the leading edge".into(),
                format!(
                    "{impacts} impacts: {:.0} % on the face, {:.0} % in the leading 30 % of the chord",
                    100.0 * face,
                    100.0 * le
                ),
                verdict(face > 0.5 && le > 0.5).into(),
            ],
        ],
    );
    if released < requested {
        let why = if seed.is_some() {
            "; the seed's rate (9600 per second through the 0.9-1.0 R patch at the advance \
             speed) would pack the patch more densely than spheres can be packed, so fewer \
             spheres, and a smaller eta drop, are the honest outcome of the seed's own \
             numbers (docs/workflow.md)"
        } else {
            ", so a rate the patch cannot pass at the release speed is not met"
        };
        md.paragraph(&format!(
            "The ice mass matters for the first two: this run released {released} of the \
             {requested} spheres the injector rate asks for. The injector skips a lattice \
             point still covered by an earlier sphere{why}."
        ));
    }
}

/// The run's answer to "does the blade survive?": the lowest safety factor of the ice and
/// open-water superposition cases against the rule's required 1.5 (seed section 4.4,
/// UR I3 I3.6.3); the ice cases' lowest scaled to the rule check's full-scale diameter
/// ([`froude_scaled_safety_factor`]) from the model's `model_diameter_m`; and the UR I3
/// check at full scale (its FEM cases on both meshes, the edge and tip thickness). No rows
/// for stages that did not run.
pub fn verdict_rows(results: &RunResults, model_diameter_m: f64) -> Vec<VerdictRow> {
    let required = uri3_rules::Edition::Ur2007Corr1
        .tables()
        .strength
        .required_sf;
    let mut rows = Vec::new();
    let lowest = |keep: &dyn Fn(&StrengthCase) -> bool| {
        results
            .strength
            .iter()
            .filter(|c| !c.case.starts_with("strip study") && keep(c))
            .min_by(|a, b| a.safety_factor.total_cmp(&b.safety_factor))
    };
    for (check, what) in [
        ("crushed-ice flow (seed eq. 19)", " ice"),
        ("open water (seed eq. 19)", " open water"),
    ] {
        if let Some(c) = lowest(&|c| c.case.contains(what)) {
            rows.push(VerdictRow {
                check: check.into(),
                result: format!(
                    "lowest SF {:.1} ({}, {:.2} MPa) against {required}",
                    c.safety_factor, c.case, c.max_von_mises_mpa
                ),
                passes: Some(c.safety_factor >= required),
            });
        }
    }
    let Some(rule) = &results.uri3_check else {
        return rows;
    };
    // A run at the rule check's diameter is at full scale already: nothing to scale.
    let scale = rule.diameter_m / model_diameter_m;
    if let Some(c) = lowest(&|c| c.case.contains(" ice")).filter(|_| (scale - 1.0).abs() > 1e-6) {
        let sf = froude_scaled_safety_factor(c.safety_factor, scale);
        rows.push(VerdictRow {
            check: format!(
                "crushed-ice flow scaled to D {} m (Froude estimate)",
                rule.diameter_m
            ),
            result: format!(
                "SF about {sf:.1}: the model's stresses times D / D_model = {scale:.1}"
            ),
            passes: Some(sf >= required),
        });
    }
    let class = format!("UR I3 {} at D {} m", rule.class, rule.diameter_m);
    if let Some(c) = rule
        .cases
        .iter()
        .min_by(|a, b| a.safety_factor.total_cmp(&b.safety_factor))
    {
        let finer = rule
            .mesh_check
            .finer_lowest_safety_factor(rule.sigma_ref_mpa);
        let on_finer = finer.map_or(String::new(), |(_, sf)| {
            format!("; {sf:.2} on the 1.5 times finer blade")
        });
        rows.push(VerdictRow {
            check: format!("{class}: FEM load cases (I3.6.3)"),
            result: format!(
                "lowest SF {:.2} ({}) against {}{on_finer}",
                c.safety_factor, c.case, rule.required_safety_factor
            ),
            passes: Some(
                c.safety_factor >= rule.required_safety_factor
                    && finer.is_none_or(|(_, sf)| sf >= rule.required_safety_factor),
            ),
        });
    }
    let stations = rule.edges.stations().count();
    let failing = rule.edges.stations().filter(|st| !st.passes()).count();
    rows.push(VerdictRow {
        check: format!("{class}: edge and tip thickness (I3.6.5)"),
        result: format!("{failing} of {stations} stations below the requirement"),
        passes: Some(rule.edges.passes()),
    });
    if let Some(f) = &rule.fatigue {
        let exemption = &rule.fatigue_exemption;
        let met = exemption.requirement_met(rule.fatigue_check.as_ref());
        let (result, passes) = match &rule.fatigue_check {
            Some(c) => (
                format!(
                    "amplitude {:.1} MPa at r/R {:.2}: {}sigma_fat / sigma_eq {:.2} \
                     (`rules.fatigue`)",
                    f.sigma_ice_max_mpa,
                    f.r_over_r,
                    match exemption.exempt {
                        Some(true) => format!(
                            "exempt, sigma_Exp >= {:.1} MPa; the full check gives ",
                            exemption.required_sigma_exp_mpa
                        ),
                        _ => String::new(),
                    },
                    c.safety_factor
                ),
                met,
            ),
            None => (
                format!(
                    "amplitude {:.1} MPa at r/R {:.2}; the check needs the material's fatigue \
                     data (`rules.fatigue`)",
                    f.sigma_ice_max_mpa, f.r_over_r
                ),
                None,
            ),
        };
        rows.push(VerdictRow {
            check: format!("{class}: fatigue (I3.6.4)"),
            result,
            passes,
        });
    }
    rows
}

/// A model-scale safety factor scaled to a propeller `scale` times larger under Froude
/// similarity (speeds as sqrt(scale), the same water): the hydrodynamic pressure
/// rho V^2 and the centrifugal load rho_b omega^2 r per unit volume times the blade's size
/// both make the blade stresses grow as `scale`, so SF falls as 1 / scale. The ice's
/// Hertz contact with the ice's own (unscaled) stiffness does not follow Froude: its peak
/// force (m v^2)^(3/5) (E* R^(1/2))^(2/5) (Johnson 1985, sec. 11.4;
/// `dem_hertz::HertzImpact`) grows as scale^(13/5) and its stress as scale^0.6, more
/// slowly. So the estimate holds for the flow's and the centrifugal share of the stress
/// (0.995 to 0.997 times `scale` measured, docs/workflow.md), and on average errs on the
/// safe side for the contact's. A single run's contact peak is one draw of a chaotic ice
/// flow, though: the seed's case run at full scale put its full-field ice peaks at 1.17,
/// 0.94 and 0.90 times `scale` times the model's at J = 0.4, 0.5 and 0.6.
pub fn froude_scaled_safety_factor(model_sf: f64, scale: f64) -> f64 {
    model_sf / scale
}

/// The report's opening verdict, the rows of [`verdict_rows`], as a table and a sentence.
fn verdict_section(md: &mut Markdown, rows: &[VerdictRow], edge_submodels: bool) {
    md.heading("Verdict");
    if rows.is_empty() {
        md.paragraph("No strength case or rule check completed (see Missing): no verdict.");
        return;
    }
    let word = |p: Option<bool>| match p {
        Some(true) => "passes",
        Some(false) => "FAILS",
        None => "-",
    };
    let table: Vec<Vec<String>> = rows
        .iter()
        .map(|r| vec![r.check.clone(), r.result.clone(), word(r.passes).into()])
        .collect();
    md.table(&["check", "this run", "verdict"], &table);
    let ice = rows.iter().find(|r| r.check.starts_with("crushed-ice"));
    let rule_fails: Vec<&str> = rows
        .iter()
        .filter(|r| r.check.starts_with("UR I3") && r.passes == Some(false))
        .map(|r| r.check.split(": ").nth(1).unwrap_or(&r.check))
        .collect();
    let scaled = rows
        .iter()
        .find(|r| r.check.contains("Froude"))
        .and_then(|r| r.passes);
    let ice_text = match (ice.and_then(|r| r.passes), scaled) {
        (Some(true), Some(true)) => {
            "The blade survives this crushed-ice flow, at model scale and scaled to full scale"
        }
        (Some(true), Some(false)) => {
            "The blade survives this crushed-ice flow at model scale, but not scaled to full \
             scale"
        }
        (Some(true), None) => "The blade survives this crushed-ice flow",
        (Some(false), _) => "The blade does not survive this crushed-ice flow",
        (None, _) => "No ice case ran",
    };
    let rule_text = if rows.iter().any(|r| r.check.starts_with("UR I3")) {
        if rule_fails.is_empty() {
            "; it meets the UR I3 checks made".to_owned()
        } else {
            format!("; it does not meet UR I3: {}", rule_fails.join(", "))
        }
    } else {
        String::new()
    };
    let edges = if edge_submodels {
        "the stresses under contacts at the thin edges are re-solved on edge windows, whose \
         cells still leave a single contact's stress some 16 % low at quick fidelity and 8 % \
         at standard (docs/workflow.md, \"Edge submodel\")"
    } else {
        "the full-field peaks where contacts land on the thin leading edge rise with the \
         mesh (docs/workflow.md; `fem.edge_submodel` re-solves them)"
    };
    md.paragraph(&format!(
        "{ice_text}{rule_text}. The ice stresses are one sample of a chaotic flow, and {edges}."
    ));
}

/// Writes `report.md`: the plan, Brash's tables (beside the seed's when the scenario is
/// the seed's case, [`is_seed_case`]), the strength and rule results, and what is missing.
pub fn write_report(
    folder: &RunFolder,
    scenario: &Scenario,
    prop: &Propeller,
    results: &RunResults,
    points: &[OperatingLoads],
) -> Result<(), BrashError> {
    let seed = is_seed_case(scenario).then(seed_tables);
    let titled = |title: &str, seed_ref: &str| match &seed {
        Some(_) => format!("{title} ({seed_ref})"),
        None => title.to_string(),
    };
    let mut md = Markdown::new(&format!("Brash run: {}", scenario.name));
    md.paragraph(&scenario.description);
    md.paragraph(&propeller_line(prop));
    let edge_submodels = results.strength.iter().any(|c| c.edge_submodel.is_some());
    verdict_section(&mut md, &results.verdict, edge_submodels);
    md.heading("Plan");
    md.paragraph(&format!("```\n{}```", results.plan.to_text()));
    step_times(&mut md, results);
    md.heading(&titled("Open water", "seed Table 6"));
    let ow = &results.open_water;
    let rows: Vec<Vec<String>> = (0..ow.j.len())
        .map(|k| match &seed {
            Some(seed) => {
                let s = seed
                    .open_water
                    .J
                    .iter()
                    .position(|&j| (j - ow.j[k]).abs() < 1e-9);
                let seed_kt = s.map_or("-".into(), |s| f3(seed.open_water.KT[s]));
                let seed_kq = s.map_or("-".into(), |s| f3(seed.open_water.KQ10[s]));
                vec![
                    f3(ow.j[k]),
                    f3(ow.kt[k]),
                    seed_kt,
                    f3(10.0 * ow.kq[k]),
                    seed_kq,
                    f3(ow.eta[k]),
                ]
            }
            None => vec![
                f3(ow.j[k]),
                f3(ow.kt[k]),
                f3(10.0 * ow.kq[k]),
                f3(ow.eta[k]),
            ],
        })
        .collect();
    let header: &[&str] = match &seed {
        Some(_) => &["J", "KT", "KT seed", "10KQ", "10KQ seed", "eta"],
        None => &["J", "KT", "10KQ", "eta"],
    };
    md.table(header, &rows);
    md.paragraph(&format!("Model: {}.", ow.model));
    cavitation_floor_line(&mut md, scenario, prop, points);
    md.image("open water", "open_water.svg");
    md.heading(&titled("Crushed-ice flow", "seed Table 7"));
    if scenario.active_ice().is_none() {
        md.paragraph(
            "The scenario has no ice (no `[ice]` table, or `ice.enabled = false`): the run is \
             open water only, with no ice-flow point and no ice load case.",
        );
    } else if results.ice_flow.is_empty() {
        md.paragraph("No ice-flow run completed (see Missing).");
    } else {
        let table = results.ice_flow_table();
        let rows: Vec<Vec<String>> = table
            .iter()
            .map(|p| {
                let seed_drop = seed.as_ref().map(|seed| {
                    let s = seed.ice_flow.J.iter().position(|&j| (j - p.j).abs() < 1e-9);
                    s.map_or("-".into(), |s| {
                        format!("{:.2} %", 100.0 * seed.ice_flow.eta_drop[s])
                    })
                });
                let mut row = vec![
                    f3(p.j),
                    f3(p.kt_open_water),
                    f3(p.kt),
                    f3(10.0 * p.kq_open_water),
                    f3(10.0 * p.kq),
                    f3(p.eta_open_water),
                    f3(p.eta),
                    eta_drop_cell(p.eta_drop, p.eta_drop_error),
                ];
                row.extend(seed_drop);
                row.push(format!(
                    "{} ({:.0} % face, {:.0} % LE)",
                    p.impacts,
                    100.0 * p.face_share,
                    100.0 * p.leading_edge_share
                ));
                row.push(format!(
                    "{} / {}",
                    p.particles_released, p.particles_requested
                ));
                row
            })
            .collect();
        let mut header = vec![
            "J", "KT ow", "KT ice", "10KQ ow", "10KQ ice", "eta ow", "eta ice", "eta drop",
        ];
        if seed.is_some() {
            header.push("seed drop");
        }
        header.extend(["impacts", "spheres released / requested"]);
        md.table(&header, &rows);
        if let Some(runs) = runs_per_point(results) {
            md.paragraph(&format!(
                "Each row is the mean of the point's {runs} runs (\"Independent runs\" below), \
                 the impacts and spheres rounded. The eta drop is the mean of the runs' drops; \
                 its error is the larger of their standard error and their own batch-means \
                 errors combined."
            ));
        }
    }
    realisations_table(&mut md, results, scenario.fem.strips);
    // With several runs the bollard table is their mean, as Table 7's bollard row.
    if let Some(p) = results.ice_flow_table().iter().find(|p| p.j == 0.0) {
        bollard_table(&mut md, p, seed.as_ref().map(|s| &s.bollard));
        if let Some(runs) = runs_per_point(results) {
            md.paragraph(&format!(
                "The thrust and torque are the means of the point's {runs} runs; each change's \
                 error is the larger of the runs' standard error and their batch-means errors \
                 combined."
            ));
        }
    }
    if !results.ice_flow.is_empty() {
        let planned = scenario.active_ice().map_or(1, |ice| ice.realisations);
        ice_flow_figures(
            &mut md,
            &results.ice_flow,
            (planned > 1).then_some(planned),
            scenario.output.frames,
        );
    }
    md.heading(&titled("Strength", "seed section 4.4, eq. 19"));
    let rows: Vec<Vec<String>> = results
        .strength
        .iter()
        .map(|c| {
            vec![
                c.case.clone(),
                format!("{:.3}", c.max_von_mises_mpa),
                peak_place(c),
                format!("{:.1}", c.safety_factor),
                format!("{:.2e}", c.max_displacement_m),
                format!("{:.1e}", c.equilibrium_residual),
            ]
        })
        .collect();
    md.table(
        &[
            "case",
            "max von Mises (MPa)",
            "where",
            "SF",
            "max displacement (m)",
            "equilibrium residual",
        ],
        &rows,
    );
    critical_instants(&mut md, results);
    edge_contact_peaks(&mut md, results);
    if let Some(seed) = &seed {
        safety_factor_table(&mut md, results, &seed.safety_factors);
        md.paragraph(&format!(
            "Seed Table 9 strip study (J = 0.6, ice): {:?} MPa for {:?} strips.",
            seed.fem_strip_study.max_stress_mpa, seed.fem_strip_study.strips
        ));
    }
    if scenario.active_ice().is_some() {
        trends(&mut md, results, seed.as_ref().map(|s| &s.ice_flow));
    }
    rule_check_section(&mut md, scenario, results);
    md.heading("Missing");
    if results.missing.is_empty() {
        md.paragraph("Every stage completed.");
    } else {
        let list: Vec<String> = results.missing.iter().map(|m| format!("- {m}")).collect();
        md.paragraph(&list.join("\n"));
    }
    md.paragraph(&format!("Wall time: {:.1} s.", results.wall_time_s));
    folder.write_bytes("report.md", md.as_str().as_bytes())?;
    Ok(())
}

/// The report's UR I3 section: the rule's cases on the full-scale blade, the governing one
/// against the rule's beam formula, and, when the check ran, its spindle torque, mesh
/// check, fatigue amplitude and edge thickness.
fn rule_check_section(md: &mut Markdown, scenario: &Scenario, results: &RunResults) {
    md.heading("UR I3 check at full scale");
    let r = &scenario.rules;
    let pitch = match r.pitch {
        uri3_rules::PitchType::Fixed => "fixed-pitch",
        uri3_rules::PitchType::Controllable => "controllable-pitch",
    };
    md.paragraph(&format!(
        "{}, {} {pitch} propeller, D {} m.",
        r.class.to_uppercase(),
        r.arrangement.name(),
        r.full_scale_diameter
    ));
    let rows: Vec<Vec<String>> = results
        .uri3
        .iter()
        .map(|c| {
            vec![
                c.case.clone(),
                format!("{:.1}", c.max_von_mises_mpa),
                peak_place(c),
                format!("{:.2}", c.safety_factor),
            ]
        })
        .collect();
    md.table(
        &["case", "max von Mises (MPa)", "where", "SF (required 1.5)"],
        &rows,
    );
    if let Some((governing, beam)) = &results.uri3_governing {
        let governing_case = results.uri3.iter().find(|c| &c.case == governing);
        if let Some(g) = governing_case {
            let sigma_ref = g.safety_factor * g.max_von_mises_mpa;
            let ratio = g.max_von_mises_mpa / beam;
            md.paragraph(&format!(
                "Governing: {governing}, SF {:.2}. The rule's own simplified root stress \
                 (I3.6.3, sigma_st = C1 M_bl / (100 c t^2), C1 = 1.6) on the same root \
                 section gives {beam:.1} MPa, SF {:.2}; the FEM peak is {ratio:.2} times it.",
                g.safety_factor,
                sigma_ref / beam
            ));
        }
    }
    let Some(check) = &results.uri3_check else {
        return;
    };
    if let Some(q) = &check.spindle_torque {
        md.paragraph(&format!(
            "Spindle torque (I3.4.4.6): the largest of the cases' torques about the spindle \
             axis (parallel to the blade's reference line through x {} m, y {} m, \
             `rules.spindle_axis`) is {:.1} kNm, the rule's minimum 0.25 F c0.7 {:.1} kNm: \
             Qsmax {:.1} kNm.",
            check.spindle_axis_m[0],
            check.spindle_axis_m[1],
            q.from_load_cases_knm.unwrap_or(f64::NAN),
            q.minimum_knm,
            q.qsmax_knm
        ));
    }
    rule_mesh_check(
        md,
        &check.cases,
        &check.mesh_check,
        check.sigma_ref_mpa,
        check.required_safety_factor,
    );
    if let Some(f) = &check.fatigue {
        md.paragraph(&format!(
            "Fatigue (I3.6.4): the stress amplitude (sigma_ice)max = 0.5 ((sigma_ice)f,max - \
             (sigma_ice)b,max), half the principal stress range between load cases {} and {} \
             in the root area (r/R < 0.5), is {:.1} MPa at r/R {:.2}; N_ice is {:.3e}. {}",
            f.backward_case,
            f.forward_case,
            f.sigma_ice_max_mpa,
            f.r_over_r,
            check.n_ice,
            match &check.fatigue_check {
                Some(c) => format!(
                    "With the scenario's fatigue data (`rules.fatigue`, not confirmed from the \
                     rule text) the equivalent stress at 1e8 cycles is {:.1} MPa against \
                     sigma_fat {:.1} MPa: sigma_fat / sigma_eq {:.2}, so the blade {} the \
                     full fatigue check. The exemption asks sigma_Exp >= {:.1} MPa, so the \
                     material {}.",
                    c.sigma_eq_mpa,
                    c.sigma_fat_mpa,
                    c.safety_factor,
                    if c.passes { "passes" } else { "fails" },
                    check.fatigue_exemption.required_sigma_exp_mpa,
                    if check.fatigue_exemption.exempt == Some(true) {
                        "is exempt and needs no fatigue check"
                    } else {
                        "is not exempt"
                    }
                ),
                None => "The fatigue check itself needs the material's fatigue data \
                         (`rules.fatigue` in the scenario, or `brash uri3 --fem --sigma-exp \
                         ...`)."
                    .to_owned(),
            }
        ));
    }
    edge_thickness(md, &check.edges);
}

/// The rule's load cases on the run's blade mesh and on a finer one: the peak and the
/// root-area peak of each, and how far they move.
fn rule_mesh_check(
    md: &mut Markdown,
    cases: &[StrengthCase],
    m: &crate::rules::RuleMeshCheck,
    sigma_ref_mpa: f64,
    required_sf: f64,
) {
    let grid = |g: [usize; 3]| format!("{}×{}×{}", g[0], g[1], g[2]);
    let (coarse, fine) = (grid(m.grid), grid(m.finer_grid));
    let change = |a: f64, b: f64| 100.0 * (b / a - 1.0);
    let rows: Vec<Vec<String>> = cases
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let (p, pf) = (m.peak_mpa[i], m.finer_peak_mpa[i]);
            let (r, rf) = (m.root_area_peak_mpa[i], m.finer_root_area_peak_mpa[i]);
            let root = |v: Option<f64>| v.map_or("-".to_owned(), |v| format!("{v:.1}"));
            let root_change = match (r, rf) {
                (Some(r), Some(rf)) => format!("{:+.0} %", change(r, rf)),
                _ => "-".to_owned(),
            };
            vec![
                c.case.clone(),
                format!("{p:.1}"),
                format!("{pf:.1}"),
                format!("{:+.0} %", change(p, pf)),
                root(r),
                root(rf),
                root_change,
            ]
        })
        .collect();
    let largest = |a: &[Option<f64>], b: &[Option<f64>]| {
        a.iter()
            .zip(b)
            .filter_map(|(x, y)| Some(change((*x)?, (*y)?).abs()))
            .fold(0.0, f64::max)
    };
    let some = |v: &[f64]| v.iter().copied().map(Some).collect::<Vec<_>>();
    md.paragraph(&format!(
        "Mesh check: the same cases on a finer blade. The peaks move by up to {:.0} %, the \
         root-area (r/R < 0.5) peaks by up to {:.0} %. On the straight-sided TET10 blade the \
         peaks rise with the mesh from below, so the finer blade's are the closer ones; the \
         root-area peaks settle first, the tip's keep gaining a few per cent per refinement \
         (docs/workflow.md).",
        largest(&some(&m.peak_mpa), &some(&m.finer_peak_mpa)),
        largest(&m.root_area_peak_mpa, &m.finer_root_area_peak_mpa)
    ));
    let lowest = cases
        .iter()
        .map(|c| c.safety_factor)
        .fold(f64::INFINITY, f64::min);
    if let Some((k, finer)) = m.finer_lowest_safety_factor(sigma_ref_mpa) {
        let word = |sf: f64| if sf >= required_sf { "passes" } else { "fails" };
        let holds = if word(finer) == word(lowest) {
            "so the verdict is the same on both meshes".to_owned()
        } else {
            format!(
                "so the verdict changes with the mesh: the blade {} on {coarse} and {} on \
                 {fine}, and this check is not converged at its SF",
                word(lowest),
                word(finer)
            )
        };
        md.paragraph(&format!(
            "On the finer blade the lowest SF is {finer:.2} ({}), against {lowest:.2} on the \
             run's, {holds}.",
            cases.get(k).map_or("-", |c| c.case.as_str())
        ));
    }
    md.table(
        &[
            "case",
            &format!("peak, {coarse} (MPa)"),
            &format!("peak, {fine} (MPa)"),
            "change",
            &format!("root area, {coarse} (MPa)"),
            &format!("root area, {fine} (MPa)"),
            "change",
        ],
        &rows,
    );
}

/// The UR I3 edge thickness along the blade (I3.6.5): the blade's thickness at x from each
/// edge and the rule's requirement there, mm against r/R, as `uri3_edges.svg`.
pub fn write_edge_thickness(
    folder: &RunFolder,
    edges: &uri3_rules::EdgeCheck,
) -> Result<(), BrashError> {
    let mm = |stations: &[uri3_rules::EdgeStation], f: fn(&uri3_rules::EdgeStation) -> f64| {
        stations.iter().map(|s| (s.r_over_r, 1e3 * f(s))).collect()
    };
    let mut series = vec![
        Series::line("leading edge, blade", mm(&edges.leading, |s| s.actual_m)),
        Series::line(
            "leading edge, required",
            mm(&edges.leading, |s| s.requirement.t_min_m),
        ),
    ];
    if !edges.trailing.is_empty() {
        series.push(Series::line(
            "trailing edge, blade",
            mm(&edges.trailing, |s| s.actual_m),
        ));
        series.push(Series::line(
            "trailing edge, required",
            mm(&edges.trailing, |s| s.requirement.t_min_m),
        ));
    }
    folder.line_plot(
        "uri3_edges.svg",
        &PlotLabels {
            title: "UR I3 edge thickness at x = 2.5 % of the chord (I3.6.5)",
            x: "r/R",
            y: "thickness (mm)",
        },
        &series,
    )?;
    Ok(())
}

/// The UR I3 edge and tip thickness table: each edge at its thinnest station against the
/// requirement there (I3.6.5), and the verdict.
fn edge_thickness(md: &mut Markdown, edges: &uri3_rules::EdgeCheck) {
    use uri3_rules::Edge;
    let mm = |m: f64| format!("{:.1}", m * 1e3);
    let rows: Vec<Vec<String>> = [Edge::Leading, Edge::Trailing, Edge::Tip]
        .into_iter()
        .filter_map(|edge| edges.governing_of(edge))
        .map(|s| {
            vec![
                s.requirement.edge.name().to_owned(),
                format!("{:.3}", s.r_over_r),
                mm(s.requirement.x_m),
                format!("{}", s.requirement.s),
                mm(s.requirement.t_min_m),
                mm(s.actual_m),
                format!("{:.2}", s.ratio),
            ]
        })
        .collect();
    let trailing = if edges.trailing.is_empty() {
        "The trailing edge is not checked (a ducted propeller)"
    } else {
        "The trailing edge is checked as for a propeller whose rotation reverses, as load \
         case 5 assumes"
    };
    md.paragraph(&format!(
        "Edge and tip thickness (I3.6.5, t >= x S Sice sqrt(3 p_ice / sigma_ref), x = 2.5 % \
         of the chord, at most 45 mm): each edge at its thinnest station of {} from the root \
         to 0.975R, the tip at its thickest point above 0.975R. {trailing}; the tip's S = 5 \
         is not confirmed against the rule text.",
        crate::rules::EDGE_STATIONS
    ));
    md.table(
        &[
            "edge",
            "r/R",
            "x (mm)",
            "S",
            "required (mm)",
            "blade (mm)",
            "blade / required",
        ],
        &rows,
    );
    let g = edges.governing();
    let verdict = if edges.passes() {
        "meets the edge and tip thickness requirement everywhere".to_owned()
    } else {
        let failing = edges.stations().filter(|s| !s.passes()).count();
        format!(
            "does not meet the edge and tip thickness requirement at {failing} of {} \
             stations; the worst is the {} at r/R {:.3}, {} mm against {} mm required",
            edges.stations().count(),
            g.requirement.edge.name(),
            g.r_over_r,
            mm(g.actual_m),
            mm(g.requirement.t_min_m)
        )
    };
    md.paragraph(&format!("The full-scale blade {verdict}."));
    md.paragraph("![edge thickness](uri3_edges.svg)");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::results::ShaftLoads;

    #[test]
    fn bollard_table_sets_our_change_and_error_beside_the_seeds() {
        let mut md = Markdown::new("t");
        let p = IceFlowPoint {
            j: 0.0,
            ..point(0.4, 0.0, 0.0)
        };
        bollard_table(&mut md, &p, Some(&seed_tables().bollard));
        let text = md.as_str();
        // Thrust 40 -> 39 N, error 1 %; the seed's 85.21 -> 85.87 N.
        assert!(
            text.contains(
                "| thrust (N) | 40.000 | 39.000 | -2.50 % ± 1.00 % | 85.21 / 85.87 | +0.77 % |"
            ),
            "{text}"
        );
        assert!(
            text.contains(
                "| torque (N m) | 1.000 | 1.020 | +2.00 % ± 1.00 % | 2.39 / 2.41 | +0.84 % |"
            ),
            "{text}"
        );
        assert!(text.contains("No ice reached the blades"), "{text}");
    }

    /// Shaft loads of 40 N and 1 N m in open water and `thrust_n`, `torque_nm` in ice.
    fn shaft(thrust_n: f64, torque_nm: f64) -> ShaftLoads {
        ShaftLoads {
            thrust_open_water_n: 40.0,
            thrust_n,
            torque_open_water_nm: 1.0,
            torque_nm,
            thrust_change_error: 0.01,
            torque_change_error: 0.01,
        }
    }

    fn point(j: f64, drop: f64, error: f64) -> IceFlowPoint {
        IceFlowPoint {
            j,
            shaft: shaft(39.0, 1.02),
            ice_at_end: String::new(),
            kt: 0.2,
            kq: 0.02,
            eta: 0.5,
            kt_open_water: 0.2,
            kq_open_water: 0.02,
            eta_open_water: 0.5,
            eta_drop: drop,
            eta_drop_error: error,
            kt_contact_change: 0.0,
            kq_contact_change: 0.0,
            impacts: 0,
            face_share: 0.0,
            leading_edge_share: 0.0,
            particles_requested: 0,
            blade_passing_hz: 40.0,
            thrust_peak_hz: None,
            contact_peak_hz: None,
            thrust_blade_passing: None,
            contact_blade_passing: None,
            particles_released: 0,
        }
    }

    /// Run `index` of the point at `j`: 10 impacts, 3/4 of them on the face, the
    /// coefficients of [`point`], no stresses yet.
    fn run(j: f64, index: usize, eta_drop: f64, eta_drop_error: f64) -> RealisationRow {
        RealisationRow {
            j,
            index,
            release_delay_s: 0.0,
            eta_drop,
            eta_drop_error,
            impacts: 10,
            face_share: 0.75,
            leading_edge_share: 0.5,
            particles_released: 100,
            kt_open_water: 0.2,
            kt: 0.2,
            kq_open_water: 0.02,
            kq: 0.02,
            eta_open_water: 0.5,
            eta: 0.5,
            kt_contact_change: 0.0,
            kq_contact_change: 0.0,
            shaft: shaft(40.0, 1.0),
            largest_full_field_mpa: f64::NAN,
            largest_strips_mpa: f64::NAN,
        }
    }

    /// The UR I3 section of the default scenario's run, with the rule check done for real
    /// on the quick blade.
    #[test]
    fn the_rule_section_gives_each_check_and_the_edges_at_their_thinnest() {
        let scenario = Scenario::seed_default();
        let prop = crate::workflow::resolve_propeller(&scenario.propeller.spec).unwrap();
        let strength = uri3_rules::Material::from_library("nab").unwrap();
        let check = crate::rules::check(&crate::rules::RuleInputs {
            propeller: &prop,
            class: "PC5",
            diameter_m: 3.19,
            rps: 2.63,
            pitch: uri3_rules::PitchType::Fixed,
            arrangement: uri3_rules::Arrangement::Open,
            strength: &strength,
            fem: crate::rules::FemBlade {
                elastic: fem_tet::Material::new(117.6e9, 0.34, 0.0).unwrap(),
                grid: [12, 10, 2],
                order: fem_tet::ElementOrder::Quadratic,
            },
            vtu: None,
            spindle_axis_m: [0.0, 0.0],
            location: uri3_rules::PropellerLocation::CentreBowFirst,
            fatigue: None,
        })
        .unwrap();
        let mut results = quick_results(&scenario, &prop, "t");
        results.uri3 = check.cases.clone();
        results.uri3_check = Some(check.clone());
        let mut md = Markdown::new("t");
        rule_check_section(&mut md, &scenario, &results);
        let md = md.as_str();
        assert!(
            md.contains("PC5, open fixed-pitch propeller, D 3.19 m."),
            "{md}"
        );
        let le = check.edges.governing_of(uri3_rules::Edge::Leading).unwrap();
        let row = format!(
            "| leading edge | {:.3} | {:.1} | 3.5 | {:.1} | {:.1} | {:.2} |",
            le.r_over_r,
            le.requirement.x_m * 1e3,
            le.requirement.t_min_m * 1e3,
            le.actual_m * 1e3,
            le.ratio
        );
        assert!(md.contains(&row), "{row} not in the report");
        assert!(md.contains("| trailing edge |") && md.contains("| tip |"));
        let f = check.fatigue.unwrap();
        assert!(md.contains(&format!(
            "load cases 1 and 3 in the root area (r/R < 0.5), is {:.1} MPa at r/R {:.2}",
            f.sigma_ice_max_mpa, f.r_over_r
        )));
        assert!(md.contains("Mesh check: the same cases on a finer blade."));
        // The surrogate fails on both meshes, further on the finer one.
        let finer = check
            .mesh_check
            .finer_lowest_safety_factor(check.sigma_ref_mpa)
            .unwrap();
        assert!(finer.1 < 1.5);
        assert!(
            md.contains(&format!(
                "On the finer blade the lowest SF is {:.2} (UR I3 case {}), against",
                finer.1,
                finer.0 + 1
            )),
            "{md}"
        );
        assert!(
            md.contains("so the verdict is the same on both meshes"),
            "{md}"
        );
        assert!(!md.contains("Spindle torque"), "an FP propeller has none");
        let failing = check.edges.stations().filter(|s| !s.passes()).count();
        assert!(failing > 0);
        assert!(
            md.contains(&format!(
                "does not meet the edge and tip thickness requirement at {failing} of 65 stations"
            )),
            "{md}"
        );

        // The verdict: the superposition cases against 1.5, then the rule's checks.
        let case = |name: &str, sf: f64| StrengthCase {
            case: name.into(),
            max_von_mises_mpa: 364.04 / sf,
            peak_at: None,
            safety_factor: sf,
            max_displacement_m: 0.0,
            equilibrium_residual: 0.0,
            critical_time_s: None,
            critical_run: None,
            candidate_stresses_mpa: Vec::new(),
            edge_submodel: None,
        };
        results.strength = vec![
            case("J=0.6 open water, 7 strips", 190.0),
            case("J=0.6 ice, 7 strips", 178.0),
            case("J=0.6 ice, full field", 133.0),
            // Studies repeat cases at other strip counts; they do not count.
            case("strip study: J=0.6 ice, 3 strips", 1.0),
        ];
        let rows = verdict_rows(&results, 0.22);
        let checks: Vec<&str> = rows.iter().map(|r| r.check.as_str()).collect();
        assert_eq!(
            checks,
            [
                "crushed-ice flow (seed eq. 19)",
                "open water (seed eq. 19)",
                "crushed-ice flow scaled to D 3.19 m (Froude estimate)",
                "UR I3 PC5 at D 3.19 m: FEM load cases (I3.6.3)",
                "UR I3 PC5 at D 3.19 m: edge and tip thickness (I3.6.5)",
                "UR I3 PC5 at D 3.19 m: fatigue (I3.6.4)",
            ]
        );
        assert!(
            rows[0]
                .result
                .starts_with("lowest SF 133.0 (J=0.6 ice, full field")
        );
        assert_eq!(rows[0].passes, Some(true));
        assert_eq!(rows[1].passes, Some(true));
        // 133 at D 0.22 m is 133 / 14.5 = 9.2 at D 3.19 m.
        assert_eq!(
            rows[2].result,
            "SF about 9.2: the model's stresses times D / D_model = 14.5"
        );
        assert_eq!(rows[2].passes, Some(true));
        assert_eq!(
            (rows[3].passes, rows[4].passes, rows[5].passes),
            (Some(false), Some(false), None)
        );
        assert!(
            verdict_text(&results).contains(
                "The blade survives this crushed-ice flow, at model scale and scaled to full \
                 scale; it does not meet UR I3: FEM load cases (I3.6.3), edge and tip \
                 thickness (I3.6.5)."
            ),
            "{}",
            verdict_text(&results)
        );
        // An ice case below 1.5 fails it.
        // A run at the rule check's diameter is at full scale already: no estimate.
        assert!(
            verdict_rows(&results, 3.19)
                .iter()
                .all(|r| !r.check.contains("Froude"))
        );
        // With the material's fatigue data the fatigue row is judged, and the report's
        // fatigue paragraph gives the check.
        let fatigue = uri3_rules::FatigueCheck {
            sigma_eq_mpa: 50.0,
            sigma_fat_mpa: 72.0,
            safety_factor: 1.44,
            passes: false,
        };
        if let Some(rule) = results.uri3_check.as_mut() {
            rule.fatigue_check = Some(fatigue);
        }
        let fatigue_row = verdict_rows(&results, 0.22).pop().unwrap();
        assert_eq!(fatigue_row.passes, Some(false));
        // An exempt material meets the requirement though the full check fails.
        if let Some(rule) = results.uri3_check.as_mut() {
            rule.fatigue_exemption.exempt = Some(true);
        }
        let exempt_row = verdict_rows(&results, 0.22).pop().unwrap();
        assert_eq!(exempt_row.passes, Some(true));
        assert!(
            exempt_row.result.contains("exempt, sigma_Exp >= "),
            "{exempt_row:?}"
        );
        if let Some(rule) = results.uri3_check.as_mut() {
            rule.fatigue_exemption.exempt = None;
        }
        assert!(
            fatigue_row
                .result
                .ends_with("sigma_fat / sigma_eq 1.44 (`rules.fatigue`)")
        );
        let mut md = Markdown::new("t");
        rule_check_section(&mut md, &scenario, &results);
        assert!(
            md.as_str().contains(
                "sigma_fat 72.0 MPa: sigma_fat / sigma_eq 1.44, so the blade fails the \
                 full fatigue check."
            ),
            "{}",
            md.as_str()
        );
        // Scaled, a model-scale SF of 20 falls to 1.4: it survives at model scale only.
        results.strength.push(case("J=0.4 ice, full field", 20.0));
        assert_eq!(verdict_rows(&results, 0.22)[2].passes, Some(false));
        assert!(verdict_text(&results).contains("at model scale, but not scaled to full scale"));
        results.strength.push(case("J=0.4 ice, 7 strips", 1.2));
        assert_eq!(verdict_rows(&results, 0.22)[0].passes, Some(false));
        assert!(
            verdict_text(&results).contains("The blade does not survive this crushed-ice flow")
        );
        // No stage: no verdict.
        let mut md = Markdown::new("t");
        verdict_section(&mut md, &[], false);
        assert!(md.as_str().contains("no verdict"));
    }

    /// Ice cases that peak within 5 % of the chord of an edge are named as lower bounds,
    /// unless an edge submodel re-solved them; open-water cases and peaks away from the
    /// edges are not named.
    #[test]
    fn ice_peaks_at_an_edge_are_reported_as_lower_bounds() {
        let scenario = Scenario::seed_default();
        let prop = scenario.propeller().unwrap();
        let mut results = quick_results(&scenario, &prop, "t");
        let case = |name: &str, chord: f64, ice: bool| StrengthCase {
            case: name.into(),
            max_von_mises_mpa: 2.0,
            peak_at: Some(crate::blade::PeakLocation {
                r_over_r: 0.8,
                chord_fraction: chord,
                surface: propeller_geom::BoundaryTag::Face,
            }),
            safety_factor: 182.0,
            max_displacement_m: 0.0,
            equilibrium_residual: 0.0,
            critical_time_s: ice.then_some(0.5),
            critical_run: None,
            candidate_stresses_mpa: Vec::new(),
            edge_submodel: None,
        };
        results.strength = vec![
            case("J=0.5 ice, full field", 0.02, true),
            case("J=0.6 ice, full field", 0.97, true),
            case("J=0.5 ice, 7 strips", 0.45, true),
            case("J=0.5 open water, 7 strips", 0.01, false),
        ];
        let mut md = Markdown::new("t");
        edge_contact_peaks(&mut md, &results);
        let text = md.as_str();
        assert!(
            text.contains("J=0.5 ice, full field (r/R 0.80, 2 % chord, face)"),
            "{text}"
        );
        assert!(text.contains("J=0.6 ice, full field"), "{text}");
        assert!(!text.contains("7 strips"), "{text}");
        assert!(text.contains("lower bounds"), "{text}");
        // With its edge submodel, J = 0.6 is reported as re-solved, not as a bound.
        let mut sub = case("J=0.6 ice, full field, edge submodel", 0.03, true);
        sub.max_von_mises_mpa = 5.0;
        sub.edge_submodel = Some(crate::submodel::SubmodelInfo {
            r_over_r: [0.81, 0.99],
            chord_fraction: [0.0, 0.28],
            elements: 16416,
            centre: crate::submodel::WindowCentre::Contact,
            contacts: 2,
            crossing_force_n: 0.0,
            whole_blade_edge_mpa: 2.0,
            whole_blade_mpa: 2.6,
            other_window_mpa: None,
        });
        results.strength.push(sub);
        let mut md = Markdown::new("t");
        edge_contact_peaks(&mut md, &results);
        let text = md.as_str();
        let (resolved, bounds) = text
            .split_once("Peaks at an edge under ice contacts")
            .unwrap();
        assert!(
            resolved.contains(
                "J=0.6 ice, full field: 5.00 MPa (r/R 0.80, 3 % chord, face) on a window of \
                 r/R 0.810-0.990, chord 0-28 % (16416 elements, 2 contacts), against 2.00 MPa \
                 near the contact on the whole blade (x2.50) and its peak of 2.60 MPa, so the \
                 edge governs the case"
            ),
            "{text}"
        );
        assert!(
            !bounds.contains("J=0.6") && bounds.contains("J=0.5 ice, full field"),
            "{text}"
        );
        results.strength.truncate(0);
        let mut md = Markdown::new("t");
        edge_contact_peaks(&mut md, &results);
        assert!(!md.as_str().contains("lower bounds"));
    }

    /// The report's verdict section of `results`' rows for a model of D 0.22 m.
    fn verdict_text(results: &RunResults) -> String {
        let mut md = Markdown::new("t");
        verdict_section(&mut md, &verdict_rows(results, 0.22), false);
        md.as_str().to_owned()
    }

    /// Empty results of a quick run of `scenario` on `prop`, named `name`.
    fn quick_results(scenario: &Scenario, prop: &Propeller, name: &str) -> RunResults {
        let plan = crate::plan::Plan::new(
            scenario,
            prop,
            crate::scenario::Fidelity::Quick,
            &crate::plan::UnitCosts::default(),
        );
        RunResults::new(name.into(), plan)
    }

    /// `report.md` of a run of `scenario` with one open-water J and one ice-flow point.
    fn report_of(scenario: &Scenario, tag: &str) -> String {
        report_with_runs(scenario, tag, Vec::new())
    }

    /// [`report_of`] with `runs` as the points' independent runs.
    fn report_with_runs(scenario: &Scenario, tag: &str, runs: Vec<RealisationRow>) -> String {
        let prop = crate::workflow::resolve_propeller(&scenario.propeller.spec).unwrap();
        let mut results = quick_results(scenario, &prop, &scenario.name);
        results.open_water = OpenWater {
            model: "tier 1".into(),
            j: vec![0.4],
            kt: vec![0.2],
            kq: vec![0.03],
            eta: vec![0.42],
        };
        if scenario.active_ice().is_some() {
            results.ice_flow = vec![point(0.4, 0.03, 0.01), point(0.0, f64::NAN, f64::NAN)];
        }
        results.realisations = runs;
        results.wall_time_s = 1.0;
        let dir = std::env::temp_dir().join(format!("brash-report-{tag}-{}", std::process::id()));
        let folder = RunFolder::create(&dir).unwrap();
        let prop = crate::workflow::resolve_propeller(&scenario.propeller.spec).unwrap();
        write_report(&folder, scenario, &prop, &results, &[]).unwrap();
        let text = std::fs::read_to_string(folder.path("report.md")).unwrap();
        std::fs::remove_dir_all(&dir).ok();
        text
    }

    #[test]
    fn the_seeds_numbers_appear_only_beside_the_seeds_case() {
        // Another propeller, or the seed's at another shaft speed, is not what the seed's
        // tables describe.
        let seed_marks = [
            "KT seed",
            "seed drop",
            "seed ow / ice",
            "seed SF",
            "Seed Table 9",
        ];
        let seed = report_of(&Scenario::seed_default(), "seed");
        for mark in seed_marks {
            assert!(
                seed.contains(mark),
                "{mark} missing in the seed's report:\n{seed}"
            );
        }
        let mut other = Scenario::seed_default();
        other.propeller.spec = "b-series:3:0.5:1.0:0.25".into();
        let mut faster = Scenario::seed_default();
        faster.operation.rps = 12.0;
        for (tag, s) in [("other", other), ("faster", faster)] {
            assert!(!is_seed_case(&s));
            let text = report_of(&s, tag);
            for mark in seed_marks {
                assert!(!text.contains(mark), "{tag}: {mark} in\n{text}");
            }
            // Brash's own columns stay.
            assert!(text.contains("| J | KT | 10KQ | eta |"), "{text}");
        }
    }

    #[test]
    fn a_scenario_without_ice_says_so_instead_of_pointing_to_missing() {
        let mut s = Scenario::seed_default();
        s.ice.as_mut().unwrap().enabled = false;
        let text = report_of(&s, "no-ice");
        assert!(text.contains("The scenario has no ice"), "{text}");
        assert!(!text.contains("No ice-flow run completed"), "{text}");
        assert!(!text.contains("trends, checked"), "{text}");
    }

    #[test]
    fn independent_runs_give_their_mean_and_spread_and_no_eta_drop_at_bollard() {
        let row = |j: f64, index: usize, eta_drop: f64, stress: f64| RealisationRow {
            release_delay_s: index as f64 * 0.0125,
            largest_full_field_mpa: stress,
            largest_strips_mpa: 0.5 * stress,
            ..run(j, index, eta_drop, 0.01)
        };
        let prop = crate::workflow::resolve_propeller("builtin:p1489r-surrogate").unwrap();
        let mut results = quick_results(&Scenario::seed_default(), &prop, "t");
        results.realisations = vec![
            row(0.4, 0, 0.02, 3.0),
            row(0.4, 1, 0.04, 4.0),
            row(0.0, 0, f64::NAN, 5.0),
            row(0.0, 1, f64::NAN, 5.0),
        ];
        let mut md = Markdown::new("t");
        realisations_table(&mut md, &results, 7);
        let text = md.as_str();
        // Mean 3 %, standard deviation sqrt(2) points, standard error 1 point; stresses 3.5
        // MPa mean, standard deviation 0.707 MPa (20 %), by strips half that.
        assert!(text.contains("eta drop 3.00 ± 1.00 %"), "{text}");
        assert!(text.contains("standard deviation 1.41 %"), "{text}");
        assert!(
            text.contains("full-field stress 3.500 MPa mean, standard deviation 0.707 MPa (20 %)"),
            "{text}"
        );
        assert!(
            text.contains(
                "strip-method stress 1.750 MPa mean, standard deviation 0.354 MPa (20 %)"
            ),
            "{text}"
        );
        assert!(text.contains("largest 7-strip stress (MPa)"), "{text}");
        assert!(
            text.contains("| 0.0000 | 2 | 12.50 | - (bollard) |"),
            "{text}"
        );
        assert!(
            text.contains("J = 0 (2 runs): largest full-field stress 5.000 MPa"),
            "{text}"
        );
        assert!(!text.contains("NaN"), "{text}");
        // Without the strength stage the stresses are unknown.
        results.realisations[0].largest_full_field_mpa = f64::NAN;
        results.realisations[0].largest_strips_mpa = f64::NAN;
        let mut md = Markdown::new("t");
        realisations_table(&mut md, &results, 7);
        let text = md.as_str();
        assert!(text.contains("| 10 | - | - |"), "{text}");
        assert!(!text.contains("NaN"), "{text}");
        // One run per point: no section.
        results.realisations.clear();
        let mut md = Markdown::new("t");
        realisations_table(&mut md, &results, 7);
        assert!(!md.as_str().contains("Independent runs"));
    }

    #[test]
    fn the_drop_trend_of_several_runs_takes_their_mean_and_the_larger_error() {
        let row = run;
        // Three runs at 2, 3 and 4 %: mean 3 %, standard error 0.577 points, larger than
        // the batch-means 0.3 points each combined, 0.173.
        let runs = [
            row(0.4, 0, 0.02, 0.003),
            row(0.4, 1, 0.03, 0.003),
            row(0.4, 2, 0.04, 0.003),
        ];
        let p = point(0.4, 0.02, 0.003).mean_of_runs(&runs);
        assert!((p.eta_drop - 0.03).abs() < 1e-12);
        assert!((p.eta_drop_error - 0.01 / 3f64.sqrt()).abs() < 1e-12);
        // Runs that agree better than their own errors keep the batch-means error.
        let close = [
            row(0.4, 0, 0.030, 0.006),
            row(0.4, 1, 0.031, 0.006),
            row(0.4, 2, 0.029, 0.006),
        ];
        let p = point(0.4, 0.03, 0.006).mean_of_runs(&close);
        assert!((p.eta_drop_error - 0.006 * 3f64.sqrt() / 3.0).abs() < 1e-12);
        // One run, or runs of other J: the point as it is.
        let p = point(0.5, 0.05, 0.004).mean_of_runs(&runs);
        assert_eq!((p.eta_drop, p.eta_drop_error), (0.05, 0.004));
    }

    /// With several runs per point, Table 7 (and `ice_flow.csv`, written from the same
    /// table) gives the runs' means.
    #[test]
    fn table_7_of_several_runs_is_their_mean() {
        let runs = vec![
            RealisationRow {
                kt: 0.19,
                impacts: 10,
                face_share: 1.0,
                shaft: shaft(38.0, 1.0),
                ..run(0.4, 0, 0.02, 0.003)
            },
            RealisationRow {
                kt: 0.20,
                impacts: 20,
                face_share: 0.5,
                shaft: shaft(40.0, 1.0),
                ..run(0.4, 1, 0.03, 0.003)
            },
            RealisationRow {
                kt: 0.24,
                impacts: 30,
                face_share: 0.0,
                shaft: shaft(45.0, 1.0),
                ..run(0.4, 2, 0.04, 0.003)
            },
        ];
        // KT 0.21 and 20 impacts on average; the face share weighted by each run's impacts,
        // (10 + 10 + 0) / 60 = 1/3, where the plain mean of the shares would be 1/2.
        let p = point(0.4, 0.02, 0.003).mean_of_runs(&runs);
        assert!((p.kt - 0.21).abs() < 1e-12);
        assert_eq!(p.impacts, 20);
        assert!((p.face_share - 1.0 / 3.0).abs() < 1e-12);
        // The thrust too (the bollard table's), with the error of the mean ratio: the
        // ratios 0.95 / 1.0 / 1.125 have a standard error of 0.052, above the batch means'
        // combined 0.01 / sqrt(3).
        assert!((p.shaft.thrust_n - 41.0).abs() < 1e-12);
        let ratios = [0.95, 1.0, 1.125];
        let (_, sd) = crate::results::mean_and_sd(&ratios);
        assert!((p.shaft.thrust_change_error - sd / 3f64.sqrt()).abs() < 1e-12);
        // The shaft loads stay flat fields of the point and of each run in the JSON.
        for json in [
            serde_json::to_value(&p).unwrap(),
            serde_json::to_value(&runs[0]).unwrap(),
        ] {
            assert!(json.get("shaft").is_none(), "{json}");
            assert!(json["thrust_n"].is_number() && json["torque_change_error"].is_number());
        }
        assert_eq!(
            p.ice_at_end,
            point(0.4, 0.02, 0.003).ice_at_end,
            "fields the runs do not carry stay the first run's"
        );
        let mut scenario = Scenario::seed_default();
        if let Some(ice) = scenario.ice.as_mut() {
            ice.realisations = 3;
        }
        let text = report_with_runs(&scenario, "runs", runs.clone());
        assert!(text.contains("| 0.4000 | 0.2000 | 0.2100 |"), "{text}");
        assert!(text.contains("| 3.00 ± 0.58 % |"), "{text}");
        assert!(
            text.contains("| 20 (33 % face, 50 % LE) | 100 / 0 |"),
            "{text}"
        );
        assert!(
            text.contains("Each row is the mean of the point's 3 runs"),
            "{text}"
        );
        assert!(
            text.contains("tagged `_r1` to `_r2` (e.g. `thrust_j0_40_r1.svg`)"),
            "{text}"
        );
        assert!(
            text.contains("mean of 3 runs: 3.00 ± 0.58 % at J = 0.4"),
            "{text}"
        );
        // The bollard point ran once: its row is its own.
        assert!(text.contains("| 0.0000 | 0.2000 | 0.2000 |"), "{text}");
        // A point whose third run failed: the counts differ, and the text says so.
        let prop = crate::workflow::resolve_propeller(&scenario.propeller.spec).unwrap();
        let mut results = quick_results(&scenario, &prop, "t");
        results.realisations = runs;
        results
            .realisations
            .extend([run(0.5, 0, 0.02, 0.003), run(0.5, 1, 0.02, 0.003)]);
        assert_eq!(runs_per_point(&results).as_deref(), Some("2 to 3"));
        results.realisations.truncate(3);
        assert_eq!(runs_per_point(&results).as_deref(), Some("3"));
        results.realisations.clear();
        assert_eq!(runs_per_point(&results), None);
    }

    #[test]
    fn drop_trend_needs_steps_beyond_twice_the_error() {
        let (a, b) = (point(0.4, 0.02, 0.002), point(0.6, 0.05, 0.002));
        assert_eq!(drop_trend(&[&a, &b]), "reproduced");
        let b = point(0.6, 0.021, 0.002);
        assert!(drop_trend(&[&a, &b]).starts_with("not resolved"));
        let b = point(0.6, 0.01, 0.002);
        assert!(drop_trend(&[&a, &b]).starts_with("not reproduced"));
    }

    #[test]
    fn seed_growth_is_compared_in_standard_errors() {
        // Seed Table 7: 2.80 % at J = 0.4, 6.35 % at J = 0.6, a growth of 3.55 points.
        let seed = seed_tables().ice_flow;
        let (a, b) = (point(0.4, 0.0318, 0.0056), point(0.6, 0.0332, 0.0090));
        let text = seed_growth_against(&[&a, &b], &seed).unwrap();
        // (3.55 - 0.14) / hypot(0.56, 0.90) = 3.2.
        assert!(
            text.contains("+3.55") && text.contains("3.2 standard errors"),
            "{text}"
        );
        assert!(text.contains("contradicts"), "{text}");
        let wide = point(0.6, 0.0332, 0.03);
        let text = seed_growth_against(&[&a, &wide], &seed).unwrap();
        assert!(text.contains("cannot tell"), "{text}");
    }
}
