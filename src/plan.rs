//! The planner: "model no more than a scene needs" (DESIGN.md, "Fidelity").
//!
//! Before anything runs, the planner picks a tier for each step of the chain, says why, and
//! estimates its cost from the sizes it chose and per-unit costs measured by the crates'
//! criterion benches on a 2-core machine. The rules:
//!
//! - no ice in the scene: no DEM and no finite-volume flow; the open-water tier answers;
//! - ice present: the finite-volume flow with the actuator-line rotor carries the ice; the
//!   coupling is two-way when the ice's volume loading in the rotor's stream tube could
//!   change the flow (above [`TWO_WAY_LOADING`]) or when the fidelity is above quick, and
//!   one-way otherwise;
//! - a particle larger than a fluid cell: the coupling grid is coarsened to at least three
//!   particle diameters (the seed's "cell cluster"), never a silent instability;
//! - the DEM time step follows from the Rayleigh and Hertz contact times of the ice, and is
//!   at most a quarter of the fluid step, which the flow solver's stability sets;
//! - FEM: TET10 by default; the mesh convergence study (seed Table 8) only at fine fidelity.

use crate::error::BrashError;
use crate::scenario::{Fidelity, Scenario};
use crate::scene::SceneSizes;
use crate::submodel::WindowSettings;
use cfd_core::bem;
use cfd_core::potential::{BladeDescription, Conditions};
use propeller_geom::Propeller;
use serde::Serialize;

/// Volume loading (particle volume over stream-tube volume) above which the ice is
/// allowed to change the flow: two-way coupling. Below it the fluid feels the particles by
/// less than the discretisation error of the quick grids.
pub const TWO_WAY_LOADING: f64 = 1.0e-3;

/// Measured per-unit costs (2-core machine, release build), used for the estimates.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct UnitCosts {
    /// Seconds per finite-volume cell update (one time step of one cell, with the
    /// multigrid pressure solve).
    pub fv_cell_update_s: f64,
    /// Seconds per DEM particle step.
    pub dem_particle_step_s: f64,
    /// Seconds per DEM step on top of its particles (the rotating wall's update).
    pub dem_step_s: f64,
    /// Seconds per panel-method influence coefficient.
    pub panel_influence_s: f64,
    /// Seconds per FEM degree of freedom (assembly, factorisation and solve).
    pub fem_dof_s: f64,
    /// Seconds per quick edge window (mesh, cut conditions, factorisation, solve).
    pub quick_edge_window_s: f64,
}

impl Default for UnitCosts {
    fn default() -> Self {
        Self {
            // The ice scene's flow (RK3, TVD, multigrid pressure, actuator line) with the
            // three quick points sharing two cores: 21 M cell updates per point took 37-60 s
            // of CFD (load average 3.5); the three costs then scaled by 0.72 to the default
            // run's crushed-ice step on the idle machine (131-143 s measured against 189.5 s
            // estimated with 2.5e-6, 1 / 1.5e7 and 1e-5).
            fv_cell_update_s: 1.8e-6,
            dem_particle_step_s: 1.0 / 2.1e7,
            dem_step_s: 7.2e-6,
            panel_influence_s: 2.0e-8,
            fem_dof_s: 2.0e-5,
            // The default run's factored quick windows: 2.9 to 4.6 s, 3.2 s on average
            // (criterion `edge_submodel/quick_window_unit_contact`, alone: 4.12 s).
            quick_edge_window_s: 3.2,
        }
    }
}

