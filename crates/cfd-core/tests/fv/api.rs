//! The coupling API: sources, interpolation, sub-boxes, output, LES, determinism.

use cfd_core::fv::output::{write_vtk, write_vtk_plane};
use cfd_core::{Boundaries, BoundaryCondition, FlowConfig, FlowSolver, Grid, Probes, Turbulence};

fn periodic(n: [usize; 3], cfg: FlowConfig) -> FlowSolver {
    let grid = Grid::new(n, [0.0; 3], [1.0, 0.5, 0.25]).unwrap();
    FlowSolver::new(grid, Boundaries::all(BoundaryCondition::Periodic), cfg).unwrap()
}

#[test]
fn uniform_body_force_accelerates_at_f_over_rho() {
    let cfg = FlowConfig {
        density: 2.0,
        viscosity: 1e-3,
        gravity: [0.0, 0.0, -9.81],
        ..FlowConfig::default()
    };
    let mut flow = periodic([8, 4, 4], cfg);
    for c in flow.grid().whole().iter() {
        flow.add_source(c, [3.0, 0.0, 0.0]).unwrap();
    }
    for _ in 0..10 {
        flow.step(0.01).unwrap();
    }
    // Uniform force, periodic box: u = f t / rho exactly; gravity is balanced by pressure
    // only with walls, so in a periodic box it accelerates w = g t.
    let u = flow.velocity_at([0.3, 0.2, 0.1]).unwrap();
    assert!((u[0] - 3.0 * 0.1 / 2.0).abs() < 1e-12, "{u:?}");
    assert!((u[2] + 9.81 * 0.1).abs() < 1e-12, "{u:?}");
}

#[test]
fn point_force_is_conserved_and_interpolation_is_exact_for_linear_fields() {
    let mut flow = periodic([8, 8, 8], FlowConfig::default());
    flow.add_point_force([0.37, 0.21, 0.11], [1.0, -2.0, 0.5])
        .unwrap();
    let v = flow.grid().cell_volume();
    let total = flow.grid().whole().iter().fold([0.0; 3], |mut s, c| {
        let f = flow.source(c);
        for a in 0..3 {
            s[a] += f[a] * v;
        }
        s
    });
    for (t, e) in total.iter().zip([1.0, -2.0, 0.5]) {
        assert!((t - e).abs() < 1e-12);
    }
    flow.clear_sources();
    assert_eq!(flow.source([4, 4, 4]), [0.0; 3]);
    // Trilinear interpolation reproduces a linear field between samples.
    let grid = *flow.grid();
    let bcs = Boundaries::all(BoundaryCondition::FreeSlip);
    let mut walls = FlowSolver::new(grid, bcs, FlowConfig::default()).unwrap();
    walls
        .set_velocity_with(|x| [1.0 + 0.0 * x[0], 2.0 * x[0] + x[2], 3.0 * x[1]])
        .unwrap();
    let p = [0.43, 0.17, 0.2];
    let u = walls.velocity_at(p).unwrap();
    assert!((u[1] - (2.0 * p[0] + p[2])).abs() < 1e-12, "{u:?}");
    assert!((u[2] - 3.0 * p[1]).abs() < 1e-12, "{u:?}");
}

#[test]
fn smagorinsky_viscosity_of_a_uniform_shear() {
    let grid = Grid::new([8, 8, 8], [0.0; 3], [1.0; 3]).unwrap();
    let cfg = FlowConfig {
        turbulence: Turbulence::Smagorinsky { cs: 0.17 },
        ..FlowConfig::default()
    };
    let mut flow =
        FlowSolver::new(grid, Boundaries::all(BoundaryCondition::FreeSlip), cfg).unwrap();
    let shear = 2.0;
    flow.set_velocity_with(|x| [shear * x[1], 0.0, 0.0])
        .unwrap();
    flow.stable_dt();
    // |S| = sqrt(2 S_ij S_ij) = shear for u = shear y; Delta = 1/8.
    let expected = (0.17f64 / 8.0).powi(2) * shear;
    let got = flow.eddy_viscosity([4, 4, 4]);
    assert!((got / expected - 1.0).abs() < 1e-12, "{got} vs {expected}");
}

