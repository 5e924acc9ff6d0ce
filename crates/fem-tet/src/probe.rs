//! Point probes: the element containing a point, found by inverting the isoparametric map,
//! and the displacement and stress interpolated there.

use serde::{Deserialize, Serialize};

use crate::element::{det3, inv3, jacobian, sub, tet_shape, tet_shape_gradients};
use crate::error::{FemError, Result};
use crate::material::von_mises;
use crate::mesh::TetMesh;
use crate::statics::StaticSolution;
use crate::submodel::{Locator, interpolate};

/// Tolerance on the barycentric coordinates for "inside" (points on faces are inside).
pub(crate) const INSIDE_TOL: f64 = 1e-8;

/// Result of a probe.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Probe {
    /// The probed point \[m\].
    pub point: [f64; 3],
    /// Element that contains it.
    pub element: usize,
    /// Reference coordinates (ξ, η, ζ) in that element.
    pub local: [f64; 3],
    /// Interpolated displacement \[m\].
    pub displacement: [f64; 3],
    /// Recovered nodal stress interpolated with the element's shape functions \[Pa\],
    /// order xx, yy, zz, xy, yz, zx.
    pub stress: [f64; 6],
    /// Von Mises stress of `stress` \[Pa\].
    pub von_mises: f64,
}

/// Evaluates `solution` at `point` by interpolation in the element that contains it.
pub fn probe(mesh: &TetMesh, solution: &StaticSolution, point: [f64; 3]) -> Result<Probe> {
    let (element, local) =
        locate(mesh, point).ok_or(FemError::ProbeOutside(point[0], point[1], point[2]))?;
    let stress = interpolate(mesh, &solution.nodal_stress, element, local);
    Ok(Probe {
        point,
        element,
        local,
        displacement: interpolate(mesh, &solution.displacement, element, local),
        stress,
        von_mises: von_mises(&stress),
    })
}

/// The element containing `p` and the reference coordinates of `p` in it; among several
/// candidates (p on a shared face) the one where p lies deepest inside. For many points on
/// one mesh, build one [`Locator`] instead.
pub fn locate(mesh: &TetMesh, p: [f64; 3]) -> Option<(usize, [f64; 3])> {
    Locator::new(mesh).locate(p)
}

/// Reference coordinates of `p`: the straight-tetrahedron solution, refined by Newton
/// iterations on the isoparametric map for TET10.
pub(crate) fn inverse_map(x: &[[f64; 3]], p: [f64; 3]) -> Option<[f64; 3]> {
    let j = [sub(x[1], x[0]), sub(x[2], x[0]), sub(x[3], x[0])];
    let jt = [
        [j[0][0], j[1][0], j[2][0]],
        [j[0][1], j[1][1], j[2][1]],
        [j[0][2], j[1][2], j[2][2]],
    ];
    let det = det3(&jt);
    if det == 0.0 {
        return None;
    }
    let inv = inv3(&jt, det);
    let d = sub(p, x[0]);
    let mut xi = [0, 1, 2].map(|r| inv[r][0] * d[0] + inv[r][1] * d[1] + inv[r][2] * d[2]);
    if x.len() == 10 {
        let mut n = [0.0; 10];
        let mut g = [[0.0; 3]; 10];
        for _ in 0..20 {
            tet_shape(xi, &mut n);
            tet_shape_gradients(xi, &mut g);
            let mut xq = [0.0; 3];
            for (a, xa) in x.iter().enumerate() {
                for i in 0..3 {
                    xq[i] += n[a] * xa[i];
                }
            }
            let r = sub(p, xq);
            let jm = jacobian(x, &g);
            let dj = det3(&jm);
            if dj == 0.0 {
                return None;
            }
            let ji = inv3(&jm, dj);
            let step = [0, 1, 2].map(|k| ji[k][0] * r[0] + ji[k][1] * r[1] + ji[k][2] * r[2]);
            for k in 0..3 {
                xi[k] += step[k];
            }
            if step.iter().map(|s| s.abs()).fold(0.0, f64::max) < 1e-13 {
                break;
            }
        }
    }
    Some(xi)
}
