//! The edge submodel (`brash::submodel`): a window on the whole blade's own grid reproduces
//! the whole blade, and a finer window converges the stress under a contact on the thin
//! leading edge that the whole blade misses, whatever blade drives its cuts.

use brash::blade::{BladeFem, PeakLocation};
use brash::ice::ContactSample;
use brash::scenario::Scenario;
use brash::submodel::{WindowSettings, contacts_inside, core_peak, edge_window, window_analysis};
use brash::workflow::elastic_material;
use fem_tet::ElementOrder;
use fem_tet::material::von_mises;
use propeller_geom::{BladeWindow, BoundaryTag, Propeller, Side, SolidMeshOptions, TetOrder};
use std::collections::HashMap;

fn seed() -> (Scenario, Propeller) {
    let scenario = Scenario::seed_default();
    let prop = scenario.propeller().unwrap();
    (scenario, prop)
}

/// A 1 N contact on the back at (r/R, chord fraction).
fn unit_contact(prop: &Propeller, r: f64, u: f64) -> ContactSample {
    ContactSample {
        tag: BoundaryTag::Back,
        r_over_r: r,
        chord_fraction: u,
        pressure: 0.0,
        force: 1.0,
        position: prop.surface_point(r, u, Side::Back),
    }
}

/// Cut out of the whole blade's own stations, the window has the blade's nodes and
/// elements there; held at the blade's displacement on its cuts and loaded alike (uniform
/// pressure on every wetted face, centrifugal load), every element's stress is the whole
/// blade's to round-off.
#[test]
fn a_window_of_the_blade_grid_reproduces_the_whole_blade() {
    let (scenario, prop) = seed();
    let material = elastic_material(&scenario).unwrap();
    let grid = SolidMeshOptions {
        span: 12,
        chord: 10,
        thickness: 2,
        order: TetOrder::Quadratic,
    };
    let global = BladeFem::new(&prop, [12, 10, 2], ElementOrder::Quadratic).unwrap();
    let loads = |fem: &BladeFem| {
        [
            fem.face_pressures(vec![5e3; fem.wetted.len()]),
            BladeFem::centrifugal(10.0),
        ]
    };
    let solution = global
        .analysis(material)
        .unwrap()
        .solve(&loads(&global))
        .unwrap();
    let all = BladeWindow::whole_blade(&prop, &grid);
    let window = BladeWindow {
        r_over_r: all.r_over_r[5..10].to_vec(),
        chord_fraction: all.chord_fraction[0..6].to_vec(),
        ..all
    };
    let local = BladeFem::window(&prop, &window).unwrap();
    let local_solution = window_analysis(&local, material, &global, &solution)
        .unwrap()
        .solve(&loads(&local))
        .unwrap();
    let key = |c: [f64; 3]| c.map(|x| (x * 1e9).round() as i64);
    let whole: HashMap<[i64; 3], f64> = (0..global.elements())
        .map(|e| {
            (
                key(global.mesh.cell_centroid(e)),
                von_mises(&solution.element_stress[e]),
            )
        })
        .collect();
    let peak = whole.values().copied().fold(0.0, f64::max);
    for e in 0..local.elements() {
        let expected = whole[&key(local.mesh.cell_centroid(e))];
        let got = von_mises(&local_solution.element_stress[e]);
        assert!(
            (got - expected).abs() < 1e-7 * peak,
            "element {e}: {got} vs {expected}"
        );
    }
}

