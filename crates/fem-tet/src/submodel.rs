//! Submodelling by cut-boundary displacements: a finer mesh of part of a solid whose cut
//! faces are driven by the displacement of a coarser global solution, so that a local
//! stress concentration converges without refining the whole model.
//!
//! This is the specified-boundary-displacement method (Cormier, Smallwood, Sinclair & Meda
//! 1999, "Aggressive submodelling of stress concentrations", *Int. J. Numer. Meth. Engng*
//! 46, 889–909, who review it; CalculiX's `*SUBMODEL`). It
//! holds where the cut lies far enough from the concentration that the global displacement
//! there has converged (St Venant's principle); a caller checks that by moving the cut.
//!
//! [`Locator`] finds the global element that holds each point in O(1) per point (a uniform
//! bucket grid over the element boxes, built once in O(N)); [`cut_constraints`] turns the
//! interpolated global displacements into one [`Dirichlet`] per cut node, the points
//! matched in space or, for meshes mapped from one parameter box, in it
//! ([`cut_constraints_mapped`]).

use rayon::prelude::*;

use crate::assembly::{Dirichlet, Target};
use crate::element::tet_shape;
use crate::error::{FemError, Result};
use crate::mesh::TetMesh;
use crate::probe::{INSIDE_TOL, inverse_map};
use crate::statics::StaticSolution;

/// Point location on one mesh, for many points: each element's bounding box is entered
/// once into a uniform grid of buckets about one element across.
#[derive(Debug)]
pub struct Locator<'m> {
    mesh: &'m TetMesh,
    boxes: Vec<[[f64; 3]; 2]>,
    origin: [f64; 3],
    cell: f64,
    dims: [usize; 3],
    /// Bucket b holds `items[start[b]..start[b + 1]]`.
    start: Vec<usize>,
    items: Vec<u32>,
}

/// Where a point lies in a mesh ([`Locator::nearest`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Location {
    /// The element.
    pub element: usize,
    /// Reference coordinates (ξ, η, ζ) of the point in it (outside \[0, 1\] if it lies
    /// outside the element).
    pub local: [f64; 3],
    /// Distance from the point to the element, m (0 inside).
    pub distance: f64,
}

impl<'m> Locator<'m> {
    /// Buckets the elements of `mesh` (O(number of elements)).
    pub fn new(mesh: &'m TetMesh) -> Self {
        let npc = mesh.order().nodes_per_cell();
        let mut x = [[0.0; 3]; 10];
        let boxes: Vec<[[f64; 3]; 2]> = (0..mesh.num_cells())
            .map(|e| {
                mesh.cell_coords(e, &mut x[..npc]);
                let lo =
                    [0, 1, 2].map(|i| x[..npc].iter().map(|v| v[i]).fold(f64::INFINITY, f64::min));
                let hi = [0, 1, 2].map(|i| {
                    x[..npc]
                        .iter()
                        .map(|v| v[i])
                        .fold(f64::NEG_INFINITY, f64::max)
                });
                [lo, hi]
            })
            .collect();
        let (origin, top) = boxes.iter().fold(
            ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
            |(lo, hi), b| {
                (
                    [0, 1, 2].map(|i| lo[i].min(b[0][i])),
                    [0, 1, 2].map(|i| hi[i].max(b[1][i])),
                )
            },
        );
        let n = boxes.len().max(1) as f64;
        let mean_size = boxes
            .iter()
            .map(|b| (0..3).map(|i| b[1][i] - b[0][i]).fold(0.0, f64::max))
            .sum::<f64>()
            / n;
        // At most a few buckets per element, however flat the mesh.
        let extent = [0, 1, 2].map(|i| (top[i] - origin[i]).max(0.0));
        let volume_cells = |c: f64| {
            extent
                .iter()
                .map(|e| (e / c).ceil().max(1.0))
                .product::<f64>()
        };
        let mut cell = mean_size.max(f64::MIN_POSITIVE);
        while volume_cells(cell) > 4.0 * n {
            cell *= 1.5;
        }
        let dims = extent.map(|e| ((e / cell).ceil() as usize).max(1));
        let mut locator = Self {
            mesh,
            boxes,
            origin,
            cell,
            dims,
            start: Vec::new(),
            items: Vec::new(),
        };
        locator.fill_buckets();
        locator
    }