/// Sizes the planner chose for one fidelity.
#[derive(Debug, Clone, Serialize)]
pub struct Resolution {
    /// Panels per blade, chordwise × spanwise.
    pub panels: [usize; 2],
    /// Fluid cells per propeller diameter.
    pub cells_per_diameter: usize,
    /// Open-water run-in before the ice is released, s.
    pub run_in_s: f64,
    /// FEM structured-grid counts: span × chord × thickness. The levels put three to
    /// 3.6 times as many cells along the span as along the chord: on the UR I3 check the
    /// peak at the thin edges converges with the span cells, so at equal wall time such a
    /// blade halves the error of one refined alike along every axis
    /// (docs/uri3-fem-mesh-cost.svg: 11 % against 27 % low on 36×10×2 and 12×10×2, about
    /// 0.43 s and 0.11 s).
    pub fem_grid: [usize; 3],
    /// Run the FEM mesh study (seed Table 8).
    pub mesh_study: bool,
    /// The window of an edge submodel ([`crate::submodel`], `fem.edge_submodel`): finer
    /// cells at higher levels (docs/edge-submodel-cost.svg).
    pub edge_window: WindowSettings,
}

impl Resolution {
    /// These sizes with the scenario's explicit grid choices in place of the level's.
    pub fn with_overrides(mut self, s: &crate::scenario::FidelitySettings) -> Self {
        self.panels = s.panels.unwrap_or(self.panels);
        self.cells_per_diameter = s.cells_per_diameter.unwrap_or(self.cells_per_diameter);
        self.run_in_s = s.run_in_s.unwrap_or(self.run_in_s);
        self.fem_grid = s.fem_grid.unwrap_or(self.fem_grid);
        self.edge_window = s.edge_window.unwrap_or(self.edge_window);
        self
    }

    /// The sizes of a fidelity level.
    pub fn of(level: Fidelity) -> Self {
        match level {
            Fidelity::Quick => Self {
                panels: [12, 10],
                cells_per_diameter: 18,
                run_in_s: 0.2,
                fem_grid: [36, 10, 2],
                mesh_study: false,
                edge_window: WindowSettings::default(),
            },
            Fidelity::Standard => Self {
                panels: [20, 16],
                cells_per_diameter: 28,
                run_in_s: 0.3,
                fem_grid: [48, 16, 3],
                mesh_study: true,
                edge_window: WindowSettings {
                    finest_cell: 1.0 / 12.0,
                    coarsest_cell: 1.0 / 3.0,
                    growth: 1.15,
                    ..WindowSettings::default()
                },
            },
            Fidelity::Fine => Self {
                panels: [30, 24],
                cells_per_diameter: 40,
                run_in_s: 0.4,
                fem_grid: [60, 20, 4],
                mesh_study: true,
                edge_window: WindowSettings {
                    finest_cell: 1.0 / 16.0,
                    coarsest_cell: 0.25,
                    growth: 1.1,
                    ..WindowSettings::default()
                },
            },
        }
    }
}

/// One planned step.
#[derive(Debug, Clone, Serialize)]
pub struct PlannedStep {
    /// The step of the chain.
    pub step: String,
    /// The model chosen.
    pub model: String,
    /// Why this model.
    pub why: String,
    /// Estimated wall time, s; `None` when the step cannot be sized (`why` says why), so no
    /// NaN or infinite estimate is ever shown.
    pub estimated_s: Option<f64>,
}

/// The whole plan.
#[derive(Debug, Clone, Serialize)]
pub struct Plan {
    /// The fidelity level planned for.
    pub fidelity: Fidelity,
    /// The sizes chosen.
    pub resolution: Resolution,
    /// The steps in order.
    pub steps: Vec<PlannedStep>,
    /// Whether the ice-flow coupling is two-way.
    pub two_way: bool,
    /// Estimated total wall time of the steps that have an estimate, s.
    pub estimated_total_s: f64,
}

/// `seconds` if it is a finite, non-negative estimate.
fn estimate(seconds: f64) -> Option<f64> {
    (seconds.is_finite() && seconds >= 0.0).then_some(seconds)
}

