//! Property tests: element stiffness symmetry, rigid-body null space and positivity;
//! quadrature exactness; stress invariants.

use fem_tet::element::{TET_EDGES, tet_shape};
use fem_tet::material::{principal_stresses, von_mises};
use fem_tet::quadrature;
use fem_tet::{Material, assembly::element_stiffness_matrix};
use proptest::prelude::*;

fn tet10(c: [[f64; 3]; 4]) -> Vec<[f64; 3]> {
    let mut x = c.to_vec();
    for [i, j] in TET_EDGES {
        x.push([0, 1, 2].map(|q| 0.5 * (c[i][q] + c[j][q])));
    }
    x
}

fn corners() -> impl Strategy<Value = [[f64; 3]; 4]> {
    proptest::array::uniform4(proptest::array::uniform3(-0.3f64..0.3)).prop_map(|d| {
        let base = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ];
        [0, 1, 2, 3].map(|a| [0, 1, 2].map(|q| base[a][q] + d[a][q]))
    })
}

fn volume(c: &[[f64; 3]; 4]) -> f64 {
    let v = |a: usize| [0, 1, 2].map(|q| c[a][q] - c[0][q]);
    let (a, b, d) = (v(1), v(2), v(3));
    a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
        + a[2] * (b[0] * d[1] - b[1] * d[0])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// K_e is symmetric, annihilates the six rigid-body motions and is positive
    /// semi-definite, for TET4 and TET10 of any (non-degenerate) shape.
    #[test]
    fn element_stiffness_is_symmetric_with_rigid_null_space(c in corners(), probe in proptest::collection::vec(-1.0f64..1.0, 30)) {
        prop_assume!(volume(&c) > 0.05);
        let mat = Material::new(1.0, 0.3, 1.0).unwrap();
        for x in [c.to_vec(), tet10(c)] {
            let k = element_stiffness_matrix(&x, &mat).unwrap();
            let nd = 3 * x.len();
            let scale = k.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for i in 0..nd { for j in 0..nd {
                prop_assert!((k[i * nd + j] - k[j * nd + i]).abs() <= 1e-12 * scale);
            }}
            let rigid = |m: usize, p: [f64; 3]| -> [f64; 3] {
                match m { 0 => [1.0, 0.0, 0.0], 1 => [0.0, 1.0, 0.0], 2 => [0.0, 0.0, 1.0],
                          3 => [0.0, -p[2], p[1]], 4 => [p[2], 0.0, -p[0]], _ => [-p[1], p[0], 0.0] }
            };
            for m in 0..6 {
                let u: Vec<f64> = x.iter().flat_map(|p| rigid(m, *p)).collect();
                for i in 0..nd {
                    let f: f64 = (0..nd).map(|j| k[i * nd + j] * u[j]).sum();
                    prop_assert!(f.abs() <= 1e-10 * scale * nd as f64, "mode {m}: {f}");
                }
            }
            let v = &probe[..nd];
            let e: f64 = (0..nd).map(|i| v[i] * (0..nd).map(|j| k[i * nd + j] * v[j]).sum::<f64>()).sum();
            prop_assert!(e >= -1e-12 * scale);
        }
    }

    /// Von Mises is invariant under rotation; principal stresses sum to the trace.
    #[test]
    fn stress_invariants(s in proptest::array::uniform6(-1e8f64..1e8), angle in 0.0f64..6.3) {
        let p = principal_stresses(&s);
        prop_assert!((p[0] + p[1] + p[2] - (s[0] + s[1] + s[2])).abs() <= 1e-6 * 1e8);
        prop_assert!(p[0] >= p[1] && p[1] >= p[2]);
        // Rotate about z by `angle`.
        let (c, sn) = (angle.cos(), angle.sin());
        let r = [[c, -sn, 0.0], [sn, c, 0.0], [0.0, 0.0, 1.0]];
        let t = [[s[0], s[3], s[5]], [s[3], s[1], s[4]], [s[5], s[4], s[2]]];
        let mut rt = [[0.0; 3]; 3];
        for i in 0..3 { for j in 0..3 { for a in 0..3 { for b in 0..3 {
            rt[i][j] += r[i][a] * t[a][b] * r[j][b];
        }}}}
        let s2 = [rt[0][0], rt[1][1], rt[2][2], rt[0][1], rt[1][2], rt[2][0]];
        prop_assert!((von_mises(&s) - von_mises(&s2)).abs() <= 1e-6 * 1e8);
    }
}

