//! Mapped solid mesh of one blade: a structured (span x chord x thickness) grid of hexahedra,
//! each split into six tetrahedra (Kuhn), linear or quadratic.

use crate::error::GeomError;
use crate::mesh::{
    BoundaryTag, Patch, check_count, chord_stations, cross, dot, span_stations, sub,
};
use crate::propeller::Propeller;
use serde::{Deserialize, Serialize};
use std::collections::{HashMap, HashSet};

/// Element order of a solid mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TetOrder {
    /// Four-node tetrahedra (TET4).
    Linear,
    /// Ten-node tetrahedra (TET10), midside nodes on the true geometry.
    Quadratic,
}

/// TET10 node order, VTK's `QUADRATIC_TETRA`: corners 0-3, then the midside nodes of the
/// edges 0-1, 1-2, 2-0, 0-3, 1-3, 2-3. (Gmsh's 10-node tetrahedron lists the last two
/// midside nodes the other way round, 2-3 before 1-3.)
pub const TET10_EDGES: [[usize; 2]; 6] = [[0, 1], [1, 2], [2, 0], [0, 3], [1, 3], [2, 3]];

/// Resolution and order of a solid mesh: cells along span, chord and thickness.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SolidMeshOptions {
    /// Cells from root to tip (>= 1).
    pub span: usize,
    /// Cells from LE to TE, cosine-spaced (>= 2).
    pub chord: usize,
    /// Cells from face to back (>= 1).
    pub thickness: usize,
    /// TET4 or TET10.
    pub order: TetOrder,
}

impl SolidMeshOptions {
    /// Accepted `span` cell counts.
    pub const SPAN: std::ops::RangeInclusive<usize> = 1..=1000;
    /// Accepted `chord` cell counts.
    pub const CHORD: std::ops::RangeInclusive<usize> = 2..=1000;
    /// Accepted `thickness` cell counts.
    pub const THICKNESS: std::ops::RangeInclusive<usize> = 1..=100;

    fn validate(&self) -> Result<(), GeomError> {
        let count = |name, n, range: std::ops::RangeInclusive<usize>| {
            check_count(name, n, *range.start(), *range.end())
        };
        count("span", self.span, Self::SPAN)?;
        count("chord", self.chord, Self::CHORD)?;
        count("thickness", self.thickness, Self::THICKNESS)
    }
}

/// Part of blade 0 for a local (window) mesh, [`Propeller::blade_window_mesh`]: the grid's
/// span and chord stations, explicit, and its cells through the thickness.
///
/// Plain data, so a whole-blade grid and a window of it can be compared node by node:
/// [`BladeWindow::whole_blade`] gives the stations of [`Propeller::blade_solid_mesh`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BladeWindow {
    /// r/R of the span stations, increasing, within [hub, meshed tip].
    pub r_over_r: Vec<f64>,
    /// Chord fractions from the leading edge, increasing, within \[0, 1\].
    pub chord_fraction: Vec<f64>,
    /// Cells from face to back (in [`SolidMeshOptions::THICKNESS`]).
    pub thickness: usize,
    /// TET4 or straight-sided TET10.
    pub order: TetOrder,
}

impl BladeWindow {
    /// Stations closer than this (in r/R or chord fraction) to a blade boundary end on it.
    const END_TOL: f64 = 1e-9;

    /// The stations of the whole-blade grid `o` ([`Propeller::blade_solid_mesh`]): span
    /// stations clustered to the tip, cosine chord spacing.
    pub fn whole_blade(p: &Propeller, o: &SolidMeshOptions) -> Self {
        Self {
            r_over_r: span_stations(p, o.span),
            chord_fraction: chord_stations(o.chord),
            thickness: o.thickness,
            order: o.order,
        }
    }

    /// Evenly spaced stations: `cells` = (span, chord, thickness) cells over r/R in
    /// `r_over_r` and the chord fraction in `chord_fraction`.
    pub fn uniform(
        r_over_r: [f64; 2],
        chord_fraction: [f64; 2],
        cells: [usize; 3],
        order: TetOrder,
    ) -> Self {
        let even = |[a, b]: [f64; 2], n: usize| -> Vec<f64> {
            (0..=n)
                .map(|i| a + (b - a) * i as f64 / n.max(1) as f64)
                .collect()
        };
        Self {
            r_over_r: even(r_over_r, cells[0]),
            chord_fraction: even(chord_fraction, cells[1]),
            thickness: cells[2],
            order,
        }
    }

    /// Number of elements the window mesh will have.
    pub fn elements(&self) -> usize {
        6 * self.r_over_r.len().saturating_sub(1)
            * self.chord_fraction.len().saturating_sub(1)
            * self.thickness
    }

