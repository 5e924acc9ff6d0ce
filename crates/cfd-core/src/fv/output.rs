//! Point probes over time, and plane / volume output as VTK rectilinear grids (`.vtr`,
//! readable by ParaView).

use std::path::Path;

use serde::{Deserialize, Serialize};
use vtkio::model::{
    Attribute, Attributes, ByteOrder, Coordinates, DataArray, DataSet, Extent,
    RectilinearGridPiece, Version, Vtk,
};

use super::error::FlowError;
use super::grid::SubBox;
use super::solver::FlowSolver;

/// Velocity and pressure at every probe at one instant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProbeSample {
    /// Time, s.
    pub time: f64,
    /// Velocity per probe, m/s.
    pub velocity: Vec<[f64; 3]>,
    /// Pressure per probe, Pa.
    pub pressure: Vec<f64>,
}

/// A set of fixed points sampled over time (trilinear interpolation).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Probes {
    /// Probe positions, m.
    pub points: Vec<[f64; 3]>,
    /// Recorded samples, oldest first.
    pub samples: Vec<ProbeSample>,
}

impl Probes {
    /// Probes at `points`, each checked to lie inside the box of `solver`.
    pub fn new(solver: &FlowSolver, points: Vec<[f64; 3]>) -> Result<Self, FlowError> {
        for &x in &points {
            solver.velocity_at(x)?;
        }
        Ok(Self {
            points,
            samples: Vec::new(),
        })
    }

    /// Samples the current state.
    pub fn record(&mut self, solver: &FlowSolver) -> Result<(), FlowError> {
        let velocity = self
            .points
            .iter()
            .map(|&x| solver.velocity_at(x))
            .collect::<Result<Vec<_>, _>>()?;
        let pressure = self
            .points
            .iter()
            .map(|&x| solver.pressure_at(x))
            .collect::<Result<Vec<_>, _>>()?;
        self.samples.push(ProbeSample {
            time: solver.time(),
            velocity,
            pressure,
        });
        Ok(())
    }

    /// CSV text: `time` then `u_i,v_i,w_i,p_i` per probe.
    pub fn to_csv(&self) -> String {
        let mut out = String::from("time");
        for i in 0..self.points.len() {
            out += &format!(",u{i},v{i},w{i},p{i}");
        }
        out.push('\n');
        for s in &self.samples {
            out += &format!("{:.9e}", s.time);
            for (v, p) in s.velocity.iter().zip(&s.pressure) {
                out += &format!(",{:.9e},{:.9e},{:.9e},{:.9e}", v[0], v[1], v[2], p);
            }
            out.push('\n');
        }
        out
    }
}

/// Writes the cells of `region` as a VTK XML rectilinear grid (`.vtr`) with cell data
/// `pressure`, `velocity` (cell-centred), `fluid_fraction`, `source` and `eddy_viscosity`.
pub fn write_vtk(
    solver: &FlowSolver,
    region: SubBox,
    path: impl AsRef<Path>,
) -> Result<(), FlowError> {
    let path = path.as_ref();
    let grid = solver.grid();
    let n = grid.cells();
    if (0..3).any(|a| region.lo[a] >= region.hi[a] || region.hi[a] > n[a]) {
        return Err(FlowError::InvalidGrid(format!(
            "output region {region:?} outside {n:?}"
        )));
    }
    let coords: [Vec<f64>; 3] =
        std::array::from_fn(|a| grid.face_coordinates(a)[region.lo[a]..=region.hi[a]].to_vec());
    let cells = region.num_cells();
    let (mut p, mut eps, mut nut) = (
        Vec::with_capacity(cells),
        Vec::with_capacity(cells),
        Vec::with_capacity(cells),
    );
    let (mut vel, mut src) = (Vec::with_capacity(3 * cells), Vec::with_capacity(3 * cells));
    for c in region.iter() {
        p.push(solver.pressure(c));
        eps.push(solver.fluid_fraction(c));
        nut.push(solver.eddy_viscosity(c));
        vel.extend(solver.cell_velocity(c));
        src.extend(solver.source(c));
    }
    let scalar = |name: &str, data: Vec<f64>| {
        Attribute::DataArray(DataArray::scalars(name, 1).with_data(data))
    };
    let vector =
        |name: &str, data: Vec<f64>| Attribute::DataArray(DataArray::vectors(name).with_data(data));
    let extent = Extent::Ranges(std::array::from_fn(|a| {
        region.lo[a] as i32..=region.hi[a] as i32
    }));
    let [x, y, z] = coords;
    let piece = RectilinearGridPiece {
        extent,
        coords: Coordinates {
            x: x.into(),
            y: y.into(),
            z: z.into(),
        },
        data: Attributes {
            point: Vec::new(),
            cell: vec![
                scalar("pressure", p),
                vector("velocity", vel),
                scalar("fluid_fraction", eps),
                vector("source", src),
                scalar("eddy_viscosity", nut),
            ],
        },
    };
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: format!("cfd-core flow at t = {} s", solver.time()),
        byte_order: ByteOrder::LittleEndian,
        data: DataSet::inline(piece),
        file_path: None,
    };
    vtk.export(path).map_err(|e| FlowError::Output {
        path: path.display().to_string(),
        reason: e.to_string(),
    })
}

/// Writes the plane of cells with index `index` along `axis` (one cell thick).
pub fn write_vtk_plane(
    solver: &FlowSolver,
    axis: usize,
    index: usize,
    path: impl AsRef<Path>,
) -> Result<(), FlowError> {
    let mut region = solver.grid().whole();
    if axis > 2 || index >= region.hi[axis.min(2)] {
        return Err(FlowError::InvalidGrid(format!(
            "plane {index} along axis {axis} outside the grid"
        )));
    }
    region.lo[axis] = index;
    region.hi[axis] = index + 1;
    write_vtk(solver, region, path)
}
