//! Point location for submodelling: a `Locator` built on a curved TET10 annulus sector of
//! 4,800 elements, then 1,000 points located in it (the cut nodes of a window number a few
//! thousand), against the bucket grid's build alone.
//!
//! `cargo bench -p fem-tet --bench locate`

use criterion::{Criterion, criterion_group, criterion_main};
use fem_tet::submodel::Locator;
use fem_tet::{ElementOrder, generate};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mesh = generate::annulus_sector(0.5, 1.0, 1.2, 0.1, [20, 20, 2], ElementOrder::Quadratic)
        .expect("sector");
    // Points on a polar grid inside the sector.
    let points: Vec<[f64; 3]> = (0..1000)
        .map(|k| {
            let (i, j, l) = (k % 10, (k / 10) % 10, k / 100);
            let r = 0.52 + 0.46 * i as f64 / 9.0;
            let t = 1.18 * (j as f64 + 0.5) / 10.0;
            [r * t.cos(), r * t.sin(), 0.1 * (l as f64 + 0.5) / 10.0]
        })
        .collect();
    c.bench_function("locator_build_4800_tet10", |b| {
        b.iter(|| Locator::new(black_box(&mesh)))
    });
    let locator = Locator::new(&mesh);
    c.bench_function("locate_1000_points_4800_tet10", |b| {
        b.iter(|| {
            points
                .iter()
                .filter(|&&p| locator.locate(black_box(p)).is_some())
                .count()
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