    fn fill_buckets(&mut self) {
        let buckets = self.dims.iter().product::<usize>();
        let mut count = vec![0usize; buckets + 1];
        for b in &self.boxes {
            self.for_buckets(b[0], b[1], |k| count[k + 1] += 1);
        }
        for k in 0..buckets {
            count[k + 1] += count[k];
        }
        let mut next = count.clone();
        let mut items = vec![0u32; count[buckets]];
        for (e, b) in self.boxes.iter().enumerate() {
            self.for_buckets(b[0], b[1], |k| {
                items[next[k]] = e as u32;
                next[k] += 1;
            });
        }
        self.start = count;
        self.items = items;
    }

    /// Calls `f` with every bucket overlapping the box \[lo, hi\].
    fn for_buckets(&self, lo: [f64; 3], hi: [f64; 3], mut f: impl FnMut(usize)) {
        let index = |x: f64, i: usize| {
            let t = ((x - self.origin[i]) / self.cell).floor();
            (t.max(0.0) as usize).min(self.dims[i] - 1)
        };
        let (a, b) = (
            [0, 1, 2].map(|i| index(lo[i], i)),
            [0, 1, 2].map(|i| index(hi[i], i)),
        );
        for i in a[0]..=b[0] {
            for j in a[1]..=b[1] {
                for k in a[2]..=b[2] {
                    f((i * self.dims[1] + j) * self.dims[2] + k);
                }
            }
        }
    }

    /// The element containing `p` and the reference coordinates of `p` in it; among
    /// several (p on a shared face) the one where p lies deepest.
    pub fn locate(&self, p: [f64; 3]) -> Option<(usize, [f64; 3])> {
        self.nearest(p, 0.0)
            .filter(|l| l.distance == 0.0)
            .map(|l| (l.element, l.local))
    }

    /// The element containing `p`, or if none does, the nearest one within `reach` (m) of
    /// it, with the distance. For points a little outside a faceted mesh, such as the
    /// nodes of a finer mesh on the same curved surface.
    pub fn nearest(&self, p: [f64; 3], reach: f64) -> Option<Location> {
        let npc = self.mesh.order().nodes_per_cell();
        let mut x = [[0.0; 3]; 10];
        let mut best: Option<(f64, Location)> = None;
        let pad = reach.max(0.0);
        self.for_buckets(p.map(|v| v - pad), p.map(|v| v + pad), |bucket| {
            for &e in &self.items[self.start[bucket]..self.start[bucket + 1]] {
                let e = e as usize;
                let bx = &self.boxes[e];
                let size = (0..3).map(|i| bx[1][i] - bx[0][i]).fold(0.0, f64::max);
                let slack = 1e-6 * size + 1e-12 + pad;
                if (0..3).any(|i| p[i] < bx[0][i] - slack || p[i] > bx[1][i] + slack) {
                    continue;
                }
                self.mesh.cell_coords(e, &mut x[..npc]);
                let Some(xi) = inverse_map(&x[..npc], p) else {
                    continue;
                };
                let depth = [1.0 - xi[0] - xi[1] - xi[2], xi[0], xi[1], xi[2]]
                    .into_iter()
                    .fold(f64::INFINITY, f64::min);
                if best.is_some_and(|b| b.0 >= depth) {
                    continue;
                }
                let distance = if depth >= -INSIDE_TOL {
                    0.0
                } else {
                    distance_to(&x[..npc], xi, p)
                };
                if distance <= pad {
                    best = Some((
                        depth,
                        Location {
                            element: e,
                            local: xi,
                            distance,
                        },
                    ));
                }
            }
        });
        best.map(|b| b.1)
    }
}

/// Distance from `p` to the point of the element nearest to reference coordinates `xi`
/// clamped into the element (barycentric coordinates clipped at 0 and renormalised).
fn distance_to(x: &[[f64; 3]], xi: [f64; 3], p: [f64; 3]) -> f64 {
    let l = [1.0 - xi[0] - xi[1] - xi[2], xi[0], xi[1], xi[2]].map(|v| v.max(0.0));
    let s: f64 = l.iter().sum();
    let c = [l[1] / s, l[2] / s, l[3] / s];
    let mut n = [0.0; 10];
    tet_shape(c, &mut n[..x.len()]);
    let mut q = [0.0; 3];
    for (a, xa) in x.iter().enumerate() {
        for i in 0..3 {
            q[i] += n[a] * xa[i];
        }
    }
    (0..3).map(|i| (p[i] - q[i]).powi(2)).sum::<f64>().sqrt()
}