/// A unit contact at 0.9 R, 5 % of the chord behind the leading edge (0.33 mm thick), on
/// the default footprint: the quick 36×10×2 blade gives 1.54 MPa under it (3.05 MPa on
/// 144×20×3, still rising). The quick edge window, driven by that blade, gives 3.9 MPa,
/// within 16 % of the finest window measured (4.67 MPa, 144,000 elements;
/// docs/workflow.md, "Edge submodel"); driven by the standard 48×16×3 blade instead, it
/// moves by under 3 %, so the cut is far enough from the contact.
#[test]
fn an_edge_window_resolves_a_contact_the_whole_blade_misses() {
    let (scenario, prop) = seed();
    let material = elastic_material(&scenario).unwrap();
    let a = scenario.contact_footprint_radius();
    let contact = unit_contact(&prop, 0.9, 0.05);
    let at = PeakLocation {
        r_over_r: 0.9,
        chord_fraction: 0.05,
        surface: BoundaryTag::Back,
    };
    let window = edge_window(&prop, &at, a, &WindowSettings::default()).unwrap();
    let (inside, crossing) = contacts_inside(&prop, &window, &[contact], a);
    assert_eq!((inside.len(), crossing), (1, 0.0));
    let local = BladeFem::window(&prop, &window).unwrap();
    let mut peaks = Vec::new();
    for grid in [[36, 10, 2], [48, 16, 3]] {
        let global = BladeFem::new(&prop, grid, ElementOrder::Quadratic).unwrap();
        let load = global.face_pressures(global.contact_pressures(&[contact], a));
        let solution = global.analysis(material).unwrap().solve(&[load]).unwrap();
        let whole = BladeFem::peak_von_mises_mpa(&solution);
        let load = local.face_pressures(local.contact_pressures(&inside, a));
        let sub = window_analysis(&local, material, &global, &solution)
            .unwrap()
            .solve(&[load])
            .unwrap();
        assert!(sub.equilibrium_error < 1e-8, "{}", sub.equilibrium_error);
        let (peak, e) = core_peak(&prop, &local, &window, a, &sub).unwrap();
        let place = local.location_of(e).unwrap();
        assert!(
            (place.r_over_r - 0.9).abs() < 0.01 && place.chord_fraction < 0.08,
            "{place}"
        );
        peaks.push((whole, peak));
    }
    let [(whole_quick, quick), (_, standard)] = [peaks[0], peaks[1]];
    assert!((1.4..1.7).contains(&whole_quick), "{whole_quick}");
    assert!((3.6..4.3).contains(&quick), "{quick}");
    assert!((standard / quick - 1.0).abs() < 0.03, "{quick} {standard}");
}

/// Contacts inside the window count, those whose footprint crosses a cut are left to the
/// cut with their force reported, those outside are ignored; at the blade's own edge there
/// is no cut, so a contact there is inside.
#[test]
fn contacts_are_sorted_by_where_their_footprint_lies() {
    let (scenario, prop) = seed();
    let a = scenario.contact_footprint_radius();
    let at = PeakLocation {
        r_over_r: 0.8,
        chord_fraction: 0.02,
        surface: BoundaryTag::Back,
    };
    let window = edge_window(&prop, &at, a, &WindowSettings::default()).unwrap();
    let r_cut = *window.r_over_r.last().unwrap();
    let samples = [
        unit_contact(&prop, 0.8, 0.02),
        unit_contact(&prop, 0.8, 0.0),
        ContactSample {
            force: 0.25,
            ..unit_contact(&prop, r_cut - 0.2 * a / prop.radius(), 0.02)
        },
        unit_contact(&prop, 0.5, 0.02),
    ];
    let (inside, crossing) = contacts_inside(&prop, &window, &samples, a);
    assert_eq!(inside.len(), 2);
    assert_eq!(crossing, 0.25);
}

/// `edge_case` re-solves a case on a window about its contact at the edge: a unit contact
/// at 0.9 R, 5 % chord, with no other load, gives a window case within the quick window's
/// measured range, named after the case, its peak under the contact; the same contact at
/// mid-chord is not windowed (a window, if any, goes to the largest edge stress), and no
/// load gives none.
#[test]
fn edge_case_windows_a_contact_at_the_edge_and_nothing_else() {
    use brash::submodel::{EdgeCase, edge_case};
    use brash::workflow::LoadSet;
    let (scenario, prop) = seed();
    let material = elastic_material(&scenario).unwrap();
    let a = scenario.contact_footprint_radius();
    let global = BladeFem::new(&prop, [36, 10, 2], ElementOrder::Quadratic).unwrap();
    let analysis = global.analysis(material).unwrap();
    let still = cfd_core::potential::PressureField {
        r_over_r: vec![0.2, 1.0],
        chord_fractions: vec![0.0, 1.0],
        face: vec![0.0; 4],
        back: vec![0.0; 4],
    };
    let run = |samples: &[ContactSample]| {
        let set = LoadSet {
            name: "J=0.5 ice".into(),
            hydro: &still,
            strip_scale: None,
            contact: global.contact_pressures(samples, a),
        };
        let solution = brash::workflow::solve_set(&global, &analysis, &set, None, 0.0).unwrap();
        let edge = EdgeCase {
            prop: &prop,
            global: (&global, &solution),
            material,
            set: &set,
            samples,
            footprint: a,
            rps: 0.0,
            settings: WindowSettings::default(),
            vtu: None,
        };
        edge_case(&edge, "J=0.5 ice, full field, edge submodel".into(), 364.0).unwrap()
    };
    let case = run(&[unit_contact(&prop, 0.9, 0.05)]).expect("a window");
    assert_eq!(case.case, "J=0.5 ice, full field, edge submodel");
    assert!((3.6..4.3).contains(&case.max_von_mises_mpa), "{case:?}");
    let info = case.edge_submodel.as_ref().unwrap();
    assert_eq!((info.contacts, info.crossing_force_n), (1, 0.0));
    assert!((1.4..1.7).contains(&info.whole_blade_edge_mpa), "{info:?}");
    let at = case.peak_at.unwrap();
    assert!(
        (at.r_over_r - 0.9).abs() < 0.01 && at.chord_fraction < 0.08,
        "{at}"
    );
    // At mid-chord the contact is not windowed; a window there goes to the largest edge
    // stress instead.
    let mid = run(&[unit_contact(&prop, 0.9, 0.5)]);
    if let Some(case) = &mid {
        let info = case.edge_submodel.as_ref().unwrap();
        assert_eq!(
            info.centre,
            brash::submodel::WindowCentre::EdgeStress,
            "{case:?}"
        );
        assert_eq!(info.contacts, 0, "{case:?}");
    }
    assert!(run(&[]).is_none());
}

