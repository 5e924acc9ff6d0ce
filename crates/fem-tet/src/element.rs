//! Reference elements: Lagrange shape functions of the TET4/TET10 solids and TRI3/TRI6
//! faces, in barycentric form.
//!
//! Node order (VTK, CalculiX C3D10, and this crate): corners 0-3, then the midside nodes of
//! edges 01, 12, 20, 03, 13, 23. Faces: corners 0-2, then midsides of 01, 12, 20. Gmsh
//! writes TET10 midsides as 01, 12, 20, 30, 32, 31, i.e. with nodes 8 and 9 swapped.

use serde::{Deserialize, Serialize};

/// Edges of a tetrahedron, in the order of its midside nodes 4..9.
pub const TET_EDGES: [[usize; 2]; 6] = [[0, 1], [1, 2], [2, 0], [0, 3], [1, 3], [2, 3]];

/// Faces of a tetrahedron as TRI6 local node lists, each ordered so that its normal
/// (right-hand rule) points out of a positively oriented tetrahedron.
pub const TET_FACES: [[usize; 6]; 4] = [
    [0, 2, 1, 6, 5, 4],
    [0, 1, 3, 4, 8, 7],
    [1, 2, 3, 5, 9, 8],
    [2, 0, 3, 6, 7, 9],
];

/// Interpolation order of the mesh: TET4 (linear) or TET10 (quadratic).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ElementOrder {
    /// 4-node linear tetrahedra with 3-node faces.
    Linear,
    /// 10-node quadratic tetrahedra with 6-node faces.
    Quadratic,
}

impl ElementOrder {
    /// Nodes per tetrahedron (4 or 10).
    pub fn nodes_per_cell(self) -> usize {
        match self {
            Self::Linear => 4,
            Self::Quadratic => 10,
        }
    }

    /// Nodes per boundary face (3 or 6).
    pub fn nodes_per_face(self) -> usize {
        match self {
            Self::Linear => 3,
            Self::Quadratic => 6,
        }
    }
}

/// Reference coordinates (ξ, η, ζ) of the TET10 nodes (the first four are TET4's).
pub const TET_NODE_COORDS: [[f64; 3]; 10] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [0.5, 0.0, 0.0],
    [0.5, 0.5, 0.0],
    [0.0, 0.5, 0.0],
    [0.0, 0.0, 0.5],
    [0.5, 0.0, 0.5],
    [0.0, 0.5, 0.5],
];

/// Derivatives of the barycentric coordinates (L0..L3) with respect to (ξ, η, ζ).
const DL_TET: [[f64; 3]; 4] = [
    [-1.0, -1.0, -1.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
];

/// Tetrahedron shape functions at reference point `x`; writes `n.len()` (4 or 10) values.
pub fn tet_shape(x: [f64; 3], n: &mut [f64]) {
    let l = [1.0 - x[0] - x[1] - x[2], x[0], x[1], x[2]];
    if n.len() == 4 {
        n.copy_from_slice(&l);
        return;
    }
    for i in 0..4 {
        n[i] = l[i] * (2.0 * l[i] - 1.0);
    }
    for (k, [i, j]) in TET_EDGES.iter().enumerate() {
        n[4 + k] = 4.0 * l[*i] * l[*j];
    }
}

/// Reference gradients dN/d(ξ, η, ζ) at `x`; writes `d.len()` (4 or 10) rows.
pub fn tet_shape_gradients(x: [f64; 3], d: &mut [[f64; 3]]) {
    if d.len() == 4 {
        d.copy_from_slice(&DL_TET);
        return;
    }
    let l = [1.0 - x[0] - x[1] - x[2], x[0], x[1], x[2]];
    for i in 0..4 {
        for c in 0..3 {
            d[i][c] = (4.0 * l[i] - 1.0) * DL_TET[i][c];
        }
    }
    for (k, [i, j]) in TET_EDGES.iter().enumerate() {
        for c in 0..3 {
            d[4 + k][c] = 4.0 * (l[*j] * DL_TET[*i][c] + l[*i] * DL_TET[*j][c]);
        }
    }
}

/// Triangle shape functions at (s, t); writes `n.len()` (3 or 6) values.
pub fn tri_shape(x: [f64; 2], n: &mut [f64]) {
    let l = [1.0 - x[0] - x[1], x[0], x[1]];
    if n.len() == 3 {
        n.copy_from_slice(&l);
        return;
    }
    for i in 0..3 {
        n[i] = l[i] * (2.0 * l[i] - 1.0);
    }
    for k in 0..3 {
        n[3 + k] = 4.0 * l[k] * l[(k + 1) % 3];
    }
}

/// Triangle reference gradients dN/d(s, t); writes `d.len()` (3 or 6) rows.
pub fn tri_shape_gradients(x: [f64; 2], d: &mut [[f64; 2]]) {
    const DL: [[f64; 2]; 3] = [[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]];
    if d.len() == 3 {
        d.copy_from_slice(&DL);
        return;
    }
    let l = [1.0 - x[0] - x[1], x[0], x[1]];
    for i in 0..3 {
        for c in 0..2 {
            d[i][c] = (4.0 * l[i] - 1.0) * DL[i][c];
        }
    }
    for k in 0..3 {
        let j = (k + 1) % 3;
        for c in 0..2 {
            d[3 + k][c] = 4.0 * (l[j] * DL[k][c] + l[k] * DL[j][c]);
        }
    }
}

/// Jacobian J\[i\]\[j\] = Σ_a x_a,i dN_a/dξ_j of an element with nodes `x` at a point with
/// reference gradients `d`.
pub fn jacobian(x: &[[f64; 3]], d: &[[f64; 3]]) -> [[f64; 3]; 3] {
    let mut j = [[0.0; 3]; 3];
    for (xa, da) in x.iter().zip(d) {
        for r in 0..3 {
            for c in 0..3 {
                j[r][c] += xa[r] * da[c];
            }
        }
    }
    j
}

/// Determinant of a 3×3 matrix.
pub fn det3(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// Inverse of a 3×3 matrix with determinant `det` (caller checks det != 0).
pub fn inv3(m: &[[f64; 3]; 3], det: f64) -> [[f64; 3]; 3] {
    let r = 1.0 / det;
    [
        [
            (m[1][1] * m[2][2] - m[1][2] * m[2][1]) * r,
            (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * r,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * r,
        ],
        [
            (m[1][2] * m[2][0] - m[1][0] * m[2][2]) * r,
            (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * r,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * r,
        ],
        [
            (m[1][0] * m[2][1] - m[1][1] * m[2][0]) * r,
            (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * r,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * r,
        ],
    ]
}

/// Physical gradients g_a = J^{-T} dN_a/dξ, written into `g`; returns det J.
pub fn physical_gradients(x: &[[f64; 3]], d: &[[f64; 3]], g: &mut [[f64; 3]]) -> f64 {
    let j = jacobian(x, d);
    let det = det3(&j);
    if det == 0.0 {
        return 0.0;
    }
    let ji = inv3(&j, det);
    for (ga, da) in g.iter_mut().zip(d) {
        for c in 0..3 {
            ga[c] = ji[0][c] * da[0] + ji[1][c] * da[1] + ji[2][c] * da[2];
        }
    }
    det
}

/// Cross product.
pub fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Difference a - b.
pub fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Dot product.
pub fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
