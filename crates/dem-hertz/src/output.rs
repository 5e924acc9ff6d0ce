//! Output: VTK PolyData (.vtp) of the particles and of a wall at its current pose, and CSV
//! of the wall loads over time.

use crate::error::{DemError, Result};
use crate::particles::Particles;
use crate::sim::Simulation;
use crate::wall::Wall;
use serde::{Deserialize, Serialize};
use std::io::Write;
use std::path::Path;
use vtkio::model::{
    Attribute, Attributes, ByteOrder, DataArray, DataSet, PolyDataPiece, Version, VertexNumbers,
    Vtk,
};

/// Writes the particles as a VTK XML PolyData file (one vertex per sphere) with the point
/// data `radius`, `velocity`, `angular_velocity`, `force`, `material` and `id`.
pub fn write_particles_vtp(particles: &Particles, path: impl AsRef<Path>) -> Result<()> {
    let path = path.as_ref();
    let n = particles.len();
    let flat = |v: &[[f64; 3]]| v.iter().flatten().copied().collect::<Vec<f64>>();
    let piece = PolyDataPiece {
        points: flat(particles.positions()).into(),
        verts: Some(VertexNumbers::XML {
            connectivity: (0..n as u64).collect(),
            offsets: (1..=n as u64).collect(),
        }),
        lines: None,
        polys: None,
        strips: None,
        data: Attributes {
            point: vec![
                Attribute::DataArray(
                    DataArray::scalars("radius", 1).with_data(particles.radii().to_vec()),
                ),
                Attribute::DataArray(
                    DataArray::vectors("velocity").with_data(flat(particles.velocities())),
                ),
                Attribute::DataArray(
                    DataArray::vectors("angular_velocity")
                        .with_data(flat(particles.angular_velocities())),
                ),
                Attribute::DataArray(
                    DataArray::vectors("force").with_data(flat(particles.forces())),
                ),
                Attribute::DataArray(
                    DataArray::scalars("material", 1).with_data(particles.materials().to_vec()),
                ),
                Attribute::DataArray(
                    DataArray::scalars("id", 1).with_data(particles.ids().to_vec()),
                ),
            ],
            cell: Vec::new(),
        },
    };
    export(piece, "dem-hertz particles", path)
}

/// Writes a wall as a VTK XML PolyData file: its triangles at the wall's current pose (world
/// frame), with the cell data `impulse` (the magnitude of the impulse the particles have
/// put on each triangle since the start or the last [`Wall::reset_loads`], N s) and `force`
/// (the magnitude of each triangle's force during the last step, N). Written at the same
/// instant as [`write_particles_vtp`], the two files show the spheres against the wall.
pub fn write_wall_vtp(wall: &Wall, path: impl AsRef<Path>) -> Result<()> {
    write_wall_piece(wall, Vec::new(), path.as_ref())
}

/// [`write_wall_vtp`] with a third cell array, `mean_force`: the magnitude of each
/// triangle's impulse since `earlier` (a copy of the wall's
/// [`crate::wall::WallLoads::triangle_impulse`] taken `interval_s` seconds before) over
/// `interval_s`, N. That is the mean contact force over the interval, which a time series
/// of frames can show: the last step's `force` is zero between contacts, and a contact
/// lasts a few microseconds.
///
/// Errors if `earlier` does not have one impulse per triangle or `interval_s` is not a
/// positive finite number.
pub fn write_wall_vtp_since(
    wall: &Wall,
    earlier: &[[f64; 3]],
    interval_s: f64,
    path: impl AsRef<Path>,
) -> Result<()> {
    let now = &wall.loads().triangle_impulse;
    if earlier.len() != now.len() {
        return Err(DemError::IndexOutOfRange {
            field: "earlier impulses",
            index: earlier.len(),
            len: now.len(),
        });
    }
    if !(interval_s.is_finite() && interval_s > 0.0) {
        return Err(DemError::InvalidInput {
            field: "interval_s",
            value: interval_s,
            limit: "a positive finite time",
        });
    }
    let mean_force: Vec<[f64; 3]> = now
        .iter()
        .zip(earlier)
        .map(|(j, j0)| [0, 1, 2].map(|k| (j[k] - j0[k]) / interval_s))
        .collect();
    let extra = vec![Attribute::DataArray(
        DataArray::scalars("mean_force", 1).with_data(magnitudes(&mean_force)),
    )];
    write_wall_piece(wall, extra, path.as_ref())
}

