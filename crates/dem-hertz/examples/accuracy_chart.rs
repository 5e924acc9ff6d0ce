//! Accuracy against cost of the DEM contact integration: peak-force and restitution errors of
//! an ice sphere (R = 2.5 mm, seed Table 4) hitting a rigid wall at 5 m/s, against the time
//! step as a fraction of the Hertz contact time and against the wall time per impact, for the
//! three damping treatments. Writes docs/dem_accuracy_vs_cost.svg and .csv.
//!
//! `cargo run --release -p dem-hertz --example accuracy_chart`

use dem_hertz::impact::{ImpactCase, ImpactOutcome, run_impact};
use dem_hertz::{ContactParams, DampingModel, Material};
use plotters::prelude::*;
use std::io::Write;
use std::time::Instant;

struct Curve {
    name: &'static str,
    damping: DampingModel,
    restitution: f64,
    /// What the error is measured against.
    reference: fn(&ImpactCase, &ImpactOutcome) -> (f64, f64),
}

const STEPS_PER_CONTACT: [f64; 8] = [4.0, 8.0, 16.0, 32.0, 64.0, 128.0, 256.0, 512.0];

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let curves = [
        Curve {
            name: "peak force, e = 1 (vs Hertz)",
            damping: DampingModel::TensileAllowed,
            restitution: 1.0,
            reference: |case, out| (out.max_force_n, case.hertz().max_force),
        },
        Curve {
            name: "restitution, tensile allowed (default), e = 0.6",
            damping: DampingModel::TensileAllowed,
            restitution: 0.6,
            reference: |_, out| (out.restitution_normal, 0.6),
        },
        Curve {
            name: "restitution, Thornton clipped, e = 0.6",
            damping: DampingModel::ThorntonClipped,
            restitution: 0.6,
            reference: |_, out| (out.restitution_normal, 0.6),
        },
        Curve {
            name: "restitution, clipped, e = 0.6 (vs its limit 0.6323)",
            damping: DampingModel::Clipped,
            restitution: 0.6,
            reference: |_, out| (out.restitution_normal, 0.6323),
        },
    ];
    let mut rows = Vec::new();
    for (c, curve) in curves.iter().enumerate() {
        for &n in &STEPS_PER_CONTACT {
            let case = ImpactCase {
                damping: curve.damping,
                steps_per_contact: n,
                ..ImpactCase::on_wall(
                    2.5e-3,
                    Material::seed_ice(),
                    5.0,
                    ContactParams::new(0.0, curve.restitution, curve.restitution, 0.0)?,
                )
            };
            let (out, seconds) = timed(&case)?;
            let (got, expected) = (curve.reference)(&case, &out);
            let error = ((got - expected) / expected).abs().max(1e-9);
            rows.push((c, 1.0 / n, seconds, error));
        }
    }
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs");
    std::fs::create_dir_all(&dir)?;
    write_csv(&dir.join("dem_accuracy_vs_cost.csv"), &curves, &rows)?;
    plot(&dir.join("dem_accuracy_vs_cost.svg"), &curves, &rows)?;
    println!("wrote {}", dir.join("dem_accuracy_vs_cost.svg").display());
    Ok(())
}

/// Runs a case repeatedly for at least 20 ms and returns the outcome and seconds per run.
fn timed(case: &ImpactCase) -> Result<(ImpactOutcome, f64), dem_hertz::DemError> {
    let start = Instant::now();
    let mut runs = 0;
    let mut out = run_impact(case)?;
    runs += 1;
    while start.elapsed().as_secs_f64() < 0.02 {
        out = run_impact(case)?;
        runs += 1;
    }
    Ok((out, start.elapsed().as_secs_f64() / runs as f64))
}

fn write_csv(
    path: &std::path::Path,
    curves: &[Curve],
    rows: &[(usize, f64, f64, f64)],
) -> std::io::Result<()> {
    let mut f = std::fs::File::create(path)?;
    writeln!(
        f,
        "# dem-hertz: ice sphere R = 2.5 mm on a rigid wall at 5 m/s; dt as a fraction of the Hertz contact time"
    )?;
    writeln!(
        f,
        "# regenerate: cargo run --release -p dem-hertz --example accuracy_chart"
    )?;
    writeln!(f, "curve,dt_over_tc,wall_time_s,relative_error")?;
    for &(c, x, t, e) in rows {
        writeln!(f, "\"{}\",{x:e},{t:e},{e:e}", curves[c].name)?;
    }
    Ok(())
}

fn plot(
    path: &std::path::Path,
    curves: &[Curve],
    rows: &[(usize, f64, f64, f64)],
) -> Result<(), Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, (1200, 520)).into_drawing_area();
    root.fill(&WHITE)?;
    let (left, right) = root.split_horizontally(600);
    let colors = [RED, BLUE, GREEN, MAGENTA];
    let t_min = rows.iter().map(|r| r.2).fold(f64::INFINITY, f64::min) * 0.5;
    let t_max = rows.iter().map(|r| r.2).fold(0.0, f64::max) * 2.0;
    // The critical step of this case: 0.2 x Rayleigh time over the contact time.
    let tc = ImpactCase::on_wall(
        2.5e-3,
        Material::seed_ice(),
        5.0,
        ContactParams::SEED_PARTICLE_WALL,
    )
    .hertz()
    .contact_time;
    let critical = 0.2 * Material::seed_ice().rayleigh_time(2.5e-3) / tc;
    for (area, by_time) in [(left, false), (right, true)] {
        let (x0, x1, label) = if by_time {
            (t_min, t_max, "wall time per impact [s]")
        } else {
            (1.0 / 1024.0, 0.5, "dt / Hertz contact time")
        };
        let title = if by_time {
            "error vs cost"
        } else {
            "error vs time step (dashed: critical dt)"
        };
        let mut chart = ChartBuilder::on(&area)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d((x0..x1).log_scale(), (1e-7..1.0f64).log_scale())?;
        chart
            .configure_mesh()
            .x_desc(label)
            .y_desc("relative error")
            .draw()?;
        for (c, curve) in curves.iter().enumerate() {
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.0 == c)
                .map(|r| (if by_time { r.2 } else { r.1 }, r.3))
                .collect();
            let color = colors[c % colors.len()];
            let series = chart.draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))?;
            if !by_time {
                series
                    .label(curve.name)
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], color));
            }
            chart.draw_series(pts.iter().map(|&p| Circle::new(p, 3, color.filled())))?;
        }
        if !by_time {
            chart.draw_series(DashedLineSeries::new(
                [(critical, 1e-7), (critical, 1.0)],
                6,
                4,
                BLACK.into(),
            ))?;
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::LowerRight)
                .border_style(BLACK)
                .background_style(WHITE.mix(0.8))
                .draw()?;
        }
    }
    root.present()?;
    Ok(())
}