    fn validate(&self, p: &Propeller) -> Result<(), GeomError> {
        let (hub, tip) = (p.hub_ratio(), crate::mesh::mesh_tip(p));
        increasing("r_over_r", &self.r_over_r, hub, tip)?;
        increasing("chord_fraction", &self.chord_fraction, 0.0, 1.0)?;
        let t = SolidMeshOptions::THICKNESS;
        check_count("thickness", self.thickness, *t.start(), *t.end())
    }

    /// Which ends of the grid lie on the blade's own boundary.
    fn ends(&self, p: &Propeller) -> GridEnds {
        let (hub, tip) = (p.hub_ratio(), crate::mesh::mesh_tip(p));
        let (r, u) = (&self.r_over_r, &self.chord_fraction);
        let near = |a: f64, b: f64| (a - b).abs() <= Self::END_TOL;
        [
            near(r[0], hub),
            near(r[r.len() - 1], tip),
            near(u[0], 0.0),
            near(u[u.len() - 1], 1.0),
        ]
    }
}

/// `v` has 2 to 1001 finite, strictly increasing values within [lo, hi] (to
/// [`BladeWindow::END_TOL`]).
fn increasing(name: &str, v: &[f64], lo: f64, hi: f64) -> Result<(), GeomError> {
    let tol = BladeWindow::END_TOL;
    if !(2..=1001).contains(&v.len()) {
        return Err(GeomError::field(
            name,
            format!("needs 2 to 1001 stations, got {}", v.len()),
        ));
    }
    if let Some(x) = v
        .iter()
        .find(|x| !x.is_finite() || **x < lo - tol || **x > hi + tol)
    {
        return Err(GeomError::field(
            name,
            format!("stations must lie in [{lo}, {hi}], got {x}"),
        ));
    }
    if v.windows(2).any(|w| w[1] <= w[0]) {
        return Err(GeomError::field(name, "stations must increase strictly"));
    }
    Ok(())
}

/// A boundary face of the solid mesh: a triangle of 3 (TET4) or 6 (TET10: corners, then
/// midside nodes of edges 0-1, 1-2, 2-0) nodes, wound counter-clockwise seen from
/// outside.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BoundaryFace {
    /// Node indices.
    pub nodes: Vec<usize>,
    /// Which boundary.
    pub tag: BoundaryTag,
    /// (r/R, chord fraction from the LE) of the face's parametric centroid.
    pub params: [f64; 2],
    /// (r/R, chord fraction from the LE) of the face's three corners, in the order of
    /// `nodes`.
    pub corner_params: [[f64; 2]; 3],
}

/// A tetrahedral mesh of blade 0 as plain arrays, the input of a FEM solver.
///
/// `tets` holds 4 (TET4) or 10 (TET10, order [`TET10_EDGES`]) node indices per element,
/// all positively oriented: (p1 - p0) . ((p2 - p0) x (p3 - p0)) > 0.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolidMesh {
    /// Element order.
    pub order: TetOrder,
    /// Node positions in the propeller frame, m.
    pub points: Vec<[f64; 3]>,
    /// Grid coordinates of every node: (r/R, chord fraction from the LE, fraction of the
    /// thickness from face to back). Midside nodes have their edge's parametric midpoint
    /// (straight-sided: the mean of its corners'). Two meshes of the same blade match
    /// material points through these, whatever their facets (submodelling).
    #[serde(default)]
    pub node_params: Vec<[f64; 3]>,
    /// Node indices per tetrahedron (4 or 10).
    pub tets: Vec<Vec<usize>>,
    /// Tagged boundary faces (face, back, root, tip, leading and trailing edge).
    pub boundary: Vec<BoundaryFace>,
    /// TET10 edges whose midside node is not on the true geometry but at, or on the way
    /// to, the straight edge midpoint: every edge of the default straight-sided mesh; on a
    /// curved one ([`Propeller::blade_solid_mesh_with_ratio`]) those of elements whose
    /// corner-to-centre Jacobian ratio was below the bound (the thin leading- and
    /// trailing-edge strips, whose thickness grows like the square root of the distance
    /// from the edge, and the tip cells).
    pub straightened_edges: usize,
    /// Of [`SolidMesh::straightened_edges`], those moved only part of the way (kept
    /// between the true geometry and the straight midpoint).
    #[serde(default)]
    pub partly_straightened_edges: usize,
}

/// Points (barycentric L0..L3) where Jacobians are checked: the corners, the 4-point
/// degree-2 rule and the 5-point degree-3 rule (Keast 1986).
pub const JACOBIAN_CHECK_POINTS: [[f64; 4]; 13] = {
    const A: f64 = 0.585_410_196_624_968_5;
    const B: f64 = 0.138_196_601_125_010_5;
    [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [A, B, B, B],
        [B, A, B, B],
        [B, B, A, B],
        [B, B, B, A],
        [0.25, 0.25, 0.25, 0.25],
        [0.5, 1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0],
        [1.0 / 6.0, 0.5, 1.0 / 6.0, 1.0 / 6.0],
        [1.0 / 6.0, 1.0 / 6.0, 0.5, 1.0 / 6.0],
        [1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0, 0.5],
    ]
};