impl Plan {
    /// Plans `scenario` at `level` with the given unit costs.
    pub fn new(scenario: &Scenario, prop: &Propeller, level: Fidelity, costs: &UnitCosts) -> Self {
        let res = Resolution::of(level).with_overrides(&scenario.fidelity);
        let mut steps = vec![open_water_step(scenario, prop, &res, costs)];
        let mut two_way = false;
        if scenario.active_ice().is_some() {
            let loading = ice_volume_loading(scenario, prop);
            two_way = loading > TWO_WAY_LOADING || level != Fidelity::Quick;
            steps.push(ice_flow_step(scenario, prop, &res, costs, loading, two_way));
        }
        steps.push(fem_step(scenario, &res, costs));
        steps.push(PlannedStep {
            step: "UR I3 rule check".into(),
            model: format!(
                "{} load cases at full scale (D {} m), same FEM blade and a 1.5 times finer one",
                scenario.rules.class, scenario.rules.full_scale_diameter
            ),
            why: "the standard check the superposition result is judged against; the finer \
                  blade shows how far its peaks move with the mesh"
                .into(),
            estimated_s: estimate(rule_check_cost(res.fem_grid)),
        });
        let estimated_total_s = steps.iter().filter_map(|s| s.estimated_s).sum();
        Self {
            fidelity: level,
            resolution: res,
            steps,
            two_way,
            estimated_total_s,
        }
    }

    /// The plan as a readable table.
    pub fn to_text(&self) -> String {
        let mut out = format!("Plan ({:?} fidelity):\n", self.fidelity);
        for s in &self.steps {
            let cost = s
                .estimated_s
                .map_or("no estimate (see why)".to_string(), |t| format!("{t:.1} s"));
            out.push_str(&format!(
                "  - {:<22} {}\n      why: {}\n      est. {cost}\n",
                s.step, s.model, s.why
            ));
        }
        let unknown: Vec<&str> = self
            .steps
            .iter()
            .filter(|s| s.estimated_s.is_none())
            .map(|s| s.step.as_str())
            .collect();
        if unknown.is_empty() {
            out.push_str(&format!(
                "  estimated total: {:.0} s\n",
                self.estimated_total_s
            ));
        } else {
            out.push_str(&format!(
                "  estimated total: {:.0} s without {}, which cannot be sized\n",
                self.estimated_total_s,
                unknown.join(", ")
            ));
        }
        out
    }
}

/// Ice volume over the volume of the rotor's stream tube swept during the release window.
pub fn ice_volume_loading(scenario: &Scenario, prop: &Propeller) -> f64 {
    let Some(ice) = scenario.active_ice() else {
        return 0.0;
    };
    let d = ice.particle_diameter;
    let [t0, t1] = ice.injector.window_s;
    let particles = ice.injector.rate_per_s * (t1 - t0);
    let ice_volume = particles * std::f64::consts::PI / 6.0 * d.powi(3);
    let diameter = prop.diameter();
    let j = scenario.operation.ice_j.iter().copied().fold(0.0, f64::max);
    let speed =
        (j * scenario.operation.rps * diameter).max(0.1 * scenario.operation.rps * diameter);
    let tube = std::f64::consts::PI / 4.0 * diameter.powi(2) * speed * (t1 - t0);
    ice_volume / tube
}

fn open_water_step(
    scenario: &Scenario,
    prop: &Propeller,
    res: &Resolution,
    costs: &UnitCosts,
) -> PlannedStep {
    let z = prop.blades() as f64;
    let panels = (res.panels[0] * res.panels[1]) as f64 * 2.0;
    let per_j = z * panels * panels * costs.panel_influence_s;
    PlannedStep {
        step: "open water".into(),
        model: format!(
            "tier 1 lifting surface, {}x{} panels per blade",
            res.panels[0], res.panels[1]
        ),
        why: "KT, KQ and the face/back pressure field in seconds; no ice is needed for Table 6"
            .into(),
        estimated_s: estimate(per_j * scenario.operation.open_water_j.len() as f64),
    }
}

