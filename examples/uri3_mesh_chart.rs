//! Accuracy against cost of the UR I3 FEM check (`brash::rules::load_cases`): the seed's
//! surrogate at full scale (D 3.19 m, PC5, open FP, 2.63 rps, NAB) on mapped,
//! straight-sided TET10 blades. Three families of grids: the cells scaled alike along
//! every axis (8×6×1 to 40×32×6), and the same chord and thickness counts with two and
//! three times the span cells. Each grid's whole-blade peak of the governing case and
//! largest root-area (r/R < 0.5) peak, against those of a reference blade of 96×40×4
//! (within 0.4 % and 1.4 % of 144×30×4 and 96×30×6), over the wall time of the check (mesh,
//! factorisation, five cases).
//!
//! Run: `cargo run --release --example uri3_mesh_chart` (writes
//! `docs/uri3-fem-mesh-cost.{csv,svg}`).
use brash::report::{PlotLabels, RunFolder, Series};
use brash::rules::{self, FemBlade, RuleCases};
use fem_tet::{ElementOrder, Material};
use std::time::Instant;
use uri3_rules::{Edition, IceClass, IceLoads, PropellerData};

/// The isotropic family; the others multiply its span counts.
const GRIDS: [[usize; 3]; 6] = [
    [8, 6, 1],
    [12, 10, 2],
    [18, 15, 3],
    [24, 20, 4],
    [30, 24, 5],
    [40, 32, 6],
];

/// Span-count factors of the families, and how many of [`GRIDS`] each runs (the span-heavy
/// ones stop before the reference's span count).
const FAMILIES: [(usize, usize); 3] = [(1, 6), (2, 4), (3, 4)];

/// The reference blade.
const REFERENCE: [usize; 3] = [96, 40, 4];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = propeller_geom::Propeller::from_spec("data/propellers/p1489r-surrogate.toml")?;
    let blade = rules::scaled(&model, 3.19)?;
    let data = PropellerData::new(
        IceClass::PC5,
        3.19,
        blade.hub_ratio(),
        blade.expanded_area_ratio(),
        blade.blades() as u32,
        2.63,
    )?;
    let loads = IceLoads::compute(&data, Edition::Ur2007Corr1)?;
    let sigma_ref = uri3_rules::Material::from_library("nab")?.sigma_ref_mpa(Edition::Ur2007Corr1);
    let check = |grid: [usize; 3]| -> Result<(f64, RuleCases), Box<dyn std::error::Error>> {
        let fem = FemBlade {
            elastic: Material::new(117.6e9, 0.34, 7600.0)?,
            grid,
            order: ElementOrder::Quadratic,
        };
        let start = Instant::now();
        let cases = rules::load_cases(&blade, &loads, sigma_ref, &fem, None)?;
        let seconds = start.elapsed().as_secs_f64();
        eprintln!("{grid:?}: {seconds:.2} s");
        Ok((seconds, cases))
    };
    let peak = RuleCases::peak_von_mises_mpa;
    let root = RuleCases::root_area_peak_mpa;
    let (_, reference) = check(REFERENCE)?;
    let (peak_ref, root_ref) = (peak(&reference), root(&reference));
    println!("reference {REFERENCE:?}: peak {peak_ref:.0} MPa, root area {root_ref:.0} MPa");
    let mut rows = Vec::new();
    let mut series = Vec::new();
    for (factor, count) in FAMILIES {
        let mut points = [Vec::new(), Vec::new()];
        for base in &GRIDS[..count] {
            let grid = [factor * base[0], base[1], base[2]];
            let (seconds, cases) = check(grid)?;
            let (p, r) = (peak(&cases), root(&cases));
            let errors = [(p / peak_ref - 1.0).abs(), (r / root_ref - 1.0).abs()];
            println!(
                "{grid:?}: {seconds:.2} s, peak {p:.0} MPa ({:+.1} %), root area {r:.0} MPa ({:+.1} %)",
                100.0 * (p / peak_ref - 1.0),
                100.0 * (r / root_ref - 1.0)
            );
            for (list, e) in points.iter_mut().zip(errors) {
                list.push((seconds.log10(), e));
            }
            let cells = (grid[0] * grid[1] * grid[2]) as f64;
            rows.push(vec![
                factor as f64,
                grid[0] as f64,
                grid[1] as f64,
                grid[2] as f64,
                cells,
                seconds,
                p,
                r,
                errors[0],
                errors[1],
            ]);
        }
        let span = if factor == 1 {
            "cells alike".to_string()
        } else {
            format!("{factor}x the span cells")
        };
        let [whole, root_area] = points;
        series.push(Series::line(format!("whole-blade peak, {span}"), whole));
        series.push(Series::line(format!("root-area peak, {span}"), root_area));
    }
    let folder = RunFolder::create(std::path::Path::new("docs"))?;
    folder.write_csv(
        "uri3-fem-mesh-cost.csv",
        &[
            "span_factor",
            "span",
            "chord",
            "thickness",
            "cells",
            "wall_time_s",
            "peak_mpa",
            "root_area_peak_mpa",
            "peak_change_vs_reference",
            "root_area_change_vs_reference",
        ],
        &rows,
    )?;
    folder.line_plot(
        "uri3-fem-mesh-cost.svg",
        &PlotLabels {
            title: "UR I3 FEM check: error against the 96x40x4 blade over wall time",
            x: "log10 of the wall time of the check (s)",
            y: "|stress / reference - 1|",
        },
        &series,
    )?;
    Ok(())
}
