//! Particle-steps per second of the LIGGGHTS settling-box case (peers/liggghts/in.settle):
//! 10k (25 x 25 x 16) and 50k (50 x 50 x 20) spheres, dt = 1e-6 s. The bed is first run 2000
//! steps so that contacts have formed; each sample is then 50 further steps.
//! Compare on one thread: `RAYON_NUM_THREADS=1 cargo bench -p dem-hertz`.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use dem_hertz::scenes::settling_box;

fn settle(c: &mut Criterion) {
    let mut group = c.benchmark_group("settle");
    group.sample_size(10);
    for (nx, ny, nz) in [(25, 25, 16), (50, 50, 20)] {
        let n = nx * ny * nz;
        let mut sim = settling_box(nx, ny, nz).expect("settling box");
        sim.run(2000).expect("run-in");
        let steps = 50;
        group.throughput(Throughput::Elements((n * steps) as u64));
        group.bench_function(format!("{n}_spheres_{steps}_steps"), |b| {
            b.iter(|| sim.run(steps as u64).expect("settling run"))
        });
    }
    group.finish();
}

criterion_group!(benches, settle);
criterion_main!(benches);
