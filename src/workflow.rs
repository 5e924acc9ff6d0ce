//! The superposition workflow, stage by stage (DESIGN.md, "The chain"):
//!
//! 1. geometry (`propeller-geom`);
//! 2. open water, tier 1 (`cfd_core::potential::vlm`): seed Table 6 and the face/back
//!    pressure field;
//! 3. crushed-ice flow ([`crate::ice`]): seed Table 7, time histories, impact map;
//! 4. load superposition: the tier-1 pressure field scaled per radial strip by the
//!    instantaneous actuator-line strip loads in ice, plus the DEM contact pressure, plus
//!    the centrifugal load;
//! 5. FEM (`fem-tet`) by the seed's strip method and by the full field; SF = sigma_ref /
//!    sigma_max (seed eq. 19); the strip study (Table 9) and, above quick fidelity, the
//!    mesh study (Table 8);
//! 6. the UR I3 check on the same blade at full scale ([`crate::rules`]).
//!
//! A stage that fails is recorded in [`RunResults::missing`]; the stages after it that do
//! not need it still run, and every file already written stays valid.

use crate::blade::BladeFem;
use crate::error::BrashError;
use crate::ice::{IceFlowOutcome, Realisation};
use crate::plan::{Plan, UnitCosts};
use crate::report::RunFolder;
use crate::results::{EdgeWindowCounts, OpenWater, RealisationRow, RunResults, StrengthCase};
use crate::rules::{self, RuleCheck, RuleInputs};
use crate::scenario::{Fidelity, Scenario};
use cfd_core::potential::{self, BladeDescription, Conditions, PressureField, vlm};
use fem_tet::{ElementOrder, Material};
use propeller_geom::{BoundaryTag, Propeller};
use rayon::prelude::*;
use std::path::Path;
use std::time::Instant;

/// The built-in propellers, by name (`builtin:NAME`).
pub const BUILTIN_PROPELLERS: [(&str, &str); 2] = [
    (
        "p1489r-surrogate",
        include_str!("../data/propellers/p1489r-surrogate.toml"),
    ),
    ("b4-60", include_str!("../data/propellers/b4-60.toml")),
];

/// Resolves a propeller spec: `builtin:NAME`, `b-series:Z:EAR:PD:D` or a file path.
pub fn resolve_propeller(spec: &str) -> Result<Propeller, BrashError> {
    if let Some(name) = spec.strip_prefix("builtin:") {
        let (_, text) = BUILTIN_PROPELLERS
            .iter()
            .find(|(n, _)| *n == name)
            .ok_or_else(|| {
                BrashError::stage(
                    "propeller",
                    format!(
                        "unknown builtin propeller `{name}`; known: {}",
                        BUILTIN_PROPELLERS.map(|(n, _)| n).join(", ")
                    ),
                )
            })?;
        return Ok(Propeller::from_toml_str(text)?);
    }
    Ok(Propeller::from_spec(spec)?)
}

/// Blade elastic constants of the scenario's material.
pub fn elastic_material(scenario: &Scenario) -> Result<Material, BrashError> {
    let m = &scenario.material;
    Ok(Material::new(m.youngs_modulus, m.poisson, m.density)?)
}

/// Tier-1 settings for the plan's panel counts: the defaults, or the B-series calibration
/// with `propeller.wageningen_calibration`, or the aligned wake alone with
/// `propeller.aligned_wake`; the hub image with `propeller.hub_image`.
fn vlm_settings(scenario: &Scenario, plan: &Plan) -> vlm::VlmSettings {
    let [chordwise, spanwise] = plan.resolution.panels;
    let base = if scenario.propeller.wageningen_calibration {
        vlm::VlmSettings::wageningen()
    } else if scenario.propeller.aligned_wake {
        vlm::VlmSettings::aligned_wake()
    } else {
        vlm::VlmSettings::default()
    };
    vlm::VlmSettings {
        spanwise,
        chordwise,
        hub_image: scenario.propeller.hub_image,
        ..base
    }
}

/// The tier-1 solution at one J, with the scenario's water; its pressure floored at the
/// vapour pressure ([`cavitation_floor`]).
pub fn tier1(
    blade: &BladeDescription,
    scenario: &Scenario,
    plan: &Plan,
    j: f64,
) -> Result<vlm::VlmResult, BrashError> {
    tier1_point(blade, scenario, plan, j).map_err(hydro)
}

