//! Submodelling: point location against a brute-force search, exact transfer of a field
//! TET10 represents, and a stress concentration converged by a local mesh.

use crate::common::{E_NAB, NU_NAB};
use fem_tet::submodel::{Locator, cut_constraints, displacements_at};
use fem_tet::{
    Dirichlet, ElementOrder, FemError, Load, Material, StaticAnalysis, Target, TetMesh, generate,
};

fn nab() -> Material {
    Material::new(E_NAB, NU_NAB, 7600.0).unwrap()
}

/// Deterministic points in the unit cube (a Halton sequence in bases 2, 3, 5).
fn halton(n: usize) -> Vec<[f64; 3]> {
    let radical = |mut i: usize, b: usize| {
        let (mut f, mut r) = (1.0, 0.0);
        while i > 0 {
            f /= b as f64;
            r += f * (i % b) as f64;
            i /= b;
        }
        r
    };
    (1..=n)
        .map(|i| [radical(i, 2), radical(i, 3), radical(i, 5)])
        .collect()
}

/// The bucket locator finds, for every point, an element that contains it exactly when the
/// brute-force scan over all elements finds one (curved TET10 annulus sector, points inside
/// and outside it).
#[test]
fn locator_agrees_with_a_scan_of_every_element() {
    let mesh =
        generate::annulus_sector(0.5, 1.0, 1.2, 0.1, [5, 7, 2], ElementOrder::Quadratic).unwrap();
    let locator = Locator::new(&mesh);
    let scan = |p: [f64; 3]| {
        (0..mesh.num_cells()).any(|e| {
            let single = TetMesh::new(
                mesh.cell(e).iter().map(|&n| mesh.points()[n]).collect(),
                ElementOrder::Quadratic,
                (0..10).collect(),
            )
            .unwrap();
            Locator::new(&single).locate(p).is_some()
        })
    };
    let (mut inside, mut outside) = (0, 0);
    for u in halton(300) {
        let p = [1.1 * u[0], 1.1 * u[1], 0.12 * u[2] - 0.01];
        let found = locator.locate(p);
        assert_eq!(found.is_some(), scan(p), "{p:?}");
        if let Some((e, xi)) = found {
            let x = fem_tet::submodel::interpolate(&mesh, mesh.points(), e, xi);
            assert!(
                (0..3).all(|i| (x[i] - p[i]).abs() < 1e-12),
                "{p:?} -> {x:?}"
            );
            inside += 1;
        } else {
            outside += 1;
        }
    }
    assert!(inside > 50 && outside > 50, "{inside} {outside}");
}

/// Pure bending u = κ(−x y, (x² + ν(y² − z²))/2, ν y z) (Timoshenko & Goodier §102) is
/// quadratic, so TET10 holds it exactly: prescribed on the boundary of a coarse box, and
/// passed from it to the cut faces of a finer, non-matching box inside, it gives
/// σ_xx = −E κ y and zero elsewhere in the submodel to round-off.
#[test]
fn submodel_reproduces_pure_bending_exactly() {
    let kappa = 1e-3;
    let exact = |p: [f64; 3]| {
        let [x, y, z] = p;
        [
            -kappa * x * y,
            0.5 * kappa * (x * x + NU_NAB * (y * y - z * z)),
            kappa * NU_NAB * y * z,
        ]
    };
    let mut global = generate::box_mesh([1.0, 0.2, 0.2], [6, 2, 2], ElementOrder::Quadratic)
        .unwrap()
        .map_points(|p| [p[0], p[1] - 0.1, p[2] - 0.1])
        .unwrap();
    let all = global.boundary_faces();
    global.add_face_group("boundary", &all).unwrap();
    let held = |mesh: &TetMesh, group: &str| -> Vec<Dirichlet> {
        mesh.group_nodes(group)
            .unwrap()
            .into_iter()
            .map(|n| Dirichlet {
                target: Target::Nodes(vec![n]),
                components: exact(mesh.points()[n]).map(Some),
            })
            .collect()
    };
    let coarse = StaticAnalysis::new(&global, nab(), &held(&global, "boundary"))
        .unwrap()
        .solve(&[])
        .unwrap();
    let mut local = generate::box_mesh([0.3, 0.13, 0.11], [7, 5, 4], ElementOrder::Quadratic)
        .unwrap()
        .map_points(|p| [p[0] + 0.31, p[1] - 0.07, p[2] - 0.04])
        .unwrap();
    let cut = local.boundary_faces();
    local.add_face_group("cut", &cut).unwrap();
    let bc = cut_constraints(&local, "cut", &global, &coarse, 0.0).unwrap();
    let fine = StaticAnalysis::new(&local, nab(), &bc)
        .unwrap()
        .solve(&[])
        .unwrap();
    for (e, s) in fine.element_stress.iter().enumerate() {
        let y = local.cell_centroid(e)[1];
        let expected = [-E_NAB * kappa * y, 0.0, 0.0, 0.0, 0.0, 0.0];
        for k in 0..6 {
            assert!(
                (s[k] - expected[k]).abs() < 1e-6 * E_NAB * kappa * 0.1,
                "{e} {k}: {s:?}"
            );
        }
    }
}

