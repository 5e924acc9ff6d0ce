//! Corner-to-centre Jacobian ratio of the TET10 solid mesh of the B4-60 blade
//! (D = 0.22 m) on several grids, with only inverted elements removed (bound 0) and with
//! the default bound [`propeller_geom::MIN_JACOBIAN_RATIO`]: the smallest ratio, the share
//! of midside nodes moved towards their straight edge midpoints, and the volume error
//! against the section-area quadrature, beside TET4's.
//!
//! `cargo run --release -p propeller-geom --example jacobian_ratio`

use propeller_geom::mesh::TIP_CUT_R_OVER_R;
use propeller_geom::{MIN_JACOBIAN_RATIO, Propeller, SolidMeshOptions, TetOrder};

/// Blade volume from the hub to r/R = `tip`, Simpson's rule on the section areas.
fn quadrature_volume(p: &Propeller, tip: f64) -> f64 {
    let n = 400;
    let (a, h) = (p.hub_ratio(), (tip - p.hub_ratio()) / n as f64);
    let f = |x: f64| p.section_properties(x).area_m2;
    let inner: f64 = (1..n)
        .map(|i| if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h))
        .sum();
    (f(a) + f(tip) + inner) * h / 3.0 * p.radius()
}

fn main() {
    let p = Propeller::wageningen_b(4, 0.60, 0.80, 0.22).expect("B4-60");
    let v = quadrature_volume(&p, TIP_CUT_R_OVER_R);
    println!("| grid | bound | min ratio | midside nodes moved | TET10 volume error | TET4 |");
    println!("|---|---|---|---|---|---|");
    for (s, c, t) in [(4, 8, 1), (12, 10, 2), (20, 16, 3), (32, 24, 4)] {
        let o = |order| SolidMeshOptions {
            span: s,
            chord: c,
            thickness: t,
            order,
        };
        let e4 = p
            .blade_solid_mesh(&o(TetOrder::Linear))
            .expect("mesh")
            .volume()
            / v
            - 1.0;
        for bound in [0.0, MIN_JACOBIAN_RATIO] {
            let m = p
                .blade_solid_mesh_with_ratio(&o(TetOrder::Quadratic), bound)
                .expect("mesh");
            let mids: std::collections::HashSet<usize> =
                m.tets.iter().flat_map(|t| t[4..].to_vec()).collect();
            println!(
                "| {s}x{c}x{t} | {bound} | {:.1e} | {} of {} | {:+.2e} | {e4:+.2e} |",
                m.min_jacobian_ratio(),
                m.straightened_edges,
                mids.len(),
                m.volume() / v - 1.0
            );
        }
    }
}