fn tier1_point(
    blade: &BladeDescription,
    scenario: &Scenario,
    plan: &Plan,
    j: f64,
) -> Result<vlm::VlmResult, potential::HydroError> {
    let mut cond = Conditions::new(j, scenario.operation.rps)?;
    cond.density = scenario.water.density;
    cond.viscosity = scenario.water.viscosity / scenario.water.density;
    let mut result = vlm::solve(blade, &cond, &vlm_settings(scenario, plan))?;
    result
        .pressure
        .apply_cavitation_floor(cavitation_floor(scenario, blade.diameter)?);
    Ok(result)
}

/// The scenario's cavitation floor of tier 1's pressure, Pa relative to p_inf
/// ([`potential::cavitation_floor`] at [`crate::scenario::Operation::shaft_depth_for`]).
pub fn cavitation_floor(scenario: &Scenario, diameter: f64) -> Result<f64, potential::HydroError> {
    let w = &scenario.water;
    potential::cavitation_floor(
        w.ambient_pressure,
        w.vapour_pressure,
        w.density,
        w.gravity,
        scenario.operation.shaft_depth_for(diameter),
    )
}

fn hydro(e: potential::HydroError) -> BrashError {
    BrashError::stage("open water", e.to_string())
}

/// Stage 2: the open-water sweep, and a "Missing" entry for each J tier 1 cannot solve
/// (naming the J and the reason); the other J still run. A last entry says so when no J
/// could be solved.
pub fn open_water(
    blade: &BladeDescription,
    scenario: &Scenario,
    plan: &Plan,
) -> (OpenWater, Vec<String>) {
    let mut out = OpenWater {
        model: format!(
            "tier 1 vortex lattice, {:?} panels{}",
            plan.resolution.panels,
            if scenario.propeller.wageningen_calibration {
                ", B-series calibration (aligned wake, section polar)"
            } else {
                ""
            }
        ),
        ..OpenWater::default()
    };
    let mut missing = Vec::new();
    for &j in &scenario.operation.open_water_j {
        match tier1_point(blade, scenario, plan, j) {
            Ok(r) => {
                out.j.push(j);
                out.kt.push(r.point.kt);
                out.kq.push(r.point.kq);
                out.eta.push(r.point.eta);
            }
            Err(e) => missing.push(format!("open water at J = {j}: {e}")),
        }
    }
    if out.j.is_empty() {
        missing.push(
            "open water: tier 1 solved none of operation.open_water_j, so the open-water \
             table and plot are empty"
                .into(),
        );
    }
    (out, missing)
}

/// One superposed load set on the FEM blade.
pub struct LoadSet<'a> {
    /// Name of the case.
    pub name: String,
    /// Hydrodynamic pressure field (tier 1) at the case's J.
    pub hydro: &'a PressureField,
    /// Per-strip scale of the hydrodynamic field (ice / open water), by r/R; `None` = 1.
    pub strip_scale: Option<&'a dyn Fn(f64) -> f64>,
    /// Contact pressure per wetted face, Pa; empty = none.
    pub contact: Vec<f64>,
}

/// The wetted-face pressure of a load set (Pa, positive into the blade): the superposition
/// of step 4.
pub fn superposed_pressure(blade: &BladeFem, set: &LoadSet<'_>) -> Vec<f64> {
    blade
        .wetted
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let side = match f.tag {
                BoundaryTag::Back => potential::Side::Back,
                _ => potential::Side::Face,
            };
            let scale = set.strip_scale.map_or(1.0, |s| s(f.r_over_r));
            let p = scale * set.hydro.at(f.r_over_r, f.chord_fraction, side);
            p + set.contact.get(k).copied().unwrap_or(0.0)
        })
        .collect()
}

/// Solves one load set, strip-averaged (`strips = Some(n)`) or as the full field.
pub fn strength_case(
    blade: &BladeFem,
    analysis: &fem_tet::StaticAnalysis<'_>,
    set: &LoadSet<'_>,
    strips: Option<usize>,
    rps: f64,
    sigma_ref_mpa: f64,
) -> Result<StrengthCase, BrashError> {
    let sol = solve_set(blade, analysis, set, strips, rps)?;
    let how = strips.map_or("full field".to_string(), |n| format!("{n} strips"));
    Ok(case_of(
        blade,
        &sol,
        format!("{}, {how}", set.name),
        sigma_ref_mpa,
    ))
}

