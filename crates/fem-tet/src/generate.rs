//! Structured mesh generators: a box split into tetrahedra and the same box mapped to
//! curved shapes (annular sectors). Tests and benchmarks use them, so that no external
//! mesher is needed.

use crate::element::ElementOrder;
use crate::error::{FemError, Result};
use crate::mesh::TetMesh;

/// Face group names of the parameter box, in the order −u, +u, −v, +v, −w, +w.
const SIDES: [&str; 6] = ["x0", "x1", "y0", "y1", "z0", "z1"];

/// A box \[0, lx\] × \[0, ly\] × \[0, lz\] with `divisions` cells per direction, each cell
/// split into 6 tetrahedra (Kuhn split, conforming between cells). Face groups `x0`, `x1`,
/// `y0`, `y1`, `z0`, `z1` hold the six sides.
pub fn box_mesh(lengths: [f64; 3], divisions: [usize; 3], order: ElementOrder) -> Result<TetMesh> {
    for (field, l) in ["lengths[0]", "lengths[1]", "lengths[2]"]
        .into_iter()
        .zip(lengths)
    {
        crate::error::positive(field, l)?;
    }
    mapped_box(divisions, order, |u| {
        [u[0] * lengths[0], u[1] * lengths[1], u[2] * lengths[2]]
    })
}

/// An annular sector r ∈ \[r_in, r_out\], θ ∈ \[0, angle\] about the z axis, z ∈ \[0,
/// thickness\], with `divisions` = (radial, angular, through-thickness) cells. TET10 midside
/// nodes lie on the true arcs (isoparametric curved edges). Face groups: `inner`, `outer`,
/// `theta0` (the y = 0 side), `theta1`, `bottom`, `top`.
pub fn annulus_sector(
    r_in: f64,
    r_out: f64,
    angle: f64,
    thickness: f64,
    divisions: [usize; 3],
    order: ElementOrder,
) -> Result<TetMesh> {
    crate::error::positive("r_in", r_in)?;
    crate::error::positive("thickness", thickness)?;
    if r_out.is_nan() || r_out <= r_in {
        return Err(FemError::InvalidParameter {
            field: "r_out",
            value: r_out,
            limit: "> r_in",
        });
    }
    if !(angle > 0.0 && angle <= std::f64::consts::PI) {
        return Err(FemError::InvalidParameter {
            field: "angle",
            value: angle,
            limit: "in (0, pi]",
        });
    }
    let mut mesh = mapped_box(divisions, order, |u| {
        let r = r_in + (r_out - r_in) * u[0];
        let t = angle * u[1];
        [r * t.cos(), r * t.sin(), thickness * u[2]]
    })?;
    for (old, new) in SIDES
        .iter()
        .zip(["inner", "outer", "theta0", "theta1", "bottom", "top"])
    {
        let faces = mesh.face_group(old)?.to_vec();
        mesh.add_face_group(new, &faces)?;
    }
    Ok(mesh)
}

/// The unit cube with `divisions` cells, mapped point-wise by `map` (which must preserve
/// orientation). Face groups `x0` … `z1` name the sides of the unit cube.
pub fn mapped_box(
    divisions: [usize; 3],
    order: ElementOrder,
    map: impl Fn([f64; 3]) -> [f64; 3],
) -> Result<TetMesh> {
    let [nx, ny, nz] = divisions;
    if nx == 0 || ny == 0 || nz == 0 {
        return Err(FemError::InvalidParameter {
            field: "divisions",
            value: nx.min(ny).min(nz) as f64,
            limit: ">= 1 in every direction",
        });
    }
    let id = |i: usize, j: usize, k: usize| i + (nx + 1) * (j + (ny + 1) * k);
    let mut points = Vec::with_capacity((nx + 1) * (ny + 1) * (nz + 1));
    for k in 0..=nz {
        for j in 0..=ny {
            for i in 0..=nx {
                points.push([
                    i as f64 / nx as f64,
                    j as f64 / ny as f64,
                    k as f64 / nz as f64,
                ]);
            }
        }
    }
    let mut cells = Vec::with_capacity(24 * nx * ny * nz);
    // Kuhn split: the 6 monotone lattice paths from (0,0,0) to (1,1,1).
    const PATHS: [[usize; 3]; 6] = [
        [0, 1, 2],
        [0, 2, 1],
        [1, 0, 2],
        [1, 2, 0],
        [2, 0, 1],
        [2, 1, 0],
    ];
    for k in 0..nz {
        for j in 0..ny {
            for i in 0..nx {
                for path in PATHS {
                    let mut c = [i, j, k];
                    let mut tet = [id(i, j, k), 0, 0, 0];
                    for (s, &axis) in path.iter().enumerate() {
                        c[axis] += 1;
                        tet[s + 1] = id(c[0], c[1], c[2]);
                    }
                    if is_odd(path) {
                        tet.swap(1, 2);
                    }
                    cells.extend_from_slice(&tet);
                }
            }
        }
    }
    let mut mesh = TetMesh::new(points, ElementOrder::Linear, cells)?;
    let eps = 1e-12;
    for (s, name) in SIDES.iter().enumerate() {
        let (axis, at) = (s / 2, (s % 2) as f64);
        mesh.add_face_group_where(name, None, |c, _| (c[axis] - at).abs() < eps)?;
    }
    if order == ElementOrder::Quadratic {
        mesh = mesh.to_quadratic();
    }
    mesh.map_points(map)
}

fn is_odd(p: [usize; 3]) -> bool {
    let inversions = (p[0] > p[1]) as u8 + (p[0] > p[2]) as u8 + (p[1] > p[2]) as u8;
    inversions % 2 == 1
}
