//! The seed's two FEM studies on the critical operating point (J = 0.6 in ice):
//! the strip study (Table 9: 3, 7 and 11 strips on one mesh) and, above quick fidelity, the
//! mesh study (Table 8: four meshes, 3 strips).

use crate::blade::BladeFem;
use crate::error::BrashError;
use crate::plan::Plan;
use crate::report::RunFolder;
use crate::results::StrengthCase;
use crate::scenario::Scenario;
use crate::workflow::{LoadSet, OperatingLoads, elastic_material, strength_case};
use fem_tet::ElementOrder;
use propeller_geom::Propeller;
use serde::Serialize;

/// Strip counts of the seed's Table 9.
pub const STRIP_COUNTS: [usize; 3] = [3, 7, 11];

/// One row of a study.
#[derive(Debug, Clone, Serialize)]
pub struct StudyRow {
    /// Elements of the mesh.
    pub elements: usize,
    /// Strips of the load.
    pub strips: usize,
    /// Maximum von Mises stress, MPa.
    pub max_von_mises_mpa: f64,
    /// Change against the previous row, relative.
    pub change: f64,
    /// Wall time of the solve, s.
    pub wall_time_s: f64,
}

fn load_set<'a>(
    p: &'a OperatingLoads,
    scale: &'a dyn Fn(f64) -> f64,
    fem: &BladeFem,
) -> LoadSet<'a> {
    LoadSet {
        name: format!(
            "J={} {}",
            p.j,
            if p.ice.is_some() { "ice" } else { "open water" }
        ),
        hydro: &p.tier1.pressure,
        strip_scale: p.ice.as_ref().map(|_| scale),
        contact: p
            .ice
            .as_ref()
            .map(|i| i.contact_pressure_on(fem))
            .unwrap_or_default(),
    }
}

fn solve_row(
    scenario: &Scenario,
    prop: &Propeller,
    p: &OperatingLoads,
    grid: [usize; 3],
    strips: usize,
    sigma_ref: f64,
) -> Result<(StudyRow, StrengthCase), BrashError> {
    let start = std::time::Instant::now();
    let fem = BladeFem::new(prop, grid, ElementOrder::Quadratic)?;
    let analysis = fem.analysis(elastic_material(scenario)?)?;
    let scale = |r: f64| p.ice.as_ref().map_or(1.0, |i| i.strip_scale(r));
    let set = load_set(p, &scale, &fem);
    let case = strength_case(
        &fem,
        &analysis,
        &set,
        Some(strips),
        scenario.operation.rps,
        sigma_ref,
    )?;
    let row = StudyRow {
        elements: fem.elements(),
        strips,
        max_von_mises_mpa: case.max_von_mises_mpa,
        change: f64::NAN,
        wall_time_s: start.elapsed().as_secs_f64(),
    };
    Ok((row, case))
}

fn with_changes(mut rows: Vec<StudyRow>) -> Vec<StudyRow> {
    for k in 1..rows.len() {
        rows[k].change = rows[k].max_von_mises_mpa / rows[k - 1].max_von_mises_mpa - 1.0;
    }
    rows
}

/// Runs the strip study and (if planned) the mesh study; writes `strip_study.json` and
/// `mesh_study.json`; returns their cases for the strength table.
pub fn run(
    scenario: &Scenario,
    plan: &Plan,
    prop: &Propeller,
    point: &OperatingLoads,
    sigma_ref: f64,
    folder: &RunFolder,
) -> Result<Vec<StrengthCase>, BrashError> {
    let grid = plan.resolution.fem_grid;
    let mut strip_rows = Vec::new();
    let mut cases = Vec::new();
    for strips in STRIP_COUNTS {
        let (row, mut case) = solve_row(scenario, prop, point, grid, strips, sigma_ref)?;
        case.case = format!("strip study: {}", case.case);
        strip_rows.push(row);
        cases.push(case);
    }
    folder.write_json("strip_study.json", &with_changes(strip_rows))?;
    if plan.resolution.mesh_study {
        let mut mesh_rows = Vec::new();
        for k in [0.5, 0.75, 1.0, 1.5] {
            let g = grid.map(|n| ((n as f64 * k).round() as usize).max(2));
            let g = [g[0], g[1], ((grid[2] as f64 * k).round() as usize).max(1)];
            mesh_rows.push(solve_row(scenario, prop, point, g, 3, sigma_ref)?.0);
        }
        folder.write_json("mesh_study.json", &with_changes(mesh_rows))?;
    }
    Ok(cases)
}