/// The blade's solution under one load set (its superposed pressure, strip-averaged if
/// `strips = Some(n)`, and the centrifugal load at `rps`).
pub fn solve_set(
    blade: &BladeFem,
    analysis: &fem_tet::StaticAnalysis<'_>,
    set: &LoadSet<'_>,
    strips: Option<usize>,
    rps: f64,
) -> Result<fem_tet::StaticSolution, BrashError> {
    let mut p = superposed_pressure(blade, set);
    if let Some(n) = strips {
        p = blade.strip_average(&p, n);
    }
    let loads = [blade.face_pressures(p), BladeFem::centrifugal(rps)];
    Ok(analysis.solve(&loads)?)
}

/// The strength case `case` of a solution on `blade`: its peak, where it lies, and the
/// safety factor against `sigma_ref_mpa`.
pub fn case_of(
    blade: &BladeFem,
    sol: &fem_tet::StaticSolution,
    case: String,
    sigma_ref_mpa: f64,
) -> StrengthCase {
    let s_max = BladeFem::peak_von_mises_mpa(sol);
    StrengthCase {
        case,
        max_von_mises_mpa: s_max,
        peak_at: blade.peak_location(sol),
        safety_factor: sigma_ref_mpa / s_max,
        max_displacement_m: sol.max_displacement().0,
        equilibrium_residual: sol.equilibrium_error,
        critical_time_s: None,
        critical_run: None,
        candidate_stresses_mpa: Vec::new(),
        edge_submodel: None,
    }
}

/// Picks each ice point's critical instant: of its candidates (the run's most loaded
/// instants), the one whose superposed load gives the largest full-field von Mises stress on
/// the blade, or with `fem.edge_submodel_every_candidate` the largest of that and its edge
/// submodel's. Each candidate's stress goes into
/// [`IceFlowOutcome::candidate_stresses_mpa`], and its strip-method stress into
/// [`IceFlowOutcome::candidate_strip_stresses_mpa`].
fn pick_critical_instants(
    stage: &FullField<'_>,
    points: &mut [OperatingLoads],
) -> Result<Vec<Option<SolvedFullField>>, BrashError> {
    let (scenario, fem, analysis) = (stage.scenario, stage.fem, stage.analysis);
    let footprint = scenario.contact_footprint_radius();
    let rps = scenario.operation.rps;
    let every = scenario.fem.edge_submodel && scenario.fem.edge_submodel_every_candidate;
    let mut picked = Vec::with_capacity(points.len());
    for p in points.iter_mut() {
        let Some(ice) = &mut p.ice else {
            picked.push(None);
            continue;
        };
        let mut stresses = Vec::with_capacity(ice.instants.len());
        let mut strip_stresses = Vec::with_capacity(ice.instants.len());
        // The most stressed candidate's solved full field so far (the last of equal
        // stresses, as the pick below), kept so that it is not solved again.
        let mut best: Option<SolvedFullField> = None;
        for instant in &ice.instants {
            let scale = |r: f64| ice.strip_scale_of(instant, r);
            let set = LoadSet {
                name: format!("J={} ice", p.j),
                hydro: &p.tier1.pressure,
                strip_scale: Some(&scale),
                contact: fem.contact_pressures(&instant.contact, footprint),
            };
            let full = if every {
                let solved = stage.solve(&set, &instant.contact)?;
                let peak = solved.peak_mpa();
                if best
                    .as_ref()
                    .is_none_or(|b| peak.total_cmp(&b.peak_mpa()).is_ge())
                {
                    best = Some(solved);
                }
                peak
            } else {
                // Only the peaks matter here, so the SF's reference stress is a placeholder.
                strength_case(fem, analysis, &set, None, rps, 1.0)?.max_von_mises_mpa
            };
            stresses.push(full);
            let strips = strength_case(fem, analysis, &set, Some(scenario.fem.strips), rps, 1.0)?;
            strip_stresses.push(strips.max_von_mises_mpa);
        }
        ice.critical = stresses
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(k, _)| k);
        ice.candidate_stresses_mpa = stresses;
        ice.candidate_strip_stresses_mpa = strip_stresses;
        picked.push(best);
    }
    Ok(picked)
}