/// The Euclidean length of each vector.
fn magnitudes(v: &[[f64; 3]]) -> Vec<f64> {
    v.iter()
        .map(|f| (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt())
        .collect()
}

/// The wall's triangles at its pose with `impulse`, `force` and the `extra` cell data.
fn write_wall_piece(wall: &Wall, extra: Vec<Attribute>, path: &Path) -> Result<()> {
    let points: Vec<f64> = wall
        .vertices()
        .into_iter()
        .flat_map(|v| wall.to_world(v))
        .collect();
    let triangles = wall.triangles();
    let loads = wall.loads();
    let mut cell = vec![
        Attribute::DataArray(
            DataArray::scalars("impulse", 1).with_data(magnitudes(&loads.triangle_impulse)),
        ),
        Attribute::DataArray(
            DataArray::scalars("force", 1).with_data(magnitudes(&loads.triangle_force)),
        ),
    ];
    cell.extend(extra);
    let piece = PolyDataPiece {
        points: points.into(),
        verts: None,
        lines: None,
        polys: Some(VertexNumbers::XML {
            connectivity: triangles.iter().flatten().map(|&v| v as u64).collect(),
            offsets: (1..=triangles.len() as u64).map(|k| 3 * k).collect(),
        }),
        strips: None,
        data: Attributes {
            point: Vec::new(),
            cell,
        },
    };
    export(piece, "dem-hertz wall", path)
}

/// Writes one PolyData piece as a VTK XML file.
fn export(piece: PolyDataPiece, title: &str, path: &Path) -> Result<()> {
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: title.into(),
        byte_order: ByteOrder::LittleEndian,
        data: DataSet::inline(piece),
        file_path: None,
    };
    vtk.export(path).map_err(|e| DemError::Output {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// One sample of the loads on one wall.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct WallLoadSample {
    /// Time \[s\].
    pub time: f64,
    /// Wall index.
    pub wall: usize,
    /// Total force on the wall, world frame \[N\].
    pub force: [f64; 3],
    /// Torque about the wall centre, world frame [N m].
    pub torque: [f64; 3],
    /// Impacts so far.
    pub impact_count: u64,
}

/// A time history of the wall loads, written as CSV.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct WallLoadLog {
    /// The samples, in recording order.
    pub samples: Vec<WallLoadSample>,
}

impl WallLoadLog {
    /// An empty log.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records the current loads of every wall.
    pub fn record(&mut self, sim: &Simulation) {
        for (w, wall) in sim.walls().iter().enumerate() {
            let l = wall.loads();
            self.samples.push(WallLoadSample {
                time: sim.time(),
                wall: w,
                force: l.force,
                torque: l.torque,
                impact_count: l.impact_count,
            });
        }
    }

    /// Writes `time,wall,fx,fy,fz,tx,ty,tz,impacts` rows.
    pub fn write_csv(&self, path: impl AsRef<Path>) -> Result<()> {
        let path = path.as_ref();
        let err = |e: std::io::Error| DemError::Output {
            path: path.display().to_string(),
            message: e.to_string(),
        };
        let mut f = std::io::BufWriter::new(std::fs::File::create(path).map_err(err)?);
        writeln!(f, "time_s,wall,fx_n,fy_n,fz_n,tx_nm,ty_nm,tz_nm,impacts").map_err(err)?;
        for s in &self.samples {
            writeln!(
                f,
                "{:e},{},{:e},{:e},{:e},{:e},{:e},{:e},{}",
                s.time,
                s.wall,
                s.force[0],
                s.force[1],
                s.force[2],
                s.torque[0],
                s.torque[1],
                s.torque[2],
                s.impact_count
            )
            .map_err(err)?;
        }
        f.flush().map_err(err)
    }
}
