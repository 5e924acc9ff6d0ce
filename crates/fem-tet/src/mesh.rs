//! Tetrahedral meshes as plain data: points, TET4/TET10 connectivity, named groups of
//! boundary faces (TRI3/TRI6) and named node sets.

use std::collections::{BTreeMap, HashMap};

use serde::{Deserialize, Serialize};

use crate::element::{
    ElementOrder, TET_EDGES, TET_FACES, TET_NODE_COORDS, cross, det3, dot, jacobian, sub,
    tet_shape_gradients,
};
use crate::error::{FemError, Result};
use crate::quadrature;

/// A tetrahedral mesh. Built with [`TetMesh::new`], which checks indices and element
/// quality, then decorated with face groups and node sets.
///
/// Faces in a group are stored outward-oriented (right-hand normal out of the solid),
/// whatever their input orientation.
///
/// Deserialisation goes through the same checks as [`TetMesh::new`],
/// [`TetMesh::add_face_group`] and [`TetMesh::add_node_set`]: a serialised mesh with an
/// index out of range, a face that is not a face of an element or a bad element is
/// rejected with the error those functions give.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "TetMeshRaw")]
pub struct TetMesh {
    points: Vec<[f64; 3]>,
    order: ElementOrder,
    cells: Vec<usize>,
    face_groups: BTreeMap<String, Vec<usize>>,
    node_sets: BTreeMap<String, Vec<usize>>,
}

/// The serialised form of a [`TetMesh`], before any check.
#[derive(Deserialize)]
struct TetMeshRaw {
    points: Vec<[f64; 3]>,
    order: ElementOrder,
    cells: Vec<usize>,
    #[serde(default)]
    face_groups: BTreeMap<String, Vec<usize>>,
    #[serde(default)]
    node_sets: BTreeMap<String, Vec<usize>>,
}

impl TryFrom<TetMeshRaw> for TetMesh {
    type Error = FemError;

    fn try_from(raw: TetMeshRaw) -> Result<Self> {
        let mut mesh = TetMesh::new(raw.points, raw.order, raw.cells)?;
        for (name, faces) in &raw.face_groups {
            mesh.add_face_group(name, faces)?;
        }
        for (name, nodes) in &raw.node_sets {
            mesh.add_node_set(name, nodes)?;
        }
        Ok(mesh)
    }
}

/// Relative volume below which a tetrahedron counts as degenerate (V < ε h³).
const ZERO_VOLUME_RATIO: f64 = 1e-10;

impl TetMesh {
    /// A mesh from `points`, the element `order` and the flat connectivity `cells`
    /// (4 or 10 node indices per element, node order of [`crate::element`]).
    ///
    /// Errors: non-finite coordinates, a connectivity length that is not a multiple of the
    /// nodes per element, an index out of range, an inverted element or a zero-volume
    /// element (the error names the element).
    pub fn new(points: Vec<[f64; 3]>, order: ElementOrder, cells: Vec<usize>) -> Result<Self> {
        let npc = order.nodes_per_cell();
        if cells.is_empty() || !cells.len().is_multiple_of(npc) {
            return Err(FemError::InvalidMesh(format!(
                "connectivity length {} is not a positive multiple of {npc} nodes per element",
                cells.len()
            )));
        }
        if let Some((i, p)) = points
            .iter()
            .enumerate()
            .find(|(_, p)| p.iter().any(|c| !c.is_finite()))
        {
            return Err(FemError::InvalidMesh(format!(
                "point {i} has a non-finite coordinate {p:?}"
            )));
        }
        if let Some((k, &n)) = cells.iter().enumerate().find(|&(_, &n)| n >= points.len()) {
            return Err(FemError::InvalidMesh(format!(
                "element {} refers to node {n}, but there are {} points",
                k / npc,
                points.len()
            )));
        }
        let mesh = Self {
            points,
            order,
            cells,
            face_groups: BTreeMap::new(),
            node_sets: BTreeMap::new(),
        };
        mesh.check_quality()?;
        Ok(mesh)
    }

    /// Node coordinates \[m\].
    pub fn points(&self) -> &[[f64; 3]] {
        &self.points
    }

    /// Element order (TET4 or TET10).
    pub fn order(&self) -> ElementOrder {
        self.order
    }

    /// Number of elements.
    pub fn num_cells(&self) -> usize {
        self.cells.len() / self.order.nodes_per_cell()
    }

