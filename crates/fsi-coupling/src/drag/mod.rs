//! Drag laws, one module each, behind the [`DragLaw`] trait (the seed's eqs. 14–15).
//!
//! A law gives the momentum-exchange coefficient `beta` of one particle, so that the drag on it
//! is `F_d = beta (u - v)` (eq. 14 with `beta = ½ C_D rho_f (pi d²/4) |u - v|`). Working with
//! `beta` rather than `C_D` keeps the Stokes limit `beta -> 3 pi mu d` finite at `Re = 0` and
//! lets voidage-dependent laws (Ergun–Wen–Yu, Di Felice) share the interface.
//!
//! The default law is the general Haider–Levenspiel formula at sphericity 1, which is what the
//! seed used (eq. 15 with coefficients from the sphericity). For spheres the dedicated sphere
//! fit ([`HaiderLevenspielSphere`]) is closer to the standard drag curve: the general formula
//! runs 4–7 % above it for 10 <= Re <= 1000.

mod di_felice;
mod ergun_wen_yu;
mod haider_levenspiel;
mod haider_levenspiel_sphere;
mod schiller_naumann;

pub use di_felice::DiFelice;
pub use ergun_wen_yu::ErgunWenYu;
pub use haider_levenspiel::HaiderLevenspiel;
pub use haider_levenspiel_sphere::HaiderLevenspielSphere;
pub use schiller_naumann::SchillerNaumann;

use crate::error::{CouplingError, Result, non_negative, positive};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The local state a drag law needs: particle size, slip speed and the fluid around it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlipState {
    /// Volume-equivalent particle diameter (m).
    pub diameter: f64,
    /// Magnitude of the slip velocity `|u - v|` (m/s), interstitial.
    pub slip_speed: f64,
    /// Fluid density (kg/m³).
    pub fluid_density: f64,
    /// Dynamic viscosity (Pa s).
    pub viscosity: f64,
    /// Local fluid volume fraction `eps_f` (1 for an isolated particle).
    pub fluid_fraction: f64,
}

impl SlipState {
    /// Particle Reynolds number on the interstitial slip, `rho |u - v| d / mu`.
    pub fn reynolds(&self) -> f64 {
        self.fluid_density * self.slip_speed * self.diameter / self.viscosity
    }

    /// Stokes drag coefficient `3 pi mu d` (kg/s).
    pub fn stokes_beta(&self) -> f64 {
        3.0 * PI * self.viscosity * self.diameter
    }
}

/// A drag law: the exchange coefficient of one particle in a fluid.
pub trait DragLaw: Send + Sync + std::fmt::Debug {
    /// Short name, as accepted by [`DragModel::from_name`].
    fn name(&self) -> &'static str;

    /// Isolated-particle Stokes correction `f(Re) = C_D Re / 24` (1 in the Stokes limit).
    fn stokes_factor(&self, re: f64) -> f64;

    /// Isolated-particle drag coefficient `C_D(Re)` (eq. 15 for Haider–Levenspiel), `Re > 0`.
    fn drag_coefficient(&self, re: f64) -> f64 {
        24.0 * self.stokes_factor(re) / re
    }

    /// Momentum-exchange coefficient `beta` (kg/s) with `F_d = beta (u - v)`.
    ///
    /// The default ignores the neighbours: `beta = 3 pi mu d f(Re)`.
    fn exchange_coefficient(&self, s: &SlipState) -> f64 {
        s.stokes_beta() * self.stokes_factor(s.reynolds())
    }
}

/// Serializable choice of drag law, with the optional Di Felice voidage correction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum DragModel {
    /// General Haider–Levenspiel (1989) with sphericity (the seed's eq. 15). The default, at 1.
    HaiderLevenspiel {
        /// Sphericity `0 < phi <= 1`.
        sphericity: f64,
    },
    /// Haider–Levenspiel sphere fit.
    HaiderLevenspielSphere,
    /// Schiller–Naumann (1933), `C_D = 0.44` above Re 1000.
    SchillerNaumann,
    /// Ergun (1952) below `eps_f = 0.8`, Wen–Yu (1966) above (Gidaspow 1994).
    ErgunWenYu {
        /// Sphericity `0 < phi <= 1`.
        sphericity: f64,
    },
}

impl Default for DragModel {
    fn default() -> Self {
        DragModel::HaiderLevenspiel { sphericity: 1.0 }
    }
}

impl DragModel {
    /// Parses a command-line name: `hl`, `hl-sphere`, `schiller-naumann` or `ergun-wen-yu`.
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "hl" => Ok(Self::default()),
            "hl-sphere" => Ok(Self::HaiderLevenspielSphere),
            "schiller-naumann" => Ok(Self::SchillerNaumann),
            "ergun-wen-yu" => Ok(Self::ErgunWenYu { sphericity: 1.0 }),
            other => Err(CouplingError::UnknownDragLaw(other.to_string())),
        }
    }

    /// Builds the law, validating its parameters.
    pub fn build(&self) -> Result<Box<dyn DragLaw>> {
        Ok(match *self {
            Self::HaiderLevenspiel { sphericity } => Box::new(HaiderLevenspiel::new(sphericity)?),
            Self::HaiderLevenspielSphere => Box::new(HaiderLevenspielSphere),
            Self::SchillerNaumann => Box::new(SchillerNaumann),
            Self::ErgunWenYu { sphericity } => Box::new(ErgunWenYu::new(sphericity)?),
        })
    }
}

/// A drag law plus the optional Di Felice (1994) voidage correction: what the coupling uses.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct DragConfig {
    /// The single-particle (or bed) law.
    pub model: DragModel,
    /// Apply the Di Felice correction `eps^(1 - chi)` with the Reynolds number of the
    /// superficial slip (ignored by laws that already depend on voidage).
    pub di_felice: bool,
}

impl DragConfig {
    /// Builds the law, wrapped in [`DiFelice`] when requested.
    pub fn build(&self) -> Result<Box<dyn DragLaw>> {
        let base = self.model.build()?;
        let voidage_aware = matches!(self.model, DragModel::ErgunWenYu { .. });
        if self.di_felice && !voidage_aware {
            Ok(Box::new(DiFelice::new(base)))
        } else {
            Ok(base)
        }
    }
}

/// Validates a slip state before it reaches a law (used by public entry points).
pub fn check_slip_state(s: &SlipState) -> Result<()> {
    positive("diameter", s.diameter)?;
    non_negative("slip_speed", s.slip_speed)?;
    positive("fluid_density", s.fluid_density)?;
    positive("viscosity", s.viscosity)?;
    positive("fluid_fraction", s.fluid_fraction)?;
    if s.fluid_fraction > 1.0 {
        return Err(CouplingError::InvalidParameter {
            field: "fluid_fraction",
            value: s.fluid_fraction,
            limit: "<= 1",
        });
    }
    Ok(())
}

/// Validates a sphericity.
pub(crate) fn check_sphericity(phi: f64) -> Result<f64> {
    if phi.is_finite() && phi > 0.0 && phi <= 1.0 {
        Ok(phi)
    } else {
        Err(CouplingError::InvalidParameter {
            field: "sphericity",
            value: phi,
            limit: "in (0, 1]",
        })
    }
}
