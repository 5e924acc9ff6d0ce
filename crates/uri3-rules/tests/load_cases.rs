//! The load-case tables against UR I3 (2007) I3.4.4.3 Tables 3 (open) and 4 (ducted), typed
//! here row by row from the rule text, and the uniform pressure of a patch.

use crate::{pc5_ducted, pc5_example, rel};
use uri3_rules::{Edition, ForceBasis, FromEdge, IceLoads, LoadCaseSpec, Side, UR_I3_2007};

/// (id, basis, fraction, side, r/R from, chord fraction, edge) as the rule's tables read.
type Row = (u8, ForceBasis, f64, Side, f64, f64, FromEdge);

const OPEN_RULE: [Row; 5] = [
    (
        1,
        ForceBasis::Fb,
        1.0,
        Side::Back,
        0.6,
        0.2,
        FromEdge::Leading,
    ),
    (
        2,
        ForceBasis::Fb,
        0.5,
        Side::Back,
        0.9,
        1.0,
        FromEdge::Leading,
    ),
    (
        3,
        ForceBasis::Ff,
        1.0,
        Side::Face,
        0.6,
        0.2,
        FromEdge::Leading,
    ),
    (
        4,
        ForceBasis::Ff,
        0.5,
        Side::Face,
        0.9,
        1.0,
        FromEdge::Leading,
    ),
    (
        5,
        ForceBasis::MaxOfFbFf,
        0.6,
        Side::Face,
        0.6,
        0.2,
        FromEdge::Trailing,
    ),
];

const DUCTED_RULE: [Row; 3] = [
    (
        1,
        ForceBasis::Fb,
        1.0,
        Side::Back,
        0.6,
        0.2,
        FromEdge::Leading,
    ),
    (
        3,
        ForceBasis::Ff,
        1.0,
        Side::Face,
        0.6,
        0.5,
        FromEdge::Leading,
    ),
    (
        5,
        ForceBasis::MaxOfFbFf,
        0.6,
        Side::Face,
        0.6,
        0.2,
        FromEdge::Trailing,
    ),
];

fn assert_table(table: &[LoadCaseSpec], rule: &[Row]) {
    assert_eq!(table.len(), rule.len());
    for (spec, &(id, basis, fraction, side, r0, chord, edge)) in table.iter().zip(rule) {
        assert_eq!(spec.id, id);
        assert_eq!(spec.basis, basis, "case {id}");
        assert_eq!(spec.force_fraction, fraction, "case {id}");
        assert_eq!(spec.side, side, "case {id}");
        assert_eq!(spec.r_over_r, [r0, 1.0], "case {id}: patch to the tip");
        assert_eq!(spec.chord_fraction, chord, "case {id}");
        assert_eq!(spec.from_edge, edge, "case {id}");
    }
}

#[test]
fn open_table_matches_rule_table_3() {
    assert_table(UR_I3_2007.open.load_cases, &OPEN_RULE);
}

#[test]
fn ducted_table_matches_rule_table_4() {
    assert_table(UR_I3_2007.ducted.load_cases, &DUCTED_RULE);
}

#[test]
fn case_forces_follow_fb_and_ff() {
    let l = IceLoads::compute(&pc5_example(4.0), Edition::Ur2007Corr1).unwrap();
    let f = |id| l.load_case(id).unwrap().force_kn;
    assert_eq!(f(1), l.fb_kn);
    assert!(rel(f(2), 0.5 * l.fb_kn) < 1e-15);
    assert_eq!(f(3), l.ff_kn);
    assert!(rel(f(4), 0.5 * l.ff_kn) < 1e-15);
    assert!(rel(f(5), 0.6 * l.fb_kn.max(l.ff_kn)) < 1e-15);
    let d = IceLoads::compute(&pc5_ducted(4.0), Edition::Ur2007Corr1).unwrap();
    let ids: Vec<u8> = d.load_cases.iter().map(|c| c.id).collect();
    assert_eq!(ids, [1, 3, 5]);
    assert!(d.load_case(4).is_err());
}

#[test]
fn case_5_takes_fb_when_fb_is_larger() {
    let spec = UR_I3_2007.open.load_cases[4];
    assert_eq!(spec.force_kn(900.0, 300.0), 0.6 * 900.0);
    assert_eq!(
        spec.force_kn(-900.0, 300.0),
        0.6 * 900.0,
        "sign of Fb is direction only"
    );
}

#[test]
fn patches_cover_the_right_chordwise_strip() {
    let [c1, c2, _, _, c5] = {
        let t = UR_I3_2007.open.load_cases;
        [t[0], t[1], t[2], t[3], t[4]]
    };
    assert!(c1.covers(0.7, 0.1) && !c1.covers(0.7, 0.3) && !c1.covers(0.5, 0.1));
    assert!(c2.covers(0.95, 0.99) && !c2.covers(0.85, 0.5));
    assert!(
        c5.covers(0.7, 0.9) && !c5.covers(0.7, 0.1),
        "case 5 from the TE"
    );
}

#[test]
fn uniform_pressure_is_force_over_area_in_mpa() {
    let l = IceLoads::compute(&pc5_example(4.0), Edition::Ur2007Corr1).unwrap();
    let c1 = l.load_case(1).unwrap();
    let p = c1.uniform_pressure_mpa(0.25).unwrap();
    // kN / m^2 = kPa; 1 MPa = 1000 kPa.
    assert!(rel(p, c1.force_kn / 0.25 / 1000.0) < 1e-15);
    assert!(c1.uniform_pressure_mpa(0.0).is_err());
    assert!(c1.uniform_pressure_mpa(f64::NAN).is_err());
}
