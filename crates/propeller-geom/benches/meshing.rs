//! Surface and solid mesh generation of the B4-60 surrogate at three sizes; the solid
//! mesh straight-sided (the default) and curved; a window of the blade.

use criterion::{Criterion, criterion_group, criterion_main};
use propeller_geom::{
    BladeWindow, MIN_JACOBIAN_RATIO, Propeller, SolidMeshOptions, SurfaceMeshOptions, TetOrder,
};
use std::hint::black_box;

fn surface(c: &mut Criterion) {
    let p = Propeller::wageningen_b(4, 0.60, 0.80, 0.22).unwrap();
    let mut g = c.benchmark_group("propeller_surface_mesh");
    for n in [8, 24, 64] {
        let o = SurfaceMeshOptions {
            span: n,
            chord: n,
            edge: 1,
        };
        g.bench_function(format!("{n}x{n}"), |b| {
            b.iter(|| black_box(p.propeller_surface_mesh(black_box(&o)).unwrap()))
        });
    }
    g.finish();
}

fn solid(c: &mut Criterion) {
    let p = Propeller::wageningen_b(4, 0.60, 0.80, 0.22).unwrap();
    let mut g = c.benchmark_group("blade_solid_mesh_tet10");
    for (s, ch, t) in [(4, 8, 1), (8, 16, 2), (16, 32, 4)] {
        let o = SolidMeshOptions {
            span: s,
            chord: ch,
            thickness: t,
            order: TetOrder::Quadratic,
        };
        g.bench_function(format!("{s}x{ch}x{t}"), |b| {
            b.iter(|| black_box(p.blade_solid_mesh(black_box(&o)).unwrap()))
        });
        // The curved mesh: midside nodes on the true geometry, pulled in where the
        // Jacobian bound asks.
        g.bench_function(format!("{s}x{ch}x{t}_curved"), |b| {
            b.iter(|| {
                black_box(
                    p.blade_solid_mesh_with_ratio(black_box(&o), MIN_JACOBIAN_RATIO)
                        .unwrap(),
                )
            })
        });
    }
    g.finish();
}

/// A window of the blade for local refinement: 0.86–0.94 R, the leading 20 % of the chord,
/// 32 × 24 × 6 cells (the size of the facade's quick edge window).
fn window(c: &mut Criterion) {
    let p = Propeller::wageningen_b(4, 0.60, 0.80, 0.22).unwrap();
    let w = BladeWindow::uniform([0.86, 0.94], [0.0, 0.2], [32, 24, 6], TetOrder::Quadratic);
    c.bench_function("blade_window_mesh_tet10_32x24x6", |b| {
        b.iter(|| black_box(p.blade_window_mesh(black_box(&w)).unwrap()))
    });
}

criterion_group!(benches, surface, solid, window);
criterion_main!(benches);