/// A nodal field of `mesh` interpolated with the shape functions of element `e` at
/// reference coordinates `xi`.
pub fn interpolate<const N: usize>(
    mesh: &TetMesh,
    field: &[[f64; N]],
    e: usize,
    xi: [f64; 3],
) -> [f64; N] {
    let npc = mesh.order().nodes_per_cell();
    let mut n = [0.0; 10];
    tet_shape(xi, &mut n[..npc]);
    let mut v = [0.0; N];
    for (a, &node) in mesh.cell(e).iter().enumerate() {
        for i in 0..N {
            v[i] += n[a] * field[node][i];
        }
    }
    v
}

/// The displacement of `solution` (on `global`) at every point, each located in the global
/// mesh or, if it lies outside it, in the nearest element within `reach` (m).
///
/// Errors: a point farther than `reach` from every element
/// ([`FemError::ProbeOutside`]), or a solution of another mesh.
pub fn displacements_at(
    global: &TetMesh,
    solution: &StaticSolution,
    points: &[[f64; 3]],
    reach: f64,
) -> Result<Vec<[f64; 3]>> {
    if solution.displacement.len() != global.num_nodes() {
        return Err(FemError::InvalidMesh(format!(
            "the solution has {} nodes, the global mesh {}",
            solution.displacement.len(),
            global.num_nodes()
        )));
    }
    let locator = Locator::new(global);
    points
        .par_iter()
        .map(|&p| {
            let l = locator
                .nearest(p, reach)
                .ok_or(FemError::ProbeOutside(p[0], p[1], p[2]))?;
            Ok(interpolate(
                global,
                &solution.displacement,
                l.element,
                l.local,
            ))
        })
        .collect()
}

/// The cut-boundary conditions of a submodel: every node of the face group or node set
/// `cut` of `local` held at the displacement of the global `solution` there
/// ([`displacements_at`], with `reach` for nodes just outside the faceted global mesh).
pub fn cut_constraints(
    local: &TetMesh,
    cut: &str,
    global: &TetMesh,
    solution: &StaticSolution,
    reach: f64,
) -> Result<Vec<Dirichlet>> {
    cut_constraints_mapped(local, cut, local.points(), global, solution, reach)
}

/// [`cut_constraints`] with the points matched in a reference configuration rather than in
/// space: `local_reference` holds the reference coordinates of every node of `local`, and
/// `global_reference` is the global mesh (same nodes and cells as the solution's) placed
/// at its nodes' reference coordinates. For two meshes mapped from one parameter box, such
/// as a blade and a finer window of it, this pairs the same material points although the
/// two meshes' facets differ near curved surfaces: matched in space, a node of the finer
/// mesh on a thin, curved edge finds a wrong point of the coarse one.
///
/// Errors: as [`cut_constraints`], and a `local_reference` of another length than the
/// local mesh's nodes.
pub fn cut_constraints_mapped(
    local: &TetMesh,
    cut: &str,
    local_reference: &[[f64; 3]],
    global_reference: &TetMesh,
    solution: &StaticSolution,
    reach: f64,
) -> Result<Vec<Dirichlet>> {
    if local_reference.len() != local.num_nodes() {
        return Err(FemError::InvalidMesh(format!(
            "{} reference points for {} local nodes",
            local_reference.len(),
            local.num_nodes()
        )));
    }
    let nodes = local.group_nodes(cut)?;
    let points: Vec<[f64; 3]> = nodes.iter().map(|&n| local_reference[n]).collect();
    let u = displacements_at(global_reference, solution, &points, reach)?;
    Ok(nodes
        .into_iter()
        .zip(u)
        .map(|(n, u)| Dirichlet {
            target: Target::Nodes(vec![n]),
            components: u.map(Some),
        })
        .collect())
}