#[test]
fn results_do_not_depend_on_the_thread_count() {
    // 16x8x8 runs every loop on the calling thread (below 32k cells); 32^3 puts the finest
    // level's loops on the pool (the coarse multigrid levels stay serial).
    let run = |threads: usize, n: [usize; 3]| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            let cfg = FlowConfig {
                density: 1.0,
                viscosity: 1e-3,
                ..FlowConfig::default()
            };
            let mut flow = periodic(n, cfg);
            flow.set_velocity_with(|x| {
                [(6.0 * x[1]).sin(), (5.0 * x[2]).cos(), (4.0 * x[0]).sin()]
            })
            .unwrap();
            flow.project().unwrap();
            for _ in 0..3 {
                flow.step_adaptive().unwrap();
            }
            (
                flow.kinetic_energy(),
                flow.pressure([3, 2, 1]),
                flow.velocity_at([0.3, 0.2, 0.1]).unwrap(),
            )
        })
    };
    for n in [[16, 8, 8], [32, 32, 32]] {
        assert_eq!(run(1, n), run(3, n), "{n:?}");
    }
}

#[test]
fn sub_boxes_tile_the_grid_and_output_files_are_written() {
    let grid = Grid::new([10, 6, 4], [0.0; 3], [1.0; 3]).unwrap();
    let parts = grid.whole().split(0, 3).unwrap();
    assert_eq!(
        parts.iter().map(|b| b.num_cells()).sum::<usize>(),
        grid.num_cells()
    );
    assert!(parts.windows(2).all(|w| w[0].hi[0] == w[1].lo[0]));
    assert!(grid.sub_box([0, 0, 0], [11, 1, 1]).is_err());
    let flow = FlowSolver::new(
        grid,
        Boundaries::all(BoundaryCondition::NoSlip),
        FlowConfig::default(),
    )
    .unwrap();
    let mut probes = Probes::new(&flow, vec![[0.5, 0.5, 0.5], [0.1, 0.9, 0.2]]).unwrap();
    probes.record(&flow).unwrap();
    assert_eq!(probes.to_csv().lines().count(), 2);
    let dir = std::env::temp_dir().join(format!("cfd-core-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    write_vtk(&flow, parts[1], dir.join("part.vtr")).unwrap();
    write_vtk_plane(&flow, 2, 1, dir.join("plane.vtr")).unwrap();
    let text = std::fs::read_to_string(dir.join("plane.vtr")).unwrap();
    assert!(text.contains("RectilinearGrid") && text.contains("pressure"));
    assert!(write_vtk_plane(&flow, 2, 9, dir.join("bad.vtr")).is_err());
    std::fs::remove_dir_all(&dir).ok();
}

/// A 2D problem one cell thick with periodic z (the axis without derivatives, filled by
/// plane copies, out-of-plane component skipped) against the same flow two cells thick,
/// where z is an ordinary periodic axis: the z-differences are then exactly zero, so the
/// two agree to the pressure-solve tolerance (1e-8 per cell, default).
#[test]
fn one_cell_periodic_axis_matches_two_cells() {
    let run = |nz: usize| {
        let grid = Grid::new([16, 16, nz], [0.0; 3], [1.0, 1.0, nz as f64 / 16.0]).unwrap();
        let bcs = Boundaries::all(BoundaryCondition::NoSlip)
            .with_axis(
                1,
                BoundaryCondition::NoSlip,
                BoundaryCondition::MovingWall {
                    velocity: [1.0, 0.0, 0.0],
                },
            )
            .with_axis(2, BoundaryCondition::Periodic, BoundaryCondition::Periodic);
        let cfg = FlowConfig {
            density: 1.0,
            viscosity: 0.01,
            ..FlowConfig::default()
        };
        let mut flow = FlowSolver::new(grid, bcs, cfg).unwrap();
        for _ in 0..40 {
            flow.step(0.01).unwrap();
        }
        let z = nz as f64 / 32.0;
        let pts = [[0.5, 0.8, z], [0.2, 0.3, z], [0.9, 0.95, z]];
        pts.map(|x| {
            let u = flow.velocity_at(x).unwrap();
            [u[0], u[1], u[2], flow.pressure_at(x).unwrap()]
        })
    };
    let (thin, thick) = (run(1), run(2));
    for (a, b) in thin.iter().zip(&thick) {
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() < 1e-6, "{a:?} vs {b:?}");
        }
        assert_eq!(a[2], 0.0);
    }
    assert!(
        thin[0][0].abs() > 0.05,
        "the lid has set the flow moving: {thin:?}"
    );
}
