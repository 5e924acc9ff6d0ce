//! Cost of one coupled step (CFD + DEM sub-steps + coupling) for 1k and 10k ice spheres on a
//! 64 x 40 x 40 = 102,400-cell periodic grid. Every axis is divisible by 8 so that the pressure
//! multigrid of cfd-core coarsens three times. The per-stage split (total, CFD, DEM, coupling
//! and particle-steps/s) is printed from the driver's cost report, averaged over every step the
//! benchmark took (warm-up included).
//!
//! `cargo bench -p fsi-coupling --bench coupled_step`

use cfd_core::fv::{Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid};
use criterion::{Criterion, SamplingMode, criterion_group, criterion_main};
use dem_hertz::{Domain, Material, MaterialTable, SimConfig, Simulation as Dem, SphereSpec};
use fsi_coupling::cfd::CfdFlow;
use fsi_coupling::coupled::{CouplingConfig, Simulation, SubCycling};
use fsi_coupling::dem::DemParticles;
use std::time::Duration;

const N: [usize; 3] = [64, 40, 40];
const H: f64 = 0.01;
const SUBSTEPS: usize = 10;

fn build(particles: usize) -> Simulation<CfdFlow, DemParticles> {
    let len = N.map(|n| n as f64 * H);
    let grid = Grid::new(N, [0.0; 3], len).expect("grid");
    let fc = FlowConfig {
        gravity: [0.0, 0.0, -9.81],
        ..FlowConfig::default()
    };
    let flow =
        FlowSolver::new(grid, Boundaries::all(BoundaryCondition::Periodic), fc).expect("flow");
    let mut materials = MaterialTable::new();
    let ice = materials
        .add_particle_material(Material::seed_ice())
        .expect("ice");
    let mut cfg = SimConfig::new(5e-7, Domain::new([0.0; 3], len, [true; 3]).expect("domain"));
    cfg.expected_speed = 0.5;
    let mut dem = Dem::new(cfg, materials).expect("dem");
    // A cubic lattice filling the box, 2 mm spheres.
    let per_axis = (particles as f64).cbrt().ceil() as usize;
    let mut added = 0;
    'fill: for k in 0..per_axis {
        for j in 0..per_axis {
            for i in 0..per_axis {
                if added == particles {
                    break 'fill;
                }
                let x = [i, j, k].map(|c| (c as f64 + 0.5) / per_axis as f64);
                let position = std::array::from_fn(|a| x[a] * len[a]);
                dem.add_sphere(SphereSpec {
                    radius: 1e-3,
                    material: ice,
                    position,
                    velocity: [0.0, 0.0, 0.05],
                    angular_velocity: [0.0; 3],
                })
                .expect("sphere");
                added += 1;
            }
        }
    }
    let cc = CouplingConfig {
        sub_cycling: SubCycling::Fixed { substeps: SUBSTEPS },
        ..CouplingConfig::default()
    };
    Simulation::new(
        CfdFlow::new(flow).expect("adapter"),
        DemParticles::new(dem).expect("dem adapter"),
        cc,
    )
    .expect("coupled")
}

fn coupled_step(c: &mut Criterion) {
    let mut group = c.benchmark_group("coupled_step_100k_cells");
    // A coupled step takes tenths of a second: ten samples of equal length, briefly warmed up.
    group.sample_size(10);
    group.sampling_mode(SamplingMode::Flat);
    group.warm_up_time(Duration::from_secs(1));
    group.measurement_time(Duration::from_secs(5));
    for particles in [1_000, 10_000] {
        let mut sim = build(particles);
        group.bench_function(format!("{particles}_particles_{SUBSTEPS}_substeps"), |b| {
            b.iter(|| sim.step().expect("step"))
        });
        let cost = sim.cost();
        let steps = cost.coupling_steps as f64;
        let per = |s: f64| 1e3 * s / steps;
        let total = cost.cfd_s + cost.dem_s + cost.coupling_s;
        eprintln!(
            "{particles} particles, {} steps: per coupled step total {:.2} ms, CFD {:.2} ms, \
             DEM {:.2} ms ({SUBSTEPS} sub-steps), coupling {:.2} ms; \
             {:.3e} particle-steps/s over the whole step, {:.3e} in the DEM stage",
            cost.coupling_steps,
            per(total),
            per(cost.cfd_s),
            per(cost.dem_s),
            per(cost.coupling_s),
            particles as f64 * cost.particle_steps as f64 / total,
            particles as f64 * cost.particle_steps as f64 / cost.dem_s
        );
    }
    group.finish();
}

criterion_group!(benches, coupled_step);
criterion_main!(benches);