/// Points (barycentric L0..L3) where [`SolidMesh::jacobian_ratio`] samples det J: the
/// [`JACOBIAN_CHECK_POINTS`] (corners, 4-point and 5-point rules) and the six edge
/// midpoints (the midside nodes, where a solver also recovers nodal stresses).
pub const JACOBIAN_RATIO_POINTS: [[f64; 4]; 19] = {
    let mut p = [[0.0; 4]; 19];
    let mut i = 0;
    while i < 13 {
        p[i] = JACOBIAN_CHECK_POINTS[i];
        i += 1;
    }
    let mut m = 0;
    while m < 6 {
        let [a, b] = TET10_EDGES[m];
        p[13 + m][a] = 0.5;
        p[13 + m][b] = 0.5;
        m += 1;
    }
    p
};

/// Keast 5-point rule on the unit tetrahedron (degree 3): (barycentric point, weight
/// relative to the volume 1/6).
const KEAST5: [([f64; 4], f64); 5] = [
    ([0.25, 0.25, 0.25, 0.25], -0.8),
    ([0.5, 1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0], 0.45),
    ([1.0 / 6.0, 0.5, 1.0 / 6.0, 1.0 / 6.0], 0.45),
    ([1.0 / 6.0, 1.0 / 6.0, 0.5, 1.0 / 6.0], 0.45),
    ([1.0 / 6.0, 1.0 / 6.0, 1.0 / 6.0, 0.5], 0.45),
];

/// Outward faces of a positively oriented tetrahedron (corner indices).
const TET_FACES: [[usize; 3]; 4] = [[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]];

impl SolidMesh {
    /// Number of elements.
    pub fn len(&self) -> usize {
        self.tets.len()
    }

    /// Whether the mesh has no elements.
    pub fn is_empty(&self) -> bool {
        self.tets.is_empty()
    }

    /// Determinant of the isoparametric Jacobian dX/d(xi, eta, zeta) of element `e` at
    /// barycentric point `l` (six times the local volume ratio).
    pub fn jacobian(&self, e: usize, l: [f64; 4]) -> f64 {
        let t = &self.tets[e];
        // dX/dL_i, then columns dX/dxi_m = dX/dL_m - dX/dL_0 (L_0 = 1 - xi - eta - zeta).
        let mut dl = [[0.0; 3]; 4];
        let mut add = |li: usize, w: f64, node: usize| {
            for (d, x) in dl[li].iter_mut().zip(self.points[node]) {
                *d += w * x;
            }
        };
        match self.order {
            TetOrder::Linear => (0..4).for_each(|i| add(i, 1.0, t[i])),
            TetOrder::Quadratic => {
                for i in 0..4 {
                    add(i, 4.0 * l[i] - 1.0, t[i]);
                }
                for (m, [i, j]) in TET10_EDGES.iter().enumerate() {
                    add(*i, 4.0 * l[*j], t[4 + m]);
                    add(*j, 4.0 * l[*i], t[4 + m]);
                }
            }
        }
        let col = |m: usize| sub(dl[m], dl[0]);
        dot(col(1), cross(col(2), col(3)))
    }

    /// Smallest Jacobian determinant over all elements and [`JACOBIAN_CHECK_POINTS`].
    pub fn min_jacobian(&self) -> f64 {
        (0..self.tets.len())
            .flat_map(|e| JACOBIAN_CHECK_POINTS.iter().map(move |&l| (e, l)))
            .map(|(e, l)| self.jacobian(e, l))
            .fold(f64::INFINITY, f64::min)
    }

    /// Corner-to-centre Jacobian ratio of element `e`: the smallest det J over
    /// [`JACOBIAN_RATIO_POINTS`] divided by det J at the centroid. 1 for a straight-sided
    /// element (det J constant); `-inf` if det J at the centroid is not positive.
    pub fn jacobian_ratio(&self, e: usize) -> f64 {
        let centre = self.jacobian(e, [0.25; 4]);
        if centre.is_nan() || centre <= 0.0 {
            return f64::NEG_INFINITY;
        }
        JACOBIAN_RATIO_POINTS
            .iter()
            .map(|&l| self.jacobian(e, l) / centre)
            .fold(f64::INFINITY, f64::min)
    }

    /// Smallest [`SolidMesh::jacobian_ratio`] over all elements (1 for TET4 and
    /// straight-sided TET10; `inf` for an empty mesh).
    pub fn min_jacobian_ratio(&self) -> f64 {
        (0..self.tets.len())
            .map(|e| self.jacobian_ratio(e))
            .fold(f64::INFINITY, f64::min)
    }

