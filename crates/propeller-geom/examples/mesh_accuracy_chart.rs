//! Accuracy against cost of the blade meshes: relative volume error (against the
//! quadrature of the section areas to the tip cut) versus wall time of mesh generation,
//! for the surface triangulation, TET4, the default straight-sided TET10 (TET4's
//! geometry) and the curved TET10 of `blade_solid_mesh_with_ratio` at
//! `MIN_JACOBIAN_RATIO`. Writes
//! `docs/propeller-geom-accuracy.svg` and `.csv`.
//!
//! `cargo run --release -p propeller-geom --example mesh_accuracy_chart`

use plotters::prelude::*;
use propeller_geom::mesh::TIP_CUT_R_OVER_R;
use propeller_geom::{
    MIN_JACOBIAN_RATIO, Propeller, SolidMeshOptions, SurfaceMeshOptions, TetOrder,
};
use std::time::Instant;

/// Blade volume from the hub to `tip` by Simpson's rule on 2000 intervals.
fn reference_volume(p: &Propeller, tip: f64) -> f64 {
    let n = 2000;
    let (a, h) = (p.hub_ratio(), (tip - p.hub_ratio()) / n as f64);
    let f = |x: f64| p.section_properties(x).area_m2;
    let mut s = f(a) + f(tip);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h);
    }
    s * h / 3.0 * p.radius()
}

/// Best of three wall times in seconds, and the last result.
fn timed<T>(mut f: impl FnMut() -> T) -> (f64, T) {
    let mut best = f64::INFINITY;
    let mut out = f();
    for _ in 0..3 {
        let t = Instant::now();
        out = f();
        best = best.min(t.elapsed().as_secs_f64());
    }
    (best, out)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let p = Propeller::wageningen_b(4, 0.60, 0.80, 0.22)?;
    let v_ref = reference_volume(&p, TIP_CUT_R_OVER_R);
    let mut rows: Vec<(String, usize, f64, f64)> = Vec::new();
    for n in [4, 8, 16, 32, 64, 128] {
        let o = SurfaceMeshOptions {
            span: n,
            chord: n,
            edge: 1,
        };
        let (t, m) = timed(|| p.blade_surface_mesh(&o).unwrap());
        rows.push((
            "surface".into(),
            m.triangles.len(),
            t,
            (m.volume() / v_ref - 1.0).abs(),
        ));
    }
    let solids = [
        (TetOrder::Linear, "TET4", 1.0),
        (TetOrder::Quadratic, "TET10 straight", 1.0),
        (TetOrder::Quadratic, "TET10 curved", MIN_JACOBIAN_RATIO),
    ];
    for (order, name, ratio) in solids {
        for n in [2, 4, 8, 16, 32] {
            let o = SolidMeshOptions {
                span: n,
                chord: 2 * n,
                thickness: (n / 4).max(1),
                order,
            };
            let (t, m) = timed(|| p.blade_solid_mesh_with_ratio(&o, ratio).unwrap());
            rows.push((
                name.into(),
                m.tets.len(),
                t,
                (m.volume() / v_ref - 1.0).abs(),
            ));
        }
    }
    let docs = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs");
    std::fs::create_dir_all(&docs)?;
    let mut csv = String::from(
        "# B4-60 P/D 0.80 D 0.22 m blade volume error vs mesh generation time (release)\nmethod,elements,seconds,relative_volume_error\n",
    );
    for (m, e, t, err) in &rows {
        csv.push_str(&format!("{m},{e},{t:.6e},{err:.6e}\n"));
    }
    std::fs::write(docs.join("propeller-geom-accuracy.csv"), csv)?;
    let svg = docs.join("propeller-geom-accuracy.svg");
    let root = SVGBackend::new(&svg, (720, 480)).into_drawing_area();
    root.fill(&WHITE)?;
    let (tmin, tmax) = rows
        .iter()
        .fold((f64::MAX, 0.0f64), |a, r| (a.0.min(r.2), a.1.max(r.2)));
    let (emin, emax) = rows
        .iter()
        .fold((f64::MAX, 0.0f64), |a, r| (a.0.min(r.3), a.1.max(r.3)));
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Blade volume error vs meshing time (B4-60)",
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(
            (tmin * 0.5..tmax * 2.0).log_scale(),
            (emin * 0.5..emax * 2.0).log_scale(),
        )?;
    chart
        .configure_mesh()
        .x_desc("wall time [s]")
        .y_desc("|V / V_ref - 1|")
        .draw()?;
    let series = [
        ("surface", BLUE),
        ("TET4", RED),
        ("TET10 straight", MAGENTA),
        ("TET10 curved", GREEN),
    ];
    for (name, colour) in series {
        let pts: Vec<(f64, f64)> = rows
            .iter()
            .filter(|r| r.0 == name)
            .map(|r| (r.2, r.3))
            .collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), colour))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        chart.draw_series(pts.into_iter().map(|p| Circle::new(p, 3, colour.filled())))?;
    }
    chart
        .configure_series_labels()
        .border_style(BLACK)
        .background_style(WHITE)
        .draw()?;
    root.present()?;
    for r in &rows {
        println!(
            "{:8} {:7} elements {:.3e} s error {:.3e}",
            r.0, r.1, r.2, r.3
        );
    }
    Ok(())
}
