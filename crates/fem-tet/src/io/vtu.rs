//! VTU (VTK XML unstructured grid) export of a mesh and, optionally, a static solution.

use vtkio::model::{
    Attribute, Attributes, ByteOrder, CellType, Cells, DataSet, UnstructuredGridPiece, Version,
    VertexNumbers, Vtk,
};

use crate::element::ElementOrder;
use crate::error::{FemError, Result};
use crate::material::von_mises;
use crate::mesh::TetMesh;
use crate::statics::StaticSolution;

/// Writes `mesh` as a `.vtu` file with, when given, point data `displacement`, `stress`
/// and `strain` (6 components xx, yy, zz, xy, yz, zx), `von_mises`, `principal_stress`
/// (σ1 ≥ σ2 ≥ σ3) and cell data `element_von_mises`. VTK's quadratic-tetra node order is
/// this crate's.
pub fn write_vtu(
    path: impl AsRef<std::path::Path>,
    mesh: &TetMesh,
    solution: Option<&StaticSolution>,
) -> Result<()> {
    let cases: Vec<(&str, &StaticSolution)> = solution.map(|s| ("", s)).into_iter().collect();
    write_vtu_cases(path, mesh, &cases)
}

/// Writes `mesh` as a `.vtu` file with the fields of [`write_vtu`] for each of several load
/// cases on it, each field's name prefixed by its case's name and `_` (`case1_von_mises`);
/// an empty name leaves the fields unprefixed.
pub fn write_vtu_cases(
    path: impl AsRef<std::path::Path>,
    mesh: &TetMesh,
    cases: &[(&str, &StaticSolution)],
) -> Result<()> {
    let path = path.as_ref();
    let npc = mesh.order().nodes_per_cell();
    let cell_type = match mesh.order() {
        ElementOrder::Linear => CellType::Tetra,
        ElementOrder::Quadratic => CellType::QuadraticTetra,
    };
    let mut data = Attributes::new();
    for (case, s) in cases {
        let name = |field: &str| {
            if case.is_empty() {
                field.to_owned()
            } else {
                format!("{case}_{field}")
            }
        };
        let flat = |rows: &[[f64; 3]]| rows.iter().flatten().copied().collect::<Vec<f64>>();
        let flat6 = |rows: &[[f64; 6]]| rows.iter().flatten().copied().collect::<Vec<f64>>();
        data.point
            .push(Attribute::vectors(name("displacement")).with_data(flat(&s.displacement)));
        data.point
            .push(Attribute::generic(name("stress"), 6).with_data(flat6(&s.nodal_stress)));
        data.point
            .push(Attribute::generic(name("strain"), 6).with_data(flat6(&s.nodal_strain)));
        data.point
            .push(Attribute::scalars(name("von_mises"), 1).with_data(s.von_mises()));
        data.point.push(
            Attribute::generic(name("principal_stress"), 3)
                .with_data(flat(&s.principal_stresses())),
        );
        data.cell.push(
            Attribute::scalars(name("element_von_mises"), 1)
                .with_data(s.element_stress.iter().map(von_mises).collect::<Vec<f64>>()),
        );
    }
    let vtk = Vtk {
        version: Version::new_xml(1, 0),
        title: "fem-tet".into(),
        byte_order: ByteOrder::LittleEndian,
        file_path: None,
        data: DataSet::inline(UnstructuredGridPiece {
            points: mesh
                .points()
                .iter()
                .flatten()
                .copied()
                .collect::<Vec<f64>>()
                .into(),
            cells: Cells {
                cell_verts: VertexNumbers::XML {
                    connectivity: mesh.cells().iter().map(|&n| n as u64).collect(),
                    offsets: (1..=mesh.num_cells()).map(|e| (e * npc) as u64).collect(),
                },
                types: vec![cell_type; mesh.num_cells()],
            },
            data,
        }),
    };
    vtk.export(path).map_err(|e| FemError::Format {
        path: path.display().to_string(),
        message: format!("VTU export: {e}"),
    })
}