    /// Volume of the mesh, m^3 (exact for TET4; degree-3 quadrature of det J for TET10,
    /// which is exact since det J is cubic).
    pub fn volume(&self) -> f64 {
        (0..self.tets.len())
            .map(|e| match self.order {
                TetOrder::Linear => self.jacobian(e, [0.25; 4]) / 6.0,
                TetOrder::Quadratic => KEAST5
                    .iter()
                    .map(|(l, w)| w * self.jacobian(e, *l) / 6.0)
                    .sum(),
            })
            .sum()
    }

    /// Area of boundary face `f` (flat triangle through its corners), m^2.
    pub fn face_area(&self, f: usize) -> f64 {
        let n = &self.boundary[f].nodes;
        let [a, b, c] = [n[0], n[1], n[2]].map(|k| self.points[k]);
        let v = cross(sub(b, a), sub(c, a));
        0.5 * dot(v, v).sqrt()
    }

    /// Unit outward normal of boundary face `f` (of its corner triangle).
    pub fn face_normal(&self, f: usize) -> [f64; 3] {
        let n = &self.boundary[f].nodes;
        let [a, b, c] = [n[0], n[1], n[2]].map(|k| self.points[k]);
        let v = cross(sub(b, a), sub(c, a));
        let len = dot(v, v).sqrt();
        v.map(|x| x / len)
    }

    /// Centroid of boundary face `f` (of its corner triangle), m.
    pub fn face_centroid(&self, f: usize) -> [f64; 3] {
        let n = &self.boundary[f].nodes;
        let [a, b, c] = [n[0], n[1], n[2]].map(|k| self.points[k]);
        [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0)
    }

    /// Total area of the boundary faces with `tag`, m^2.
    pub fn tagged_area(&self, tag: BoundaryTag) -> f64 {
        (0..self.boundary.len())
            .filter(|&f| self.boundary[f].tag == tag)
            .map(|f| self.face_area(f))
            .sum()
    }

    /// Each boundary face's share of its area inside `patch` ([`Patch::area_fraction`]):
    /// 1 inside, 0 outside, the clipped share where the patch's outline crosses it.
    pub fn patch_shares(&self, patch: &Patch) -> Vec<f64> {
        self.boundary
            .iter()
            .map(|b| patch.area_fraction(b.tag, b.corner_params))
            .collect()
    }

    /// Indices of the boundary faces inside `patch`.
    pub fn select_boundary(&self, patch: &Patch) -> Vec<usize> {
        (0..self.boundary.len())
            .filter(|&f| {
                let b = &self.boundary[f];
                patch.contains(b.tag, b.params[0], b.params[1])
            })
            .collect()
    }
}

/// The corner-to-centre Jacobian ratio ([`SolidMesh::jacobian_ratio`]) studied as the
/// bound for curved TET10 meshes ([`Propeller::blade_solid_mesh_with_ratio`]).
///
/// Why a bound. The strain of an isoparametric element is B u = (dN/dxi) J⁻¹ u. A midside
/// node moved by d from its straight edge midpoint adds a rank-one term to the Jacobian,
/// J = (I + 4 d ⊗ ∇L) J₀ at the corner where it acts most (∇L the gradient of the
/// barycentric coordinate of the edge's far end, of length 1/h for its height h over the
/// opposite face), so det J / det J₀ = 1 + 4 d · ∇L = ρ and, by Sherman-Morrison, J⁻¹ is
/// stretched by 1/ρ along d. The corner values of the element's field, which are the
/// nodal stresses a solver recovers, are amplified the same way: at ρ = 2e-6 five
/// hundred thousand-fold. Optimal-order estimates for isoparametric elements need det J
/// bounded away from zero uniformly in h (Ciarlet and Raviart 1972, in Aziz (ed.), *The
/// Mathematical Foundations of the Finite Element Method*, 409-474; Lenoir 1986, SIAM J.
/// Numer. Anal. 23, 562-580), which any fixed positive floor gives; the floor then only
/// trades geometric fidelity against the size of the amplification.
///
/// Why 0.5. It caps the amplification at 2 and admits a midside node off its straight
/// midpoint by up to an eighth of the element height (4 |d · ∇L| <= 0.5). Measured on
/// the B4-60 blade (D 0.22 m, P/D 0.9) clamped at the root under a 10 kPa face pressure,
/// on eight grids from 8 x 6 x 1 to 40 x 30 x 5 (`docs/propeller-geom.md`): with only
/// inverted elements removed (bound 0) the peak nodal von Mises stress is 0.2-15 GPa and
/// grows with refinement; with 0.2 or 0.3 it is bounded but has tip and edge spikes of
/// up to 2-4 times the root stress; with 0.5 it is within 4 % of straight-sided TET10 on
/// seven grids and 20 % above on one, while 58 % and 71 % of the midside nodes of the
/// 20 x 16 x 3 and 32 x 24 x 4 grids stay on the true geometry and the TET10 volume error
/// stays 4-80 times below TET4's on the same grid (4 x 8 x 1 to 32 x 24 x 4). It is much stricter than the Jacobian-ratio warning limits
/// of commercial preprocessors (max/min 30-40), which guard against a failing solve, not
/// against the stress at a node.
///
/// Under the UR I3 patch loads at the thin leading edge it is not enough (see
/// [`Propeller::blade_solid_mesh`]), so the default mesh is straight-sided.
pub const MIN_JACOBIAN_RATIO: f64 = 0.5;

