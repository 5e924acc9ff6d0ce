//! Accuracy against cost of the UR I3 FEM check (`brash::rules::load_cases`): the seed's
//! surrogate at full scale (D 3.19 m, PC5, open FP, 2.63 rps, NAB) on mapped,
//! straight-sided TET10 blades from 8×6×1 to 40×32×6. Each grid's whole-blade peak of the governing case and largest
//! root-area (r/R < 0.5) peak, against those of the finest grid, over the wall time of the
//! check (mesh, factorisation, five cases). The finest grid is the reference, so its own
//! point is left out; the chart shows which of the two converges.
//!
//! Run: `cargo run --release --example uri3_mesh_chart` (writes
//! `docs/uri3-fem-mesh-cost.{csv,svg}`).
use brash::report::{PlotLabels, RunFolder, Series};
use brash::rules::{self, FemBlade, RuleCases};
use fem_tet::{ElementOrder, Material};
use std::time::Instant;
use uri3_rules::{Edition, IceClass, IceLoads, PropellerData};

const GRIDS: [[usize; 3]; 6] = [
    [8, 6, 1],
    [12, 10, 2],
    [18, 15, 3],
    [24, 20, 4],
    [30, 24, 5],
    [40, 32, 6],
];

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
    let mut runs: Vec<([usize; 3], f64, RuleCases)> = Vec::new();
    for grid in GRIDS {
        let fem = FemBlade {
            elastic: Material::new(117.6e9, 0.34, 7600.0)?,
            grid,
            order: ElementOrder::Quadratic,
        };
        let start = Instant::now();
        let cases = rules::load_cases(&blade, &loads, sigma_ref, &fem, None)?;
        let seconds = start.elapsed().as_secs_f64();
        eprintln!("{grid:?}: {seconds:.2} s");
        runs.push((grid, seconds, cases));
    }
    let peak = RuleCases::peak_von_mises_mpa;
    let root = RuleCases::root_area_peak_mpa;
    let (_, _, finest) = runs.last().ok_or("no grid")?;
    let (peak_ref, root_ref) = (peak(finest), root(finest));
    let mut rows = Vec::new();
    for (grid, seconds, cases) in &runs {
        let cells = (grid[0] * grid[1] * grid[2]) as f64;
        rows.push(vec![
            cells,
            *seconds,
            peak(cases),
            root(cases),
            (peak(cases) / peak_ref - 1.0).abs(),
            (root(cases) / root_ref - 1.0).abs(),
        ]);
        println!(
            "{grid:?}: {seconds:.2} s, peak {:.0} MPa, root area {:.0} MPa",
            peak(cases),
            root(cases)
        );
    }
    let folder = RunFolder::create(std::path::Path::new("docs"))?;
    folder.write_csv(
        "uri3-fem-mesh-cost.csv",
        &[
            "cells",
            "wall_time_s",
            "peak_mpa",
            "root_area_peak_mpa",
            "peak_change_vs_finest",
            "root_area_change_vs_finest",
        ],
        &rows,
    )?;
    let coarser = &rows[..rows.len() - 1];
    let series = [
        Series::line(
            "whole-blade peak",
            coarser.iter().map(|r| (r[1], r[4])).collect(),
        ),
        Series::line(
            "root-area peak",
            coarser.iter().map(|r| (r[1], r[5])).collect(),
        ),
    ];
    folder.line_plot(
        "uri3-fem-mesh-cost.svg",
        &PlotLabels {
            title: "UR I3 FEM check: change against the 30x24x5 blade over wall time",
            x: "wall time of the check (s)",
            y: "|stress / finest - 1|",
        },
        &series,
    )?;
    Ok(())
}
