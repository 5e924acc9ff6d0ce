//! CalculiX `.inp` export of a complete static model (mesh, material, Dirichlet conditions,
//! loads), so that a result can be cross-checked with `ccx`. Numbers are written with 13
//! significant digits: ccx reads at most 20 characters per field.

use std::fmt::Write as _;

use crate::assembly::{Dirichlet, Target};
use crate::element::ElementOrder;
use crate::error::{FemError, Result};
use crate::loads::{Load, load_vector};
use crate::material::Material;
use crate::mesh::TetMesh;

/// CalculiX face label (P1..P4) of each local face of [`crate::element::TET_FACES`].
const CCX_FACE: [usize; 4] = [1, 2, 3, 4];

/// What to export.
#[derive(Clone, Copy, Debug)]
pub struct InpModel<'a> {
    /// The mesh.
    pub mesh: &'a TetMesh,
    /// The material.
    pub material: &'a Material,
    /// Dirichlet conditions.
    pub constraints: &'a [Dirichlet],
    /// One static load case.
    pub loads: &'a [Load],
}

/// Writes the model as a CalculiX deck: C3D4/C3D10 elements (node order identical to this
/// crate's), a node set per group, `*BOUNDARY`, pressures as `*DLOAD P` on element faces,
/// gravity and rotation as `*DLOAD GRAV`/`CENTRIF`, tractions and nodal forces as
/// `*CLOAD` with this crate's consistent nodal forces. Requests U and S output.
pub fn write_inp(path: impl AsRef<std::path::Path>, model: &InpModel<'_>) -> Result<()> {
    let path = path.as_ref();
    let text = inp_text(model)?;
    std::fs::write(path, text).map_err(|source| FemError::Io {
        path: path.display().to_string(),
        source,
    })
}

fn inp_text(m: &InpModel<'_>) -> Result<String> {
    let mesh = m.mesh;
    let mut s = String::with_capacity(64 * mesh.num_nodes() + 96 * mesh.num_cells());
    let w = |s: &mut String, line: std::fmt::Arguments<'_>| {
        let _ = s.write_fmt(line);
    };
    s.push_str("*HEADING\nfem-tet model\n*NODE, NSET=NALL\n");
    for (i, p) in mesh.points().iter().enumerate() {
        w(
            &mut s,
            format_args!("{}, {:.12e}, {:.12e}, {:.12e}\n", i + 1, p[0], p[1], p[2]),
        );
    }
    let ty = match mesh.order() {
        ElementOrder::Linear => "C3D4",
        ElementOrder::Quadratic => "C3D10",
    };
    w(&mut s, format_args!("*ELEMENT, TYPE={ty}, ELSET=EALL\n"));
    for e in 0..mesh.num_cells() {
        let ids: Vec<String> = mesh.cell(e).iter().map(|n| (n + 1).to_string()).collect();
        w(&mut s, format_args!("{}, {}\n", e + 1, ids.join(", ")));
    }
    let mut set_names = Vec::new();
    for (k, bc) in m.constraints.iter().enumerate() {
        let nodes = match &bc.target {
            Target::Group(g) => mesh.group_nodes(g)?,
            Target::Nodes(v) => v.clone(),
        };
        let name = format!("BC{k}");
        write_nset(&mut s, &name, &nodes);
        set_names.push(name);
    }
    let mat = m.material;
    w(
        &mut s,
        format_args!(
            "*MATERIAL, NAME=M1\n*ELASTIC\n{:.12e}, {:.12e}\n",
            mat.young(),
            mat.poisson()
        ),
    );
    if mat.density() > 0.0 {
        w(&mut s, format_args!("*DENSITY\n{:.12e}\n", mat.density()));
    }
    s.push_str("*SOLID SECTION, ELSET=EALL, MATERIAL=M1\n*BOUNDARY\n");
    for (bc, name) in m.constraints.iter().zip(&set_names) {
        for (c, v) in bc.components.iter().enumerate() {
            if let Some(v) = v {
                w(&mut s, format_args!("{name}, {0}, {0}, {v:.12e}\n", c + 1));
            }
        }
    }
    s.push_str("*STEP\n*STATIC\n");
    write_loads(&mut s, m)?;
    s.push_str("*NODE FILE\nU\n*EL FILE\nS\n*END STEP\n");
    Ok(s)
}

fn write_loads(s: &mut String, m: &InpModel<'_>) -> Result<()> {
    let mesh = m.mesh;
    let npf = mesh.order().nodes_per_face();
    let mut cload = Vec::new();
    let mut dload = String::new();
    for load in m.loads {
        match load {
            Load::Pressure { group, pressure } => {
                let n = mesh.face_group(group)?.len() / npf;
                write_face_pressures(&mut dload, mesh, group, &vec![*pressure; n])?;
            }
            Load::FacePressures { group, pressures } => {
                write_face_pressures(&mut dload, mesh, group, pressures)?
            }
            Load::Gravity { acceleration } => {
                let g = acceleration.iter().map(|a| a * a).sum::<f64>().sqrt();
                if g > 0.0 {
                    let d = acceleration.map(|a| a / g);
                    let _ = writeln!(
                        dload,
                        "EALL, GRAV, {g:.12e}, {:.12e}, {:.12e}, {:.12e}",
                        d[0], d[1], d[2]
                    );
                }
            }
            Load::Centrifugal {
                omega,
                axis_point: p,
                axis_direction: a,
            } => {
                let _ = writeln!(
                    dload,
                    "EALL, CENTRIF, {:.12e}, {:.12e}, {:.12e}, {:.12e}, {:.12e}, {:.12e}, {:.12e}",
                    omega * omega,
                    p[0],
                    p[1],
                    p[2],
                    a[0],
                    a[1],
                    a[2]
                );
            }
            Load::Traction { .. } | Load::NodalForce { .. } => cload.push(load.clone()),
        }
    }
    if !cload.is_empty() {
        let f = load_vector(mesh, m.material, &cload)?;
        s.push_str("*CLOAD\n");
        // Round-off residues (corner nodes of TRI6 faces carry exactly zero) are dropped.
        let max = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (g, v) in f.iter().enumerate() {
            if v.abs() > 1e-12 * max {
                let _ = writeln!(s, "{}, {}, {v:.12e}", g / 3 + 1, g % 3 + 1);
            }
        }
    }
    if !dload.is_empty() {
        s.push_str("*DLOAD\n");
        s.push_str(&dload);
    }
    Ok(())
}

fn write_face_pressures(
    out: &mut String,
    mesh: &TetMesh,
    group: &str,
    pressures: &[f64],
) -> Result<()> {
    let npf = mesh.order().nodes_per_face();
    let faces = mesh.face_group(group)?;
    if pressures.len() != faces.len() / npf {
        return Err(FemError::InvalidParameter {
            field: "pressures.len()",
            value: pressures.len() as f64,
            limit: "one per face",
        });
    }
    let lookup = mesh.face_lookup();
    for (f, p) in faces.chunks(npf).zip(pressures) {
        let mut key = [f[0], f[1], f[2]];
        key.sort_unstable();
        if let Some(&(e, lf)) = lookup.get(&key) {
            let _ = writeln!(out, "{}, P{}, {p:.12e}", e + 1, CCX_FACE[lf]);
        }
    }
    Ok(())
}

fn write_nset(s: &mut String, name: &str, nodes: &[usize]) {
    let _ = writeln!(s, "*NSET, NSET={name}");
    for chunk in nodes.chunks(10) {
        let ids: Vec<String> = chunk.iter().map(|n| (n + 1).to_string()).collect();
        let _ = writeln!(s, "{},", ids.join(", "));
    }
}