/// Curvature factors tried, from the geometry-following midside node (1) to the straight
/// edge midpoint (0).
const CURVATURE_STEPS: [f64; 9] = [1.0, 0.875, 0.75, 0.625, 0.5, 0.375, 0.25, 0.125, 0.0];

/// Pulls the midside nodes of every TET10 whose [`SolidMesh::jacobian_ratio`] is below
/// `min_ratio` towards the straight midpoints of their edges:
/// x = x_mid + s (x_curved - x_mid). For each such element the largest s of
/// [`CURVATURE_STEPS`] that lifts its ratio to the bound is applied to its midside nodes
/// (never raising a factor a neighbour has already lowered), first to its interior
/// midside nodes only (so that boundary nodes stay on the true surface), then, if that is
/// not enough, to all six. Passes repeat until no element is below the bound. Factors
/// only decrease on a finite ladder and a straight-sided element has ratio 1, so the loop
/// ends. Returns (midside nodes moved, of which only partly).
fn straighten_distorted(mesh: &mut SolidMesh, min_ratio: f64) -> (usize, usize) {
    let on_boundary: HashSet<usize> = mesh
        .boundary
        .iter()
        .flat_map(|f| f.nodes[3..].iter().copied())
        .collect();
    // Curved position, straight midpoint and current factor of every midside node.
    let mut nodes: HashMap<usize, ([f64; 3], [f64; 3], f64)> = HashMap::new();
    for t in &mesh.tets {
        for (m, [a, b]) in TET10_EDGES.iter().enumerate() {
            let (pa, pb) = (mesh.points[t[*a]], mesh.points[t[*b]]);
            let straight = [0, 1, 2].map(|c| 0.5 * (pa[c] + pb[c]));
            nodes
                .entry(t[4 + m])
                .or_insert((mesh.points[t[4 + m]], straight, 1.0));
        }
    }
    loop {
        let bad: Vec<usize> = (0..mesh.tets.len())
            .filter(|&e| mesh.jacobian_ratio(e) < min_ratio)
            .collect();
        let mut changed = false;
        for e in bad {
            if mesh.jacobian_ratio(e) >= min_ratio {
                continue; // fixed by a neighbour earlier in this pass
            }
            let mids: Vec<usize> = mesh.tets[e][4..].to_vec();
            let saved: Vec<([f64; 3], [f64; 3], f64)> = mids.iter().map(|m| nodes[m]).collect();
            // Apply factor `s` to the movable midside nodes of `e`; returns the factors.
            let apply = |points: &mut [[f64; 3]], s: f64, boundary_too: bool| {
                let mut out = Vec::with_capacity(6);
                for (&id, &(curved, straight, s0)) in mids.iter().zip(&saved) {
                    let f = if boundary_too || !on_boundary.contains(&id) {
                        s.min(s0)
                    } else {
                        s0
                    };
                    points[id] = [0, 1, 2].map(|c| straight[c] + f * (curved[c] - straight[c]));
                    out.push(f);
                }
                out
            };
            let mut chosen = None;
            'search: for boundary_too in [false, true] {
                for s in CURVATURE_STEPS {
                    let f = apply(&mut mesh.points, s, boundary_too);
                    if mesh.jacobian_ratio(e) >= min_ratio {
                        chosen = Some(f);
                        break 'search;
                    }
                }
            }
            // Not reachable for a positive corner tetrahedron (straight sides give ratio
            // 1); otherwise leave it straight and let the final check report it.
            let f = chosen.unwrap_or_else(|| apply(&mut mesh.points, 0.0, true));
            for ((id, (curved, straight, s0)), f) in mids.iter().zip(saved).zip(f) {
                changed |= f < s0;
                nodes.insert(*id, (curved, straight, f));
            }
        }
        if !changed {
            break;
        }
    }
    let moved = nodes.values().filter(|n| n.2 < 1.0).count();
    let partly = nodes.values().filter(|n| n.2 < 1.0 && n.2 > 0.0).count();
    (moved, partly)
}