/// `run` of every job, returned in the order of `jobs`, run on the thread pool by the
/// longest-processing-time-first rule of list scheduling: the jobs sorted by decreasing
/// `cost` (equal costs in their order), each thread taking the next one as it finishes
/// (Graham, SIAM J. Appl. Math. 17 (1969) 416: within 4/3 of the shortest schedule).
fn longest_first<T: Sync, R: Send>(
    jobs: &[T],
    cost: impl Fn(&T) -> f64,
    run: impl Fn(&T) -> R + Sync,
) -> Vec<R> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    let costs: Vec<f64> = jobs.iter().map(cost).collect();
    let mut order: Vec<usize> = (0..jobs.len()).collect();
    order.sort_by(|&a, &b| costs[b].total_cmp(&costs[a]));
    let next = AtomicUsize::new(0);
    let workers = rayon::current_num_threads().clamp(1, jobs.len().max(1));
    let mut ran: Vec<(usize, R)> = (0..workers)
        .into_par_iter()
        .flat_map_iter(|_| {
            std::iter::from_fn(|| {
                let i = *order.get(next.fetch_add(1, Ordering::Relaxed))?;
                Some((i, run(&jobs[i])))
            })
            .collect::<Vec<_>>()
        })
        .collect();
    ran.sort_by_key(|&(i, _)| i);
    ran.into_iter().map(|(_, r)| r).collect()
}

/// Fills each run's largest full-field and strip-method stresses over its own candidate
/// instants.
fn largest_stress_per_run(rows: &mut [RealisationRow], points: &[OperatingLoads]) {
    for row in rows {
        let Some(ice) = points
            .iter()
            .find(|p| p.j == row.j)
            .and_then(|p| p.ice.as_ref())
        else {
            continue;
        };
        let largest = |stresses: &[f64]| {
            ice.instants
                .iter()
                .zip(stresses)
                .filter(|(instant, _)| instant.realisation == row.index)
                .fold(f64::NAN, |acc, (_, &s)| acc.max(s))
        };
        row.largest_full_field_mpa = largest(&ice.candidate_stresses_mpa);
        row.largest_strips_mpa = largest(&ice.candidate_strip_stresses_mpa);
    }
}

/// Everything the strength stage needs from the earlier stages, per operating point.
pub struct OperatingLoads {
    /// J of the point.
    pub j: f64,
    /// Tier-1 solution at J.
    pub tier1: vlm::VlmResult,
    /// The ice-flow outcome at J, if it ran.
    pub ice: Option<IceFlowOutcome>,
}

