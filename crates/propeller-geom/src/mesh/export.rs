//! STL and VTK export of the meshes.

use crate::error::GeomError;
use crate::mesh::{SolidMesh, SurfaceMesh, TetOrder};
use std::path::Path;
use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataSet, UnstructuredGridPiece, Version,
    VertexNumbers, Vtk,
};

fn io_error(path: &Path, source: std::io::Error) -> GeomError {
    GeomError::Io {
        path: path.display().to_string(),
        source,
    }
}

impl SurfaceMesh {
    /// Writes a binary STL file (single precision, as the format holds).
    pub fn write_stl(&self, path: impl AsRef<Path>) -> Result<(), GeomError> {
        let path = path.as_ref();
        let f32x3 = |v: [f64; 3]| [v[0] as f32, v[1] as f32, v[2] as f32];
        let triangles: Vec<stl_io::Triangle> = (0..self.triangles.len())
            .map(|i| stl_io::Triangle {
                normal: stl_io::Normal::new(f32x3(self.triangle_normal(i))),
                vertices: self.triangles[i]
                    .map(|k| stl_io::Vertex::new(f32x3(self.vertices[k as usize]))),
            })
            .collect();
        let mut file =
            std::io::BufWriter::new(std::fs::File::create(path).map_err(|e| io_error(path, e))?);
        stl_io::write_stl(&mut file, triangles.iter()).map_err(|e| io_error(path, e))
    }

    /// Writes a VTK unstructured grid: `.vtu` (XML) or `.vtk` (legacy), with the cell
    /// data `tag` ([`crate::mesh::BoundaryTag::code`]), `r_over_r`, `chord_fraction` and
    /// `blade`.
    pub fn write_vtk(&self, path: impl AsRef<Path>) -> Result<(), GeomError> {
        let cells: Vec<Vec<u64>> = self
            .triangles
            .iter()
            .map(|t| t.iter().map(|&k| k as u64).collect())
            .collect();
        let data = vec![
            Attribute::scalars("tag", 1)
                .with_data(self.tags.iter().map(|t| t.code()).collect::<Vec<i32>>()),
            Attribute::scalars("r_over_r", 1)
                .with_data(self.params.iter().map(|p| p[0]).collect::<Vec<f64>>()),
            Attribute::scalars("chord_fraction", 1)
                .with_data(self.params.iter().map(|p| p[1]).collect::<Vec<f64>>()),
            Attribute::scalars("blade", 1).with_data(self.blade.clone()),
        ];
        write_grid(
            path.as_ref(),
            &self.vertices,
            &cells,
            CellType::Triangle,
            data,
        )
    }
}

impl SolidMesh {
    /// Writes the tetrahedra as a VTK unstructured grid (`.vtu` or `.vtk`); TET10 uses
    /// VTK's quadratic tetra, whose node order is the one of [`SolidMesh`].
    pub fn write_vtk(&self, path: impl AsRef<Path>) -> Result<(), GeomError> {
        let cell_type = match self.order {
            TetOrder::Linear => CellType::Tetra,
            TetOrder::Quadratic => CellType::QuadraticTetra,
        };
        let cells: Vec<Vec<u64>> = self
            .tets
            .iter()
            .map(|t| t.iter().map(|&k| k as u64).collect())
            .collect();
        write_grid(path.as_ref(), &self.points, &cells, cell_type, Vec::new())
    }
}

fn write_grid(
    path: &Path,
    points: &[[f64; 3]],
    cells: &[Vec<u64>],
    cell_type: CellType,
    cell_data: Vec<Attribute>,
) -> Result<(), GeomError> {
    let mut offsets = Vec::with_capacity(cells.len());
    let mut connectivity = Vec::new();
    for c in cells {
        connectivity.extend_from_slice(c);
        offsets.push(connectivity.len() as u64);
    }
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: String::from("propeller-geom"),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: points
                .iter()
                .flatten()
                .copied()
                .collect::<Vec<f64>>()
                .into(),
            cells: Cells {
                cell_verts: VertexNumbers::XML {
                    connectivity,
                    offsets,
                },
                types: vec![cell_type; cells.len()],
            },
            data: Attributes {
                point: Vec::new(),
                cell: cell_data,
            },
        }),
    };
    vtk.export(path).map_err(|e| GeomError::Vtk {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}
