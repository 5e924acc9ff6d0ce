//! Monotonicity of the loads in class, n and D (property tests).
//!
//! Within one branch the rule's loads are strictly monotonic: Fb and Qmax grow with n
//! (exponents 0.7, 0.17), Ff does not depend on n; all grow with D. Across a Dlimit the
//! rounded Dlimit coefficients leave a step of at most 0.25 % (ducted Fb and ducted Qmax step
//! down, open Fb and Qmax up), and across classes the same rounding lets Fb of the lower class
//! exceed the higher one by up to 0.22 % just past a Dlimit. The properties therefore allow a
//! relative slack of 0.3 % (`SLACK`); a real inversion (a wrong exponent or class constant)
//! would exceed it by far.

use proptest::prelude::*;
use uri3_rules::{Arrangement, Edition, IceClass, IceLoads, PropellerData};

const ED: Edition = Edition::Ur2007Corr1;
const SLACK: f64 = 0.003;

fn propeller(
    class: IceClass,
    d: f64,
    hub: f64,
    ear: f64,
    z: u32,
    n: f64,
    ducted: bool,
) -> PropellerData {
    let arrangement = if ducted {
        Arrangement::Ducted
    } else {
        Arrangement::Open
    };
    PropellerData::new(class, d, hub, ear, z, n)
        .unwrap()
        .with_bollard_rps(n)
        .with_section_07(0.9, 0.02)
        .with_arrangement(arrangement)
}

fn loads(p: &PropellerData) -> IceLoads {
    IceLoads::compute(p, ED).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn fb_non_increasing_from_pc1_to_pc7(
        d in 0.5f64..12.0, hub in 0.15f64..0.45, ear in 0.3f64..1.2, z in 2u32..=7,
        n in 0.5f64..8.0, ducted: bool,
    ) {
        let fb: Vec<f64> = IceClass::ALL
            .iter()
            .map(|&c| loads(&propeller(c, d, hub, ear, z, n, ducted)).fb_kn)
            .collect();
        for w in fb.windows(2) {
            prop_assert!(w[1] <= w[0] * (1.0 + SLACK), "{fb:?}");
        }
    }

    #[test]
    fn loads_monotonic_in_n(
        c in 0usize..7, d in 0.5f64..12.0, hub in 0.15f64..0.45, ear in 0.3f64..1.2,
        z in 2u32..=7, n in 0.5f64..8.0, factor in 1.001f64..3.0, ducted: bool,
    ) {
        let class = IceClass::ALL[c];
        let lo = loads(&propeller(class, d, hub, ear, z, n, ducted));
        let hi = loads(&propeller(class, d, hub, ear, z, n * factor, ducted));
        // D fixed: the branches do not change with n, so strictly monotonic.
        prop_assert!(hi.fb_kn > lo.fb_kn);
        prop_assert!(hi.qmax_knm.unwrap() > lo.qmax_knm.unwrap());
        prop_assert_eq!(hi.ff_kn, lo.ff_kn);
        prop_assert!(hi.tb_kn > lo.tb_kn);
    }

    #[test]
    fn loads_monotonic_in_d(
        c in 0usize..7, d in 0.5f64..12.0, hub in 0.15f64..0.45, ear in 0.3f64..1.2,
        z in 2u32..=7, n in 0.5f64..8.0, factor in 1.001f64..2.0, ducted: bool,
    ) {
        let class = IceClass::ALL[c];
        let lo = loads(&propeller(class, d, hub, ear, z, n, ducted));
        let hi = loads(&propeller(class, d * factor, hub, ear, z, n, ducted));
        let grows = |a: f64, b: f64, same_branch: bool| {
            if same_branch { b > a } else { b > a * (1.0 - SLACK) }
        };
        prop_assert!(grows(lo.fb_kn, hi.fb_kn, lo.fb_branch == hi.fb_branch));
        prop_assert!(hi.ff_kn > lo.ff_kn, "Ff is continuous at Dlimit");
        prop_assert!(grows(
            lo.qmax_knm.unwrap(),
            hi.qmax_knm.unwrap(),
            lo.qmax_branch == hi.qmax_branch,
        ));
    }
}

#[test]
fn the_rule_rounding_lets_fb_rise_slightly_from_pc2_to_pc3_past_the_pc3_dlimit() {
    // Pins the effect the slack allows for: PC3 Dlimit = 0.85 * 3^1.4 = 3.957 m. At 3.96 m
    // PC3 is in the large branch (23 Hice^1.4 D) while PC2 is still in the small one (27 D^2):
    // 23 * 4.6555 * 3.96 = 424.0 against 27 * 3.96^2 = 423.4, +0.15 %.
    let pc2 = loads(&propeller(IceClass::PC2, 3.96, 0.3, 0.6, 4, 2.5, false)).fb_kn;
    let pc3 = loads(&propeller(IceClass::PC3, 3.96, 0.3, 0.6, 4, 2.5, false)).fb_kn;
    assert!(pc3 > pc2 && pc3 < pc2 * (1.0 + SLACK), "{pc2} {pc3}");
}