/// Runs the whole chain and writes the run folder.
pub fn run(
    scenario: &Scenario,
    level: Fidelity,
    out: &Path,
    progress: bool,
) -> Result<RunResults, BrashError> {
    let start = Instant::now();
    let prop = scenario.propeller()?;
    let plan = Plan::new(scenario, &prop, level, &UnitCosts::default());
    let folder = RunFolder::create(out)?;
    folder.write_json("plan.json", &plan)?;
    let mut results = RunResults::new(scenario.name.clone(), plan.clone());
    let blade = match scenario.hydro_blade(&prop) {
        Ok(blade) => blade,
        Err(e) => {
            // Every tier-1 solve needs the blade: open water, the ice flow's rotor and the
            // strength loads go to Missing; the rule check needs only the geometry.
            for stage in ["open water", "ice flow", "strength"] {
                results
                    .missing
                    .push(format!("{stage}: the blade has no tier-1 description: {e}"));
            }
            crate::output::write_open_water(&folder, &results.open_water, scenario)?;
            crate::output::write_ice_flow(&folder, &results.ice_flow)?;
            return finish(scenario, &plan, &prop, &folder, results, &[], start);
        }
    };

    let step = Instant::now();
    let (table, missing) = open_water(&blade, scenario, &plan);
    results.record_step("open water", step);
    results.open_water = table;
    results.missing.extend(missing);
    crate::output::write_open_water(&folder, &results.open_water, scenario)?;

    // The operating points are independent scenes: one task each, in parallel (on two
    // cores this beats splitting each scene's small grid loops across threads).
    let bollard = scenario.operation.bollard.then_some(0.0);
    let js: Vec<f64> = scenario
        .operation
        .ice_j
        .iter()
        .copied()
        .chain(bollard)
        .collect();
    let bars = progress.then(indicatif::MultiProgress::new);
    let step = Instant::now();
    // Tier 1 once per point: every run of it shares the pressure field.
    let tier1s: Vec<_> = js
        .par_iter()
        .map(|&j| tier1(&blade, scenario, &plan, j))
        .collect();
    let mut points: Vec<OperatingLoads> = Vec::new();
    for (&j, t1) in js.iter().zip(tier1s) {
        match t1 {
            Ok(tier1) => points.push(OperatingLoads {
                j,
                tier1,
                ice: None,
            }),
            Err(e) => results.missing.push(format!("tier 1 at J = {j}: {e}")),
        }
    }
    // Every run of every point is its own scene: one task each.
    let count = scenario.active_ice().map_or(1, |ice| ice.realisations);
    let jobs: Vec<(usize, Realisation)> = points
        .iter()
        .enumerate()
        .flat_map(|(k, p)| {
            (0..count).map(move |index| {
                (
                    k,
                    Realisation {
                        j: p.j,
                        index,
                        count,
                    },
                )
            })
        })
        .collect();
    // Longest scenes first, each thread taking the next as it finishes: the bollard point,
    // twice as long as the others, no longer starts last behind one of them.
    let scene_cost = |&(k, _): &(usize, Realisation)| {
        let p = &points[k];
        crate::scene::SceneSizes::new(
            scenario,
            &plan.resolution,
            &prop,
            p.j,
            p.tier1.point.kt,
            0.0,
        )
        .map_or(0.0, |s| {
            crate::plan::ice_scene_cost_s(&s, &UnitCosts::default())
        })
    };
    let outcomes = longest_first(&jobs, scene_cost, |&(k, realisation)| {
        scenario.active_ice().map(|_| {
            crate::scene::simulate(
                scenario,
                &plan,
                &prop,
                &points[k].tier1,
                realisation,
                &folder,
                bars.as_ref(),
            )
        })
    });
    for (&(k, realisation), outcome) in jobs.iter().zip(outcomes) {
        let ice = match outcome {
            None => None,
            Some(Ok(o)) => Some(o),
            Some(Err(e)) => {
                let run = match count {
                    1 => String::new(),
                    n => format!(" (run {} of {n})", realisation.index + 1),
                };
                let j = realisation.j;
                results
                    .missing
                    .push(format!("ice flow at J = {j}{run}: {e}"));
                None
            }
        };
        if let Some(o) = &ice
            && count > 1
        {
            results.realisations.push(RealisationRow::of(o));
        }
        // The point's first run that succeeded is its `ice_flow` entry (Table 7 takes the
        // mean of all its runs); the others add their candidate instants to it.
        match (&mut points[k].ice, ice) {
            (Some(base), Some(o)) => base.instants.extend(o.instants),
            (slot @ None, Some(o)) => *slot = Some(o),
            (_, None) => {}
        }
    }
    if scenario.active_ice().is_some() {
        results.record_step("crushed-ice flow", step);
    }
    for p in &points {
        if let Some(o) = &p.ice {
            results.ice_flow.push(o.point.clone());
        }
    }
    crate::output::write_ice_flow(&folder, &results.ice_flow_table())?;

    if points.is_empty() {
        results.missing.push(if js.is_empty() {
            "strength: no operating point to load the blade with (operation.ice_j is empty \
             and operation.bollard is off)"
                .to_string()
        } else {
            "strength: tier 1 solved none of the operating points (see above)".to_string()
        });
    } else {
        let step = Instant::now();
        match strength(scenario, &plan, &prop, &mut points, &folder) {
            Ok((cases, windows)) => {
                largest_stress_per_run(&mut results.realisations, &points);
                results.strength = cases;
                results.edge_windows = windows;
            }
            Err(e) => results.missing.push(format!("strength: {e}")),
        }
        results.record_step("blade strength", step);
    }
    finish(scenario, &plan, &prop, &folder, results, &points, start)
}