/// r/R at doubled span index `i2` of a grid with `n` span cells (as
/// [`span_stations`], which it matches at even indices).
fn grid_fraction(p: &Propeller, i2: usize, n: usize) -> f64 {
    if i2 == 2 * n {
        return span_stations(p, n)[n];
    }
    let (hub, tip) = (p.hub_ratio(), crate::mesh::mesh_tip(p));
    hub + (tip - hub) * (0.5 * std::f64::consts::PI * i2 as f64 / (2 * n) as f64).sin()
}

/// Grid coordinates (i, j, k) of the hexahedron corners by offset bits.
fn corner(i: usize, j: usize, k: usize, bits: usize) -> (usize, usize, usize) {
    (i + (bits & 1), j + ((bits >> 1) & 1), k + ((bits >> 2) & 1))
}

/// The six Kuhn tetrahedra of a hexahedron as corner bit patterns, each a path
/// 000 -> e_a -> e_a + e_b -> 111, and whether the axis permutation is odd.
const KUHN: [([usize; 4], bool); 6] = [
    ([0, 1, 3, 7], false),
    ([0, 1, 5, 7], true),
    ([0, 2, 3, 7], true),
    ([0, 2, 6, 7], false),
    ([0, 4, 5, 7], false),
    ([0, 4, 6, 7], true),
];

impl Propeller {
    /// Solid tetrahedral mesh of blade 0 from the structured grid (r/R, chord fraction,
    /// thickness fraction): span stations clustered to the tip, cosine chord spacing,
    /// uniform through the thickness. Edges keep the description's minimum edge
    /// thickness ([`crate::MIN_EDGE_THICKNESS_RATIO`]), so no element degenerates.
    ///
    /// TET10 elements are straight-sided (subparametric): the midside nodes sit at the
    /// midpoints of the straight edges, the bound 1 of
    /// [`Propeller::blade_solid_mesh_with_ratio`]. The geometry is then the TET4 mesh's
    /// (volume error 1.9 % on 12 × 10 × 2, 0.9 % on 18 × 15 × 3 on the seed's surrogate,
    /// against 0.2 % and 0.05 % with curved sides), and the stress converges. Why, measured
    /// on that blade at D 3.19 m under the UR I3 patch loads (load case 2: 50 % of Fb on
    /// the back outside 0.9 R), clamped at the root, on 12 × 10 × 2 to 36 × 30 × 5 grids:
    /// with the midside nodes on the true geometry as far as [`MIN_JACOBIAN_RATIO`]
    /// allows, the peak element stress sits in the leading-edge row of cells at the
    /// patch's inner edge and jumps with the mesh (1030 / 1455 / 1341 / 2784 / 1624 MPa),
    /// and bounds of 0.8 and 0.95, or curving only the boundary edges, do no better;
    /// straight-sided, the same grids give 603 / 692 / 735 / 775 / 798 MPa, rising
    /// monotonically (docs/propeller-geom.md). A positive Jacobian is not enough: the
    /// thin, strongly curved leading-edge cells spoil the element's field long before
    /// they invert.
    ///
    /// Errors if the counts are out of range or any Jacobian at
    /// [`JACOBIAN_CHECK_POINTS`] is not positive.
    pub fn blade_solid_mesh(&self, o: &SolidMeshOptions) -> Result<SolidMesh, GeomError> {
        self.blade_solid_mesh_with_ratio(o, 1.0)
    }

