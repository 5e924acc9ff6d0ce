//! File formats: Gmsh MSH 4.1 import (a Gmsh 4.8 TET10 file, tests/data/beam_small.msh
//! from beam_small.geo), VTU and CalculiX export.

use fem_tet::io::{InpModel, read_msh, write_inp, write_vtu, write_vtu_cases};
use fem_tet::{Dirichlet, ElementOrder, Load, Material, StaticAnalysis};

use crate::common::*;

fn data(name: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

/// The imported mesh carries the physical surfaces as face groups, has positive TET10
/// elements (the Gmsh 8/9 swap applied), and the tip-loaded beam solved on it matches the
/// structured-mesh answer within 1.5 % of Timoshenko.
#[test]
fn gmsh_tet10_import_solves_the_cantilever() {
    let mesh = read_msh(data("beam_small.msh")).unwrap();
    assert_eq!(mesh.order(), ElementOrder::Quadratic);
    let names: Vec<&str> = mesh.face_group_names().collect();
    assert_eq!(names, ["root", "tip"]);
    // Midside nodes sit at their edge midpoints (straight box edges): checks the node order.
    for e in 0..mesh.num_cells() {
        let c = mesh.cell(e);
        for (k, [i, j]) in fem_tet::element::TET_EDGES.iter().enumerate() {
            let (a, b, m) = (
                mesh.points()[c[*i]],
                mesh.points()[c[*j]],
                mesh.points()[c[4 + k]],
            );
            let d: f64 = (0..3)
                .map(|q| (0.5 * (a[q] + b[q]) - m[q]).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(d < 1e-9, "element {e} edge {k} off by {d}");
        }
    }
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let s = StaticAnalysis::new(&mesh, nab, &[Dirichlet::fixed("root")])
        .unwrap()
        .solve(&[Load::Traction {
            group: "tip".into(),
            traction: [0.0, 0.0, -P / 0.01],
        }])
        .unwrap();
    let err = rel(tip_w(&mesh, &s), timoshenko_tip(0.1, 0.1));
    assert!(err.abs() < 0.015, "tip error {:.3} %", 100.0 * err);
    assert!((s.reaction_force[2] - P).abs() < 1e-6 * P);
}

#[test]
fn vtu_and_inp_export() {
    let mesh = cantilever_mesh([4, 1, 1], ElementOrder::Quadratic);
    let s = cantilever(&mesh);
    let dir = std::env::temp_dir().join(format!("fem-tet-io-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let vtu = dir.join("beam.vtu");
    write_vtu(&vtu, &mesh, Some(&s)).unwrap();
    let text = std::fs::read_to_string(&vtu).unwrap();
    for field in [
        "displacement",
        "von_mises",
        "principal_stress",
        "stress",
        "strain",
    ] {
        assert!(
            text.contains(&format!("Name=\"{field}\"")),
            "missing {field}"
        );
    }
    // Two cases in one file: each field once per case, prefixed by the case's name.
    let both = dir.join("beam_cases.vtu");
    write_vtu_cases(&both, &mesh, &[("up", &s), ("down", &s)]).unwrap();
    let text = std::fs::read_to_string(&both).unwrap();
    for case in ["up", "down"] {
        for field in ["displacement", "von_mises", "element_von_mises"] {
            let tag = format!("Name=\"{case}_{field}\"");
            assert_eq!(text.matches(&tag).count(), 1, "{tag}");
        }
    }
    assert!(!text.contains("Name=\"von_mises\""));
    let inp = dir.join("beam.inp");
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let loads = [
        Load::Traction {
            group: "x1".into(),
            traction: [0.0, 0.0, -P / 0.01],
        },
        Load::Pressure {
            group: "z1".into(),
            pressure: 1e3,
        },
    ];
    write_inp(
        &inp,
        &InpModel {
            mesh: &mesh,
            material: &nab,
            constraints: &[Dirichlet::fixed("x0")],
            loads: &loads,
        },
    )
    .unwrap();
    let deck = std::fs::read_to_string(&inp).unwrap();
    assert!(deck.contains("TYPE=C3D10"));
    assert_eq!(
        deck.lines().filter(|l| l.contains(", P")).count(),
        mesh.face_group("z1").unwrap().len() / 6
    );
    // The CLOAD lines sum to the applied 1 kN.
    let cload: f64 = deck
        .split("*CLOAD\n")
        .nth(1)
        .unwrap()
        .lines()
        .take_while(|l| !l.starts_with('*'))
        .map(|l| l.split(", ").nth(2).unwrap().parse::<f64>().unwrap())
        .sum();
    assert!((cload + P).abs() < 1e-9 * P, "{cload}");
    std::fs::remove_dir_all(&dir).ok();
}