/// The stages after the strength: the rule check, then `results.json` and `report.md`.
fn finish(
    scenario: &Scenario,
    plan: &Plan,
    prop: &Propeller,
    folder: &RunFolder,
    mut results: RunResults,
    points: &[OperatingLoads],
    start: Instant,
) -> Result<RunResults, BrashError> {
    let step = Instant::now();
    let check = rule_check(scenario, plan, prop, folder);
    results.record_step("UR I3 rule check", step);
    match check {
        Ok(check) => {
            folder.write_json("uri3.json", &check)?;
            results.uri3 = check.cases.clone();
            results.uri3_governing =
                Some((check.governing_case.clone(), check.beam_root_stress_mpa));
            crate::output::write_edge_thickness(folder, &check.edges)?;
            results.uri3_check = Some(check);
        }
        Err(e) => results.missing.push(format!("UR I3 check: {e}")),
    }
    results.verdict = crate::output::verdict_rows(&results, prop.diameter());
    results.wall_time_s = start.elapsed().as_secs_f64();
    folder.write_json("results.json", &results)?;
    crate::output::write_report(folder, scenario, prop, &results, points)?;
    Ok(results)
}

/// The FEM grid of a fidelity, span × chord × thickness.
fn fem_grid(plan: &Plan) -> [usize; 3] {
    plan.resolution.fem_grid
}

fn element_order(scenario: &Scenario) -> ElementOrder {
    if scenario.fem.order == 1 {
        ElementOrder::Linear
    } else {
        ElementOrder::Quadratic
    }
}

fn sigma_ref(scenario: &Scenario) -> Result<f64, BrashError> {
    let m = uri3_rules::Material::from_library(&scenario.material.name)?;
    Ok(m.sigma_ref_mpa(uri3_rules::Edition::Ur2007Corr1))
}

/// Stage 5: FEM of every operating point, open water and ice, strips and full field, the
/// strip study (Table 9) and the mesh study (Table 8).
fn strength(
    scenario: &Scenario,
    plan: &Plan,
    prop: &Propeller,
    points: &mut [OperatingLoads],
    folder: &RunFolder,
) -> Result<(Vec<StrengthCase>, Option<EdgeWindowCounts>), BrashError> {
    let sigma_ref = sigma_ref(scenario)?;
    let order = element_order(scenario);
    let fem = BladeFem::new(prop, fem_grid(plan), order)?;
    let analysis = fem.analysis(elastic_material(scenario)?)?;
    let rps = scenario.operation.rps;
    let strips = scenario.fem.strips;
    let window_models = crate::submodel::WindowModels::new();
    let windows = crate::submodel::WindowCache::new(
        prop,
        &window_models,
        crate::submodel::WINDOW_CACHE_BYTES,
    );
    let stage = FullField {
        scenario,
        plan,
        prop,
        fem: &fem,
        analysis: &analysis,
        windows: &windows,
        folder,
        sigma_ref,
    };
    let mut picked = pick_critical_instants(&stage, points)?;
    let mut cases = Vec::new();
    for (p, picked) in points.iter().zip(picked.iter_mut()) {
        let ow = LoadSet {
            name: format!("J={} open water", p.j),
            hydro: &p.tier1.pressure,
            strip_scale: None,
            contact: Vec::new(),
        };
        cases.push(strength_case(
            &fem,
            &analysis,
            &ow,
            Some(strips),
            rps,
            sigma_ref,
        )?);
        let tag = crate::figures::tag(p.j);
        if scenario.fem.full_field {
            cases.extend(stage.cases(&ow, &[], Some(&format!("{tag}_open_water")))?);
        }
        if let Some(ice) = &p.ice {
            let scale = |r: f64| ice.strip_scale(r);
            let set = LoadSet {
                name: format!("J={} ice", p.j),
                hydro: &p.tier1.pressure,
                strip_scale: Some(&scale),
                contact: ice.contact_pressure_on(&fem, scenario.contact_footprint_radius()),
            };
            let with_instant = |case: StrengthCase| StrengthCase {
                critical_time_s: Some(ice.critical_instant().time),
                critical_run: (ice.realisation.count > 1)
                    .then_some(ice.critical_instant().realisation),
                candidate_stresses_mpa: ice.candidate_stresses_mpa.clone(),
                ..case
            };
            cases.push(with_instant(strength_case(
                &fem,
                &analysis,
                &set,
                Some(strips),
                rps,
                sigma_ref,
            )?));
            if scenario.fem.full_field {
                // With every candidate windowed, the pick solved the critical one already.
                let full = match picked.take() {
                    Some(solved) => stage.finish(solved, Some(&tag))?,
                    None => stage.cases(&set, &ice.critical_instant().contact, Some(&tag))?,
                };
                cases.extend(full.into_iter().map(with_instant));
            }
        }
    }
    if let Some(p) = points.iter().max_by(|a, b| a.j.total_cmp(&b.j)) {
        let studies = crate::studies::run(scenario, plan, prop, p, sigma_ref, folder)?;
        cases.extend(studies);
    }
    if scenario.output.vtk {
        crate::output::write_blade_vtu(folder, &fem, &analysis, points, scenario)?;
    }
    let (solved, factorisations) = windows.counts();
    let counts = (solved > 0).then_some(EdgeWindowCounts {
        solved,
        factorisations,
    });
    Ok((cases, counts))
}