    /// Blade 0 with curved TET10 sides: midside nodes placed on the true geometry (the
    /// grid's parametric midpoints), except where that would distort an element. Every
    /// element is checked at its corners, midside nodes and the 4- and 5-point rules
    /// ([`JACOBIAN_RATIO_POINTS`]); if its smallest det J there is below `min_ratio`
    /// times det J at its centroid, its midside nodes are moved towards the straight edge
    /// midpoints, interior nodes first, by the fewest eighths of their offset that restore
    /// the bound. Such elements sit in the leading- and trailing-edge strips, whose
    /// thickness grows like the square root of the distance from the edge so the cell
    /// there does not become straighter under refinement, and at the tip. The number of
    /// moved nodes is [`SolidMesh::straightened_edges`].
    ///
    /// `min_ratio` in \[0, 1\]: 0 only removes elements with a negative det J,
    /// [`MIN_JACOBIAN_RATIO`] (0.5) is the bound studied for curved meshes, 1 straightens
    /// every element (the default of [`Propeller::blade_solid_mesh`]). For geometric
    /// fidelity (volume, mass) and for studies of the bound. Ignored for TET4.
    ///
    /// Errors as [`Propeller::blade_solid_mesh`], and names `min_ratio` if it is outside
    /// \[0, 1\].
    pub fn blade_solid_mesh_with_ratio(
        &self,
        o: &SolidMeshOptions,
        min_ratio: f64,
    ) -> Result<SolidMesh, GeomError> {
        if !(0.0..=1.0).contains(&min_ratio) {
            return Err(GeomError::field(
                "min_ratio",
                format!("must lie in [0, 1], got {min_ratio}"),
            ));
        }
        o.validate()?;
        let window = BladeWindow::whole_blade(self, o);
        // Curved midside nodes sit at the parametric midpoints of the computational grid
        // (doubled indices), so they follow its clustering.
        let grid_point = |g2: [usize; 3]| {
            let x = grid_fraction(self, g2[0], o.span);
            let u =
                0.5 * (1.0 - (std::f64::consts::PI * g2[1] as f64 / (2 * o.chord) as f64).cos());
            [x, u, g2[2] as f64 / (2 * o.thickness) as f64]
        };
        let straight_sided = min_ratio >= 1.0;
        let curved: Option<&dyn Fn([usize; 3]) -> [f64; 3]> =
            (!straight_sided).then_some(&grid_point as &dyn Fn([usize; 3]) -> [f64; 3]);
        let (mut mesh, mids) = self.grid_mesh(&window, curved);
        if o.order == TetOrder::Quadratic {
            (mesh.straightened_edges, mesh.partly_straightened_edges) = if straight_sided {
                (mids, 0)
            } else {
                straighten_distorted(&mut mesh, min_ratio)
            };
        }
        check_positive(mesh)
    }

    /// A straight-sided solid mesh of the part of blade 0 between the span and chord
    /// stations of `window`: the same map (r/R, chord fraction, thickness fraction) -> X as
    /// [`Propeller::blade_solid_mesh`], on the window's own grid. Faces where the window
    /// cuts the blade are tagged [`BoundaryTag::Cut`]; where it reaches the root, tip,
    /// leading or trailing edge they keep those tags. For local refinement
    /// (submodelling): a window whose stations are a subset of a whole-blade grid's
    /// ([`BladeWindow::whole_blade`]) has exactly that grid's nodes there.
    ///
    /// Errors: stations not increasing, outside [hub, meshed tip] or \[0, 1\], fewer than
    /// two per direction, a thickness count outside [`SolidMeshOptions::THICKNESS`], or an
    /// element with a non-positive Jacobian.
    pub fn blade_window_mesh(&self, window: &BladeWindow) -> Result<SolidMesh, GeomError> {
        window.validate(self)?;
        let (mut mesh, mids) = self.grid_mesh(window, None);
        if window.order == TetOrder::Quadratic {
            mesh.straightened_edges = mids;
        }
        check_positive(mesh)
    }