/// A window met again is not factored again ([`brash::submodel::WindowCache`]): two cases
/// with their contact at the same station, one 1 N and one 3 N with the blade's own
/// pressure, give through one cache exactly what fresh windows give (`edge_case`, whose
/// cache keeps nothing), with one factorisation per station; a cache of another propeller
/// is refused.
#[test]
fn a_window_cache_factors_a_station_once_and_changes_nothing() {
    use brash::submodel::{EdgeCase, WindowCache, edge_case, edge_solution};
    use brash::workflow::LoadSet;
    let (scenario, prop) = seed();
    let material = elastic_material(&scenario).unwrap();
    let a = scenario.contact_footprint_radius();
    let global = BladeFem::new(&prop, [36, 10, 2], ElementOrder::Quadratic).unwrap();
    let analysis = global.analysis(material).unwrap();
    let field = |p: f64| cfd_core::potential::PressureField {
        r_over_r: vec![0.2, 1.0],
        chord_fractions: vec![0.0, 1.0],
        face: vec![p; 4],
        back: vec![-p; 4],
    };
    let cases = [(1.0, field(0.0)), (3.0, field(2e3))];
    let solved: Vec<_> = cases
        .iter()
        .map(|(force, hydro)| {
            let samples = vec![ContactSample {
                force: *force,
                ..unit_contact(&prop, 0.9, 0.05)
            }];
            let set = LoadSet {
                name: "J=0.5 ice".into(),
                hydro,
                strip_scale: None,
                contact: global.contact_pressures(&samples, a),
            };
            let solution =
                brash::workflow::solve_set(&global, &analysis, &set, None, 10.0).unwrap();
            (samples, set, solution)
        })
        .collect();
    let edge = |k: usize| {
        let (samples, set, solution) = &solved[k];
        EdgeCase {
            prop: &prop,
            global: (&global, solution),
            material,
            set,
            samples,
            footprint: a,
            rps: 10.0,
            settings: WindowSettings::default(),
            vtu: None,
        }
    };
    let name = || "J=0.5 ice, full field, edge submodel".to_string();
    let fresh: Vec<_> = (0..2)
        .map(|k| edge_case(&edge(k), name(), 364.0).unwrap().unwrap())
        .collect();
    let run = |budget: usize| {
        let models = brash::submodel::WindowModels::new();
        let cache = WindowCache::new(&prop, &models, budget);
        let stresses: Vec<f64> = (0..2)
            .map(|k| {
                let s = edge_solution(&edge(k), name(), 364.0, &cache)
                    .unwrap()
                    .unwrap();
                s.case.max_von_mises_mpa
            })
            .collect();
        (stresses, cache.counts())
    };
    // Each case has two windows, its contact's and its largest edge stress outside it,
    // both on the same stations in the two cases.
    let (kept, counts) = run(brash::submodel::WINDOW_CACHE_BYTES);
    assert_eq!(counts, (4, 2));
    for (k, f) in fresh.iter().enumerate() {
        assert_eq!(kept[k], f.max_von_mises_mpa, "case {k}");
    }
    assert!(fresh[1].max_von_mises_mpa > 2.0 * fresh[0].max_von_mises_mpa);
    let other = Propeller::from_spec("b-series:4:0.55:1.0:0.25").unwrap();
    let models = brash::submodel::WindowModels::new();
    let foreign = WindowCache::new(&other, &models, 0);
    let err = edge_solution(&edge(0), name(), 364.0, &foreign)
        .err()
        .unwrap();
    assert!(err.to_string().contains("another propeller"), "{err}");
}