    /// Number of nodes.
    pub fn num_nodes(&self) -> usize {
        self.points.len()
    }

    /// Flat connectivity (nodes per element = `order().nodes_per_cell()`).
    pub fn cells(&self) -> &[usize] {
        &self.cells
    }

    /// Node indices of element `e`.
    pub fn cell(&self, e: usize) -> &[usize] {
        let npc = self.order.nodes_per_cell();
        &self.cells[e * npc..(e + 1) * npc]
    }

    /// Coordinates of the nodes of element `e`, written into `x` (length 4 or 10).
    pub fn cell_coords(&self, e: usize, x: &mut [[f64; 3]]) {
        for (xa, &n) in x.iter_mut().zip(self.cell(e)) {
            *xa = self.points[n];
        }
    }

    /// Centroid of element `e`, the mean of its four corners (where
    /// [`crate::StaticSolution::element_stress`] is evaluated).
    pub fn cell_centroid(&self, e: usize) -> [f64; 3] {
        let corners = &self.cell(e)[..4];
        std::array::from_fn(|k| corners.iter().map(|&n| self.points[n][k]).sum::<f64>() / 4.0)
    }

    /// Names of the face groups.
    pub fn face_group_names(&self) -> impl Iterator<Item = &str> {
        self.face_groups.keys().map(String::as_str)
    }

    /// Names of the node sets.
    pub fn node_set_names(&self) -> impl Iterator<Item = &str> {
        self.node_sets.keys().map(String::as_str)
    }

    /// Flat node lists (3 or 6 per face, outward-oriented) of the face group `name`.
    pub fn face_group(&self, name: &str) -> Result<&[usize]> {
        self.face_groups
            .get(name)
            .map(Vec::as_slice)
            .ok_or_else(|| FemError::UnknownName {
                kind: "face group",
                name: name.to_owned(),
                known: join_names(self.face_groups.keys()),
            })
    }

    /// Nodes of the node set `name`.
    pub fn node_set(&self, name: &str) -> Result<&[usize]> {
        self.node_sets
            .get(name)
            .map(Vec::as_slice)
            .ok_or_else(|| FemError::UnknownName {
                kind: "node set",
                name: name.to_owned(),
                known: join_names(self.node_sets.keys()),
            })
    }

    /// Nodes of a face group or, failing that, of a node set called `name` (sorted, unique).
    pub fn group_nodes(&self, name: &str) -> Result<Vec<usize>> {
        let mut nodes = match (self.face_groups.get(name), self.node_sets.get(name)) {
            (Some(f), _) => f.clone(),
            (None, Some(s)) => s.clone(),
            (None, None) => {
                return Err(FemError::UnknownName {
                    kind: "face group or node set",
                    name: name.to_owned(),
                    known: join_names(self.face_groups.keys().chain(self.node_sets.keys())),
                });
            }
        };
        nodes.sort_unstable();
        nodes.dedup();
        Ok(nodes)
    }

    /// Adds (or replaces) the face group `name` from flat face node lists (3 or 6 per face,
    /// any orientation). Every face must be a face of some element; it is stored outward,
    /// with the midside nodes (TRI6) of that element face.
    ///
    /// Errors: a length that is not a multiple of the nodes per face, a node index out of
    /// range, or a face whose corners are not the corners of an element face.
    pub fn add_face_group(&mut self, name: &str, faces: &[usize]) -> Result<()> {
        let npf = self.order.nodes_per_face();
        self.check_face_nodes(name, faces)?;
        let lookup = self.face_lookup();
        let mut out = Vec::with_capacity(faces.len());
        for (k, f) in faces.chunks(npf).enumerate() {
            let key = sorted3([f[0], f[1], f[2]]);
            let &(e, lf) = lookup.get(&key).ok_or_else(|| {
                FemError::InvalidMesh(format!(
                    "face group `{name}`: face {k} with corners {:?} is not a face of any element",
                    &f[..3]
                ))
            })?;
            let cell = self.cell(e);
            out.extend(TET_FACES[lf][..npf].iter().map(|&l| cell[l]));
        }
        self.face_groups.insert(name.to_owned(), out);
        Ok(())
    }

