//! Section families and section properties against their references.

use approx::assert_relative_eq;
use propeller_geom::section::{naca_a08_camber, naca_a08_ordinate, naca66_thickness, wageningen_v};
use propeller_geom::{Propeller, PropellerDescription};

/// NACA a = 0.8 meanline: maximum y/c = 0.0679 for an ideal lift coefficient of 1
/// (Abbott and von Doenhoff; the same f0/c is quoted by OpenProp's GeometryFoil2D) and
/// the maximum lies near x/c = 0.5 (rounded table value, hence 2e-4).
#[test]
fn a08_meanline_peak_matches_reference() {
    let (mut best_u, mut best) = (0.0, 0.0);
    for i in 1..2000 {
        let u = i as f64 / 2000.0;
        let y = naca_a08_camber(u);
        if y > best {
            (best_u, best) = (u, y);
        }
    }
    assert_relative_eq!(best, 1.0, epsilon = 1e-6);
    assert!((best_u - 0.5).abs() < 0.05, "peak at {best_u}");
    // The raw ordinate for c_li = 1 peaks at the tabulated f0/c = 0.0679.
    let raw_peak = (1..2000)
        .map(|i| naca_a08_ordinate(i as f64 / 2000.0))
        .fold(0.0, f64::max);
    assert!((raw_peak - 0.0679).abs() < 1e-4, "peak {raw_peak}");
    // The meanline closes at both edges.
    assert!(naca_a08_ordinate(0.0).abs() < 1e-12 && naca_a08_ordinate(1.0).abs() < 1e-12);
}

/// NACA 66 (DTRC modified): the interpolant passes through the table and its area is
/// As0 = 0.7207 c t0 (OpenProp GeometryFoil2D, trapezoidal on a 1e-5 grid of the pchip
/// interpolant; our Akima interpolant in sqrt(u) differs by < 0.5 %).
#[test]
fn naca66_thickness_table_and_area() {
    for (x, t) in [
        (0.0125, 0.2088),
        (0.1, 0.5814),
        (0.45, 1.0),
        (0.8, 0.6220),
        (1.0, 0.0666),
    ] {
        assert_relative_eq!(naca66_thickness(x), t, epsilon = 1e-12);
    }
    let n = 100_000;
    let area: f64 = (0..n)
        .map(|i| {
            let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            0.5 * (naca66_thickness(a) + naca66_thickness(b)) / n as f64
        })
        .sum();
    assert!((area / 0.7207 - 1.0).abs() < 5e-3, "area {area}");
}

/// B-series V1/V2 reproduce the sample section of wageningen-b.md (B4-60, r/R = 0.5,
/// b = 0.355): y_face/tmax and y_back/tmax with zero edge thickness, 4 decimals.
#[test]
fn wageningen_sample_section_at_half_radius() {
    let rows = [
        (0.0000, 0.1278, 0.1278),
        (0.0355, 0.0500, 0.3556),
        (0.1420, 0.0034, 0.7512),
        (0.3550, 0.0000, 1.0000),
        (0.6130, 0.0000, 0.8456),
        (0.8710, 0.0190, 0.3759),
        (1.0000, 0.0522, 0.0522),
    ];
    for (u, face, back) in rows {
        let (v1, v2) = wageningen_v(0.5, u, 0.355);
        assert_relative_eq!(v1, face, epsilon = 1e-4);
        assert_relative_eq!(v1 + v2, back, epsilon = 1e-4);
    }
}

/// Section area from the crate's quadrature against an independent fine trapezoid rule
/// over the same offsets, and modulus sanity (back fibre farther than face fibre for a
/// flat-faced section, so W_back < W_face).
#[test]
fn section_properties_match_direct_integration() {
    let p = Propeller::wageningen_b(4, 0.60, 0.8, 0.22).unwrap();
    for x in [0.2, 0.5, 0.8] {
        let props = p.section_properties(x);
        let n = 200_000;
        let c = p.chord(x);
        let area: f64 = (0..=n)
            .map(|i| {
                let u = i as f64 / n as f64;
                let w = if i == 0 || i == n { 0.5 } else { 1.0 };
                w * p.thickness_at(x, u) * c / n as f64
            })
            .sum();
        assert_relative_eq!(props.area_m2, area, max_relative = 1e-5);
        assert!(props.modulus_back_m3 < props.modulus_face_m3);
    }
}

/// A NACA section of constant properties: area = c ((t - te) As + te) where As is the
/// thickness shape's area, and the blade volume of a rectangular blade is area x span.
#[test]
fn naca_blade_volume_is_area_times_span() {
    let text = r#"
        blades = 3
        diameter_m = 1.0
        hub_ratio = 0.3
        section = "naca66-a08"
        edge_thickness_ratio = 0.01
        [radial]
        r_over_r = [0.3, 0.6, 1.0]
        chord_over_d = [0.2, 0.2, 0.2]
        pitch_over_d = [1.0, 1.0, 1.0]
        skew_deg = [0.0, 0.0, 0.0]
        rake_over_d = [0.0, 0.0, 0.0]
        thickness_over_d = [0.02, 0.02, 0.02]
        camber_over_c = [0.02, 0.02, 0.02]
    "#;
    let p = Propeller::from_toml_str(text).unwrap();
    let n = 100_000;
    let shape: f64 = (0..n)
        .map(|i| {
            let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
            0.5 * (naca66_thickness(a) + naca66_thickness(b)) / n as f64
        })
        .sum();
    let area = 0.2 * ((0.02 - 0.0002) * shape + 0.0002);
    assert_relative_eq!(p.section_properties(0.5).area_m2, area, max_relative = 1e-4);
    assert_relative_eq!(p.blade_volume(), area * 0.35, max_relative = 1e-4);
    // Camber of the section: f = 0.02 c above the nose-tail line.
    assert_relative_eq!(p.section(0.5).camber_max_m, 0.004, max_relative = 1e-3);
    // Round trip through the serialised description.
    let back: PropellerDescription = toml::from_str(&p.to_toml_string()).unwrap();
    assert_eq!(&back, p.description());
}
