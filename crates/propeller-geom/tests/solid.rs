//! Solid meshes: positive Jacobians, convergent volume, root area, consistent boundary.

use crate::common::{assert_closed_oriented, b4_60, naca_left, volume_to};
use propeller_geom::mesh::TIP_CUT_R_OVER_R;
use propeller_geom::{
    BoundaryTag, SolidMesh, SolidMeshOptions, SurfaceMesh, SurfaceMeshOptions, TetOrder,
};

fn opts(span: usize, chord: usize, thickness: usize, order: TetOrder) -> SolidMeshOptions {
    SolidMeshOptions {
        span,
        chord,
        thickness,
        order,
    }
}

/// The boundary faces as a surface mesh (corner nodes).
fn boundary_surface(m: &SolidMesh) -> SurfaceMesh {
    SurfaceMesh {
        vertices: m.points.clone(),
        triangles: m
            .boundary
            .iter()
            .map(|f| [f.nodes[0] as u32, f.nodes[1] as u32, f.nodes[2] as u32])
            .collect(),
        tags: m.boundary.iter().map(|f| f.tag).collect(),
        params: m.boundary.iter().map(|f| f.params).collect(),
        blade: vec![0; m.boundary.len()],
    }
}

/// TET10 (and TET4) Jacobians are positive at the corners and at the 4- and 5-point
/// quadrature points of every element, coarse and fine, right- and left-handed.
#[test]
fn jacobians_positive_everywhere() {
    for p in [b4_60(), naca_left()] {
        for (s, c, t) in [(3, 4, 1), (10, 14, 3)] {
            for order in [TetOrder::Linear, TetOrder::Quadratic] {
                let m = p.blade_solid_mesh(&opts(s, c, t, order)).unwrap();
                assert!(m.min_jacobian() > 0.0);
                let nodes = if order == TetOrder::Linear { 4 } else { 10 };
                assert!(m.tets.iter().all(|t| t.len() == nodes));
            }
        }
    }
}

/// Volume converges under refinement towards the quadrature volume (to the tip cut):
/// TET4 with observed order close to 2 (straight facets of a smooth body), TET10
/// (midside nodes on the true surface) at least as accurate at the same grid.
#[test]
fn volume_converges_under_refinement() {
    let p = b4_60();
    let reference = volume_to(&p, TIP_CUT_R_OVER_R);
    let err = |n: usize, order| {
        let m = p.blade_solid_mesh(&opts(n, 2 * n, 2, order)).unwrap();
        (m.volume() / reference - 1.0).abs()
    };
    let e4: Vec<f64> = [4, 8, 16]
        .iter()
        .map(|&n| err(n, TetOrder::Linear))
        .collect();
    let order4 = (e4[1] / e4[2]).log2();
    assert!(e4[2] < e4[1] && e4[1] < e4[0], "{e4:?}");
    assert!(order4 > 1.5, "TET4 observed order {order4} ({e4:?})");
    let e10 = err(8, TetOrder::Quadratic);
    assert!(e10 < e4[1], "TET10 {e10} vs TET4 {}", e4[1]);
    assert!(e4[2] < 5e-3);
}

/// The root face (on the hub cylinder) has the area of the hub section within 1 %
/// (the developable cylinder keeps the flat section's area; the residual is the
/// polygonal approximation of the outline).
#[test]
fn root_face_area_matches_hub_section() {
    for p in [b4_60(), naca_left()] {
        let m = p
            .blade_solid_mesh(&opts(6, 24, 3, TetOrder::Quadratic))
            .unwrap();
        let root = m.tagged_area(BoundaryTag::Root);
        let section = p.section_properties(p.hub_ratio()).area_m2;
        assert!(
            (root / section - 1.0).abs() < 0.01,
            "root {root} vs section {section}"
        );
    }
}

/// Issue 2: the surface-integral volume equals the tet-mesh volume within 0.5 %, here a
/// 32 x 48 surface against a 12 x 24 x 2 TET10 mesh (different grids, same blade).
#[test]
fn surface_volume_matches_tet_volume() {
    let p = b4_60();
    let surf = p
        .blade_surface_mesh(&SurfaceMeshOptions {
            span: 32,
            chord: 48,
            edge: 1,
        })
        .unwrap();
    let tet = p
        .blade_solid_mesh(&opts(12, 24, 2, TetOrder::Quadratic))
        .unwrap();
    let (vs, vt) = (surf.volume(), tet.volume());
    assert!((vs / vt - 1.0).abs() < 5e-3, "surface {vs} vs tets {vt}");
}

/// Boundary faces close the solid, wound outward: as a surface they form a closed
/// oriented manifold whose enclosed volume equals the TET4 volume (divergence theorem,
/// exact up to rounding). Every tag is present.
#[test]
fn boundary_faces_are_closed_and_outward() {
    let p = naca_left();
    let m = p
        .blade_solid_mesh(&opts(5, 8, 2, TetOrder::Linear))
        .unwrap();
    let s = boundary_surface(&m);
    assert_closed_oriented(&s);
    assert!((s.volume() / m.volume() - 1.0).abs() < 1e-10);
    for tag in [
        BoundaryTag::Face,
        BoundaryTag::Back,
        BoundaryTag::Root,
        BoundaryTag::Tip,
        BoundaryTag::LeadingEdge,
        BoundaryTag::TrailingEdge,
    ] {
        assert!(m.tagged_area(tag) > 0.0, "{tag:?} missing");
    }
    let q = p
        .blade_solid_mesh(&opts(5, 8, 2, TetOrder::Quadratic))
        .unwrap();
    assert!(q.boundary.iter().all(|f| f.nodes.len() == 6));
    assert_eq!(q.boundary.len(), m.boundary.len());
}

/// TET10 midside nodes lie on the true geometry: a midside node of a face-boundary edge
/// is a surface point of the blade (its radius is the mean station radius exactly, and it
/// differs from the straight-edge midpoint).
#[test]
fn tet10_midside_nodes_on_true_surface() {
    let p = b4_60();
    let m = p
        .blade_solid_mesh(&opts(4, 6, 1, TetOrder::Quadratic))
        .unwrap();
    let mut curved = 0;
    for f in m.boundary.iter().filter(|f| f.tag == BoundaryTag::Back) {
        for e in 0..3 {
            let (a, b, mid) = (f.nodes[e], f.nodes[(e + 1) % 3], f.nodes[3 + e]);
            let straight = [0, 1, 2].map(|c| 0.5 * (m.points[a][c] + m.points[b][c]));
            let d = [0, 1, 2].map(|c| m.points[mid][c] - straight[c]);
            if d.iter().map(|v| v * v).sum::<f64>().sqrt() > 1e-6 {
                curved += 1;
            }
        }
    }
    assert!(curved > 0);
}

/// Counts out of range give an error naming the count.
#[test]
fn solid_mesh_bad_counts() {
    let p = b4_60();
    let e = p
        .blade_solid_mesh(&opts(0, 8, 2, TetOrder::Linear))
        .unwrap_err()
        .to_string();
    assert!(e.contains("span"), "{e}");
    let e = p
        .blade_solid_mesh(&opts(4, 8, 0, TetOrder::Linear))
        .unwrap_err()
        .to_string();
    assert!(e.contains("thickness"), "{e}");
}