    /// Checks that `faces` is a whole number of faces and that every node is in range.
    fn check_face_nodes(&self, name: &str, faces: &[usize]) -> Result<()> {
        let npf = self.order.nodes_per_face();
        if !faces.len().is_multiple_of(npf) {
            return Err(FemError::InvalidMesh(format!(
                "face group `{name}`: length {} is not a multiple of {npf} nodes per face",
                faces.len()
            )));
        }
        if let Some((k, &n)) = faces
            .iter()
            .enumerate()
            .find(|&(_, &n)| n >= self.points.len())
        {
            return Err(FemError::InvalidMesh(format!(
                "face group `{name}`: face {} refers to node {n}, but there are {} points",
                k / npf,
                self.points.len()
            )));
        }
        Ok(())
    }

    /// Adds (or replaces) the node set `name`.
    ///
    /// Errors: a node index out of range (the error names the set, the node and the
    /// number of points).
    pub fn add_node_set(&mut self, name: &str, nodes: &[usize]) -> Result<()> {
        if let Some(&n) = nodes.iter().find(|&&n| n >= self.points.len()) {
            return Err(FemError::InvalidMesh(format!(
                "node set `{name}`: node {n} out of range, there are {} points",
                self.points.len()
            )));
        }
        let mut v = nodes.to_vec();
        v.sort_unstable();
        v.dedup();
        self.node_sets.insert(name.to_owned(), v);
        Ok(())
    }

    /// All boundary faces (faces of exactly one element), outward-oriented, flat.
    pub fn boundary_faces(&self) -> Vec<usize> {
        let npf = self.order.nodes_per_face();
        let mut count: HashMap<[usize; 3], (u32, usize, usize)> = HashMap::new();
        for e in 0..self.num_cells() {
            let c = self.cell(e);
            for (lf, f) in TET_FACES.iter().enumerate() {
                let entry = count
                    .entry(sorted3([c[f[0]], c[f[1]], c[f[2]]]))
                    .or_insert((0, e, lf));
                entry.0 += 1;
            }
        }
        let mut faces: Vec<(usize, usize)> = count
            .values()
            .filter(|v| v.0 == 1)
            .map(|v| (v.1, v.2))
            .collect();
        faces.sort_unstable();
        faces
            .iter()
            .flat_map(|&(e, lf)| TET_FACES[lf][..npf].iter().map(move |&l| self.cell(e)[l]))
            .collect()
    }

    /// Adds the face group `name` made of the faces of `source` (a face group name, or
    /// `None` for the whole boundary) for which `keep(centroid, unit outward normal)` is
    /// true. Returns the number of faces kept. This is how radial strips or load patches
    /// are cut out of a tagged surface.
    pub fn add_face_group_where(
        &mut self,
        name: &str,
        source: Option<&str>,
        mut keep: impl FnMut([f64; 3], [f64; 3]) -> bool,
    ) -> Result<usize> {
        let npf = self.order.nodes_per_face();
        let faces = match source {
            Some(s) => self.face_group(s)?.to_vec(),
            None => self.boundary_faces(),
        };
        let mut out = Vec::new();
        for f in faces.chunks(npf) {
            let (c, n) = self.face_centroid_normal(f);
            if keep(c, n) {
                out.extend_from_slice(f);
            }
        }
        let kept = out.len() / npf;
        self.face_groups.insert(name.to_owned(), out);
        Ok(kept)
    }

    /// Centroid of the corners and unit right-hand normal of a face.
    pub fn face_centroid_normal(&self, face: &[usize]) -> ([f64; 3], [f64; 3]) {
        let p = [
            self.points[face[0]],
            self.points[face[1]],
            self.points[face[2]],
        ];
        let c = [0, 1, 2].map(|i| (p[0][i] + p[1][i] + p[2][i]) / 3.0);
        let n = cross(sub(p[1], p[0]), sub(p[2], p[0]));
        let len = dot(n, n).sqrt();
        (c, n.map(|v| v / len))
    }

