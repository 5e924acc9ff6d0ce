//! Patch test: an affine displacement prescribed on the boundary of a distorted patch is
//! reproduced exactly inside, with the constant stress of Hooke's law.

use fem_tet::{Dirichlet, ElementOrder, Material, StaticAnalysis, Target, TetMesh, generate};

const GRAD: [[f64; 3]; 3] = [
    [1e-3, 2e-4, -3e-4],
    [5e-4, -7e-4, 1e-4],
    [-2e-4, 3e-4, 4e-4],
];

fn exact(p: [f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| {
        1e-4 * (i as f64 + 1.0) + GRAD[i][0] * p[0] + GRAD[i][1] * p[1] + GRAD[i][2] * p[2]
    })
}

/// A 3×3×3 Kuhn cube with interior corner nodes moved (straight edges, so that the TET10
/// Jacobian stays constant and its quadrature exact).
fn distorted(order: ElementOrder) -> TetMesh {
    let m = generate::box_mesh([1.0, 1.0, 1.0], [3, 3, 3], ElementOrder::Linear).unwrap();
    let m = m
        .map_points(|p| {
            let interior = p.iter().all(|&c| c > 1e-9 && c < 1.0 - 1e-9);
            if interior {
                [
                    p[0] + 0.07 * (7.0 * p[1]).sin(),
                    p[1] + 0.06 * (5.0 * p[2]).cos(),
                    p[2] - 0.05 * (3.0 * p[0]).sin(),
                ]
            } else {
                p
            }
        })
        .unwrap();
    if order == ElementOrder::Quadratic {
        m.to_quadratic()
    } else {
        m
    }
}

fn check(order: ElementOrder) {
    let mesh = distorted(order);
    let steel = Material::new(210e9, 0.3, 0.0).unwrap();
    let mut boundary: Vec<usize> = Vec::new();
    for g in ["x0", "x1", "y0", "y1", "z0", "z1"] {
        boundary.extend(mesh.group_nodes(g).unwrap());
    }
    boundary.sort_unstable();
    boundary.dedup();
    let bcs: Vec<Dirichlet> = boundary
        .iter()
        .map(|&n| Dirichlet {
            target: Target::Nodes(vec![n]),
            components: exact(mesh.points()[n]).map(Some),
        })
        .collect();
    let s = StaticAnalysis::new(&mesh, steel, &bcs)
        .unwrap()
        .solve(&[])
        .unwrap();
    let strain = [GRAD[0][0], GRAD[1][1], GRAD[2][2]];
    let sigma = steel.stress_from_gradient(&GRAD);
    let scale = sigma.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for (n, p) in mesh.points().iter().enumerate() {
        let u = exact(*p);
        for i in 0..3 {
            assert!(
                (s.displacement[n][i] - u[i]).abs() <= 1e-10 * 1e-3,
                "{order:?} node {n}"
            );
        }
        for k in 0..6 {
            assert!(
                (s.nodal_stress[n][k] - sigma[k]).abs() <= 1e-10 * scale,
                "{order:?} stress node {n}"
            );
        }
        for i in 0..3 {
            assert!((s.nodal_strain[n][i] - strain[i]).abs() <= 1e-10 * 1e-3);
        }
    }
    for st in &s.element_stress {
        for k in 0..6 {
            assert!((st[k] - sigma[k]).abs() <= 1e-10 * scale);
        }
    }
    // Reactions balance: no external load, so they sum to zero.
    let r = s.reaction_force.iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!(r <= 1e-10 * scale, "{r}");
}

#[test]
fn patch_test_tet4() {
    check(ElementOrder::Linear);
}

#[test]
fn patch_test_tet10() {
    check(ElementOrder::Quadratic);
}
