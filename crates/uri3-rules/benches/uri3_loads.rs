//! Cost of a full rule assessment (loads, load cases, root check, fatigue exemption) and of
//! the Weibull Miner sum. Trivial, kept to catch regressions.
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use uri3_rules::{
    Arrangement, Edition, IceClass, IceLoads, Material, PropellerData, PropellerLocation,
    RootSection, WeibullSpectrum, assess,
};

fn seed_propeller() -> PropellerData {
    PropellerData::new(IceClass::PC5, 3.19, 0.2, 0.6, 4, 2.63)
        .expect("valid propeller")
        .with_section_07(0.9, 0.0156)
        .with_chord_07_m(1.026)
}

fn bench(c: &mut Criterion) {
    let prop = seed_propeller();
    let nab = Material::from_library("nab").expect("library material");
    let root = RootSection::new(0.3, 0.9, 0.103).expect("valid section");
    c.bench_function("ice_loads_compute", |b| {
        b.iter(|| IceLoads::compute(black_box(&prop), Edition::Ur2007Corr1))
    });
    c.bench_function("assess_full", |b| {
        b.iter(|| {
            assess(
                black_box(&prop),
                &nab,
                Edition::Ur2007Corr1,
                Some(root),
                PropellerLocation::CentreBowFirst,
                Some(100.0),
            )
        })
    });
    let spectrum =
        WeibullSpectrum::new(Edition::Ur2007Corr1, Arrangement::Open, 3e7).expect("valid");
    c.bench_function("weibull_miner_sum_m10", |b| {
        b.iter(|| black_box(&spectrum).miner_sum(10.0))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
