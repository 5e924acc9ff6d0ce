//! Patch selection on surface triangles and solid boundary faces.

use crate::common::b4_60;
use propeller_geom::Propeller;
use propeller_geom::mesh::TIP_CUT_R_OVER_R;

/// Area of the back over r/R and chord-fraction ranges by the midpoint rule on
/// |X_u x X_r| with central differences (200 x 200 cells).
fn back_area(p: &Propeller, r: [f64; 2], u: [f64; 2]) -> f64 {
    let n = 200;
    let dr = (r[1] - r[0]) / n as f64;
    let x = |a: f64, b: f64| p.surface_point(a, b, Side::Back);
    let mut area = 0.0;
    for i in 0..n {
        let a = r[0] + (i as f64 + 0.5) * dr;
        for j in 0..n {
            // Cosine substitution clusters cells at the leading edge.
            let w = (j as f64 + 0.5) / n as f64;
            let b = u[0] + (u[1] - u[0]) * (1.0 - (0.5 * std::f64::consts::PI * w).cos());
            let db =
                (u[1] - u[0]) * 0.5 * std::f64::consts::PI * (0.5 * std::f64::consts::PI * w).sin()
                    / n as f64;
            let h = 1e-6;
            let (xr1, xr0) = (x(a + h, b), x(a - h, b));
            let (xu1, xu0) = (x(a, b + h), x(a, (b - h).max(0.0)));
            let hu = b + h - (b - h).max(0.0);
            let xr = [0, 1, 2].map(|k| (xr1[k] - xr0[k]) / (2.0 * h));
            let xu = [0, 1, 2].map(|k| (xu1[k] - xu0[k]) / hu);
            let c = [
                xr[1] * xu[2] - xr[2] * xu[1],
                xr[2] * xu[0] - xr[0] * xu[2],
                xr[0] * xu[1] - xr[1] * xu[0],
            ];
            area += (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt() * dr * db;
        }
    }
    area
}
use propeller_geom::{
    BoundaryTag, ChordFrom, Patch, Side, SolidMeshOptions, SurfaceMeshOptions, TetOrder,
};
use proptest::prelude::*;

/// URI3 load case 1 (back, 0.6R to tip, LE to 0.2 chord): the selected triangles are on
/// the back inside the ranges, and their area is the true surface area of that region
/// (the parametric integral of |X_u x X_r|) within 4 %: selection is by centroid, so up
/// to half a cell is gained or lost at each range end (at 100 x 100 cells about 3 % at
/// u = 0.2 and 1 % at r/R = 0.6).
#[test]
fn uri3_case1_patch_area() {
    let p = b4_60();
    let m = p
        .blade_surface_mesh(&SurfaceMeshOptions {
            span: 100,
            chord: 100,
            edge: 1,
        })
        .unwrap();
    let patch = Patch::new([0.6, 1.0], ChordFrom::LeadingEdge, [0.0, 0.2], Side::Back).unwrap();
    let sel = m.select(&patch);
    assert!(!sel.is_empty());
    for &i in &sel {
        assert_eq!(m.tags[i], BoundaryTag::Back);
        assert!(m.params[i][0] >= 0.6 && m.params[i][1] <= 0.2);
    }
    let strip = back_area(&p, [0.6, TIP_CUT_R_OVER_R], [0.0, 0.2]);
    let area = m.patch_area(&patch);
    assert!((area / strip - 1.0).abs() < 0.04, "{area} vs {strip}");
    // The same patch on the solid mesh's boundary faces.
    let s = p
        .blade_solid_mesh(&SolidMeshOptions {
            span: 50,
            chord: 100,
            thickness: 1,
            order: TetOrder::Linear,
        })
        .unwrap();
    let faces = s.select_boundary(&patch);
    let solid_area: f64 = faces.iter().map(|&f| s.face_area(f)).sum();
    assert!(
        (solid_area / strip - 1.0).abs() < 0.06,
        "{solid_area} vs {strip}"
    );
}

#[test]
fn bad_patch_ranges_name_the_field() {
    let e = Patch::new([0.8, 0.6], ChordFrom::LeadingEdge, [0.0, 0.2], Side::Face).unwrap_err();
    assert!(e.to_string().contains("patch.r_over_r"));
    let e = Patch::new(
        [0.6, 1.0],
        ChordFrom::TrailingEdge,
        [0.0, f64::NAN],
        Side::Face,
    )
    .unwrap_err();
    assert!(e.to_string().contains("patch.chord_fraction"));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Measuring from the TE is the mirror of measuring from the LE:
    /// TE [a, b] selects the same triangles as LE [1 - b, 1 - a].
    #[test]
    fn te_patch_mirrors_le_patch(a in 0.0f64..0.5, w in 0.01f64..0.5, r0 in 0.2f64..0.8) {
        let p = b4_60();
        let m = p.blade_surface_mesh(&SurfaceMeshOptions { span: 6, chord: 10, edge: 1 }).unwrap();
        let te = Patch::new([r0, 1.0], ChordFrom::TrailingEdge, [a, a + w], Side::Face).unwrap();
        let le = Patch::new([r0, 1.0], ChordFrom::LeadingEdge, [1.0 - a - w, 1.0 - a], Side::Face).unwrap();
        prop_assert_eq!(m.select(&te), m.select(&le));
    }
}