fn ice_flow_step(
    scenario: &Scenario,
    prop: &Propeller,
    res: &Resolution,
    costs: &UnitCosts,
    loading: f64,
    two_way: bool,
) -> PlannedStep {
    let js: Vec<f64> = scenario
        .operation
        .ice_j
        .iter()
        .copied()
        .chain(scenario.operation.bollard.then_some(0.0))
        .collect();
    let coupling = if two_way { "two-way" } else { "one-way" };
    let sizes: Result<Vec<SceneSizes>, BrashError> = js
        .iter()
        .map(|&j| SceneSizes::new(scenario, res, prop, j, tier0_kt(prop, scenario, j), 0.0))
        .collect();
    let sizes = match sizes {
        Ok(s) if !s.is_empty() => s,
        Ok(_) => Vec::new(),
        Err(e) => {
            return PlannedStep {
                step: "crushed-ice flow".into(),
                model: format!("FV + actuator line, Hertz-Mindlin DEM, {coupling} coupling"),
                why: format!("the scene cannot be sized: {e}"),
                estimated_s: None,
            };
        }
    };
    let cost = |s: &SceneSizes| ice_scene_cost_s(s, costs);
    // Each point runs `ice.realisations` times, the runs' release delays under a blade
    // passage apart (negligible here).
    let runs = scenario.active_ice().map_or(1, |ice| ice.realisations);
    let total: f64 = runs as f64 * sizes.iter().map(cost).sum::<f64>();
    let scenes = (sizes.len() * runs).max(1);
    let threads = rayon::current_num_threads().clamp(1, scenes) as f64;
    let first = sizes.first();
    let cells = first.map_or(0, |s| s.cells.iter().product::<usize>());
    let (dem_dt, coupling_dt) = first.map_or((0.0, 0.0), |s| (s.dem_dt, s.coupling_dt));
    let release = js
        .first()
        .map_or(String::new(), |&j| release_text(scenario, prop, j));
    PlannedStep {
        step: "crushed-ice flow".into(),
        model: format!(
            "FV + actuator line ({} cells/D, {:.0}k cells, RK3, step {coupling_dt:.1e} s), \
             Hertz-Mindlin DEM (step {dem_dt:.1e} s), {coupling} coupling; {} in parallel{}",
            res.cells_per_diameter,
            cells as f64 / 1e3,
            match runs {
                1 if sizes.len() == 1 => "1 point".to_owned(),
                1 => format!("{} points", sizes.len()),
                n => format!("{} points x {n} runs", sizes.len()),
            },
            match scenario.output.frames {
                0 => String::new(),
                n => format!("; {n} ParaView frames per run"),
            }
        ),
        why: format!(
            "the ice must be carried by the rotor's flow; ice volume loading {loading:.1e} \
             (two-way above {TWO_WAY_LOADING:.0e} or beyond quick fidelity); the fluid step \
             lets the blade tip sweep one cell; the DEM step is dem-hertz's critical step \
             (Rayleigh and Hertz times), at most a quarter of the fluid step{release}{}",
            if scenario.operation.bollard {
                "; at bollard the ice is released at rest, all at once (seed section 4.3)"
            } else {
                ""
            }
        ),
        estimated_s: estimate(total / threads),
    }
}

/// Estimated seconds of one ice scene of sizes `s` on one thread: its fluid cell updates,
/// DEM steps and particle steps (half the requested particles on average over the run) at
/// `costs`.
pub fn ice_scene_cost_s(s: &SceneSizes, costs: &UnitCosts) -> f64 {
    let cells = s.cells.iter().product::<usize>() as f64;
    let fv = cells * s.coupling_steps as f64 * costs.fv_cell_update_s;
    let dem_steps = (s.coupling_steps * s.substeps) as f64;
    let particle_steps = s.particles_requested as f64 * 0.5 * (s.end_s / s.dem_dt);
    fv + dem_steps * costs.dem_step_s + particle_steps * costs.dem_particle_step_s
}

