//! Results do not depend on the number of threads.

use dem_hertz::scenes::settling_box;

fn run_on(threads: usize) -> (Vec<[f64; 3]>, Vec<[f64; 3]>, [f64; 3]) {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap();
    pool.install(|| {
        let mut sim = settling_box(16, 16, 10).unwrap();
        sim.run(1500).unwrap();
        let p = sim.particles();
        (
            p.positions().to_vec(),
            p.angular_velocities().to_vec(),
            sim.walls()[0].loads().impulse,
        )
    })
}

/// Bit-identical positions, spins and wall impulse on 1, 2 and 3 threads (2560 spheres, so
/// the parallel loops really split).
#[test]
fn results_are_independent_of_thread_count() {
    let one = run_on(1);
    assert_eq!(one, run_on(2));
    assert_eq!(one, run_on(3));
    assert!(one.2[2] < 0.0, "the bed pushes the floor down: {:?}", one.2);
}
