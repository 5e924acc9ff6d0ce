//! Solid meshes: positive Jacobians, convergent volume, root area, consistent boundary.

use crate::common::{assert_closed_oriented, b4_60, naca_left, volume_to};
use propeller_geom::mesh::TIP_CUT_R_OVER_R;
use propeller_geom::{
    BladeWindow, BoundaryTag, MIN_JACOBIAN_RATIO, Propeller, SolidMesh, SolidMeshOptions,
    SurfaceMesh, SurfaceMeshOptions, TET10_EDGES, TetOrder,
};
use std::collections::HashSet;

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

/// The geometry-following TET10 mesh, midside nodes pulled in only as far as
/// [`MIN_JACOBIAN_RATIO`] asks.
fn curved(p: &Propeller, o: &SolidMeshOptions) -> SolidMesh {
    p.blade_solid_mesh_with_ratio(o, MIN_JACOBIAN_RATIO)
        .unwrap()
}

/// Independent corner-to-centre Jacobian ratio of TET10 element `t`: det J from the
/// shape-function derivatives written out here (VTK node order), at the corners, the
/// midside nodes, the 4-point rule (Keast 1986) and the 5-point rule, over det J at the
/// centroid.
fn ratio_of(points: &[[f64; 3]], t: &[usize]) -> f64 {
    let det = |l: [f64; 4]| {
        // dX/dL_i of X = sum_i L_i (2 L_i - 1) x_i + sum_edges 4 L_a L_b x_ab.
        let mut d = [[0.0; 3]; 4];
        for i in 0..4 {
            for c in 0..3 {
                d[i][c] += (4.0 * l[i] - 1.0) * points[t[i]][c];
            }
        }
        for (m, [a, b]) in TET10_EDGES.iter().enumerate() {
            for c in 0..3 {
                d[*a][c] += 4.0 * l[*b] * points[t[4 + m]][c];
                d[*b][c] += 4.0 * l[*a] * points[t[4 + m]][c];
            }
        }
        let g = |k: usize| [0, 1, 2].map(|c| d[k][c] - d[0][c]);
        let (u, v, w) = (g(1), g(2), g(3));
        u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
            + u[2] * (v[0] * w[1] - v[1] * w[0])
    };
    let (a, b) = (0.585_410_196_624_968_5, 0.138_196_601_125_010_5);
    let mut pts = vec![
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [a, b, b, b],
        [b, a, b, b],
        [b, b, a, b],
        [b, b, b, a],
    ];
    for k in 0..4 {
        let mut p = [1.0 / 6.0; 4];
        p[k] = 0.5;
        pts.push(p);
    }
    for [i, j] in TET10_EDGES {
        let mut p = [0.0; 4];
        p[i] = 0.5;
        p[j] = 0.5;
        pts.push(p);
    }
    let centre = det([0.25; 4]);
    assert!(centre > 0.0);
    pts.iter()
        .map(|&l| det(l) / centre)
        .fold(f64::INFINITY, f64::min)
}

/// Regression of the fem-tet blade study, which found TET10 corners of the thin leading-,
/// trailing-edge and tip cells with det J down to 2e-6 of the centre value (nodal
/// stresses of GPa, growing under refinement). With the straightening rule of
/// `blade_solid_mesh_with_ratio` at [`MIN_JACOBIAN_RATIO`], every element of the B4-60 (D 0.22 m) and of the skewed
/// left-handed NACA blade keeps a corner-to-centre ratio of at least
/// [`MIN_JACOBIAN_RATIO`] on 4 x 8 x 1, 12 x 10 x 2 and 20 x 16 x 3 grids, checked by an
/// independent evaluation of det J at the corners, midside nodes and the 4- and 5-point
/// rules. The rule stays local: the share of midside nodes it moves falls under
/// refinement (B4-60: 0.81, 0.58, 0.42) and is below a half on the finest grid. The
/// TET10 volume stays closer to the section-area quadrature than TET4 on the same grid,
/// and within 0.5 % (the tolerance of the surface/tet comparison) on the two finer grids.
#[test]
fn tet10_corner_to_centre_jacobian_ratio_bounded() {
    for (p, name) in [(b4_60(), "B4-60"), (naca_left(), "NACA")] {
        let reference = volume_to(&p, TIP_CUT_R_OVER_R);
        let mut last_share = 1.0;
        for ((s, c, t), tol) in [((4, 8, 1), 1.0), ((12, 10, 2), 5e-3), ((20, 16, 3), 5e-3)] {
            let m = curved(&p, &opts(s, c, t, TetOrder::Quadratic));
            let worst = m
                .tets
                .iter()
                .map(|t| ratio_of(&m.points, t))
                .fold(f64::INFINITY, f64::min);
            assert!(
                worst >= MIN_JACOBIAN_RATIO,
                "{name} {s}x{c}x{t}: min ratio {worst}"
            );
            assert!((m.min_jacobian_ratio() - worst).abs() < 1e-9 * worst.abs().max(1.0));
            // The rule is local to the edge strips and the tip: the share of midside nodes
            // it moves falls under refinement, below a half on the finest grid.
            let mids: HashSet<usize> = m.tets.iter().flat_map(|t| t[4..].to_vec()).collect();
            let share = m.straightened_edges as f64 / mids.len() as f64;
            assert!(share < last_share, "{name} {s}x{c}x{t}: moved {share}");
            last_share = share;
            let m4 = p
                .blade_solid_mesh(&opts(s, c, t, TetOrder::Linear))
                .unwrap();
            assert_eq!(m4.min_jacobian_ratio(), 1.0);
            let (e10, e4) = (
                (m.volume() / reference - 1.0).abs(),
                (m4.volume() / reference - 1.0).abs(),
            );
            assert!(
                e10 < e4 && e10 < tol,
                "{name} {s}x{c}x{t}: TET10 {e10:e}, TET4 {e4:e}"
            );
        }
        assert!(last_share < 0.5, "{name}: moved {last_share}");
    }
}

