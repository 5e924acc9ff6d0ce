//! Haider–Levenspiel (1989) sphere fit.

use super::DragLaw;
use super::haider_levenspiel::hl_stokes_factor;
use serde::{Deserialize, Serialize};

/// `C_D = 24/Re (1 + 0.1806 Re^0.6459) + 0.4251 / (1 + 6880.95/Re)` for Re <= 2e5
/// (Haider & Levenspiel 1989; as in CalebBell/fluids `Haider_Levenspiel`).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct HaiderLevenspielSphere;

impl DragLaw for HaiderLevenspielSphere {
    fn name(&self) -> &'static str {
        "hl-sphere"
    }

    fn stokes_factor(&self, re: f64) -> f64 {
        hl_stokes_factor(re, [0.1806, 0.6459, 0.4251, 6880.95])
    }
}