/// How the ice leaves the injector at the first ice-flow J, for the plan.
fn release_text(scenario: &Scenario, prop: &Propeller, j: f64) -> String {
    let Some(ice) = scenario.active_ice() else {
        return String::new();
    };
    let inj = &ice.injector;
    let speed = inj
        .initial_speed
        .unwrap_or(j * scenario.operation.rps * prop.diameter());
    match inj.concentration {
        None => format!(
            "; ice from the {}x{} lattice over the patch, points an earlier sphere covers \
             skipped",
            inj.rows, inj.columns
        ),
        Some(c) => match crate::scene::StreamLayout::new(ice, prop, speed, c) {
            Ok(l) => format!(
                "; ice as a stream of {} spheres/s at {:.0} % by volume: {} rows x {} columns \
                 over {:.0} deg at J = {j}",
                inj.rate_per_s,
                100.0 * c,
                l.rows,
                l.columns,
                l.arc.to_degrees()
            ),
            Err(e) => format!("; ice release impossible: {e}"),
        },
    }
}

/// Tier-0 (blade-element momentum) thrust coefficient at `j`, for the planner's travel
/// time estimate; 0.2 if tier 0 cannot answer. With `propeller.wageningen_calibration`
/// tier 0 runs with its own B-series calibration ([`bem::BemSettings::wageningen`] and
/// [`bem::WAGENINGEN_BEM_CAMBER_EFFECTIVENESS`] unless the scenario sets the camber
/// effectiveness), not with tier 1's camber effectiveness.
fn tier0_kt(prop: &Propeller, scenario: &Scenario, j: f64) -> f64 {
    let kt = (|| {
        let (blade, settings) = if scenario.propeller.wageningen_calibration {
            let eta = scenario
                .propeller
                .camber_effectiveness
                .unwrap_or(bem::WAGENINGEN_BEM_CAMBER_EFFECTIVENESS);
            let blade = BladeDescription::from_propeller(prop)
                .and_then(|b| b.with_camber_effectiveness(eta))
                .ok()?;
            (blade, bem::BemSettings::wageningen())
        } else {
            (
                scenario.hydro_blade(prop).ok()?,
                bem::BemSettings::default(),
            )
        };
        let cond = Conditions::new(j, scenario.operation.rps).ok()?;
        bem::solve(&blade, &cond, &settings).ok()
    })();
    kt.map_or(0.2, |r| r.point.kt)
}

/// The rule check's measured wall time on the quick blade and its finer mesh-check blade
/// (five load cases each, one factorisation per blade): the default run, 2.8 to 2.9 s.
const RULE_CHECK_QUICK_S: f64 = 2.8;

/// Exponent of the rule check's growth with the blades' TET10 node counts (the
/// factorisation's fill and flops grow faster than the nodes): fitted so that the quick
/// measurement above also gives the standard fidelity's, 42.2 s on 48×16×3 and its finer
/// blade (2026-12-15), from 31,318 against 100,562 nodes.
const RULE_CHECK_NODE_EXPONENT: f64 = 2.3;

/// Estimated seconds of the UR I3 check on a blade `grid` and its finer mesh-check blade.
fn rule_check_cost(grid: [usize; 3]) -> f64 {
    let nodes = |[s, c, t]: [usize; 3]| ((2 * s + 1) * (2 * c + 1) * (2 * t + 1)) as f64;
    let size = |g: [usize; 3]| {
        nodes(g).powf(RULE_CHECK_NODE_EXPONENT)
            + nodes(crate::rules::finer_grid(g)).powf(RULE_CHECK_NODE_EXPONENT)
    };
    RULE_CHECK_QUICK_S * size(grid) / size(Resolution::of(Fidelity::Quick).fem_grid)
}

/// Seconds of one FEM load case on a fresh blade of `grid` (TET10 node count times
/// [`UnitCosts::fem_dof_s`] per dof).
fn fem_cost(grid: [usize; 3], costs: &UnitCosts) -> f64 {
    let [s, c, t] = grid;
    let nodes = ((2 * s + 1) * (2 * c + 1) * (2 * t + 1)) as f64;
    3.0 * nodes * costs.fem_dof_s
}