/// A stress concentration converged locally: a cantilever plate (1 × 0.2 × 0.02 m, clamped
/// at x = 0) loaded by 1 kN on a 50 × 40 mm patch at its free corner. A submodel of the
/// 0.15 m tip region, driven by the coarse plate, matches the peak stress near the patch
/// (x ≥ 0.9 m) of the plate refined everywhere to its own resolution, which the coarse
/// plate alone misses by half.
#[test]
fn a_submodel_converges_a_local_peak_the_coarse_model_misses() {
    let patch = |c: [f64; 3], _n: [f64; 3]| c[0] > 0.95 && c[1] > 0.16 && c[2] > 0.0199;
    let area = 0.05 * 0.04;
    let with_patch = |mut m: TetMesh| {
        m.add_face_group_where("patch", Some("z1"), patch).unwrap();
        m
    };
    let plate = |n: [usize; 3]| {
        with_patch(generate::box_mesh([1.0, 0.2, 0.02], n, ElementOrder::Quadratic).unwrap())
    };
    let solve = |m: &TetMesh, bc: &[Dirichlet]| {
        let load = Load::Pressure {
            group: "patch".into(),
            pressure: 1e3 / area,
        };
        StaticAnalysis::new(m, nab(), bc)
            .unwrap()
            .solve(&[load])
            .unwrap()
    };
    let near_patch_peak = |m: &TetMesh, s: &fem_tet::StaticSolution| {
        (0..m.num_cells())
            .filter(|&e| m.cell_centroid(e)[0] >= 0.9)
            .map(|e| fem_tet::material::von_mises(&s.element_stress[e]))
            .fold(0.0, f64::max)
    };
    let coarse_mesh = plate([20, 10, 1]);
    let coarse = solve(&coarse_mesh, &[Dirichlet::fixed("x0")]);
    let fine_mesh = plate([100, 20, 4]);
    let fine = solve(&fine_mesh, &[Dirichlet::fixed("x0")]);
    let mut local = with_patch(
        generate::box_mesh([0.15, 0.2, 0.02], [15, 20, 4], ElementOrder::Quadratic)
            .unwrap()
            .map_points(|p| [p[0] + 0.85, p[1], p[2]])
            .unwrap(),
    );
    let cut = local.face_group("x0").unwrap().to_vec();
    local.add_face_group("cut", &cut).unwrap();
    let bc = cut_constraints(&local, "cut", &coarse_mesh, &coarse, 0.0).unwrap();
    let sub = solve(&local, &bc);
    let c = near_patch_peak(&coarse_mesh, &coarse);
    let f = near_patch_peak(&fine_mesh, &fine);
    let s = near_patch_peak(&local, &sub);
    println!("near-patch peak: coarse {c:.4e}, fine {f:.4e}, submodel {s:.4e}");
    assert!(c < 0.6 * f, "coarse {c:.4e} fine {f:.4e}");
    // Measured: coarse 4.11, fine 7.96, submodel 7.98 MPa; the cut, 0.1 m (5 thicknesses)
    // from the patch, costs 0.2 %.
    assert!((s / f - 1.0).abs() < 0.01, "submodel {s:.4e} fine {f:.4e}");
}

