//! General Haider–Levenspiel (1989) drag with sphericity: the seed's eq. 15.

use super::{DragLaw, check_sphericity};
use crate::error::Result;
use serde::{Deserialize, Serialize};

/// `C_D = 24/Re (1 + A Re^B) + C / (1 + D/Re)` with `A..D` functions of the sphericity `phi`
/// (Haider & Levenspiel 1989, Powder Technol. 58, 63; the seed's eq. 15; coefficients as in
/// OpenFOAM's `NonSphereDrag`).
///
/// At `phi = 1` this is *not* the sphere fit: `A = 0.18624, B = 0.65290, C = 0.43732,
/// D = 7185.35`, which runs 4–7 % above [`super::HaiderLevenspielSphere`] for 10 <= Re <= 1000.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HaiderLevenspiel {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

impl HaiderLevenspiel {
    /// Coefficients for sphericity `0 < phi <= 1`.
    pub fn new(phi: f64) -> Result<Self> {
        let phi = check_sphericity(phi)?;
        let p2 = phi * phi;
        let p3 = p2 * phi;
        Ok(Self {
            a: (2.3288 - 6.4581 * phi + 2.4486 * p2).exp(),
            b: 0.0964 + 0.5565 * phi,
            c: (4.905 - 13.8944 * phi + 18.4222 * p2 - 10.2599 * p3).exp(),
            d: (1.4681 + 12.2584 * phi - 20.7322 * p2 + 15.8855 * p3).exp(),
        })
    }

    /// The coefficients `[A, B, C, D]`.
    pub fn coefficients(&self) -> [f64; 4] {
        [self.a, self.b, self.c, self.d]
    }
}

/// Shared form of both Haider–Levenspiel fits: `C_D Re / 24`, finite at `Re = 0`.
pub(super) fn hl_stokes_factor(re: f64, [a, b, c, d]: [f64; 4]) -> f64 {
    1.0 + a * re.powf(b) + c * re * re / (24.0 * (re + d))
}

impl DragLaw for HaiderLevenspiel {
    fn name(&self) -> &'static str {
        "hl"
    }

    fn stokes_factor(&self, re: f64) -> f64 {
        hl_stokes_factor(re, self.coefficients())
    }
}