    /// Axis-aligned bounding box (min, max).
    pub fn bounding_box(&self) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in &self.points {
            for i in 0..3 {
                lo[i] = lo[i].min(p[i]);
                hi[i] = hi[i].max(p[i]);
            }
        }
        (lo, hi)
    }

    /// Map from sorted face corners to (element, local face).
    pub(crate) fn face_lookup(&self) -> HashMap<[usize; 3], (usize, usize)> {
        let mut map = HashMap::with_capacity(4 * self.num_cells());
        for e in 0..self.num_cells() {
            let c = self.cell(e);
            for (lf, f) in TET_FACES.iter().enumerate() {
                map.insert(sorted3([c[f[0]], c[f[1]], c[f[2]]]), (e, lf));
            }
        }
        map
    }

    /// Checks every element: a volume below 1e-10 h³ (h the longest edge) is a zero-volume
    /// error, a negative Jacobian determinant at a corner, midside node or quadrature
    /// point is an inversion error.
    pub fn check_quality(&self) -> Result<()> {
        let npc = self.order.nodes_per_cell();
        let rule = quadrature::tet4();
        let mut x = [[0.0; 3]; 10];
        let mut d = [[0.0; 3]; 10];
        for e in 0..self.num_cells() {
            self.cell_coords(e, &mut x[..npc]);
            let h2 = TET_EDGES
                .iter()
                .map(|[i, j]| {
                    let v = sub(x[*i], x[*j]);
                    dot(v, v)
                })
                .fold(0.0, f64::max);
            let volume = det3(&[sub(x[1], x[0]), sub(x[2], x[0]), sub(x[3], x[0])]) / 6.0;
            let limit = ZERO_VOLUME_RATIO * h2 * h2.sqrt();
            if volume.abs() <= limit {
                return Err(FemError::ZeroVolumeElement {
                    element: e,
                    volume,
                    limit,
                });
            }
            let mut min_det = volume * 6.0;
            if npc == 10 {
                let samples = TET_NODE_COORDS.iter().chain(rule.points.iter());
                for xi in samples {
                    tet_shape_gradients(*xi, &mut d);
                    min_det = min_det.min(det3(&jacobian(&x, &d)));
                }
            }
            if min_det <= 0.0 {
                return Err(FemError::InvertedElement {
                    element: e,
                    det_j: min_det,
                });
            }
        }
        Ok(())
    }

    /// The TET10 mesh with straight-edged midside nodes added to a TET4 mesh (face groups
    /// become TRI6, node sets are kept). A TET10 mesh is returned unchanged.
    pub fn to_quadratic(&self) -> TetMesh {
        if self.order == ElementOrder::Quadratic {
            return self.clone();
        }
        let mut points = self.points.clone();
        let mut edge_node: HashMap<(usize, usize), usize> = HashMap::new();
        let mut midside = |a: usize, b: usize, points: &mut Vec<[f64; 3]>| -> usize {
            let key = (a.min(b), a.max(b));
            *edge_node.entry(key).or_insert_with(|| {
                let (p, q) = (points[a], points[b]);
                points.push([0, 1, 2].map(|i| 0.5 * (p[i] + q[i])));
                points.len() - 1
            })
        };
        let mut cells = Vec::with_capacity(self.num_cells() * 10);
        for c in self.cells.chunks(4) {
            cells.extend_from_slice(c);
            for [i, j] in TET_EDGES {
                cells.push(midside(c[i], c[j], &mut points));
            }
        }
        let mut face_groups = BTreeMap::new();
        for (name, faces) in &self.face_groups {
            let mut out = Vec::with_capacity(faces.len() * 2);
            for f in faces.chunks(3) {
                out.extend_from_slice(f);
                for k in 0..3 {
                    out.push(midside(f[k], f[(k + 1) % 3], &mut points));
                }
            }
            face_groups.insert(name.clone(), out);
        }
        TetMesh {
            points,
            order: ElementOrder::Quadratic,
            cells,
            face_groups,
            node_sets: self.node_sets.clone(),
        }
    }

    /// Nodes referenced by at least one element.
    pub fn used_nodes(&self) -> Vec<bool> {
        let mut used = vec![false; self.points.len()];
        for &n in &self.cells {
            used[n] = true;
        }
        used
    }
}

fn sorted3(mut a: [usize; 3]) -> [usize; 3] {
    a.sort_unstable();
    a
}

fn join_names<'a>(names: impl Iterator<Item = &'a String>) -> String {
    let v: Vec<&str> = names.map(String::as_str).collect();
    if v.is_empty() {
        "none".to_owned()
    } else {
        v.join(", ")
    }
}

impl TetMesh {
    /// The mesh with every point moved by `map` (which must preserve orientation); element
    /// quality is checked again, groups are kept.
    pub fn map_points(mut self, map: impl Fn([f64; 3]) -> [f64; 3]) -> Result<TetMesh> {
        for p in &mut self.points {
            *p = map(*p);
        }
        self.check_quality()?;
        Ok(self)
    }
}
