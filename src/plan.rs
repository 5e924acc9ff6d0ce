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
//! - the DEM time step follows from the Rayleigh and Hertz contact times of the ice;
//! - FEM: TET10 by default; the mesh convergence study (seed Table 8) only at fine fidelity.

use crate::scenario::{Fidelity, Scenario};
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
    /// Seconds per panel-method influence coefficient.
    pub panel_influence_s: f64,
    /// Seconds per FEM degree of freedom (assembly, factorisation and solve).
    pub fem_dof_s: f64,
}

impl Default for UnitCosts {
    fn default() -> Self {
        Self {
            fv_cell_update_s: 1.0 / 8.0e6,
            dem_particle_step_s: 1.0 / 1.5e7,
            panel_influence_s: 2.0e-8,
            fem_dof_s: 2.0e-5,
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
    /// FEM structured-grid counts: span × chord × thickness.
    pub fem_grid: [usize; 3],
    /// Run the FEM mesh study (seed Table 8).
    pub mesh_study: bool,
}

impl Resolution {
    /// The sizes of a fidelity level.
    pub fn of(level: Fidelity) -> Self {
        match level {
            Fidelity::Quick => Self {
                panels: [12, 10],
                cells_per_diameter: 18,
                run_in_s: 0.1,
                fem_grid: [12, 10, 2],
                mesh_study: false,
            },
            Fidelity::Standard => Self {
                panels: [20, 16],
                cells_per_diameter: 28,
                run_in_s: 0.2,
                fem_grid: [20, 16, 3],
                mesh_study: true,
            },
            Fidelity::Fine => Self {
                panels: [30, 24],
                cells_per_diameter: 40,
                run_in_s: 0.3,
                fem_grid: [30, 24, 4],
                mesh_study: true,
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
    /// Estimated wall time, s.
    pub estimated_s: f64,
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
    /// Estimated total wall time, s.
    pub estimated_total_s: f64,
}

impl Plan {
    /// Plans `scenario` at `level` with the given unit costs.
    pub fn new(scenario: &Scenario, level: Fidelity, costs: &UnitCosts) -> Self {
        let res = Resolution::of(level);
        let mut steps = vec![open_water_step(scenario, &res, costs)];
        let mut two_way = false;
        if scenario.active_ice().is_some() {
            let loading = ice_volume_loading(scenario);
            two_way = loading > TWO_WAY_LOADING || level != Fidelity::Quick;
            steps.push(ice_flow_step(scenario, &res, costs, loading, two_way));
        }
        steps.push(fem_step(scenario, &res, costs));
        steps.push(PlannedStep {
            step: "UR I3 rule check".into(),
            model: format!(
                "{} load cases at full scale (D {} m), same FEM blade",
                scenario.rules.class, scenario.rules.full_scale_diameter
            ),
            why: "the standard check the superposition result is judged against".into(),
            estimated_s: 5.0 * fem_cost(&res, costs),
        });
        let estimated_total_s = steps.iter().map(|s| s.estimated_s).sum();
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
            out.push_str(&format!(
                "  - {:<22} {}\n      why: {}\n      est. {:.1} s\n",
                s.step, s.model, s.why, s.estimated_s
            ));
        }
        out.push_str(&format!(
            "  estimated total: {:.0} s\n",
            self.estimated_total_s
        ));
        out
    }
}

/// Ice volume over the volume of the rotor's stream tube swept during the release window.
pub fn ice_volume_loading(scenario: &Scenario) -> f64 {
    let Some(ice) = scenario.active_ice() else {
        return 0.0;
    };
    let d = ice.particle_diameter;
    let [t0, t1] = ice.injector.window_s;
    let particles = ice.injector.rate_per_s * (t1 - t0);
    let ice_volume = particles * std::f64::consts::PI / 6.0 * d.powi(3);
    let diameter = propeller_diameter_hint(scenario);
    let speed = advance_speed(scenario).max(0.1 * scenario.operation.rps * diameter);
    let tube = std::f64::consts::PI / 4.0 * diameter.powi(2) * speed * (t1 - t0);
    ice_volume / tube
}

fn advance_speed(scenario: &Scenario) -> f64 {
    let j = scenario.operation.ice_j.iter().copied().fold(0.0, f64::max);
    j * scenario.operation.rps * propeller_diameter_hint(scenario)
}

/// The propeller diameter for cost estimates, from the spec when it states it.
fn propeller_diameter_hint(scenario: &Scenario) -> f64 {
    let spec = &scenario.propeller.spec;
    spec.strip_prefix("b-series:")
        .and_then(|rest| rest.split(':').nth(3))
        .and_then(|d| d.parse().ok())
        .unwrap_or(0.22)
}

fn open_water_step(scenario: &Scenario, res: &Resolution, costs: &UnitCosts) -> PlannedStep {
    let z = 4.0;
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
        estimated_s: per_j * scenario.operation.open_water_j.len() as f64,
    }
}

fn ice_flow_step(
    scenario: &Scenario,
    res: &Resolution,
    costs: &UnitCosts,
    loading: f64,
    two_way: bool,
) -> PlannedStep {
    let Some(ice) = scenario.active_ice() else {
        unreachable!("ice_flow_step is only planned with ice")
    };
    let n_d = res.cells_per_diameter as f64;
    let cells = (3.5 * n_d) * (1.6 * n_d) * (1.6 * n_d);
    let diameter = propeller_diameter_hint(scenario);
    let dx = diameter / n_d;
    let tip_speed = std::f64::consts::PI * scenario.operation.rps * diameter;
    let fv_dt = 0.5 * dx / tip_speed.max(1e-9);
    let [t0, t1] = ice.injector.window_s;
    let travel = ice.injector.distance_diameters * diameter / advance_speed(scenario).max(0.3);
    let sim_time = res.run_in_s + (t1 - t0) + travel;
    let fv = cells * (sim_time / fv_dt) * costs.fv_cell_update_s;
    let particles = ice.injector.rate_per_s * (t1 - t0);
    let dem_dt = 0.2 * rayleigh_time(ice);
    let dem = particles * 0.5 * ((t1 - t0) + travel) / dem_dt * costs.dem_particle_step_s;
    let runs = scenario.operation.ice_j.len() + usize::from(scenario.operation.bollard);
    let coupling = if two_way { "two-way" } else { "one-way" };
    PlannedStep {
        step: "crushed-ice flow".into(),
        model: format!(
            "FV + actuator line ({n_d:.0} cells/D, {:.0}k cells), Hertz-Mindlin DEM, {coupling} coupling",
            cells / 1e3
        ),
        why: format!(
            "the ice must be carried by the rotor's flow; ice volume loading {loading:.1e} \
             (two-way above {TWO_WAY_LOADING:.0e} or beyond quick fidelity); DEM dt {dem_dt:.1e} s from the Rayleigh time"
        ),
        estimated_s: (fv + dem) * runs as f64,
    }
}

/// Rayleigh time of the ice spheres, π R √(ρ/G) / (0.1631 ν + 0.8766) (LIGGGHTS
/// `check/timestep/gran`; verification.md §A.0).
pub fn rayleigh_time(ice: &crate::scenario::Ice) -> f64 {
    let r = 0.5 * ice.particle_diameter;
    let g = ice.youngs_modulus / (2.0 * (1.0 + ice.poisson));
    std::f64::consts::PI * r * (ice.density / g).sqrt() / (0.1631 * ice.poisson + 0.8766)
}

fn fem_cost(res: &Resolution, costs: &UnitCosts) -> f64 {
    let [s, c, t] = res.fem_grid;
    let nodes = ((2 * s + 1) * (2 * c + 1) * (2 * t + 1)) as f64;
    3.0 * nodes * costs.fem_dof_s
}

fn fem_step(scenario: &Scenario, res: &Resolution, costs: &UnitCosts) -> PlannedStep {
    let order = if scenario.fem.order == 2 {
        "TET10"
    } else {
        "TET4"
    };
    let [s, c, t] = res.fem_grid;
    let cases = 2 + usize::from(scenario.operation.bollard) * 2 + scenario.operation.ice_j.len();
    let study = if res.mesh_study { 4.0 } else { 0.0 };
    PlannedStep {
        step: "blade strength".into(),
        model: format!(
            "{order} blade {s}x{c}x{t}, root clamped; {} strips and full field{}",
            scenario.fem.strips,
            if res.mesh_study { "; mesh study" } else { "" }
        ),
        why: "TET10 avoids the locking of TET4 on a bending-dominated blade (fem-tet verification)"
            .into(),
        estimated_s: (cases as f64 + study) * fem_cost(res, costs),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_ice_means_no_ice_flow_step() {
        let mut s = Scenario::seed_default();
        s.ice = None;
        let plan = Plan::new(&s, Fidelity::Quick, &UnitCosts::default());
        assert!(plan.steps.iter().all(|p| p.step != "crushed-ice flow"));
        assert!(!plan.two_way);
    }

    #[test]
    fn seed_case_plans_every_step_with_finite_costs() {
        let s = Scenario::seed_default();
        let plan = Plan::new(&s, Fidelity::Quick, &UnitCosts::default());
        assert_eq!(plan.steps.len(), 4);
        assert!(plan.estimated_total_s.is_finite() && plan.estimated_total_s > 0.0);
        assert!(plan.to_text().contains("crushed-ice flow"));
    }

    #[test]
    fn rayleigh_time_of_seed_ice() {
        // R 2.5 mm, rho 920, E 2.7 GPa, nu 0.35: G = 1.0 GPa,
        // pi R sqrt(rho/G) = 7.53e-6 s, divided by 0.9337 = 8.07e-6 s.
        let s = Scenario::seed_default();
        let t = rayleigh_time(s.active_ice().unwrap());
        approx::assert_relative_eq!(t, 8.07e-6, max_relative = 2e-3);
    }
}
