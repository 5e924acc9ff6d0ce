//! Tier 1: steady open-water potential flow about the propeller, and the data shared by
//! all hydrodynamic tiers.
//!
//! [`vlm::solve`] is a vortex-lattice lifting surface with thickness sources (PUF-2 /
//! MPUF-3A style, Kerwin & Lee 1978). It was chosen over a Morino panel method because the
//! lifting surface is robust at the thin, sharp-edged tips of marine blades, needs no
//! trailing-edge pressure Kutta iteration, and reaches B-series accuracy with a few hundred
//! unknowns (milliseconds to a second), while the pressure jump it gives is exactly what the
//! FEM loads need on face and back. Its outputs: KT, KQ, eta over J, the radial circulation and
//! loads, and the face/back pressure keyed by (r/R, chord fraction, side) in
//! [`PressureField`]. For the Wageningen B-series, [`vlm::VlmSettings::wageningen`] with a
//! blade carrying [`section::WAGENINGEN_CAMBER_EFFECTIVENESS`] is the calibrated model (aligned
//! wake, [`section::WAGENINGEN_POLAR`]).
//!
//! ```
//! use cfd_core::potential::{BladeDescription, BladeSection, Conditions, vlm};
//! // A flat-plate-like blade of constant chord and pitch, Z = 4.
//! let s = vec![0.0, 0.5, 1.0];
//! let sections: Vec<BladeSection> = [0.2, 0.6, 1.0]
//!     .iter()
//!     .map(|&x| BladeSection {
//!         r_over_r: x, chord_over_d: 0.25, pitch_over_d: 1.0, skew_rad: 0.0,
//!         rake_over_d: 0.0, camber: vec![0.0, 0.02, 0.0], thickness: vec![0.0, 0.04, 0.0],
//!     })
//!     .collect();
//! let blade = BladeDescription::new(4, 0.22, 0.2, s, sections)?;
//! let cond = Conditions::new(0.5, 10.0)?;
//! let r = vlm::solve(&blade, &cond, &vlm::VlmSettings::with_panels(6, 4))?;
//! assert!(r.point.kt > 0.0 && r.point.kq > 0.0);
//! # Ok::<(), cfd_core::potential::HydroError>(())
//! ```

pub mod blade;
pub mod boundary_layer;
pub mod error;
mod from_geom;
mod lattice;
pub mod section;
mod singularity;
pub mod vlm;

use serde::{Deserialize, Serialize};

pub use blade::{BladeDescription, BladeSection, RadialValues};
pub use error::HydroError;
use error::check_range;

/// Fresh water at 15 deg C (ITTC 7.5-02-01-03): density, kg/m^3.
pub const FRESH_WATER_DENSITY: f64 = 999.1;
/// Fresh water at 15 deg C: kinematic viscosity, m^2/s.
pub const FRESH_WATER_VISCOSITY: f64 = 1.1386e-6;

/// The open-water operating point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Conditions {
    /// Advance coefficient J = V_A / (n D).
    pub j: f64,
    /// Shaft speed n, rev/s.
    pub rps: f64,
    /// Water density, kg/m^3.
    pub density: f64,
    /// Kinematic viscosity, m^2/s.
    pub viscosity: f64,
}

impl Conditions {
    /// Fresh water at 15 deg C.
    pub fn new(j: f64, rps: f64) -> Result<Self, HydroError> {
        let c = Self {
            j,
            rps,
            density: FRESH_WATER_DENSITY,
            viscosity: FRESH_WATER_VISCOSITY,
        };
        c.validate()?;
        Ok(c)
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), HydroError> {
        check_range("j", self.j, 0.0, 5.0, "0..=5")?;
        check_range("rps", self.rps, 1e-3, 1e4, "1e-3..=1e4 rev/s")?;
        check_range("density", self.density, 1.0, 2e4, "1..=2e4 kg/m^3")?;
        check_range("viscosity", self.viscosity, 1e-8, 1e-2, "1e-8..=1e-2 m^2/s")?;
        Ok(())
    }
}

/// Loads of one radial strip (all blades together).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RadialLoad {
    /// Strip radius r/R.
    pub r_over_r: f64,
    /// Bound circulation of one blade at this radius, m^2/s.
    pub circulation: f64,
    /// Thrust per unit radius, all blades, N/m.
    pub thrust_per_length: f64,
    /// Torque per unit radius, all blades, N m / m.
    pub torque_per_length: f64,
    /// Hydrodynamic inflow angle beta_i, rad.
    pub beta_i: f64,
}

/// Side of the blade.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Side {
    /// Pressure side (downstream).
    Face,
    /// Suction side (upstream).
    Back,
}

/// Pressure relative to the free stream, p - p_inf (Pa), on face and back of one blade.
///
/// Tabulated on the grid `r_over_r` x `chord_fractions` (index j * chord_fractions.len() + i);
/// [`PressureField::at`] interpolates at any (r/R, chord fraction, side).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PressureField {
    /// Radii r/R of the rows.
    pub r_over_r: Vec<f64>,
    /// Chord fractions (0 = leading edge) of the columns.
    pub chord_fractions: Vec<f64>,
    /// Face pressure, Pa.
    pub face: Vec<f64>,
    /// Back pressure, Pa.
    pub back: Vec<f64>,
}

impl PressureField {
    /// Bilinear interpolation at (r/R, chord fraction), clamped to the table's ends.
    pub fn at(&self, r_over_r: f64, chord_fraction: f64, side: Side) -> f64 {
        let values = match side {
            Side::Face => &self.face,
            Side::Back => &self.back,
        };
        let n = self.chord_fractions.len();
        let row = |j: usize| {
            blade::interp(
                &self.chord_fractions,
                &values[j * n..(j + 1) * n],
                chord_fraction,
            )
        };
        let rows: Vec<f64> = (0..self.r_over_r.len()).map(row).collect();
        blade::interp(&self.r_over_r, &rows, r_over_r)
    }

    /// Pressure at many (r/R, chord fraction, side) points, e.g. the FEM's surface nodes.
    pub fn sample(&self, points: &[(f64, f64, Side)]) -> Vec<f64> {
        points
            .iter()
            .map(|&(r, s, side)| self.at(r, s, side))
            .collect()
    }
}
