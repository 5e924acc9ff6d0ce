//! Failure modes: each is a clear error naming what is wrong, never NaN.

use fem_tet::{
    Dirichlet, ElementOrder, FemError, Material, StaticAnalysis, Target, TetMesh, generate,
};

fn unit_tet() -> Vec<[f64; 3]> {
    vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ]
}

#[test]
fn no_constraints_is_an_error() {
    let mesh = generate::box_mesh([1.0, 0.1, 0.1], [4, 1, 1], ElementOrder::Quadratic).unwrap();
    let mat = Material::new(1e9, 0.3, 1.0).unwrap();
    let err = StaticAnalysis::new(&mesh, mat, &[]).err().unwrap();
    assert!(
        matches!(err, FemError::Unconstrained { free_modes: 6, .. }),
        "{err}"
    );
    // Fixing a single node leaves the three rotations free.
    let one = [Dirichlet {
        target: Target::Nodes(vec![0]),
        components: [Some(0.0); 3],
    }];
    let err = StaticAnalysis::new(&mesh, mat, &one).err().unwrap();
    assert!(
        matches!(err, FemError::Unconstrained { free_modes: 3, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("rotation"), "{err}");
}

#[test]
fn unconstrained_second_part_is_an_error() {
    let mut pts = unit_tet();
    pts.extend(unit_tet().iter().map(|p| [p[0] + 5.0, p[1], p[2]]));
    let mut mesh = TetMesh::new(pts, ElementOrder::Linear, vec![0, 1, 2, 3, 4, 5, 6, 7]).unwrap();
    mesh.add_node_set("first", &[0, 1, 2, 3]).unwrap();
    let mat = Material::new(1e9, 0.3, 1.0).unwrap();
    let err = StaticAnalysis::new(&mesh, mat, &[Dirichlet::fixed("first")])
        .err()
        .unwrap();
    assert!(
        matches!(
            err,
            FemError::Unconstrained {
                free_modes: 6,
                node: 4,
                ..
            }
        ),
        "{err}"
    );
}

#[test]
fn inverted_element_is_named() {
    let mut cells: Vec<usize> = (0..4).collect();
    let mut pts = unit_tet();
    pts.push([1.0, 1.0, 1.0]);
    cells.extend_from_slice(&[1, 2, 3, 4]);
    cells.extend_from_slice(&[1, 3, 2, 4]); // inverted
    let err = TetMesh::new(pts, ElementOrder::Linear, cells).unwrap_err();
    assert!(
        matches!(err, FemError::InvertedElement { element: 2, .. }),
        "{err}"
    );
    assert!(err.to_string().contains("element 2"));
}

#[test]
fn inverted_tet10_midside_is_named() {
    let mesh = generate::box_mesh([1.0, 1.0, 1.0], [1, 1, 1], ElementOrder::Quadratic).unwrap();
    // Pull the first element's 01 midside node far beyond its edge: the Jacobian turns negative.
    let m = mesh.cell(0)[4];
    let cells = mesh.cells().to_vec();
    let mut pts = mesh.points().to_vec();
    let (a, b) = (pts[cells[0]], pts[cells[1]]);
    pts[m] = [0, 1, 2].map(|i| a[i] + 2.0 * (b[i] - a[i]));
    let err = TetMesh::new(pts, ElementOrder::Quadratic, cells).unwrap_err();
    assert!(matches!(err, FemError::InvertedElement { .. }), "{err}");
}

#[test]
fn zero_volume_element_is_named() {
    let mut pts = unit_tet();
    pts.push([0.5, 0.5, 0.0]); // coplanar with nodes 0, 1, 2
    let err = TetMesh::new(pts, ElementOrder::Linear, vec![0, 1, 2, 3, 0, 1, 2, 4]).unwrap_err();
    assert!(
        matches!(err, FemError::ZeroVolumeElement { element: 1, .. }),
        "{err}"
    );
}

#[test]
fn poisson_ratio_at_or_above_half_is_refused() {
    for nu in [0.5, 0.6, -0.1, f64::NAN] {
        let err = Material::new(1e9, nu, 1.0).unwrap_err();
        assert!(err.to_string().contains("poisson"), "{err}");
    }
    assert!(
        Material::new(0.0, 0.3, 1.0)
            .unwrap_err()
            .to_string()
            .contains("young")
    );
    assert!(
        Material::new(1e9, 0.3, -1.0)
            .unwrap_err()
            .to_string()
            .contains("density")
    );
}

#[test]
fn unknown_group_and_outside_probe() {
    let mesh = generate::box_mesh([1.0, 1.0, 1.0], [1, 1, 1], ElementOrder::Linear).unwrap();
    let mat = Material::new(1e9, 0.3, 1.0).unwrap();
    let err = StaticAnalysis::new(&mesh, mat, &[Dirichlet::fixed("root")])
        .err()
        .unwrap();
    assert!(
        err.to_string().contains("root") && err.to_string().contains("x0"),
        "{err}"
    );
    let s = StaticAnalysis::new(&mesh, mat, &[Dirichlet::fixed("x0")])
        .unwrap()
        .solve(&[])
        .unwrap();
    assert!(matches!(
        fem_tet::probe(&mesh, &s, [2.0, 0.0, 0.0]),
        Err(FemError::ProbeOutside(..))
    ));
}