    /// The structured grid of `w` split into Kuhn tetrahedra, with tagged boundary faces;
    /// TET10 midside nodes at the straight edge midpoints, or at `curved(doubled grid
    /// index)`'s (r/R, chord fraction, thickness fraction) if given. Returns the mesh and
    /// the number of midside nodes.
    fn grid_mesh(
        &self,
        w: &BladeWindow,
        curved: Option<&dyn Fn([usize; 3]) -> [f64; 3]>,
    ) -> (SolidMesh, usize) {
        let (xs, us) = (&w.r_over_r, &w.chord_fraction);
        let (ni, nj, nk) = (xs.len() - 1, us.len() - 1, w.thickness);
        let node = |i: usize, j: usize, k: usize| (i * (nj + 1) + j) * (nk + 1) + k;
        let through = |k: usize| k as f64 / nk as f64;
        let place = |[x, u, xi]: [f64; 3]| {
            let st = self.station(x);
            let (yf, yb) = st.offsets(u);
            st.point(u, yf + xi * (yb - yf))
        };
        let mut points = Vec::with_capacity(xs.len() * us.len() * (nk + 1));
        let mut node_params = Vec::with_capacity(points.capacity());
        for &x in xs {
            let st = self.station(x);
            for &u in us {
                let (yf, yb) = st.offsets(u);
                for k in 0..=nk {
                    points.push(st.point(u, yf + through(k) * (yb - yf)));
                    node_params.push([x, u, through(k)]);
                }
            }
        }
        let param = |(i, j, k): (usize, usize, usize)| [xs[i], us[j], through(k)];
        // Orientation of the map (r, u, xi) -> X: mirror images and frames may flip it.
        let flip = {
            let (a, b, c, d) = (node(0, 0, 0), node(1, 0, 0), node(0, 1, 0), node(0, 0, 1));
            let [pa, pb, pc, pd] = [a, b, c, d].map(|n| points[n]);
            dot(sub(pb, pa), cross(sub(pc, pa), sub(pd, pa))) < 0.0
        };
        let mut tets: Vec<Vec<usize>> = Vec::with_capacity(6 * ni * nj * nk);
        let mut grid_of: Vec<[(usize, usize, usize); 4]> = Vec::with_capacity(tets.capacity());
        for i in 0..ni {
            for j in 0..nj {
                for k in 0..nk {
                    for (bits, odd) in KUHN {
                        let mut g = bits.map(|b| corner(i, j, k, b));
                        if odd != flip {
                            g.swap(1, 2);
                        }
                        tets.push(g.iter().map(|&(a, b, c)| node(a, b, c)).collect());
                        grid_of.push(g);
                    }
                }
            }
        }
        let mut mids: HashMap<(usize, usize), usize> = HashMap::new();
        if w.order == TetOrder::Quadratic {
            for (t, g) in tets.iter_mut().zip(&grid_of) {
                for [a, b] in TET10_EDGES {
                    let key = (t[a].min(t[b]), t[a].max(t[b]));
                    let id = *mids.entry(key).or_insert_with(|| {
                        let (ga, gb) = (g[a], g[b]);
                        let (mid, param) = match curved {
                            Some(f) => {
                                let q = f([ga.0 + gb.0, ga.1 + gb.1, ga.2 + gb.2]);
                                (place(q), q)
                            }
                            None => {
                                let mean = |v: &[[f64; 3]]| {
                                    let (pa, pb) = (v[key.0], v[key.1]);
                                    [0, 1, 2].map(|c| 0.5 * (pa[c] + pb[c]))
                                };
                                (mean(&points), mean(&node_params))
                            }
                        };
                        points.push(mid);
                        node_params.push(param);
                        points.len() - 1
                    });
                    t.push(id);
                }
            }
        }
        let ends = w.ends(self);
        let mut boundary = Vec::new();
        for (t, g) in tets.iter().zip(&grid_of) {
            for f in TET_FACES {
                let c = f.map(|n| g[n]);
                let Some(tag) = boundary_tag(c, (ni, nj, nk), ends) else {
                    continue;
                };
                let mut nodes: Vec<usize> = f.iter().map(|&n| t[n]).collect();
                if w.order == TetOrder::Quadratic {
                    for e in 0..3 {
                        let (a, b) = (t[f[e]], t[f[(e + 1) % 3]]);
                        nodes.push(mids[&(a.min(b), a.max(b))]);
                    }
                }
                let ps = c.map(param);
                let params = [
                    (ps[0][0] + ps[1][0] + ps[2][0]) / 3.0,
                    (ps[0][1] + ps[1][1] + ps[2][1]) / 3.0,
                ];
                let corner_params = ps.map(|p| [p[0], p[1]]);
                boundary.push(BoundaryFace {
                    nodes,
                    tag,
                    params,
                    corner_params,
                });
            }
        }
        let mesh = SolidMesh {
            order: w.order,
            points,
            node_params,
            tets,
            boundary,
            straightened_edges: 0,
            partly_straightened_edges: 0,
        };
        (mesh, mids.len())
    }
}

/// The mesh, or an error if any element is inverted or degenerate.
fn check_positive(mesh: SolidMesh) -> Result<SolidMesh, GeomError> {
    let jmin = mesh.min_jacobian();
    if jmin.is_nan() || jmin <= 0.0 {
        return Err(GeomError::Mesh(format!(
            "an element is inverted or degenerate (min Jacobian {jmin:e}): refine the \
             span/chord counts or raise edge_thickness_ratio"
        )));
    }
    Ok(mesh)
}

/// Whether a window's grid ends on the blade's own boundaries: (root, tip, leading edge,
/// trailing edge). Grid planes that do not are cuts.
type GridEnds = [bool; 4];

/// The tag of a tetrahedron face whose three corners share a boundary plane of the grid:
/// the blade's own boundary where the grid ends on it (`ends`), else [`BoundaryTag::Cut`].
fn boundary_tag(
    c: [(usize, usize, usize); 3],
    (ni, nj, nk): (usize, usize, usize),
    [root, tip, le, te]: GridEnds,
) -> Option<BoundaryTag> {
    let all = |f: &dyn Fn((usize, usize, usize)) -> bool| c.iter().all(|&g| f(g));
    let or_cut = |own: bool, tag| Some(if own { tag } else { BoundaryTag::Cut });
    if all(&|g| g.0 == 0) {
        or_cut(root, BoundaryTag::Root)
    } else if all(&|g| g.0 == ni) {
        or_cut(tip, BoundaryTag::Tip)
    } else if all(&|g| g.1 == 0) {
        or_cut(le, BoundaryTag::LeadingEdge)
    } else if all(&|g| g.1 == nj) {
        or_cut(te, BoundaryTag::TrailingEdge)
    } else if all(&|g| g.2 == 0) {
        Some(BoundaryTag::Face)
    } else if all(&|g| g.2 == nk) {
        Some(BoundaryTag::Back)
    } else {
        None
    }
}