fn fem_step(scenario: &Scenario, res: &Resolution, costs: &UnitCosts) -> PlannedStep {
    let (order, why) = if scenario.fem.order == 2 {
        (
            "TET10",
            "TET10 avoids the locking of TET4 on a bending-dominated blade (fem-tet \
             verification)",
        )
    } else {
        (
            "TET4",
            "TET4 as fem.order = 1 asks; it locks in bending, so its stresses on the blade \
             are low against TET10's (fem-tet verification)",
        )
    };
    let [s, c, t] = res.fem_grid;
    let cases = 2 + usize::from(scenario.operation.bollard) * 2 + scenario.operation.ice_j.len();
    let study = if res.mesh_study { 4.0 } else { 0.0 };
    PlannedStep {
        step: "blade strength".into(),
        model: format!(
            "{order} blade {s}x{c}x{t}, root clamped; {} strips and full field{}{}",
            scenario.fem.strips,
            if res.mesh_study { "; mesh study" } else { "" },
            if scenario.fem.edge_submodel && scenario.active_ice().is_some() {
                format!(
                    "; stresses under edge contacts and at the leading edge in open water \
                     re-solved on a window with cells of a/{:.0}",
                    1.0 / res.edge_window.finest_cell
                )
            } else {
                String::new()
            }
        ),
        why: why.into(),
        estimated_s: estimate(
            (cases as f64 + study) * fem_cost(res.fem_grid, costs)
                + edge_windows_cost(scenario, res, costs),
        ),
    }
}

/// Edge windows per candidate instant of an ice run: up to two pass the submodel's screen
/// (the strongest edge contact's and the largest edge stress outside it). Measured on the
/// default case: 29 windows for 24 candidates, beside the 4 open-water ones.
const EDGE_WINDOW_SHARE: f64 = 1.2;

/// Share of the edge windows that need their own factorisation: the others fall on
/// stations an earlier window of the stage used ([`crate::submodel::WindowCache`]).
/// Measured on the default run: 13 factorisations for 33 windows.
const EDGE_WINDOW_FACTORED_SHARE: f64 = 0.4;

/// Cost of a window whose factor is reused, over a factored one's: the cuts re-prescribed,
/// one solve and the stress recovery. Measured on the default run: 0.25 to 0.33 s against
/// 2.9 to 4.6 s.
const REUSED_WINDOW_COST: f64 = 0.09;