/// What the full-field cases of the strength stage share.
struct FullField<'a> {
    scenario: &'a Scenario,
    plan: &'a Plan,
    prop: &'a Propeller,
    fem: &'a BladeFem,
    analysis: &'a fem_tet::StaticAnalysis<'a>,
    /// The edge windows' models and factors, reused where windows meet again.
    windows: &'a crate::submodel::WindowCache<'a>,
    folder: &'a RunFolder,
    sigma_ref: f64,
}

impl FullField<'_> {
    /// The full-field case of `set` and, with `fem.edge_submodel`, its edge submodel
    /// ([`crate::submodel::edge_case`]) under the contacts `samples`, whose window goes to
    /// `edge_window_<tag>.vtu` with `output.vtk` and a `tag`.
    fn cases(
        &self,
        set: &LoadSet<'_>,
        samples: &[crate::ice::ContactSample],
        tag: Option<&str>,
    ) -> Result<Vec<StrengthCase>, BrashError> {
        let solved = self.solve(set, samples)?;
        self.finish(solved, tag)
    }

    /// The full-field case of `set` and its edge submodel's solution, writing nothing.
    fn solve(
        &self,
        set: &LoadSet<'_>,
        samples: &[crate::ice::ContactSample],
    ) -> Result<SolvedFullField, BrashError> {
        let rps = self.scenario.operation.rps;
        let solution = solve_set(self.fem, self.analysis, set, None, rps)?;
        let name = format!("{}, full field", set.name);
        let whole = case_of(self.fem, &solution, name.clone(), self.sigma_ref);
        if !self.scenario.fem.edge_submodel {
            return Ok(SolvedFullField { whole, edge: None });
        }
        let edge = crate::submodel::EdgeCase {
            prop: self.prop,
            global: (self.fem, &solution),
            material: elastic_material(self.scenario)?,
            set,
            samples,
            footprint: self.scenario.contact_footprint_radius(),
            rps,
            settings: self.plan.resolution.edge_window,
            vtu: None,
        };
        let name = format!("{name}, edge submodel");
        let edge = crate::submodel::edge_solution(&edge, name, self.sigma_ref, self.windows)?;
        Ok(SolvedFullField { whole, edge })
    }

    /// The cases of a solved full field; its window written to `edge_window_<tag>.vtu`
    /// with `output.vtk` and a `tag`.
    fn finish(
        &self,
        solved: SolvedFullField,
        tag: Option<&str>,
    ) -> Result<Vec<StrengthCase>, BrashError> {
        if let (Some(edge), Some(tag)) = (&solved.edge, tag)
            && self.scenario.output.vtk
        {
            edge.write_vtu(&self.folder.path(&format!("edge_window_{tag}.vtu")))?;
        }
        let edge = solved.edge.map(|e| e.case);
        Ok(std::iter::once(solved.whole).chain(edge).collect())
    }
}

/// A full-field case and its edge submodel, solved ([`FullField::solve`]).
struct SolvedFullField {
    whole: StrengthCase,
    edge: Option<crate::submodel::EdgeSolution>,
}