/// The default TET10 mesh is the bound 1: every midside node is straightened, so the
/// TET10 mesh has the TET4 mesh's straight facets, its exact volume equals the TET4
/// volume to rounding and det J is constant in every element.
#[test]
fn default_tet10_is_straight_sided() {
    let p = b4_60();
    let o = opts(6, 8, 2, TetOrder::Quadratic);
    let m = p.blade_solid_mesh(&o).unwrap();
    let m4 = p
        .blade_solid_mesh(&opts(6, 8, 2, TetOrder::Linear))
        .unwrap();
    assert!((m.volume() / m4.volume() - 1.0).abs() < 1e-12);
    assert!((m.min_jacobian_ratio() - 1.0).abs() < 1e-9);
    let mids: HashSet<usize> = m.tets.iter().flat_map(|t| t[4..].to_vec()).collect();
    assert_eq!(m.straightened_edges, mids.len());
    assert_eq!(m.partly_straightened_edges, 0);
}

/// Volume converges under refinement towards the quadrature volume (to the tip cut):
/// TET4 with observed order close to 2 (straight facets of a smooth body), TET10
/// (midside nodes on the true surface) at least as accurate at the same grid.
#[test]
fn volume_converges_under_refinement() {
    let p = b4_60();
    let reference = volume_to(&p, TIP_CUT_R_OVER_R);
    let err = |n: usize, order| {
        let m = curved(&p, &opts(n, 2 * n, 2, order));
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

/// The surface-integral volume equals the tet-mesh volume within 0.5 %, here a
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
    let tet = curved(&p, &opts(12, 24, 2, TetOrder::Quadratic));
    let (vs, vt) = (surf.volume(), tet.volume());
    assert!((vs / vt - 1.0).abs() < 5e-3, "surface {vs} vs tets {vt}");
}

/// The faces' normals are outward and close the surface: the sum of n A vanishes, and
/// (1/3) sum (c . n) A over the faces is the TET4 volume (divergence theorem, exact for
/// flat faces).
#[test]
fn face_normals_are_outward_and_close_the_surface() {
    let m = b4_60()
        .blade_solid_mesh(&opts(8, 10, 2, TetOrder::Linear))
        .unwrap();
    let mut sum = [0.0; 3];
    let mut volume = 0.0;
    for f in 0..m.boundary.len() {
        let (n, a, c) = (m.face_normal(f), m.face_area(f), m.face_centroid(f));
        assert!((n.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
        (0..3).for_each(|k| sum[k] += n[k] * a);
        volume += (c[0] * n[0] + c[1] * n[1] + c[2] * n[2]) * a / 3.0;
    }
    let area: f64 = (0..m.boundary.len()).map(|f| m.face_area(f)).sum();
    assert!(sum.iter().all(|s| s.abs() < 1e-12 * area), "{sum:?}");
    assert!((volume / m.volume() - 1.0).abs() < 1e-10);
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
    let m = curved(&p, &opts(4, 6, 1, TetOrder::Quadratic));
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

/// The whole blade's own stations as a window give the whole-blade mesh itself, and a window
/// of a subset of them has exactly those nodes (what submodelling against a coarser model
/// relies on), with cut faces wherever it does not reach a blade boundary.
#[test]
fn window_mesh_of_whole_blade_stations_is_the_whole_blade_mesh() {
    for p in [b4_60(), naca_left()] {
        for order in [TetOrder::Linear, TetOrder::Quadratic] {
            let o = opts(8, 10, 2, order);
            let whole = p.blade_solid_mesh(&o).unwrap();
            let all = BladeWindow::whole_blade(&p, &o);
            assert_eq!(p.blade_window_mesh(&all).unwrap(), whole);
            let part = BladeWindow {
                r_over_r: all.r_over_r[2..6].to_vec(),
                chord_fraction: all.chord_fraction[0..4].to_vec(),
                ..all.clone()
            };
            let m = p.blade_window_mesh(&part).unwrap();
            assert_eq!(m.len(), part.elements());
            let known: HashSet<[u64; 3]> =
                whole.points.iter().map(|x| x.map(f64::to_bits)).collect();
            assert!(
                m.points
                    .iter()
                    .all(|x| known.contains(&x.map(f64::to_bits)))
            );
            let tags: HashSet<BoundaryTag> = m.boundary.iter().map(|f| f.tag).collect();
            let expected = [
                BoundaryTag::Cut,
                BoundaryTag::Face,
                BoundaryTag::Back,
                BoundaryTag::LeadingEdge,
            ];
            assert_eq!(tags, expected.into_iter().collect());
            assert_closed_oriented(&boundary_surface(&m));
        }
    }
}

/// Windows that tile the blade add up to its volume, and the section where they meet is a
/// cut face of both, of the same area.
#[test]
fn windows_tile_the_blade_volume() {
    let p = b4_60();
    let o = opts(10, 12, 2, TetOrder::Linear);
    let all = BladeWindow::whole_blade(&p, &o);
    let whole = p.blade_solid_mesh(&o).unwrap().volume();
    let (inner, outer) = (
        BladeWindow {
            r_over_r: all.r_over_r[..=4].to_vec(),
            ..all.clone()
        },
        BladeWindow {
            r_over_r: all.r_over_r[4..].to_vec(),
            ..all.clone()
        },
    );
    let (a, b) = (
        p.blade_window_mesh(&inner).unwrap(),
        p.blade_window_mesh(&outer).unwrap(),
    );
    assert!(((a.volume() + b.volume()) / whole - 1.0).abs() < 1e-12);
    let (ca, cb) = (
        a.tagged_area(BoundaryTag::Cut),
        b.tagged_area(BoundaryTag::Cut),
    );
    assert!(ca > 0.0 && ((ca - cb) / ca).abs() < 1e-12, "{ca} {cb}");
    assert_eq!(a.tagged_area(BoundaryTag::Tip), 0.0);
    assert_eq!(b.tagged_area(BoundaryTag::Root), 0.0);
}

/// A uniform window is evenly spaced, valid, and lies within its radii (the thickness
/// offsets leave the radius's cylinder by a fraction of a percent of R).
#[test]
fn uniform_window_is_evenly_spaced_and_inside_the_blade() {
    let p = b4_60();
    let w = BladeWindow::uniform([0.85, 0.95], [0.0, 0.1], [4, 5, 2], TetOrder::Quadratic);
    assert_eq!(w.r_over_r.len(), 5);
    assert!((w.chord_fraction[1] - 0.02).abs() < 1e-15);
    let m = p.blade_window_mesh(&w).unwrap();
    assert_eq!(m.len(), 6 * 4 * 5 * 2);
    assert!(m.min_jacobian() > 0.0);
    let r: Vec<f64> = m
        .points
        .iter()
        .map(|x| x[1].hypot(x[2]) / p.radius())
        .collect();
    let (lo, hi) = (
        r.iter().copied().fold(1.0, f64::min),
        r.iter().copied().fold(0.0, f64::max),
    );
    assert!(lo > 0.845 && hi < 0.955, "{lo} {hi}");
}

/// Bad windows: the error names the field and the limit.
#[test]
fn window_mesh_bad_input() {
    let p = b4_60();
    let good = BladeWindow::uniform([0.5, 0.6], [0.0, 0.2], [2, 2, 1], TetOrder::Linear);
    let cases = [
        (
            "r_over_r",
            BladeWindow {
                r_over_r: vec![0.6, 0.5],
                ..good.clone()
            },
        ),
        (
            "r_over_r",
            BladeWindow {
                r_over_r: vec![0.1, 0.5],
                ..good.clone()
            },
        ),
        (
            "r_over_r",
            BladeWindow {
                r_over_r: vec![0.5],
                ..good.clone()
            },
        ),
        (
            "chord_fraction",
            BladeWindow {
                chord_fraction: vec![0.0, f64::NAN],
                ..good.clone()
            },
        ),
        (
            "chord_fraction",
            BladeWindow {
                chord_fraction: vec![0.5, 1.2],
                ..good.clone()
            },
        ),
        (
            "thickness",
            BladeWindow {
                thickness: 0,
                ..good.clone()
            },
        ),
    ];
    for (field, w) in cases {
        let e = p.blade_window_mesh(&w).unwrap_err().to_string();
        assert!(e.contains(field), "{field}: {e}");
    }
    assert!(p.blade_window_mesh(&good).is_ok());
}
