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
    /// Strips of the load; `None` for the full field.
    pub strips: Option<usize>,
    /// Maximum von Mises stress, MPa.
    pub max_von_mises_mpa: f64,
    /// Change against the previous row of the same load (strips or full field), relative.
    pub change: f64,
    /// Wall time of the mesh, factorisation and solve, s.
    pub wall_time_s: f64,
}

fn load_set<'a>(
    scenario: &Scenario,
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
            .map(|i| i.contact_pressure_on(fem, scenario.contact_footprint_radius()))
            .unwrap_or_default(),
    }
}

/// Solves the point's load on one mesh for each strip choice (`None`: the full field), on
/// one factorisation.
fn solve_rows(
    scenario: &Scenario,
    prop: &Propeller,
    p: &OperatingLoads,
    grid: [usize; 3],
    strip_choices: &[Option<usize>],
    sigma_ref: f64,
) -> Result<Vec<(StudyRow, StrengthCase)>, BrashError> {
    let start = std::time::Instant::now();
    let fem = BladeFem::new(prop, grid, ElementOrder::Quadratic)?;
    let analysis = fem.analysis(elastic_material(scenario)?)?;
    let scale = |r: f64| p.ice.as_ref().map_or(1.0, |i| i.strip_scale(r));
    let set = load_set(scenario, p, &scale, &fem);
    strip_choices
        .iter()
        .map(|&strips| {
            let case = strength_case(
                &fem,
                &analysis,
                &set,
                strips,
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
        })
        .collect()
}

/// Fills each row's change against the previous row of the same load.
fn with_changes(mut rows: Vec<StudyRow>) -> Vec<StudyRow> {
    for k in 1..rows.len() {
        if let Some(prev) = (0..k).rev().find(|&i| rows[i].strips == rows[k].strips) {
            rows[k].change = rows[k].max_von_mises_mpa / rows[prev].max_von_mises_mpa - 1.0;
        }
    }
    rows
}

/// Mesh scales of the mesh study, against the planned FEM grid.
pub const MESH_SCALES: [f64; 4] = [0.5, 0.75, 1.0, 1.5];

/// The mesh study's finest scale, the largest of [`MESH_SCALES`]: the scenario's grid
/// limits keep a grid this much finer within the mesher's.
pub fn finest_mesh_scale() -> f64 {
    MESH_SCALES.iter().copied().fold(1.0, f64::max)
}

/// `grid` (span × chord × thickness) with every count scaled by `k` and rounded, at least
/// 2 along the span and chord and 1 through the thickness.
pub fn scaled_grid(grid: [usize; 3], k: f64) -> [usize; 3] {
    let scaled = |n: usize, min: usize| ((n as f64 * k).round() as usize).max(min);
    [scaled(grid[0], 2), scaled(grid[1], 2), scaled(grid[2], 1)]
}

/// Runs the strip study and (if planned) the mesh study; writes `strip_study.json` and
/// `mesh_study.json`; returns their cases for the strength table. The mesh study solves
/// the seed's 3 strips and, when `fem.full_field` is set, the full field on every mesh.
pub fn run(
    scenario: &Scenario,
    plan: &Plan,
    prop: &Propeller,
    point: &OperatingLoads,
    sigma_ref: f64,
    folder: &RunFolder,
) -> Result<Vec<StrengthCase>, BrashError> {
    let grid = plan.resolution.fem_grid;
    let choices: Vec<Option<usize>> = STRIP_COUNTS.iter().map(|&n| Some(n)).collect();
    let (strip_rows, mut cases): (Vec<_>, Vec<_>) =
        solve_rows(scenario, prop, point, grid, &choices, sigma_ref)?
            .into_iter()
            .map(|(row, mut case)| {
                case.case = format!("strip study: {}", case.case);
                (row, case)
            })
            .unzip();
    folder.write_json("strip_study.json", &with_changes(strip_rows))?;
    if plan.resolution.mesh_study {
        let mut choices = vec![Some(3)];
        if scenario.fem.full_field {
            choices.push(None);
        }
        let mut mesh_rows = Vec::new();
        for k in MESH_SCALES {
            let g = scaled_grid(grid, k);
            for (row, mut case) in solve_rows(scenario, prop, point, g, &choices, sigma_ref)? {
                case.case = format!("mesh study, {} elements: {}", row.elements, case.case);
                mesh_rows.push(row);
                cases.push(case);
            }
        }
        folder.write_json("mesh_study.json", &with_changes(mesh_rows))?;
    }
    Ok(cases)
}
