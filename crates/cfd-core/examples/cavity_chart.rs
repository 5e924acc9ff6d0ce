//! Accuracy against cost: max centreline error vs Ghia et al. (1982) against wall time for
//! the lid-driven cavity over grids and convection schemes, with icoFoam's points
//! (shared/peers/RESULTS.md) for scale. Writes `docs/cfd-core-cavity-accuracy.{svg,csv}`.
//!
//! `cargo run --release -p cfd-core --example cavity_chart [-- --quick]`

use cfd_core::fv::cavity::{CavitySettings, ghia, run_cavity};
use cfd_core::{ConvectionScheme, Limiter};
use plotters::prelude::*;
use std::fmt::Write as _;

/// icoFoam on this machine, Re 100 to t = 20: (cells per side, wall s, max error).
const ICOFOAM: [(usize, f64, f64); 2] = [(64, 6.05, 0.0034), (128, 90.7, 0.0045)];

struct Series {
    name: String,
    re: u32,
    points: Vec<(usize, f64, f64, u64)>,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let quick = std::env::args().any(|a| a == "--quick");
    let schemes = [
        ("central", ConvectionScheme::Central),
        ("QUICK-limited", ConvectionScheme::Tvd(Limiter::Quick)),
        ("van Leer", ConvectionScheme::Tvd(Limiter::VanLeer)),
    ];
    let grids_100: &[usize] = if quick { &[16, 32] } else { &[16, 32, 64, 128] };
    let grids_1000: &[usize] = if quick { &[32] } else { &[32, 64, 128] };
    let mut series = Vec::new();
    for (re, grids) in [(100u32, grids_100), (1000, grids_1000)] {
        let reference = ghia(re)?;
        for (name, scheme) in schemes {
            if re == 1000 && name == "van Leer" {
                continue;
            }
            let mut s = Series {
                name: format!("Re {re}, {name}"),
                re,
                points: vec![],
            };
            for &n in grids {
                let mut cfg = CavitySettings::new(re as f64, n);
                cfg.convection = scheme;
                let r = run_cavity(&cfg)?;
                let e = r.max_error(&reference);
                eprintln!(
                    "{}: n {n}, {:.3} s, error {e:.4}, {} steps",
                    s.name, r.wall_time_s, r.steps
                );
                s.points.push((n, r.wall_time_s, e, r.steps));
            }
            series.push(s);
        }
    }
    let mut csv = String::from("series,re,n,wall_time_s,max_error,steps\n");
    for s in &series {
        for &(n, t, e, steps) in &s.points {
            writeln!(csv, "{},{},{n},{t:.4},{e:.5},{steps}", s.name, s.re)?;
        }
    }
    for (n, t, e) in ICOFOAM {
        writeln!(csv, "icoFoam (peer),100,{n},{t},{e},")?;
    }
    let docs = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs");
    std::fs::write(format!("{docs}/cfd-core-cavity-accuracy.csv"), &csv)?;
    draw(&series, &format!("{docs}/cfd-core-cavity-accuracy.svg"))?;
    println!("{csv}");
    Ok(())
}

fn draw(series: &[Series], path: &str) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (900, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let all = series
        .iter()
        .flat_map(|s| s.points.iter().map(|p| (p.1, p.2)));
    let (mut tmin, mut tmax, mut emin, mut emax) = (f64::MAX, 100.0f64, f64::MAX, 0.0f64);
    for (t, e) in all.chain(ICOFOAM.iter().map(|p| (p.1, p.2))) {
        tmin = tmin.min(t);
        tmax = tmax.max(t);
        emin = emin.min(e);
        emax = emax.max(e);
    }
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Lid-driven cavity: max centreline error vs Ghia et al. (1982) against wall time",
            ("sans-serif", 18),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(
            ((tmin * 0.5).max(1e-3)..tmax * 2.0).log_scale(),
            ((emin * 0.5).max(1e-4)..emax * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("wall time to steady state [s] (2 shared cores)")
        .y_desc("max |error| over the 34 Ghia points")
        .draw()?;
    let colours = [BLUE, RED, GREEN, MAGENTA, CYAN, BLACK];
    for (i, s) in series.iter().enumerate() {
        let c = colours[i % colours.len()];
        let pts: Vec<(f64, f64)> = s.points.iter().map(|p| (p.1, p.2)).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(2)))?
            .label(s.name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, c.filled())))?;
        chart.draw_series(s.points.iter().map(|p| {
            Text::new(
                format!("{}²", p.0),
                (p.1, p.2),
                ("sans-serif", 12).into_font(),
            )
        }))?;
    }
    let ico: Vec<(f64, f64)> = ICOFOAM.iter().map(|p| (p.1, p.2)).collect();
    chart
        .draw_series(
            ico.iter()
                .map(|&p| TriangleMarker::new(p, 7, BLACK.filled())),
        )?
        .label("icoFoam Re 100 (peer, t = 20)")
        .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, BLACK.filled()));
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE.mix(0.8))
        .draw()?;
    root.present()?;
    Ok(())
}
