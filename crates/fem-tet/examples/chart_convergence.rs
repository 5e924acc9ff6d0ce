//! Accuracy against cost of TET4 and TET10 on the peer cantilever (L = 1 m, 0.1 × 0.1 m,
//! NAB, 1 kN tip load): the bending stress σ_xx at the top fibre at x = 0.1 m against the
//! converged 3-D value, and the tip deflection, over mesh refinements, against the wall
//! time of assembly + factorisation + solve + recovery.
//!
//! Writes docs/fem_tet_convergence.svg and docs/fem_tet_convergence.csv:
//! `cargo run --release -p fem-tet --example chart_convergence`

use std::time::Instant;

use fem_tet::{Dirichlet, ElementOrder, Load, Material, StaticAnalysis, generate, probe};
use plotters::prelude::*;

/// Converged 3-D stress at the probe: CalculiX C3D10 at 198k DOF gives 5.419 MPa
/// (peers/RESULTS.md, case sq4); beam theory gives 5.400 MPa.
const SIGMA_REF: f64 = 5.419e6;

struct Point {
    order: &'static str,
    n: usize,
    dofs: usize,
    wall_s: f64,
    sigma: f64,
    stress_err: f64,
    tip_w: f64,
}

fn run(order: ElementOrder, n: usize) -> Point {
    let t0 = Instant::now();
    let mesh = generate::box_mesh([1.0, 0.1, 0.1], [10 * n, n, n], order).unwrap();
    let nab = Material::new(117.6e9, 0.34, 7600.0).unwrap();
    let analysis = StaticAnalysis::new(&mesh, nab, &[Dirichlet::fixed("x0")]).unwrap();
    let s = analysis
        .solve(&[Load::Traction {
            group: "x1".into(),
            traction: [0.0, 0.0, -1e5],
        }])
        .unwrap();
    let sigma = probe(&mesh, &s, [0.1, 0.05, 0.1]).unwrap().stress[0];
    let tip_w = -probe(&mesh, &s, [1.0, 0.05, 0.05]).unwrap().displacement[2];
    let wall_s = t0.elapsed().as_secs_f64();
    let name = if order == ElementOrder::Linear {
        "TET4"
    } else {
        "TET10"
    };
    Point {
        order: name,
        n,
        dofs: 3 * mesh.num_nodes(),
        wall_s,
        sigma,
        stress_err: ((sigma - SIGMA_REF) / SIGMA_REF).abs(),
        tip_w,
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut points = Vec::new();
    for n in [2, 4, 6, 8, 10] {
        points.push(run(ElementOrder::Linear, n));
    }
    for n in [1, 2, 3, 4, 6] {
        points.push(run(ElementOrder::Quadratic, n));
    }
    let docs = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs");
    std::fs::create_dir_all(&docs)?;
    let mut csv = String::from("element,n,dofs,wall_s,sigma_xx_pa,stress_rel_error,tip_w_m\n");
    for p in &points {
        csv.push_str(&format!(
            "{},{},{},{:.6},{:.6e},{:.6e},{:.6e}\n",
            p.order, p.n, p.dofs, p.wall_s, p.sigma, p.stress_err, p.tip_w
        ));
        println!(
            "{:5} n={:2} dofs={:7} wall={:8.3}s sigma={:.5e} err={:.3e} w={:.6e}",
            p.order, p.n, p.dofs, p.wall_s, p.sigma, p.stress_err, p.tip_w
        );
    }
    std::fs::write(docs.join("fem_tet_convergence.csv"), csv)?;
    let svg = docs.join("fem_tet_convergence.svg");
    let root = SVGBackend::new(&svg, (800, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let (tmin, tmax) = points.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| {
        (a.min(p.wall_s), b.max(p.wall_s))
    });
    let (emin, emax) = points.iter().fold((f64::INFINITY, 0.0f64), |(a, b), p| {
        (a.min(p.stress_err), b.max(p.stress_err))
    });
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Cantilever: root bending stress error vs wall time",
            ("sans-serif", 22),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(
            (tmin * 0.5..tmax * 2.0).log_scale(),
            (emin.max(1e-6) * 0.5..emax * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("wall time: assembly + factorisation + solve + recovery [s]")
        .y_desc("|sigma_xx - sigma_ref| / sigma_ref")
        .draw()?;
    for (name, color) in [("TET4", RED), ("TET10", BLUE)] {
        let series: Vec<(f64, f64)> = points
            .iter()
            .filter(|p| p.order == name)
            .map(|p| (p.wall_s, p.stress_err.max(1e-6)))
            .collect();
        chart
            .draw_series(LineSeries::new(series.clone(), color.stroke_width(2)))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
        chart.draw_series(series.iter().map(|&p| Circle::new(p, 4, color.filled())))?;
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    println!("wrote {}", svg.display());
    Ok(())
}
