//! Cantilever with a tip load (peer case: L = 1 m, 0.1 × 0.1 m, E = 117.6 GPa, ν = 0.34,
//! P = 1 kN), against Timoshenko beam theory and CalculiX C3D10.

use fem_tet::ElementOrder;

use crate::common::*;

/// TET10 on a modest mesh (8.2k DOF) is within 1.5 % of Timoshenko. The fully clamped
/// 3-D root makes the solid about 1 % stiffer than beam theory (CalculiX C3D10 on this
/// beam: −0.9 % to −1.1 %), so the 3-D answer is expected *below* theory by 0–1.5 %.
#[test]
fn tet10_tip_deflection_matches_timoshenko() {
    let mesh = cantilever_mesh([20, 2, 2], ElementOrder::Quadratic);
    let s = cantilever(&mesh);
    let err = rel(tip_w(&mesh, &s), timoshenko_tip(0.1, 0.1));
    assert!(err.abs() < 0.015 && err < 0.0, "tip error {:.3} %", 100.0 * err);
    // Equilibrium: reactions balance the 1 kN load.
    assert!(s.equilibrium_error < 1e-9, "{}", s.equilibrium_error);
    assert!((s.reaction_force[2] - P).abs() < 1e-6 * P);
    // Strain energy equals the external work ½ P w for a traction-loaded body (Clapeyron),
    // w the mean tip-face deflection; with the centre value the match is to 0.2 %.
    let w = tip_w(&mesh, &s);
    assert!(rel(s.strain_energy, 0.5 * P * w).abs() < 2e-3, "{} vs {}", s.strain_energy, 0.5 * P * w);
}

/// Root bending stress at x = 0.1 (top fibre) against beam theory P(L−x)(H/2)/I =
/// 5.40 MPa; CalculiX gives 5.419 MPa (+0.3 %, the clamp's 3-D effect).
#[test]
fn tet10_bending_stress_at_probe() {
    let mesh = cantilever_mesh([20, 2, 2], ElementOrder::Quadratic);
    let s = cantilever(&mesh);
    let p = fem_tet::probe(&mesh, &s, [0.1, 0.05, 0.1]).unwrap();
    let beam = P * 0.9 * 0.05 / (0.1f64 * 0.1f64.powi(3) / 12.0);
    let err = rel(p.stress[0], beam);
    assert!(err.abs() < 0.02, "sigma_xx {:.4e} vs {beam:.4e}", p.stress[0]);
}

/// Tip deflection over refinements: the observed order p = log2(|w_h − w_h/2| /
/// |w_h/2 − w_h/4|) (no exact 3-D value needed). TET4 converges at about p = 2 from far
/// above the answer (locking); TET10 is close from the start.
#[test]
fn cantilever_convergence_order_and_tet4_locking() {
    let w = |n: usize, order| {
        let mesh = cantilever_mesh([10 * n, n, n], order);
        tip_w(&mesh, &cantilever(&mesh))
    };
    let (a, b, c) = (w(2, ElementOrder::Linear), w(4, ElementOrder::Linear), w(8, ElementOrder::Linear));
    let p4 = ((a - b) / (b - c)).abs().log2();
    assert!(p4 > 1.5 && p4 < 2.6, "TET4 observed order {p4}");
    // TET4 at 8×80 elements (… DOF) is still far below the TET10 answer at 2×20.
    let theory = timoshenko_tip(0.1, 0.1);
    let tet10 = w(2, ElementOrder::Quadratic);
    let (e4, e10) = (rel(b, theory).abs(), rel(tet10, theory).abs());
    // Equal DOF: TET4 with n = 4 has 5·5·41·3 = 3075 DOF, TET10 with n = 2: 5·5·41·3 = 3075.
    assert!(e4 > 10.0 * e10, "TET4 {e4:.3} vs TET10 {e10:.3}");
    assert!(e4 > 0.2, "TET4 locking: error {e4:.3}");
}

/// TET10 observed order of the strain-energy error on the ν = 0 rotating bar (smooth,
/// exact cubic solution): p ≈ 4 for TET10, 2 for TET4 (energy error ∝ h^{2k}).
#[test]
fn energy_convergence_order_rotating_bar() {
    for (order, expected) in [(ElementOrder::Linear, 2.0), (ElementOrder::Quadratic, 4.0)] {
        let e = |n: usize| crate::centrifugal::bar_energy_error(n, order);
        let (e1, e2) = (e(2), e(4));
        let p = (e1 / e2).log2();
        assert!((p - expected).abs() < 0.35, "{order:?}: observed energy order {p}");
    }
}
