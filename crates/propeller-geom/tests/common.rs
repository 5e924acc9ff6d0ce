//! Shared fixtures.

use propeller_geom::{Propeller, SurfaceMesh};

/// The seed's surrogate: B4-60, P/D 0.80, D 0.22 m.
pub fn b4_60() -> Propeller {
    Propeller::wageningen_b(4, 0.60, 0.80, 0.22).unwrap()
}

/// A skewed, raked, left-handed NACA propeller (exercises the mirror and skew paths).
pub fn naca_left() -> Propeller {
    Propeller::from_toml_str(
        r#"
        blades = 5
        diameter_m = 0.3
        hub_ratio = 0.22
        rotation = "left"
        section = "naca66-a08"
        [radial]
        r_over_r = [0.22, 0.4, 0.6, 0.8, 1.0]
        chord_over_d = [0.18, 0.24, 0.28, 0.25, 0.0]
        pitch_over_d = [0.9, 1.0, 1.05, 1.0, 0.9]
        skew_deg = [0.0, 3.0, 10.0, 20.0, 32.0]
        rake_over_d = [0.0, 0.01, 0.02, 0.03, 0.04]
        thickness_over_d = [0.045, 0.03, 0.02, 0.011, 0.003]
        camber_over_c = [0.03, 0.028, 0.024, 0.018, 0.01]
        "#,
    )
    .unwrap()
}

/// Blade volume from the hub to r/R = `tip` by Simpson's rule on the section areas.
pub fn volume_to(p: &Propeller, tip: f64) -> f64 {
    let n = 400;
    let (a, b) = (p.hub_ratio(), tip);
    let h = (b - a) / n as f64;
    let f = |x: f64| p.section_properties(x).area_m2;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(a + i as f64 * h);
    }
    s * h / 3.0 * p.radius()
}

/// Independent closed-manifold check: every undirected edge used exactly twice, with
/// opposite directions.
pub fn assert_closed_oriented(m: &SurfaceMesh) {
    use std::collections::HashMap;
    let mut count: HashMap<(u32, u32), i32> = HashMap::new();
    for t in &m.triangles {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let key = (a.min(b), a.max(b));
            *count.entry(key).or_default() += if a < b { 1 } else { 1000 };
        }
    }
    for (e, c) in count {
        assert_eq!(
            c, 1001,
            "edge {e:?} is not shared by exactly two opposed triangles"
        );
    }
}
