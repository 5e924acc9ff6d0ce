//! Lid-driven cavity against Ghia et al. (1982), Tables I-II.
//!
//! The 128^2 runs required by the acceptance criterion are in release (the `cavity`
//! example and `cavity_chart`; numbers in docs/cfd-core.md). Here, within the dev-profile
//! budget, coarser grids with tolerances taken from the recorded grid convergence.

use cfd_core::fv::cavity::{CavitySettings, ghia, run_cavity};

/// Re 100 at 32^2: measured 0.0072 in release (docs/cfd-core.md records the grid series);
/// 2x margin for the coarser steady-state stop in other settings.
const TOL_100: f64 = 0.015;
/// Re 1000 at 32^2: measured 0.086; the lid and wall layers span only ~3 cells here, the
/// error falls with refinement (docs/cfd-core.md).
const TOL_1000: f64 = 0.12;

#[test]
fn re_100_centrelines_on_32_squared() {
    let mut s = CavitySettings::new(100.0, 32);
    s.steady_tolerance = 1e-3;
    s.t_max = 40.0;
    let r = run_cavity(&s).unwrap();
    assert!(r.steady);
    let e = r.max_error(&ghia(100).unwrap());
    eprintln!("Re 100, 32^2: max error {e:.4} after {} steps", r.steps);
    assert!(e < TOL_100, "max error {e}");
}

#[test]
fn re_1000_centrelines_on_32_squared() {
    let mut s = CavitySettings::new(1000.0, 32);
    s.steady_tolerance = 1e-3;
    s.t_max = 80.0;
    let r = run_cavity(&s).unwrap();
    assert!(r.steady);
    let e = r.max_error(&ghia(1000).unwrap());
    eprintln!("Re 1000, 32^2: max error {e:.4} after {} steps", r.steps);
    assert!(e < TOL_1000, "max error {e}");
}
