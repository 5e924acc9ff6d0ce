//! Void fraction, coarse coupling grid and reaction transfer.

use fsi_coupling::CouplingError;
use fsi_coupling::grid::{CartesianGrid, CoarseningPolicy, CouplingGrid};
use fsi_coupling::voidfraction::{Kernel, Stencils, VoidFraction, deposit_reaction};
use proptest::prelude::*;

const KERNELS: [Kernel; 4] = [
    Kernel::Centre,
    Kernel::Trilinear,
    Kernel::DividedSphere { points_per_axis: 4 },
    Kernel::Gaussian { width: 0.6 },
];

fn box_grid(periodic: bool) -> CouplingGrid {
    let fluid = CartesianGrid::new([0.0; 3], [1e-3; 3], [12, 10, 9], [periodic; 3]).unwrap();
    CouplingGrid::new(fluid, 1e-3, CoarseningPolicy::default()).unwrap()
}

fn solid_volume(grid: &CouplingGrid, void: &VoidFraction) -> f64 {
    (0..void.coarse.len())
        .map(|c| (1.0 - void.coarse[c]) * grid.cell_volume(c))
        .sum()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn every_kernel_conserves_particle_volume_and_reaction(
        pts in prop::collection::vec((0.0f64..0.012, 0.0f64..0.010, 0.0f64..0.009), 1..40),
        periodic in any::<bool>(),
    ) {
        // Partial clusters at the upper faces (12, 10, 9 cells in clusters of 3) and particles
        // near non-periodic walls: the solid volume and total reaction are still exact.
        let grid = box_grid(periodic);
        let positions: Vec<[f64; 3]> = pts.iter().map(|&(x, y, z)| [x, y, z]).collect();
        let diameters = vec![1e-3; positions.len()];
        let volumes = vec![std::f64::consts::PI * 1e-9 / 6.0; positions.len()];
        let forces: Vec<[f64; 3]> = (0..positions.len()).map(|p| [1.0 + p as f64, -2.0, 0.5 * p as f64]).collect();
        for kernel in KERNELS {
            let mut st = Stencils::new();
            st.build(&grid, kernel, &positions, &diameters).unwrap();
            let void = VoidFraction::compute(&grid, &st, &volumes, 0.01).unwrap();
            let total: f64 = volumes.iter().sum();
            prop_assert!((solid_volume(&grid, &void) - total).abs() < 1e-12 * total, "{kernel:?}");
            let mut cells = vec![[0.0; 3]; grid.coarse().cell_count()];
            deposit_reaction(&st, &forces, &mut cells).unwrap();
            for k in 0..3 {
                let want: f64 = -forces.iter().map(|f| f[k]).sum::<f64>();
                let got: f64 = cells.iter().map(|c| c[k]).sum();
                prop_assert!((got - want).abs() < 1e-12 * want.abs().max(1.0), "{kernel:?} axis {k}");
            }
        }
    }
}

#[test]
fn smooth_kernels_change_eps_gradually_as_a_particle_crosses_a_cell_face() {
    // Moving a particle by 1 % of a coupling cell: the piecewise-constant centre kernel jumps
    // by the whole V_p / V_c at the face, the continuous kernels (trilinear, Gaussian) by 1-2 %
    // of it, and the divided sphere by one layer of sub-volumes at a time (12 of its 32).
    let grid = box_grid(true);
    let h = grid.coarse().spacing[0];
    let vp = std::f64::consts::PI * 1e-9 / 6.0;
    let full_jump = vp / grid.cell_volume(0);
    let max_jump = |kernel: Kernel| {
        let mut st = Stencils::new();
        let mut last: Option<f64> = None;
        let mut jump = 0.0f64;
        for s in 0..=200 {
            let x = [0.5 * h + s as f64 * 0.01 * h, 0.5 * h, 0.5 * h];
            st.build(&grid, kernel, &[x], &[1e-3]).unwrap();
            let eps = VoidFraction::compute(&grid, &st, &[vp], 0.01)
                .unwrap()
                .coarse[0];
            if let Some(l) = last {
                jump = jump.max((eps - l).abs());
            }
            last = Some(eps);
        }
        jump
    };
    assert!((max_jump(Kernel::Centre) - full_jump).abs() < 1e-12);
    for (kernel, bound) in [
        (KERNELS[1], 0.05),
        (KERNELS[3], 0.05),
        (KERNELS[2], 12.0 / 32.0 + 1e-9),
    ] {
        let j = max_jump(kernel);
        assert!(
            j <= bound * full_jump,
            "{kernel:?}: jump {j} vs {full_jump}"
        );
    }
}

#[test]
fn coarse_grid_spans_three_diameters_and_says_so() {
    let fluid = CartesianGrid::new([0.0; 3], [2e-3; 3], [40, 40, 40], [false; 3]).unwrap();
    let grid = CouplingGrid::new(fluid, 5e-3, CoarseningPolicy::default()).unwrap();
    // ceil(3 * 5 mm / 2 mm) = 8 fluid cells per coupling cell: 16 mm >= 15 mm.
    assert_eq!(grid.cluster(), [8; 3]);
    assert!(grid.coarse().spacing[0] >= 3.0 * 5e-3);
    assert!(grid.note().unwrap().contains("coarsened"));
}

#[test]
fn particle_as_large_as_the_fluid_cell_is_refused_without_coarsening() {
    let fluid = CartesianGrid::new([0.0; 3], [4e-3; 3], [10, 10, 10], [false; 3]).unwrap();
    let err = CouplingGrid::new(fluid, 5e-3, CoarseningPolicy::Off).unwrap_err();
    assert!(matches!(err, CouplingError::ParticleLargerThanCell { .. }));
    let msg = err.to_string();
    assert!(
        msg.contains("0.005") && msg.contains("0.004") && msg.contains("Auto"),
        "{msg}"
    );
    // Smaller particles are accepted on the fluid grid itself.
    assert_eq!(
        CouplingGrid::new(fluid, 1e-3, CoarseningPolicy::Off)
            .unwrap()
            .cluster(),
        [1; 3]
    );
}

#[test]
fn dense_packing_is_floored_at_the_minimum_fluid_fraction() {
    let grid = box_grid(true);
    let positions: Vec<[f64; 3]> = (0..60)
        .map(|i| [1.5e-3 + 1e-5 * i as f64, 1.5e-3, 1.5e-3])
        .collect();
    let volumes = vec![std::f64::consts::PI * 1e-9 / 6.0; positions.len()];
    let mut st = Stencils::new();
    st.build(
        &grid,
        Kernel::Centre,
        &positions,
        &vec![1e-3; positions.len()],
    )
    .unwrap();
    let void = VoidFraction::compute(&grid, &st, &volumes, 0.4).unwrap();
    assert!(void.floored_cells >= 1 && void.min_raw < 0.4);
    assert!(void.coarse.iter().all(|&e| e >= 0.4));
}

#[test]
fn particle_outside_a_bounded_grid_is_an_error() {
    let grid = box_grid(false);
    let mut st = Stencils::new();
    let err = st
        .build(&grid, Kernel::Trilinear, &[[0.02, 0.0, 0.0]], &[1e-3])
        .unwrap_err();
    assert!(matches!(err, CouplingError::OutsideGrid { index: 0, .. }));
}
