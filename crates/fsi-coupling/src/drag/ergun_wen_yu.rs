//! Ergun / Wen–Yu bed drag (Gidaspow 1994), the law of CFDEMcoupling's Ergun test.

use super::{DragLaw, SlipState, check_sphericity};
use crate::error::Result;
use serde::{Deserialize, Serialize};

/// Per-particle exchange coefficient `beta = beta_v V_p / (1 - eps)` from the two-fluid
/// coefficient `beta_v` (kg/m³/s):
/// - `eps < 0.8`, Ergun (1952): `beta_v = 150 (1-eps)² mu / (eps (phi d)²) + 1.75 (1-eps) rho |u-v| / (phi d)`;
/// - `eps >= 0.8`, Wen & Yu (1966): `beta_v = ¾ C_D eps (1-eps) rho |u-v| / d eps^-2.65` with the
///   Schiller–Naumann `C_D` on `Re = eps rho |u-v| d / mu`.
///
/// With the `-eps grad p` momentum form of eq. 2, a fixed bed then reproduces Ergun's pressure
/// drop exactly: `dP/L = beta_v U / eps²` with the superficial velocity `U = eps |u - v|`.
/// For an isolated particle (`eps -> 1`) it tends to Schiller–Naumann.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ErgunWenYu {
    sphericity: f64,
}

impl ErgunWenYu {
    /// Law for sphericity `0 < phi <= 1`.
    pub fn new(phi: f64) -> Result<Self> {
        Ok(Self {
            sphericity: check_sphericity(phi)?,
        })
    }
}

impl DragLaw for ErgunWenYu {
    fn name(&self) -> &'static str {
        "ergun-wen-yu"
    }

    fn stokes_factor(&self, re: f64) -> f64 {
        super::SchillerNaumann.stokes_factor(re)
    }

    fn exchange_coefficient(&self, s: &SlipState) -> f64 {
        let eps = s.fluid_fraction.min(1.0);
        if eps >= 0.8 {
            let re = eps * s.reynolds();
            // ¾ C_D eps (1-eps) rho w / d eps^-2.65 * V_p/(1-eps) = 3 pi mu d f(Re) eps^-2.65.
            return s.stokes_beta() * self.stokes_factor(re) * eps.powf(-2.65);
        }
        let d = self.sphericity * s.diameter;
        let volume = std::f64::consts::PI * s.diameter.powi(3) / 6.0;
        let one_m = 1.0 - eps;
        let viscous = 150.0 * one_m * one_m * s.viscosity / (eps * d * d);
        let inertial = 1.75 * one_m * s.fluid_density * s.slip_speed / d;
        (viscous + inertial) * volume / one_m
    }
}
