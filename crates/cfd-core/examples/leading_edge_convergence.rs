//! Tier 1's leading-edge suction against the chordwise lattice count and its wall time: the
//! seed surrogate at bollard (J = 0, 10 rps), 12 strips, back pressure at 0.9 R.
//!
//! Three readings per lattice: the nose (chord fraction 0) with Lighthill's correction, the
//! pressure at 1 % of the chord, and what the table gave at the edge before the correction,
//! the first control point's pressure held to the edge. Writes
//! docs/tier1-leading-edge-cost.{csv,svg}.
//!
//! `cargo run --release -p cfd-core --example leading_edge_convergence`

use std::fmt::Write as _;
use std::time::Instant;

use cfd_core::potential::{BladeDescription, Conditions, Side, vlm};
use plotters::prelude::*;

type Res<T> = Result<T, Box<dyn std::error::Error>>;

/// Strip radius and chordwise counts of the study.
const RADIUS: f64 = 0.9;
const CHORDWISE: [usize; 9] = [6, 8, 10, 12, 16, 20, 24, 32, 40];

/// One lattice's readings: chordwise count, wall time (s), nose, 1 % chord and first
/// control point's back pressure (kPa).
struct Row {
    n: usize,
    wall_s: f64,
    nose: f64,
    one_percent: f64,
    first_control: f64,
}

fn main() -> Res<()> {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");
    let prop = propeller_geom::Propeller::from_file(format!(
        "{root}/data/propellers/p1489r-surrogate.toml"
    ))?;
    let blade = BladeDescription::from_propeller(&prop)?;
    let cond = Conditions::new(0.0, 10.0)?;
    let mut rows = Vec::new();
    for n in CHORDWISE {
        let settings = vlm::VlmSettings::with_panels(12, n);
        let start = Instant::now();
        let r = vlm::solve(&blade, &cond, &settings)?;
        let wall_s = start.elapsed().as_secs_f64();
        let p = &r.pressure;
        let first = p.chord_fractions[p.chord_fractions.len() - n];
        rows.push(Row {
            n,
            wall_s,
            nose: p.at(RADIUS, 0.0, Side::Back) / 1e3,
            one_percent: p.at(RADIUS, 0.01, Side::Back) / 1e3,
            first_control: p.at(RADIUS, first, Side::Back) / 1e3,
        });
    }
    let mut csv = String::from("chordwise,wall_s,nose_kpa,one_percent_kpa,first_control_kpa\n");
    for r in &rows {
        writeln!(
            csv,
            "{},{:.4},{:.2},{:.2},{:.2}",
            r.n, r.wall_s, r.nose, r.one_percent, r.first_control
        )?;
        println!(
            "N {:2}: {:7.3} s  nose {:8.1} kPa  1 % chord {:7.1} kPa  first control point {:7.1} kPa",
            r.n, r.wall_s, r.nose, r.one_percent, r.first_control
        );
    }
    std::fs::write(format!("{root}/docs/tier1-leading-edge-cost.csv"), csv)?;
    draw(&rows, &format!("{root}/docs/tier1-leading-edge-cost.svg"))
}

/// A chart series: its label, colour and the reading it plots.
type Series = (&'static str, RGBColor, fn(&Row) -> f64);

fn draw(rows: &[Row], path: &str) -> Res<()> {
    let area = SVGBackend::new(path, (760, 500)).into_drawing_area();
    area.fill(&WHITE)?;
    let tmin = rows.iter().map(|r| r.wall_s).fold(f64::INFINITY, f64::min) * 0.7;
    let tmax = rows.iter().map(|r| r.wall_s).fold(0.0, f64::max) * 1.5;
    let pmax = rows.iter().map(|r| -r.nose).fold(0.0, f64::max) * 1.15;
    let mut chart = ChartBuilder::on(&area)
        .caption(
            "Tier 1 leading-edge suction at 0.9 R, bollard, seed surrogate (12 strips)",
            ("sans-serif", 17),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d((tmin..tmax).log_scale(), 0.0..pmax)?;
    chart
        .configure_mesh()
        .x_desc("tier-1 wall time (s), chordwise elements 6 to 40")
        .x_label_formatter(&|t| format!("{t:.2}"))
        .y_desc("suction on the back, -(p - p_inf) (kPa)")
        .draw()?;
    let series: [Series; 3] = [
        ("nose, Lighthill-corrected", BLUE, |r| -r.nose),
        ("1 % of the chord", GREEN, |r| -r.one_percent),
        ("first control point (the edge before)", RED, |r| {
            -r.first_control
        }),
    ];
    for (label, color, value) in series {
        let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.wall_s, value(r))).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 4, color.filled())))?;
    }
    // The vapour pressure at one diameter's depth under the atmosphere, which the facade
    // floors the pressure at (20 C water).
    let floor =
        -cfd_core::potential::cavitation_floor(101_325.0, 2339.0, 1000.0, 9.81, 0.22)? / 1e3;
    let grey = RGBColor(90, 90, 90);
    chart
        .draw_series(LineSeries::new(
            [(tmin, floor), (tmax, floor)],
            grey.stroke_width(1),
        ))?
        .label("cavitation floor at 1 D depth")
        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], grey));
    for r in rows {
        chart.draw_series(std::iter::once(Text::new(
            format!("{}", r.n),
            (r.wall_s, -r.nose),
            ("sans-serif", 12),
        )))?;
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperLeft)
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()?;
    area.present()?;
    Ok(())
}
