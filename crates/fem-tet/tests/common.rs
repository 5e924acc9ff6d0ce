//! Shared cases: the cantilever of the peer runs (L = 1 m, 0.1 × 0.1 m, NAB).

use fem_tet::{
    Dirichlet, ElementOrder, Load, Material, StaticAnalysis, StaticSolution, TetMesh, generate,
};

pub const E_NAB: f64 = 117.6e9;
pub const NU_NAB: f64 = 0.34;
pub const P: f64 = 1000.0;

/// Timoshenko tip deflection w = PL³/3EI + PL/κGA, Cowper κ = 10(1+ν)/(12+11ν).
pub fn timoshenko_tip(b: f64, h: f64) -> f64 {
    let i = b * h.powi(3) / 12.0;
    let g = E_NAB / (2.0 * (1.0 + NU_NAB));
    let kappa = 10.0 * (1.0 + NU_NAB) / (12.0 + 11.0 * NU_NAB);
    P / (3.0 * E_NAB * i) + P / (kappa * g * b * h)
}

pub fn cantilever_mesh(n: [usize; 3], order: ElementOrder) -> TetMesh {
    generate::box_mesh([1.0, 0.1, 0.1], n, order).unwrap()
}

/// Clamped at x = 0, uniform shear traction P/(BH) in −z on x = 1.
pub fn cantilever(mesh: &TetMesh) -> StaticSolution {
    let nab = Material::new(E_NAB, NU_NAB, 7600.0).unwrap();
    let analysis = StaticAnalysis::new(mesh, nab, &[Dirichlet::fixed("x0")]).unwrap();
    analysis
        .solve(&[Load::Traction {
            group: "x1".into(),
            traction: [0.0, 0.0, -P / 0.01],
        }])
        .unwrap()
}

/// Tip deflection −w at the centre of the tip face.
pub fn tip_w(mesh: &TetMesh, s: &StaticSolution) -> f64 {
    -fem_tet::probe(mesh, s, [1.0, 0.05, 0.05])
        .unwrap()
        .displacement[2]
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b) / b
}