impl SolvedFullField {
    /// The larger of the whole blade's and the window's peak, MPa.
    fn peak_mpa(&self) -> f64 {
        let edge = self
            .edge
            .as_ref()
            .map_or(f64::NAN, |e| e.case.max_von_mises_mpa);
        self.whole.max_von_mises_mpa.max(edge)
    }
}

/// Stage 6: the rule check at full scale.
fn rule_check(
    scenario: &Scenario,
    plan: &Plan,
    prop: &Propeller,
    folder: &RunFolder,
) -> Result<RuleCheck, BrashError> {
    let vtu = folder.path("uri3_cases.vtu");
    let d_full = scenario.rules.full_scale_diameter;
    let rps = scenario.rules.full_scale_rps.unwrap_or_else(|| {
        // Froude similarity: n_full = n_model sqrt(D_model / D_full).
        scenario.operation.rps * (prop.diameter() / d_full).sqrt()
    });
    let strength = uri3_rules::Material::from_library(&scenario.material.name)?;
    rules::check(&RuleInputs {
        propeller: prop,
        class: &scenario.rules.class,
        diameter_m: d_full,
        rps,
        pitch: scenario.rules.pitch,
        arrangement: scenario.rules.arrangement,
        strength: &strength,
        fem: rules::FemBlade {
            elastic: elastic_material(scenario)?,
            grid: fem_grid(plan),
            order: element_order(scenario),
        },
        vtu: scenario.output.vtk.then_some(vtu.as_path()),
        spindle_axis_m: scenario.rules.spindle_axis,
        location: scenario.rules.location,
        fatigue: scenario.rules.fatigue,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The jobs run longest first (one thread: in that order exactly), ties in their
    /// order, and their results come back in the jobs' order, also on two threads.
    #[test]
    fn longest_first_runs_the_costly_jobs_first_and_keeps_the_order() {
        let jobs = [1.0, 5.0, 3.0, 5.0, 0.5];
        let started = std::sync::Mutex::new(Vec::new());
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let out = one.install(|| {
            longest_first(
                &jobs,
                |&c| c,
                |&c| {
                    started.lock().unwrap().push(c);
                    2.0 * c
                },
            )
        });
        assert_eq!(out, vec![2.0, 10.0, 6.0, 10.0, 1.0]);
        assert_eq!(*started.lock().unwrap(), vec![5.0, 5.0, 3.0, 1.0, 0.5]);
        let two = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let out = two.install(|| longest_first(&jobs, |&c| c, |&c| -c));
        assert_eq!(out, vec![-1.0, -5.0, -3.0, -5.0, -0.5]);
        assert!(longest_first(&[] as &[f64], |&c| c, |&c| c).is_empty());
    }

    #[test]
    fn tier_1_settings_follow_the_plan_and_the_calibration_switch() {
        let mut scenario = Scenario::seed_default();
        let prop = resolve_propeller(&scenario.propeller.spec).unwrap();
        let plan = Plan::new(&scenario, &prop, Fidelity::Quick, &UnitCosts::default());
        let [chordwise, spanwise] = plan.resolution.panels;
        let plain = vlm_settings(&scenario, &plan);
        assert_eq!(plain, vlm::VlmSettings::with_panels(spanwise, chordwise));
        scenario.propeller.wageningen_calibration = true;
        let calibrated = vlm_settings(&scenario, &plan);
        assert_eq!(
            (calibrated.spanwise, calibrated.chordwise),
            (spanwise, chordwise)
        );
        assert_eq!(calibrated.polar, vlm::VlmSettings::wageningen().polar);
        assert_eq!(
            calibrated.wake_iterations,
            vlm::VlmSettings::wageningen().wake_iterations
        );
        assert!(!calibrated.hub_image);
        scenario.propeller.hub_image = true;
        assert!(vlm_settings(&scenario, &plan).hub_image);
        scenario.propeller.wageningen_calibration = false;
        scenario.propeller.aligned_wake = true;
        let aligned = vlm_settings(&scenario, &plan);
        assert_eq!(
            aligned.wake_iterations,
            vlm::VlmSettings::aligned_wake().wake_iterations
        );
        assert_eq!(aligned.polar, vlm::VlmSettings::default().polar);
    }
}
