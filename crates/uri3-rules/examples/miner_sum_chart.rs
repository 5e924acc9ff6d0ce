//! Accuracy against cost of the Miner sum of the UR I3 Weibull ice-load spectrum
//! (UR I3 2007, I3.4.3 and I3.6.4): the crate's incomplete-gamma series against composite
//! trapezoid and Simpson quadrature of the untransformed damage integral
//! S = m \int_0^1 x^(m-1) N(x) dx - 1, for an open propeller (k = 0.75), N_ice = 2.893e7
//! (PC5, n 2.63 rps) and S-N slope m = 10.
//!
//! Reference: Simpson's rule on the smooth substituted integral (u = x^k) with 2^22 panels.
//! Writes docs/uri3-miner-sum-cost.svg and docs/uri3-miner-sum-cost.csv at the workspace
//! root. Run: `cargo run --release -p uri3-rules --example miner_sum_chart`.
use plotters::prelude::*;
use std::hint::black_box;
use std::time::Instant;
use uri3_rules::{Arrangement, Edition, WeibullSpectrum};

const M: f64 = 10.0;
const N_ICE: f64 = 2.893e7;

/// Composite Simpson (or trapezoid) of `f` on [0, 1] with `panels` intervals.
fn quadrature(f: impl Fn(f64) -> f64, panels: usize, simpson: bool) -> f64 {
    let h = 1.0 / panels as f64;
    let inner: f64 = (1..panels)
        .map(|i| {
            let w = if !simpson {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * f(i as f64 * h)
        })
        .sum();
    let ends = f(0.0) + f(1.0);
    if simpson {
        (ends + inner) * h / 3.0
    } else {
        (0.5 * ends + inner) * h
    }
}

/// The damage integral in x (kinked at 0 for k < 1).
fn original(w: &WeibullSpectrum, panels: usize, simpson: bool) -> f64 {
    quadrature(
        |x| M * x.powf(M - 1.0) * w.cycles_exceeding(x),
        panels,
        simpson,
    ) - 1.0
}

/// The same integral in u = x^k: (m/k) u^(m/k - 1) N_ice e^(-u ln N_ice), smooth on [0, 1].
fn substituted(w: &WeibullSpectrum, panels: usize) -> f64 {
    let a = M / w.k;
    let ln_n = w.n_ice.ln();
    quadrature(
        |u| a * u.powf(a - 1.0) * (ln_n * (1.0 - u)).exp(),
        panels,
        true,
    ) - 1.0
}

/// Mean wall time of `f` in seconds, repeated for at least 20 ms.
fn time(mut f: impl FnMut() -> f64) -> f64 {
    let start = Instant::now();
    let mut reps = 0u32;
    while start.elapsed().as_secs_f64() < 0.02 || reps < 3 {
        black_box(f());
        reps += 1;
    }
    start.elapsed().as_secs_f64() / f64::from(reps)
}

type Curve = (&'static str, Vec<(f64, f64, usize)>);

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let w = WeibullSpectrum::new(Edition::Ur2007Corr1, Arrangement::Open, N_ICE)?;
    let reference = substituted(&w, 1 << 22);
    let err = |v: f64| ((v - reference).abs() / reference).max(1e-16);
    let mut curves: Vec<Curve> = Vec::new();
    let series = w.miner_sum(M)?;
    curves.push((
        "series (crate)",
        vec![(time(|| w.miner_sum(M).unwrap_or(f64::NAN)), err(series), 0)],
    ));
    for (name, simpson) in [("trapezoid in x", false), ("Simpson in x", true)] {
        let points = (4..=16)
            .step_by(2)
            .map(|p| {
                let panels = 1usize << p;
                let value = original(&w, panels, simpson);
                (time(|| original(&w, panels, simpson)), err(value), panels)
            })
            .collect();
        curves.push((name, points));
    }
    let docs = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs");
    std::fs::create_dir_all(docs)?;
    let mut csv = String::from(
        "# Miner sum of the UR I3 Weibull spectrum (k 0.75, N_ice 2.893e7, m 10): relative error \
         against Simpson on the substituted integral with 2^22 panels, and mean wall time.\n\
         method,panels,wall_time_s,relative_error\n",
    );
    for (name, points) in &curves {
        for (t, e, panels) in points {
            csv.push_str(&format!("{name},{panels},{t:.6e},{e:.6e}\n"));
        }
    }
    std::fs::write(format!("{docs}/uri3-miner-sum-cost.csv"), &csv)?;
    print!("{csv}");

    let svg = format!("{docs}/uri3-miner-sum-cost.svg");
    let root = SVGBackend::new(&svg, (800, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let all = curves.iter().flat_map(|(_, p)| p.iter());
    let (tmin, tmax) = all
        .clone()
        .fold((f64::MAX, 0.0_f64), |(a, b), p| (a.min(p.0), b.max(p.0)));
    let (emin, emax) = all.fold((f64::MAX, 0.0_f64), |(a, b), p| (a.min(p.1), b.max(p.1)));
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "UR I3 Weibull spectrum, Miner sum: error vs wall time",
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (tmin * 0.5..tmax * 2.0).log_scale(),
            (emin * 0.5..emax * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("wall time per evaluation [s]")
        .y_desc("relative error")
        .x_label_formatter(&|v| format!("{v:.0e}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .draw()?;
    for ((name, points), color) in curves.iter().zip([RED, BLUE, GREEN]) {
        let xy: Vec<(f64, f64)> = points.iter().map(|p| (p.0, p.1)).collect();
        chart
            .draw_series(LineSeries::new(xy.clone(), color.stroke_width(2)))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        chart.draw_series(xy.iter().map(|&p| Circle::new(p, 4, color.filled())))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    println!("wrote {svg}");
    Ok(())
}
