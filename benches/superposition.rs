//! Cost of the workflow's own steps around the solvers: planning the default scenario,
//! spreading DEM contact forces over the FEM surface (the contact footprint), and one
//! strength case on the quick blade (superposed pressure, strip average, solve on the
//! factorised TET10 blade), and the whole UR I3 check of the quick blade at full scale
//! (mesh, factorisation, five load cases, fatigue amplitude, spindle torques) and its edge
//! thickness, and the same check on its mesh check's finer blade; the quick edge submodel
//! under a unit contact, factored and with its factor reused. The solvers have their own benches in their crates.

use brash::blade::BladeFem;
use brash::ice::ContactSample;
use brash::plan::{Plan, Resolution, UnitCosts};
use brash::scenario::{Fidelity, Scenario};
use criterion::{Criterion, criterion_group, criterion_main};
use fem_tet::{ElementOrder, Material};
use propeller_geom::{BoundaryTag, Side};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let scenario = Scenario::seed_default();
    let prop = scenario.propeller().expect("builtin");
    c.bench_function("plan_default_quick", |b| {
        b.iter(|| {
            Plan::new(
                black_box(&scenario),
                &prop,
                Fidelity::Quick,
                &UnitCosts::default(),
            )
        })
    });

    // The quick fidelity's blade, 36×10×2.
    let quick_grid = Resolution::of(Fidelity::Quick).fem_grid;
    let fem = BladeFem::new(&prop, quick_grid, ElementOrder::Quadratic).expect("quick blade");
    // 100 contacts over the leading 30 % of the outer blade, as an ice run leaves them.
    let samples: Vec<ContactSample> = (0..100)
        .map(|k| {
            let r = 0.7 + 0.3 * (k % 10) as f64 / 10.0;
            let s = 0.03 * (k / 10) as f64;
            ContactSample {
                tag: BoundaryTag::Face,
                r_over_r: r,
                chord_fraction: s,
                pressure: 0.0,
                force: 0.3,
                position: prop.surface_point(r, s, Side::Face),
            }
        })
        .collect();
    c.bench_function("contact_footprint_100_samples_quick_blade", |b| {
        b.iter(|| fem.contact_pressures(black_box(&samples), 0.0025))
    });

    let material = Material::new(117.6e9, 0.34, 7600.0).expect("NAB");
    let analysis = fem.analysis(material).expect("factorised");
    let pressure = fem.strip_average(&fem.contact_pressures(&samples, 0.0025), 7);
    c.bench_function("strength_solve_quick_blade_7_strips", |b| {
        b.iter(|| {
            let loads = [
                fem.face_pressures(black_box(pressure.clone())),
                BladeFem::centrifugal(10.0),
            ];
            analysis.solve(&loads).expect("solve")
        })
    });

    let full = brash::rules::scaled(&prop, 3.19).expect("full scale");
    let data = uri3_rules::PropellerData::new(
        uri3_rules::IceClass::PC5,
        3.19,
        full.hub_ratio(),
        full.expanded_area_ratio(),
        4,
        2.63,
    )
    .expect("PC5 propeller");
    let loads =
        uri3_rules::IceLoads::compute(&data, uri3_rules::Edition::Ur2007Corr1).expect("rule loads");
    let blade = brash::rules::FemBlade {
        elastic: material,
        grid: quick_grid,
        order: ElementOrder::Quadratic,
    };
    c.bench_function("uri3_load_cases_quick_blade_full_scale", |b| {
        b.iter(|| brash::rules::load_cases(black_box(&full), &loads, 364.04, &blade, None))
    });
    // The quick mesh check's 54×15×3 blade, 52 M factor values: held in f64 by
    // `BladeFem::analysis` (`DOUBLE_FACTOR_MAX_VALUES`), where fem-tet's own default would
    // factor it in f32 and iterate each of the five solves.
    let finer = brash::rules::FemBlade {
        grid: brash::rules::finer_grid(quick_grid),
        ..blade
    };
    let mut slow = c.benchmark_group("uri3_mesh_check");
    slow.sample_size(10);
    slow.bench_function("load_cases_finer_quick_blade_full_scale", |b| {
        b.iter(|| brash::rules::load_cases(black_box(&full), &loads, 364.04, &finer, None))
    });
    slow.finish();
    // The quick edge window about a unit contact at 0.9 R, 5 % chord (16,416 TET10): mesh,
    // cut conditions from the quick blade, factorisation, solve and core peak.
    let contact = ContactSample {
        tag: BoundaryTag::Back,
        r_over_r: 0.9,
        chord_fraction: 0.05,
        pressure: 0.0,
        force: 1.0,
        position: prop.surface_point(0.9, 0.05, Side::Back),
    };
    let footprint = scenario.contact_footprint_radius();
    let whole = analysis
        .solve(&[fem.face_pressures(fem.contact_pressures(&[contact], footprint))])
        .expect("whole blade");
    let at = brash::blade::PeakLocation {
        r_over_r: 0.9,
        chord_fraction: 0.05,
        surface: BoundaryTag::Back,
    };
    let settings = Resolution::of(Fidelity::Quick).edge_window;
    let mut edge = c.benchmark_group("edge_submodel");
    edge.sample_size(10);
    edge.bench_function("quick_window_unit_contact", |b| {
        b.iter(|| {
            let window = brash::submodel::edge_window(&prop, &at, footprint, black_box(&settings))
                .expect("window");
            let local = BladeFem::window(&prop, &window).expect("window");
            let a = brash::submodel::window_analysis(&local, material, &fem, &whole).expect("cuts");
            let load = local.face_pressures(local.contact_pressures(&[contact], footprint));
            let sol = a.solve(&[load]).expect("solve");
            brash::submodel::core_peak(&prop, &local, &window, footprint, &sol)
        })
    });
    // The same window met again through a window cache: its factor kept, the cuts
    // re-prescribed from the whole blade, one solve and the core peak.
    let still = cfd_core::potential::PressureField {
        r_over_r: vec![0.2, 1.0],
        chord_fractions: vec![0.0, 1.0],
        face: vec![0.0; 4],
        back: vec![0.0; 4],
    };
    let set = brash::workflow::LoadSet {
        name: "unit contact".into(),
        hydro: &still,
        strip_scale: None,
        contact: fem.contact_pressures(&[contact], footprint),
    };
    let case = brash::submodel::EdgeCase {
        prop: &prop,
        global: (&fem, &whole),
        material,
        set: &set,
        samples: &[contact],
        footprint,
        rps: 0.0,
        settings,
        vtu: None,
    };
    let models = brash::submodel::WindowModels::new();
    let cache =
        brash::submodel::WindowCache::new(&prop, &models, brash::submodel::WINDOW_CACHE_BYTES);
    let solve = || {
        brash::submodel::edge_solution(black_box(&case), "unit contact".into(), 364.0, &cache)
            .expect("window")
    };
    solve();
    edge.bench_function("quick_window_unit_contact_reused", |b| b.iter(solve));
    edge.finish();
    c.bench_function("uri3_edge_check_32_stations", |b| {
        b.iter(|| {
            brash::rules::edge_check(black_box(&full), uri3_rules::IceClass::PC5, 364.04, true)
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
