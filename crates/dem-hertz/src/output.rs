//! Output: VTK PolyData (.vtp) of the particles and CSV of the wall loads over time.

use crate::error::{DemError, Result};
use crate::particles::Particles;
use crate::sim::Simulation;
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
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: String::from("dem-hertz particles"),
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