/// Estimated seconds of the edge windows: [`EDGE_WINDOW_SHARE`] per ice point, or per
/// candidate instant (`fem.edge_submodel_every_candidate`), and one for each
/// point's open-water case (its leading-edge suction, with `fem.full_field`); each the quick
/// window's cost scaled by its elements to the power 1.35 (the standard and fine windows'
/// measured 11 and 27 s against 4.3), the share [`EDGE_WINDOW_FACTORED_SHARE`] of them at
/// full cost and the rest at [`REUSED_WINDOW_COST`] of it.
fn edge_windows_cost(scenario: &Scenario, res: &Resolution, costs: &UnitCosts) -> f64 {
    if scenario.active_ice().is_none() || !scenario.fem.edge_submodel {
        return 0.0;
    }
    let points = scenario.operation.ice_j.len() + usize::from(scenario.operation.bollard);
    let per_point = if scenario.fem.edge_submodel_every_candidate {
        scenario.fem.critical_candidates
    } else {
        1
    };
    let quick = WindowSettings::default().nominal_elements() as f64;
    let this = res.edge_window.nominal_elements() as f64;
    let open_water = if scenario.fem.full_field { points } else { 0 };
    let windows = (points * per_point) as f64 * EDGE_WINDOW_SHARE + open_water as f64;
    let share =
        EDGE_WINDOW_FACTORED_SHARE + (1.0 - EDGE_WINDOW_FACTORED_SHARE) * REUSED_WINDOW_COST;
    windows * share * costs.quick_edge_window_s * (this / quick).powf(1.35)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seed_propeller() -> Propeller {
        crate::workflow::resolve_propeller(&Scenario::seed_default().propeller.spec).unwrap()
    }

    #[test]
    fn no_ice_means_no_ice_flow_step() {
        let mut s = Scenario::seed_default();
        s.ice = None;
        let plan = Plan::new(
            &s,
            &seed_propeller(),
            Fidelity::Quick,
            &UnitCosts::default(),
        );
        assert!(plan.steps.iter().all(|p| p.step != "crushed-ice flow"));
        assert!(!plan.two_way);
    }

    #[test]
    fn seed_case_plans_every_step_with_finite_costs() {
        let s = Scenario::seed_default();
        let plan = Plan::new(
            &s,
            &seed_propeller(),
            Fidelity::Quick,
            &UnitCosts::default(),
        );
        assert_eq!(plan.steps.len(), 4);
        assert!(plan.estimated_total_s.is_finite() && plan.estimated_total_s > 0.0);
        assert!(plan.to_text().contains("crushed-ice flow"));
    }

    #[test]
    fn open_water_cost_counts_the_propellers_blades() {
        // The influence count is Z (2 c s)^2 per J: a three-bladed propeller costs 3/4 of
        // the same blade with four, not the same.
        let s = Scenario::seed_default();
        let res = Resolution::of(Fidelity::Quick);
        let cost = |spec: &str| {
            let prop = crate::workflow::resolve_propeller(spec).unwrap();
            open_water_step(&s, &prop, &res, &UnitCosts::default())
                .estimated_s
                .unwrap()
        };
        let (three, four) = (
            cost("b-series:3:0.5:1.0:0.25"),
            cost("b-series:4:0.5:1.0:0.25"),
        );
        approx::assert_relative_eq!(three / four, 0.75, max_relative = 1e-12);
    }

    #[test]
    fn fem_step_text_follows_the_element_order() {
        // TET4 must not be described as the element that avoids TET4's locking.
        let mut s = Scenario::seed_default();
        let res = Resolution::of(Fidelity::Quick);
        let tet10 = fem_step(&s, &res, &UnitCosts::default());
        assert!(tet10.model.starts_with("TET10"), "{}", tet10.model);
        assert!(tet10.why.contains("TET10 avoids"), "{}", tet10.why);
        s.fem.order = 1;
        let tet4 = fem_step(&s, &res, &UnitCosts::default());
        assert!(tet4.model.starts_with("TET4"), "{}", tet4.model);
        assert!(tet4.why.contains("fem.order = 1"), "{}", tet4.why);
        assert!(!tet4.why.contains("avoids"), "{}", tet4.why);
    }

    #[test]
    fn a_step_without_an_estimate_is_said_so_in_the_text() {
        let s = Scenario::seed_default();
        let mut plan = Plan::new(
            &s,
            &seed_propeller(),
            Fidelity::Quick,
            &UnitCosts::default(),
        );
        plan.steps[1].estimated_s = None;
        let text = plan.to_text();
        assert!(text.contains("no estimate"), "{text}");
        assert!(text.contains("without crushed-ice flow"), "{text}");
    }

    #[test]
    fn calibrated_scenarios_estimate_the_thrust_with_tier_0s_own_calibration() {
        // B4-55 P/D 1.0 at J 0.5, n = 10 rps: the regression's KT is 0.265 (Rn 2e6).
        // Default tier 0 gives 0.338 (+27 %), calibrated 0.265; the calibration's own fit
        // row at this P/D is within 4 % (docs/openwater-accuracy.md, column t0w), hence 5 %.
        let mut s = Scenario::seed_default();
        s.propeller.spec = "b-series:4:0.55:1.0:0.25".into();
        let prop = crate::workflow::resolve_propeller(&s.propeller.spec).unwrap();
        let reference = cfd_core::bseries::BSeries::new(4, 0.55, 1.0)
            .unwrap()
            .point(0.5)
            .kt;
        let default = tier0_kt(&prop, &s, 0.5);
        s.propeller.wageningen_calibration = true;
        let calibrated = tier0_kt(&prop, &s, 0.5);
        assert!(default / reference > 1.2, "{default} against {reference}");
        assert!(
            (calibrated / reference - 1.0).abs() < 0.05,
            "{calibrated} against {reference}"
        );
    }
}
