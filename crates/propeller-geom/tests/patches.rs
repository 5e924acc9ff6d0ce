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

/// The clipped share of a triangle: whole inside, none outside or on the other side,
/// and the exact area fraction where an edge of the patch crosses it (in the parameter
/// plane), from the trailing edge too.
#[test]
fn area_fraction_clips_the_triangle_to_the_patch() {
    let patch = Patch::new([0.9, 1.0], ChordFrom::LeadingEdge, [0.0, 0.2], Side::Back).unwrap();
    let tri = |r0: f64, u0: f64, d: f64| [[r0, u0], [r0 + d, u0], [r0, u0 + d]];
    assert_eq!(
        patch.area_fraction(BoundaryTag::Back, tri(0.92, 0.05, 0.02)),
        1.0
    );
    assert_eq!(
        patch.area_fraction(BoundaryTag::Face, tri(0.92, 0.05, 0.02)),
        0.0
    );
    assert_eq!(
        patch.area_fraction(BoundaryTag::Back, tri(0.5, 0.05, 0.02)),
        0.0
    );
    // The line r = 0.9 cuts the right triangle (0.88, 0.1) + legs 0.04 at half its r
    // extent: the part beyond it is a similar triangle of a quarter of the area.
    let share = patch.area_fraction(BoundaryTag::Back, tri(0.88, 0.1, 0.04));
    assert!((share - 0.25).abs() < 1e-12, "{share}");
    // The chord bound: u = 0.2 halves the legs of (0.95, 0.18) + 0.04, so 3/4 is inside.
    let share = patch.area_fraction(BoundaryTag::Back, tri(0.95, 0.18, 0.04));
    assert!((share - 0.75).abs() < 1e-12, "{share}");
    // From the trailing edge, chord fraction 0.8 from the LE is 0.2 from the TE: of the
    // same triangle at 0.78 from the LE, the quarter beyond 0.8 is inside.
    let te = Patch::new([0.9, 1.0], ChordFrom::TrailingEdge, [0.0, 0.2], Side::Face).unwrap();
    let share = te.area_fraction(BoundaryTag::Face, tri(0.95, 0.78, 0.04));
    assert!((share - 0.25).abs() < 1e-12, "{share}");
}

/// Loaded by their shares, the faces of the solid mesh carry the patch's area whatever
/// the mesh: the UR I3 tip patch (back, outside 0.9 R) on four grids. By face centroids
/// the area jumps with the grid, as the patch's inner edge falls between face rows.
#[test]
fn patch_shares_give_a_mesh_independent_area() {
    let p = b4_60();
    let patch = Patch::new([0.9, 1.0], ChordFrom::LeadingEdge, [0.0, 1.0], Side::Back).unwrap();
    let strip = back_area(&p, [0.9, TIP_CUT_R_OVER_R], [0.0, 1.0]);
    let mut by_centroid = Vec::new();
    for (span, chord, thickness) in [(12, 10, 2), (18, 15, 3), (24, 20, 4), (30, 24, 5)] {
        let s = p
            .blade_solid_mesh(&SolidMeshOptions {
                span,
                chord,
                thickness,
                order: TetOrder::Linear,
            })
            .unwrap();
        let shared: f64 = s
            .patch_shares(&patch)
            .iter()
            .enumerate()
            .map(|(f, share)| share * s.face_area(f))
            .sum();
        // The mesh reaches the tip, the reference stops at the tip cut: the tip
        // sliver adds well under 1 %.
        assert!(
            (shared / strip - 1.0).abs() < 0.02,
            "{span}: {shared} vs {strip}"
        );
        let faces = s.select_boundary(&patch);
        by_centroid.push(faces.iter().map(|&f| s.face_area(f)).sum::<f64>() / strip);
    }
    let spread = by_centroid
        .iter()
        .fold(0.0_f64, |a, &b| a.max((b - 1.0).abs()));
    assert!(spread > 0.05, "centroid rule within {spread}");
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