/// Without contacts the window goes to the whole blade's largest stress at an edge. At
/// bollard that is tier 1's suction at the leading edge near the tip, which the window
/// resolves once tier 1 does (Lighthill's correction at fixed leading-edge stations, the
/// pressure floored at the vapour pressure): the quick window gives 4.60 / 4.82 MPa at 0.94 R,
/// 3 % chord, on the back with 12×10 / 20×16 panels (+5 %; before the correction 4.89 /
/// 7.08 MPa), against 2.75 MPa there on the whole blade, whose peak of 3.1 MPa is at the root.
/// Pinned: the window, its place, 1.4 times the whole blade's edge stress, 10 % between the
/// panel counts.
#[test]
fn an_open_water_case_is_windowed_at_its_leading_edge_suction() {
    use brash::submodel::WindowCentre;
    let window_stress = |m: usize, n: usize| {
        let case = bollard_edge_case(m, n, &[], "J=0 open water").expect("a window at the edge");
        let info = case.edge_submodel.clone().unwrap();
        let at = case.peak_at.unwrap();
        eprintln!(
            "{m}x{n}: window {:.2} MPa at {at}, whole blade {:.2} at the edge, {:.2} peak",
            case.max_von_mises_mpa, info.whole_blade_edge_mpa, info.whole_blade_mpa
        );
        assert_eq!((info.centre, info.contacts), (WindowCentre::EdgeStress, 0));
        assert!(at.r_over_r > 0.85 && at.chord_fraction < 0.1, "{at}");
        assert!(case.max_von_mises_mpa > 1.4 * info.whole_blade_edge_mpa);
        case.max_von_mises_mpa
    };
    let (coarse, fine) = (window_stress(12, 10), window_stress(20, 16));
    assert!((fine / coarse - 1.0).abs() < 0.1, "{coarse} {fine}");
}

/// The edge case `name` at bollard on the quick 36×10×2 blade under tier 1's pressure on
/// `m` × `n` panels, floored at the vapour pressure (which it reaches), and `samples`.
fn bollard_edge_case(
    m: usize,
    n: usize,
    samples: &[ContactSample],
    name: &str,
) -> Option<brash::results::StrengthCase> {
    use brash::submodel::{EdgeCase, edge_case};
    use brash::workflow::LoadSet;
    use cfd_core::potential::{BladeDescription, Conditions, vlm};
    let (scenario, prop) = seed();
    let material = elastic_material(&scenario).unwrap();
    let blade = BladeDescription::from_propeller(&prop).unwrap();
    let floor = brash::workflow::cavitation_floor(&scenario, blade.diameter).unwrap();
    let (rps, a) = (scenario.operation.rps, scenario.contact_footprint_radius());
    let global = BladeFem::new(&prop, [36, 10, 2], ElementOrder::Quadratic).unwrap();
    let analysis = global.analysis(material).unwrap();
    let cond = Conditions::new(0.0, rps).unwrap();
    let mut r = vlm::solve(&blade, &cond, &vlm::VlmSettings::with_panels(m, n)).unwrap();
    assert!(r.pressure.apply_cavitation_floor(floor) > 0);
    let set = LoadSet {
        name: name.into(),
        hydro: &r.pressure,
        strip_scale: None,
        contact: global.contact_pressures(samples, a),
    };
    let solution = brash::workflow::solve_set(&global, &analysis, &set, None, rps).unwrap();
    let edge = EdgeCase {
        prop: &prop,
        global: (&global, &solution),
        material,
        set: &set,
        samples,
        footprint: a,
        rps,
        settings: WindowSettings::default(),
        vtu: None,
    };
    edge_case(&edge, format!("{name}, full field, edge submodel"), 364.0).unwrap()
}

/// An ice case's own hydrodynamic edge peak is windowed beside its contact's: at bollard,
/// with tier 1's pressure (12×10 panels, floored) and a 0.05 N contact on the leading edge
/// at 0.7 R, the case is governed by the window at the suction near the tip (0.94 R, the
/// open-water test's 4.6 MPa), and the contact's window is reported as the other one.
#[test]
fn an_ice_case_windows_its_suction_beside_its_contact() {
    let (_, prop) = seed();
    let samples = [ContactSample {
        tag: BoundaryTag::Face,
        force: 0.05,
        position: prop.surface_point(0.7, 0.0, Side::Face),
        ..unit_contact(&prop, 0.7, 0.0)
    }];
    let case = bollard_edge_case(12, 10, &samples, "J=0 ice").expect("windows");
    let info = case.edge_submodel.clone().unwrap();
    let at = case.peak_at.unwrap();
    eprintln!(
        "governing {:.2} MPa at {at} ({:?}), other window {:?}",
        case.max_von_mises_mpa, info.centre, info.other_window_mpa
    );
    assert_eq!(info.centre, brash::submodel::WindowCentre::EdgeStress);
    assert!(at.r_over_r > 0.85 && at.chord_fraction < 0.1, "{at}");
    assert!((4.3..4.9).contains(&case.max_von_mises_mpa), "{case:?}");
    let other = info.other_window_mpa.expect("the contact's window");
    assert!(other < case.max_von_mises_mpa, "{other}");
}
