//! External loads and their consistent nodal force vectors: surface pressure and traction
//! on TRI3/TRI6 faces, gravity and centrifugal body forces, nodal forces.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::assembly::{Tabulated, rules};
use crate::element::{
    ElementOrder, cross, dot, physical_gradients, tri_shape, tri_shape_gradients,
};
use crate::error::{FemError, Result, finite};
use crate::material::Material;
use crate::mesh::TetMesh;
use crate::quadrature;

/// An external load case component.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Load {
    /// Uniform pressure \[Pa\] on a face group; positive pushes into the solid (t = −p n).
    Pressure {
        /// Face group.
        group: String,
        /// Pressure \[Pa\].
        pressure: f64,
    },
    /// One pressure \[Pa\] per face of a face group (a sampled pressure field).
    FacePressures {
        /// Face group.
        group: String,
        /// Pressure per face, in the group's face order.
        pressures: Vec<f64>,
    },
    /// Uniform traction vector \[Pa\] on a face group.
    Traction {
        /// Face group.
        group: String,
        /// Traction \[Pa\].
        traction: [f64; 3],
    },
    /// Gravity: body force ρ g per volume.
    Gravity {
        /// Acceleration of gravity \[m/s²\].
        acceleration: [f64; 3],
    },
    /// Steady rotation: centrifugal body force ρ ω² r⊥ per volume, r⊥ the position
    /// relative to the axis, perpendicular to it.
    Centrifugal {
        /// Angular speed \[rad/s\].
        omega: f64,
        /// A point on the axis \[m\].
        axis_point: [f64; 3],
        /// Axis direction (normalised internally).
        axis_direction: [f64; 3],
    },
    /// A force \[N\] on one node.
    NodalForce {
        /// Node index.
        node: usize,
        /// Force \[N\].
        force: [f64; 3],
    },
}

/// The consistent global load vector (3 per node) of `loads`.
pub fn load_vector(mesh: &TetMesh, material: &Material, loads: &[Load]) -> Result<Vec<f64>> {
    let mut f = vec![0.0; 3 * mesh.num_nodes()];
    for load in loads {
        match load {
            Load::Pressure { group, pressure } => {
                let p = finite("pressure", *pressure)?;
                surface_load(
                    mesh,
                    mesh.face_group(group)?,
                    |_, n| n.map(|v| -p * v),
                    &mut f,
                );
            }
            Load::FacePressures { group, pressures } => {
                let faces = mesh.face_group(group)?;
                let nf = faces.len() / mesh.order().nodes_per_face();
                if pressures.len() != nf {
                    return Err(FemError::InvalidParameter {
                        field: "pressures.len()",
                        value: pressures.len() as f64,
                        limit: "equal to the number of faces in the group",
                    });
                }
                for &p in pressures {
                    finite("pressures", p)?;
                }
                surface_load(mesh, faces, |k, n| n.map(|v| -pressures[k] * v), &mut f);
            }
            Load::Traction { group, traction } => {
                for &t in traction {
                    finite("traction", t)?;
                }
                surface_load(
                    mesh,
                    mesh.face_group(group)?,
                    |_, n| traction.map(|t| t * dot(n, n).sqrt()),
                    &mut f,
                );
            }
            Load::Gravity { acceleration } => {
                for &a in acceleration {
                    finite("acceleration", a)?;
                }
                let rho = material.density();
                body_load(mesh, |_| acceleration.map(|a| rho * a), &mut f);
            }
            Load::Centrifugal {
                omega,
                axis_point,
                axis_direction,
            } => {
                let w2 = finite("omega", *omega)?.powi(2) * material.density();
                let len = dot(*axis_direction, *axis_direction).sqrt();
                if !(len.is_finite() && len > 0.0) {
                    return Err(FemError::InvalidParameter {
                        field: "axis_direction",
                        value: len,
                        limit: "a finite non-zero vector",
                    });
                }
                let a = axis_direction.map(|v| v / len);
                let p0 = *axis_point;
                body_load(
                    mesh,
                    |x| {
                        let d = [x[0] - p0[0], x[1] - p0[1], x[2] - p0[2]];
                        let along = dot(d, a);
                        [0, 1, 2].map(|i| w2 * (d[i] - along * a[i]))
                    },
                    &mut f,
                );
            }
            Load::NodalForce { node, force } => {
                if *node >= mesh.num_nodes() {
                    return Err(FemError::InvalidParameter {
                        field: "node",
                        value: *node as f64,
                        limit: "< number of nodes",
                    });
                }
                for c in 0..3 {
                    f[3 * node + c] += finite("force", force[c])?;
                }
            }
        }
    }
    Ok(f)
}

/// Adds ∫ N_a t dA over outward faces; `traction(face, n)` gets the area-scaled outward
/// normal n = ∂x/∂s × ∂x/∂t and returns the traction times the area scale.
fn surface_load(
    mesh: &TetMesh,
    faces: &[usize],
    traction: impl Fn(usize, [f64; 3]) -> [f64; 3],
    f: &mut [f64],
) {
    let npf = mesh.order().nodes_per_face();
    let rule = match mesh.order() {
        ElementOrder::Linear => quadrature::tri3(),
        ElementOrder::Quadratic => quadrature::tri6(),
    };
    let mut n = [0.0; 6];
    let mut d = [[0.0; 2]; 6];
    for (k, face) in faces.chunks(npf).enumerate() {
        for (q, w) in rule.points.iter().zip(&rule.weights) {
            tri_shape(*q, &mut n[..npf]);
            tri_shape_gradients(*q, &mut d[..npf]);
            let (mut xs, mut xt) = ([0.0; 3], [0.0; 3]);
            for (a, &node) in face.iter().enumerate() {
                let x = mesh.points()[node];
                for i in 0..3 {
                    xs[i] += x[i] * d[a][0];
                    xt[i] += x[i] * d[a][1];
                }
            }
            let t = traction(k, cross(xs, xt));
            for (a, &node) in face.iter().enumerate() {
                for i in 0..3 {
                    f[3 * node + i] += w * n[a] * t[i];
                }
            }
        }
    }
}

/// Adds ∫ N_a b(x) dV over all elements for a body force density b \[N/m³\].
fn body_load(mesh: &TetMesh, b: impl Fn([f64; 3]) -> [f64; 3] + Sync, f: &mut [f64]) {
    let npc = mesh.order().nodes_per_cell();
    let tab = Tabulated::new(&rules(mesh.order()).1, npc);
    let element_forces: Vec<[f64; 30]> = (0..mesh.num_cells())
        .into_par_iter()
        .map(|e| {
            let mut x = [[0.0; 3]; 10];
            let mut g = [[0.0; 3]; 10];
            mesh.cell_coords(e, &mut x[..npc]);
            let mut fe = [0.0; 30];
            for (q, w) in tab.weights.iter().enumerate() {
                let det = physical_gradients(&x[..npc], &tab.grad[q][..npc], &mut g[..npc]);
                let nq = &tab.shape[q];
                let mut xq = [0.0; 3];
                for a in 0..npc {
                    for i in 0..3 {
                        xq[i] += nq[a] * x[a][i];
                    }
                }
                let bq = b(xq);
                for a in 0..npc {
                    for i in 0..3 {
                        fe[3 * a + i] += w * det * nq[a] * bq[i];
                    }
                }
            }
            fe
        })
        .collect();
    for (e, fe) in element_forces.iter().enumerate() {
        for (a, &node) in mesh.cell(e).iter().enumerate() {
            for i in 0..3 {
                f[3 * node + i] += fe[3 * a + i];
            }
        }
    }
}
