//! Blades and reference points shared by the hydrodynamics tests.

use cfd_core::potential::BladeDescription;
use propeller_geom::Propeller;

/// The B-series blade B`z`-`ear` at `p_over_d`, D = 0.25 m, from propeller-geom.
pub fn bseries_blade(z: u32, ear: f64, p_over_d: f64) -> BladeDescription {
    let prop = Propeller::wageningen_b(z, ear, p_over_d, 0.25).expect("B-series geometry");
    BladeDescription::from_propeller(&prop).expect("blade description")
}

/// Advance coefficients from 0.1 to 0.9 J(KT = 0), `count` points.
pub fn j_range(j_zero: f64, count: usize) -> Vec<f64> {
    let (lo, hi) = (0.1, 0.9 * j_zero);
    (0..count)
        .map(|k| lo + (hi - lo) * k as f64 / (count - 1) as f64)
        .collect()
}