fn factorial(n: usize) -> f64 {
    (1..=n).map(|k| k as f64).product()
}

/// Each rule integrates every monomial up to its degree exactly:
/// ∫ ξ^a η^b ζ^c dV = a! b! c! / (a+b+c+3)! on the reference tetrahedron.
#[test]
fn quadrature_rules_are_exact_to_their_degree() {
    for rule in [quadrature::tet1(), quadrature::tet4(), quadrature::tet11()] {
        for a in 0..=rule.degree {
            for b in 0..=rule.degree - a {
                for c in 0..=rule.degree - a - b {
                    let q: f64 = rule
                        .points
                        .iter()
                        .zip(&rule.weights)
                        .map(|(p, w)| {
                            w * p[0].powi(a as i32) * p[1].powi(b as i32) * p[2].powi(c as i32)
                        })
                        .sum();
                    let exact =
                        factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3);
                    assert!(
                        (q - exact).abs() < 1e-14,
                        "tet degree {} monomial {a}{b}{c}: {q} vs {exact}",
                        rule.degree
                    );
                }
            }
        }
    }
    for rule in [quadrature::tri3(), quadrature::tri6()] {
        for a in 0..=rule.degree {
            for b in 0..=rule.degree - a {
                let q: f64 = rule
                    .points
                    .iter()
                    .zip(&rule.weights)
                    .map(|(p, w)| w * p[0].powi(a as i32) * p[1].powi(b as i32))
                    .sum();
                let exact = factorial(a) * factorial(b) / factorial(a + b + 2);
                assert!(
                    (q - exact).abs() < 1e-14,
                    "tri degree {} monomial {a}{b}: {q} vs {exact}",
                    rule.degree
                );
            }
        }
    }
}

/// Shape functions form a partition of unity and interpolate nodally.
#[test]
fn shape_functions_partition_of_unity() {
    let mut n = [0.0; 10];
    for (k, x) in fem_tet::element::TET_NODE_COORDS.iter().enumerate() {
        tet_shape(*x, &mut n);
        for (a, v) in n.iter().enumerate() {
            assert!((v - if a == k { 1.0 } else { 0.0 }).abs() < 1e-15);
        }
    }
    tet_shape([0.2, 0.3, 0.1], &mut n);
    assert!((n.iter().sum::<f64>() - 1.0).abs() < 1e-15);
}

proptest! {
    /// The element centroid is the mean of the four corners, also for a TET10 whose midside
    /// nodes are off their edges: the point where a linear field takes its element mean.
    #[test]
    fn cell_centroid_is_the_mean_of_the_corners(c in corners(), bend in -0.02f64..0.02) {
        let c = if volume(&c) > 0.0 { c } else { [c[0], c[2], c[1], c[3]] };
        let mut points = tet10(c);
        points[4] = [0, 1, 2].map(|q| points[4][q] + bend);
        let mesh = fem_tet::TetMesh::new(points, fem_tet::ElementOrder::Quadratic, (0..10).collect());
        // A shape the mesh refuses (nearly flat, or inverted by the bend) has no centroid.
        prop_assume!(mesh.is_ok());
        let centroid = mesh.unwrap().cell_centroid(0);
        for q in 0..3 {
            let mean = (c[0][q] + c[1][q] + c[2][q] + c[3][q]) / 4.0;
            prop_assert!((centroid[q] - mean).abs() < 1e-15);
        }
    }
}