/// Points beyond the reach of every element, unknown groups and foreign solutions are
/// errors that say so.
#[test]
fn submodel_bad_input_is_an_error() {
    let mesh = generate::box_mesh([1.0, 0.1, 0.1], [4, 1, 1], ElementOrder::Linear).unwrap();
    let s = StaticAnalysis::new(&mesh, nab(), &[Dirichlet::fixed("x0")])
        .unwrap()
        .solve(&[Load::Gravity {
            acceleration: [0.0, 0.0, -9.81],
        }])
        .unwrap();
    let outside = displacements_at(&mesh, &s, &[[0.5, 0.05, 0.2]], 0.01).unwrap_err();
    assert!(matches!(outside, FemError::ProbeOutside(..)), "{outside}");
    assert!(displacements_at(&mesh, &s, &[[0.5, 0.05, 0.105]], 0.01).is_ok());
    let unknown = cut_constraints(&mesh, "nowhere", &mesh, &s, 0.0).unwrap_err();
    assert!(unknown.to_string().contains("nowhere"), "{unknown}");
    let other = generate::box_mesh([1.0, 0.1, 0.1], [2, 1, 1], ElementOrder::Linear).unwrap();
    assert!(displacements_at(&other, &s, &[[0.5, 0.05, 0.05]], 0.0).is_err());
}

/// One factorisation serves a submodel driven by several global solutions: re-prescribing
/// the cut displacements ([`StaticAnalysis::set_prescribed`]) gives what a fresh analysis
/// with those displacements gives, to round-off, and constraints on other dofs are refused.
#[test]
fn re_prescribed_cut_displacements_match_a_fresh_analysis() {
    let global = generate::box_mesh([1.0, 0.2, 0.02], [20, 6, 2], ElementOrder::Quadratic).unwrap();
    let analysis = StaticAnalysis::new(&global, nab(), &[Dirichlet::fixed("x0")]).unwrap();
    let bend = analysis
        .solve(&[Load::Gravity {
            acceleration: [0.0, 0.0, -9.81],
        }])
        .unwrap();
    let twist = analysis
        .solve(&[Load::Gravity {
            acceleration: [0.0, 30.0, 5.0],
        }])
        .unwrap();
    let mut local = generate::box_mesh([0.2, 0.2, 0.02], [9, 7, 3], ElementOrder::Quadratic)
        .unwrap()
        .map_points(|p| [p[0] + 0.41, p[1], p[2]])
        .unwrap();
    let cut: Vec<_> = [
        local.face_group("x0").unwrap(),
        local.face_group("x1").unwrap(),
    ]
    .concat();
    local.add_face_group("cut", &cut).unwrap();
    let gravity = [Load::Gravity {
        acceleration: [0.0, 0.0, -9.81],
    }];
    let bc_bend = cut_constraints(&local, "cut", &global, &bend, 0.0).unwrap();
    let bc_twist = cut_constraints(&local, "cut", &global, &twist, 0.0).unwrap();
    let mut reused = StaticAnalysis::new(&local, nab(), &bc_bend).unwrap();
    let first = reused.solve(&gravity).unwrap();
    reused.set_prescribed(&bc_twist).unwrap();
    let second = reused.solve(&gravity).unwrap();
    let fresh = StaticAnalysis::new(&local, nab(), &bc_twist)
        .unwrap()
        .solve(&gravity)
        .unwrap();
    let peak = |s: &fem_tet::StaticSolution| s.max_von_mises().0;
    assert!((peak(&first) - peak(&second)).abs() > 0.1 * peak(&second));
    for (a, b) in second.element_stress.iter().zip(&fresh.element_stress) {
        for k in 0..6 {
            assert!((a[k] - b[k]).abs() <= 1e-9 * peak(&fresh), "{a:?} {b:?}");
        }
    }
    let other = reused
        .set_prescribed(&[Dirichlet::fixed("x0")])
        .unwrap_err();
    assert!(
        matches!(other, FemError::InvalidParameter { field, .. } if field.starts_with("constraints")),
        "{other}"
    );
}
