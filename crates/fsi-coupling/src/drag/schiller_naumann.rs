//! Schiller–Naumann (1933) drag.

use super::DragLaw;
use serde::{Deserialize, Serialize};

/// `C_D = 24/Re (1 + 0.15 Re^0.687)` below Re 1000 and `0.44` above.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct SchillerNaumann;

impl DragLaw for SchillerNaumann {
    fn name(&self) -> &'static str {
        "schiller-naumann"
    }

    fn stokes_factor(&self, re: f64) -> f64 {
        if re < 1000.0 {
            1.0 + 0.15 * re.powf(0.687)
        } else {
            0.44 * re / 24.0
        }
    }
}
