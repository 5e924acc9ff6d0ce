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
pub mod leading_edge;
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

/// The lowest pressure relative to p_inf that water holds, `p_v - p_inf`, Pa, with
/// `p_inf = ambient + density gravity depth` the static pressure at the shaft's depth (the
/// blade's own ±R of depth is left out) and `vapour` the vapour pressure. Errors name the
/// argument out of range: ambient and vapour pressure 0 to 1e8 Pa, density 1 to 2e4 kg/m^3,
/// gravity 0 to 100 m/s^2, depth 0 to 1e4 m.
pub fn cavitation_floor(
    ambient: f64,
    vapour: f64,
    density: f64,
    gravity: f64,
    depth: f64,
) -> Result<f64, HydroError> {
    check_range("ambient_pressure", ambient, 0.0, 1e8, "0..=1e8 Pa")?;
    check_range("vapour_pressure", vapour, 0.0, 1e8, "0..=1e8 Pa")?;
    check_range("density", density, 1.0, 2e4, "1..=2e4 kg/m^3")?;
    check_range("gravity", gravity, 0.0, 100.0, "0..=100 m/s^2")?;
    check_range("shaft_depth", depth, 0.0, 1e4, "0..=1e4 m")?;
    Ok(vapour - (ambient + density * gravity * depth))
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
/// [`PressureField::at`] interpolates at any (r/R, chord fraction, side). Deserializing checks
/// the table as [`PressureField::validate`] does.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "PressureFieldTable")]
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

/// The fields of [`PressureField`] as read, before they are checked.
#[derive(Deserialize)]
struct PressureFieldTable {
    r_over_r: Vec<f64>,
    chord_fractions: Vec<f64>,
    face: Vec<f64>,
    back: Vec<f64>,
}

impl TryFrom<PressureFieldTable> for PressureField {
    type Error = HydroError;

    fn try_from(t: PressureFieldTable) -> Result<Self, HydroError> {
        Self::new(t.r_over_r, t.chord_fractions, t.face, t.back)
    }
}

/// Checks that `values` are finite and increase strictly, with at least one entry.
pub(crate) fn check_axis(field: &'static str, values: &[f64]) -> Result<(), HydroError> {
    if values.is_empty() {
        return Err(HydroError::BadTable {
            field,
            reason: "needs at least 1 value".into(),
        });
    }
    if values.iter().any(|v| !v.is_finite()) || values.windows(2).any(|w| w[1] <= w[0]) {
        return Err(HydroError::BadTable {
            field,
            reason: "values must be finite and increase strictly".into(),
        });
    }
    Ok(())
}

impl PressureField {
    /// Checks and builds a field; see [`PressureField::validate`].
    pub fn new(
        r_over_r: Vec<f64>,
        chord_fractions: Vec<f64>,
        face: Vec<f64>,
        back: Vec<f64>,
    ) -> Result<Self, HydroError> {
        let p = Self {
            r_over_r,
            chord_fractions,
            face,
            back,
        };
        p.validate()?;
        Ok(p)
    }

    /// Checks the table: `r_over_r` and `chord_fractions` non-empty, finite and strictly
    /// increasing; `face` and `back` finite, each of length
    /// `r_over_r.len() * chord_fractions.len()`. The error names the field.
    pub fn validate(&self) -> Result<(), HydroError> {
        check_axis("r_over_r", &self.r_over_r)?;
        check_axis("chord_fractions", &self.chord_fractions)?;
        let (m, n) = (self.r_over_r.len(), self.chord_fractions.len());
        for (field, values) in [("face", &self.face), ("back", &self.back)] {
            if values.len() != m * n {
                return Err(HydroError::BadTable {
                    field,
                    reason: format!(
                        "needs r_over_r.len() * chord_fractions.len() = {m} * {n} = {} values, got {}",
                        m * n,
                        values.len()
                    ),
                });
            }
            if let Some(&bad) = values.iter().find(|v| !v.is_finite()) {
                return Err(HydroError::OutOfRange {
                    field,
                    value: bad,
                    limit: "finite",
                });
            }
        }
        Ok(())
    }

    /// Bilinear interpolation at (r/R, chord fraction), clamped to the table's ends.
    ///
    /// NaN for a NaN coordinate, or when the table's lengths disagree (its fields are
    /// public; [`PressureField::validate`] says what is wrong).
    pub fn at(&self, r_over_r: f64, chord_fraction: f64, side: Side) -> f64 {
        let values = match side {
            Side::Face => &self.face,
            Side::Back => &self.back,
        };
        let (m, n) = (self.r_over_r.len(), self.chord_fractions.len());
        if m == 0 || n == 0 || values.len() != m * n {
            return f64::NAN;
        }
        let rows: Vec<f64> = values
            .chunks_exact(n)
            .map(|row| blade::interp(&self.chord_fractions, row, chord_fraction))
            .collect();
        blade::interp(&self.r_over_r, &rows, r_over_r)
    }

    /// Raises every pressure below `floor` (Pa, relative to p_inf) to it and returns how
    /// many table values it raised: the liquid cannot hold a pressure below its vapour
    /// pressure, so where the suction exceeds the cavitation number,
    /// `-C_p > sigma = (p_inf - p_v) / (rho V^2 / 2)`, a sheet cavity forms at the vapour
    /// pressure (Carlton 2019, Marine Propellers and Propulsion, 4th ed., ch. 9). The floor
    /// keeps the cavity's pressure and leaves out its displacement of the flow over the rest
    /// of the chord (a partial-cavity model, Kinnas & Fine 1993, is not built). `floor` is
    /// [`cavitation_floor`]; a NaN floor raises nothing.
    pub fn apply_cavitation_floor(&mut self, floor: f64) -> usize {
        let mut raised = 0;
        for p in self.face.iter_mut().chain(self.back.iter_mut()) {
            if *p < floor {
                *p = floor;
                raised += 1;
            }
        }
        raised
    }

    /// Pressure at many (r/R, chord fraction, side) points, e.g. the FEM's surface nodes.
    pub fn sample(&self, points: &[(f64, f64, Side)]) -> Vec<f64> {
        points
            .iter()
            .map(|&(r, s, side)| self.at(r, s, side))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table() -> PressureField {
        PressureField::new(
            vec![0.2, 1.0],
            vec![0.0, 1.0],
            vec![1.0, 2.0, 3.0, 4.0],
            vec![-1.0, -2.0, -3.0, -4.0],
        )
        .unwrap()
    }

    #[test]
    fn pressure_field_interpolates_bilinearly() {
        let p = table();
        assert!((p.at(0.6, 0.5, Side::Face) - 2.5).abs() < 1e-12);
        assert!((p.at(0.2, 1.0, Side::Back) + 2.0).abs() < 1e-12);
        assert_eq!(p.sample(&[(2.0, -1.0, Side::Face)]), vec![3.0]);
    }

    #[test]
    fn pressure_field_at_nan_is_nan_not_a_panic() {
        let p = table();
        assert!(p.at(f64::NAN, 0.5, Side::Face).is_nan());
        assert!(p.at(0.5, f64::NAN, Side::Back).is_nan());
    }

    #[test]
    fn pressure_field_with_short_face_is_refused_and_at_does_not_panic() {
        let mut p = table();
        p.face = vec![1.0];
        match p.validate() {
            Err(HydroError::BadTable { field: "face", .. }) => {}
            other => panic!("{other:?}"),
        }
        assert!(p.at(0.5, 0.5, Side::Face).is_nan());
        assert!((p.at(0.6, 0.5, Side::Back) + 2.5).abs() < 1e-12);
        p.chord_fractions.clear();
        assert!(p.at(0.5, 0.5, Side::Back).is_nan());
        let e = PressureField::new(vec![0.2, 1.0], vec![0.0, 1.0], vec![1.0], vec![0.0; 4]);
        assert!(matches!(e, Err(HydroError::BadTable { field: "face", .. })));
    }

    #[test]
    fn pressure_field_rejects_bad_axes() {
        let e = PressureField::new(vec![], vec![0.0], vec![], vec![]).unwrap_err();
        assert!(
            matches!(
                e,
                HydroError::BadTable {
                    field: "r_over_r",
                    ..
                }
            ),
            "{e}"
        );
        let e =
            PressureField::new(vec![0.5], vec![1.0, 0.0], vec![0.0; 2], vec![0.0; 2]).unwrap_err();
        assert!(
            matches!(
                e,
                HydroError::BadTable {
                    field: "chord_fractions",
                    ..
                }
            ),
            "{e}"
        );
        let e =
            PressureField::new(vec![0.5], vec![0.0], vec![0.0], vec![f64::INFINITY]).unwrap_err();
        assert!(
            matches!(e, HydroError::OutOfRange { field: "back", .. }),
            "{e}"
        );
    }

    #[test]
    fn pressure_field_deserialize_checks_the_table() {
        let bad =
            r#"{"r_over_r":[0.2,1.0],"chord_fractions":[0.0,1.0],"face":[1.0],"back":[0,0,0,0]}"#;
        let e = serde_json::from_str::<PressureField>(bad).unwrap_err();
        assert!(e.to_string().contains("face"), "{e}");
        let good = serde_json::to_string(&table()).unwrap();
        assert_eq!(
            serde_json::from_str::<PressureField>(&good).unwrap(),
            table()
        );
    }

    #[test]
    fn cavitation_floor_is_vapour_less_static_pressure_and_raises_only_below_it() {
        // 20 deg C water at 1 m under the standard atmosphere.
        let floor = cavitation_floor(101_325.0, 2339.0, 1000.0, 9.81, 1.0).unwrap();
        assert!((floor - (2339.0 - 101_325.0 - 9810.0)).abs() < 1e-9);
        let mut p = table();
        p.back = vec![-1.0e6, -50.0, -3.0, -4.0];
        assert_eq!(p.apply_cavitation_floor(-100.0), 1);
        assert_eq!(p.back, vec![-100.0, -50.0, -3.0, -4.0]);
        assert_eq!(p.face, vec![1.0, 2.0, 3.0, 4.0]);
        assert_eq!(p.apply_cavitation_floor(f64::NAN), 0);
        for (field, args) in [
            ("ambient_pressure", [-1.0, 0.0, 1000.0, 9.81, 1.0]),
            ("vapour_pressure", [1e5, f64::NAN, 1000.0, 9.81, 1.0]),
            ("shaft_depth", [1e5, 0.0, 1000.0, 9.81, -1.0]),
        ] {
            let e = cavitation_floor(args[0], args[1], args[2], args[3], args[4]).unwrap_err();
            assert!(e.to_string().contains(field), "{e}");
        }
    }
}
