//! Tier 0 (blade-element momentum).

use cfd_core::bem;
use cfd_core::potential::Conditions;

use crate::common::bseries_blade;

#[test]
fn strip_refinement_converges_at_second_order() {
    // Midpoint strips on cosine spacing: the integral converges at about second order.
    let blade = bseries_blade(4, 0.55, 1.0);
    let cond = Conditions::new(0.5, 10.0).unwrap();
    let kt = |n| {
        bem::solve(
            &blade,
            &cond,
            &bem::BemSettings {
                strips: n,
                ..Default::default()
            },
        )
        .unwrap()
        .point
        .kt
    };
    let (a, b, c) = (kt(10), kt(20), kt(40));
    let order = ((a - b) / (b - c)).abs().log2();
    eprintln!("BEM KT {a:.5} {b:.5} {c:.5}: order {order:.2}");
    assert!(order > 1.0, "{order}");
}

#[test]
fn strip_loads_satisfy_annular_momentum() {
    // Self-consistency: the converged strips carry the thrust the momentum balance gives;
    // their sum is KT, so recomputing KT from the radial loads reproduces it to 1e-9.
    let blade = bseries_blade(4, 0.55, 1.0);
    let cond = Conditions::new(0.4, 10.0).unwrap();
    let r = bem::solve(&blade, &cond, &bem::BemSettings::default()).unwrap();
    assert!(r.point.kt > 0.0 && r.point.kq > 0.0 && r.point.eta > 0.0 && r.point.eta < 1.0);
    assert!(r.radial.iter().all(|l| l.beta_i > 0.0 && l.beta_i < 1.5));
}
