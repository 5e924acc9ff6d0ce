//! The radial description of a blade that the hydrodynamic tiers read.
//!
//! Plain data, so that any geometry source can fill it: `propeller-geom` through
//! [`BladeDescription::from_propeller`], or a table. Frame: the one of `propeller-geom`
//! (x downstream along the shaft, blade 0 along +z, the blade moves toward +y, right-handed
//! rotation omega = -2 pi n e_x). The mean surface of a section at radius r is the helicoidal
//! surface
//!
//! ```text
//! x     = x_m + s sin(phi) - f cos(phi)
//! theta = theta_m - (s cos(phi) + f sin(phi)) / r      (y = r sin theta, z = r cos theta)
//! ```
//!
//! with s the chordwise distance from mid-chord (positive toward the trailing edge), phi the
//! nose-tail pitch angle tan(phi) = P / (2 pi r), f the camber toward the back (suction side,
//! upstream), theta_m = -skew (skew positive against the rotation, "skew-back") and
//! x_m = rake (positive downstream). This is Kerwin's lifting-surface geometry (Kerwin & Lee
//! 1978, "Prediction of steady and unsteady marine propeller performance by numerical lifting
//! surface theory", SNAME Trans. 86) written in the Brash frame.

use serde::{Deserialize, Serialize};

use super::HydroError;
use super::error::check_range;

/// Smallest leading-edge radius over chord that [`BladeDescription::leading_edge_radius_over_chord`]
/// returns: a sharp edge's suction peak is then bounded (at `sqrt(1 + 2e5 A0^2)` times the
/// stream) rather than infinite.
pub const MIN_LEADING_EDGE_RADIUS: f64 = 1e-5;

/// One radial station of the blade.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BladeSection {
    /// Radius as a fraction of the tip radius, r/R.
    pub r_over_r: f64,
    /// Expanded chord length over diameter, c/D.
    pub chord_over_d: f64,
    /// Pitch of the section's pitch line over diameter, P/D. It is the nose-tail pitch when
    /// the mean line ends on the pitch line; otherwise [`BladeSection::camber`], measured from
    /// the pitch line, carries the difference (the B-series' face pitch: at the root the mean
    /// line's ends lie 0.056 c and 0.044 c off the face, a nose-tail line 0.6 degree off), and
    /// the zero-lift angle of [`super::section::zero_lift_angle`] includes it.
    pub pitch_over_d: f64,
    /// Skew angle of the mid-chord point, rad, positive against the rotation (skew-back).
    pub skew_rad: f64,
    /// Axial position of the mid-chord point over D, positive downstream (aft rake).
    pub rake_over_d: f64,
    /// Mean-line ordinate over chord from the pitch line at
    /// [`BladeDescription::chord_fractions`], toward the back.
    pub camber: Vec<f64>,
    /// Total section thickness over chord at [`BladeDescription::chord_fractions`].
    pub thickness: Vec<f64>,
}

impl BladeSection {
    /// Maximum thickness over chord.
    pub fn max_thickness(&self) -> f64 {
        self.thickness.iter().copied().fold(0.0, f64::max)
    }
}

/// A blade as radial stations, with the chordwise sampling its section shapes share.
/// Deserialising checks it as [`BladeDescription::new`] does. The fields are public plain
/// data; the geometric accessors ([`at`](Self::at), [`shape_at`](Self::shape_at),
/// [`surface_point`](Self::surface_point)) assume a description that passes
/// [`validate`](Self::validate), which the solvers check first. They never panic: on a
/// description with fewer than two sections they return NaN.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "BladeDescriptionFields")]
pub struct BladeDescription {
    /// Number of blades Z.
    pub blades: usize,
    /// Propeller diameter D, m.
    pub diameter: f64,
    /// Hub radius over tip radius; the lifting surface starts here.
    pub hub_ratio: f64,
    /// Chord fractions from the leading edge (0) to the trailing edge (1), increasing.
    pub chord_fractions: Vec<f64>,
    /// Radial stations, r/R increasing, the last at r/R = 1.
    pub sections: Vec<BladeSection>,
}

/// The serialised form of a [`BladeDescription`], checked before it becomes one.
#[derive(Deserialize)]
struct BladeDescriptionFields {
    blades: usize,
    diameter: f64,
    hub_ratio: f64,
    chord_fractions: Vec<f64>,
    sections: Vec<BladeSection>,
}

impl TryFrom<BladeDescriptionFields> for BladeDescription {
    type Error = HydroError;
    fn try_from(f: BladeDescriptionFields) -> Result<Self, HydroError> {
        BladeDescription::new(
            f.blades,
            f.diameter,
            f.hub_ratio,
            f.chord_fractions,
            f.sections,
        )
    }
}

/// The interpolated radial quantities at one radius.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RadialValues {
    /// c/D.
    pub chord_over_d: f64,
    /// P/D.
    pub pitch_over_d: f64,
    /// Skew, rad (skew-back positive).
    pub skew_rad: f64,
    /// Rake over D (downstream positive).
    pub rake_over_d: f64,
    /// Maximum thickness over chord.
    pub max_thickness: f64,
}

impl BladeDescription {
    /// Checks and builds a description.
    pub fn new(
        blades: usize,
        diameter: f64,
        hub_ratio: f64,
        chord_fractions: Vec<f64>,
        sections: Vec<BladeSection>,
    ) -> Result<Self, HydroError> {
        let d = Self {
            blades,
            diameter,
            hub_ratio,
            chord_fractions,
            sections,
        };
        d.validate()?;
        Ok(d)
    }

    /// Checks every field; the error names the field and its limit.
    pub fn validate(&self) -> Result<(), HydroError> {
        if !(1..=12).contains(&self.blades) {
            return Err(HydroError::OutOfRange {
                field: "blades",
                value: self.blades as f64,
                limit: "1..=12",
            });
        }
        check_range("diameter", self.diameter, 1e-3, 1e3, "1e-3..=1e3 m")?;
        check_range("hub_ratio", self.hub_ratio, 0.0, 0.6, "0..=0.6")?;
        let s = &self.chord_fractions;
        if s.len() < 3 || s[0] != 0.0 || s[s.len() - 1] != 1.0 || s.windows(2).any(|w| w[1] <= w[0])
        {
            return Err(HydroError::BadTable {
                field: "chord_fractions",
                reason: "needs >= 3 strictly increasing values from 0 to 1".into(),
            });
        }
        if self.sections.len() < 3 {
            return Err(HydroError::BadTable {
                field: "sections",
                reason: format!("needs >= 3 radial stations, got {}", self.sections.len()),
            });
        }
        for w in self.sections.windows(2) {
            if w[1].r_over_r <= w[0].r_over_r {
                return Err(HydroError::BadTable {
                    field: "sections.r_over_r",
                    reason: "must increase strictly".into(),
                });
            }
        }
        let last = self.sections[self.sections.len() - 1].r_over_r;
        if (last - 1.0).abs() > 1e-9 || self.sections[0].r_over_r > self.hub_ratio + 1e-9 {
            return Err(HydroError::BadTable {
                field: "sections.r_over_r",
                reason: format!(
                    "must span hub_ratio {} to 1, spans {} to {last}",
                    self.hub_ratio, self.sections[0].r_over_r
                ),
            });
        }
        for sec in &self.sections {
            self.validate_section(sec)?;
        }
        Ok(())
    }

    fn validate_section(&self, sec: &BladeSection) -> Result<(), HydroError> {
        check_range("sections.chord_over_d", sec.chord_over_d, 0.0, 2.0, "0..=2")?;
        check_range(
            "sections.pitch_over_d",
            sec.pitch_over_d,
            0.05,
            4.0,
            "0.05..=4",
        )?;
        check_range(
            "sections.skew_rad",
            sec.skew_rad,
            -1.5,
            1.5,
            "-1.5..=1.5 rad",
        )?;
        check_range("sections.rake_over_d", sec.rake_over_d, -1.0, 1.0, "-1..=1")?;
        let n = self.chord_fractions.len();
        if sec.camber.len() != n || sec.thickness.len() != n {
            return Err(HydroError::BadTable {
                field: "sections.camber/thickness",
                reason: format!("need {n} values (one per chord fraction)"),
            });
        }
        for &f in &sec.camber {
            check_range("sections.camber", f, -0.2, 0.2, "-0.2..=0.2 of the chord")?;
        }
        for &t in &sec.thickness {
            check_range("sections.thickness", t, 0.0, 0.5, "0..=0.5 of the chord")?;
        }
        Ok(())
    }

    /// The blade as the flow sees it when only the fraction `eta` of each mean line's camber
    /// is effective: every camber ordinate times `eta`, all else unchanged.
    ///
    /// This is the camber-effectiveness model of viscous decambering: in real flow the thick
    /// back boundary layer of a cambered section (separated near the trailing edge on flat-faced
    /// ogival sections) lifts the effective trailing edge toward the back, so the section's
    /// zero-lift angle is the fraction `eta` of the thin-aerofoil one, which in thin-aerofoil
    /// theory is linear in the camber (Abbott & von Doenhoff 1959, eq. 4.24). For the
    /// Wageningen B-series use [`super::section::WAGENINGEN_CAMBER_EFFECTIVENESS`] (a
    /// calibration; its fit and validation are documented there). The FEM and the solid
    /// geometry keep the true sections: the pressure field is keyed by (r/R, chord fraction).
    ///
    /// `eta` must lie in 0.05..=1.5.
    pub fn with_camber_effectiveness(mut self, eta: f64) -> Result<Self, HydroError> {
        check_range("camber_effectiveness", eta, 0.05, 1.5, "0.05..=1.5")?;
        for f in self.sections.iter_mut().flat_map(|s| s.camber.iter_mut()) {
            *f *= eta;
        }
        self.validate()?;
        Ok(self)
    }

    /// Tip radius R, m.
    pub fn radius(&self) -> f64 {
        0.5 * self.diameter
    }

    /// The two stations around `x` and the weight of the upper one (NaN for a NaN `x`);
    /// `None` with fewer than two stations.
    fn bracket(&self, x: f64) -> Option<(&BladeSection, &BladeSection, f64)> {
        let secs = &self.sections;
        if secs.len() < 2 {
            return None;
        }
        // Not `clamp`, which panics on a NaN bound; a NaN `x` stays NaN.
        let x = if x.is_nan() {
            x
        } else {
            x.max(secs[0].r_over_r).min(1.0)
        };
        let i = secs
            .partition_point(|s| s.r_over_r <= x)
            .clamp(1, secs.len() - 1)
            - 1;
        let (a, b) = (&secs[i], &secs[i + 1]);
        Some((a, b, (x - a.r_over_r) / (b.r_over_r - a.r_over_r)))
    }

    /// Radial quantities at r/R = `x`, linearly interpolated and clamped to the hub and the
    /// tip. A NaN `x`, or a description with fewer than two sections, gives NaN values.
    pub fn at(&self, x: f64) -> RadialValues {
        let Some((a, b, w)) = self.bracket(x) else {
            return RadialValues {
                chord_over_d: f64::NAN,
                pitch_over_d: f64::NAN,
                skew_rad: f64::NAN,
                rake_over_d: f64::NAN,
                max_thickness: f64::NAN,
            };
        };
        let lerp = |p: f64, q: f64| p + w * (q - p);
        RadialValues {
            chord_over_d: lerp(a.chord_over_d, b.chord_over_d),
            pitch_over_d: lerp(a.pitch_over_d, b.pitch_over_d),
            skew_rad: lerp(a.skew_rad, b.skew_rad),
            rake_over_d: lerp(a.rake_over_d, b.rake_over_d),
            max_thickness: lerp(a.max_thickness(), b.max_thickness()),
        }
    }

    /// Camber f/c and thickness t/c at r/R = `x` and chord fraction `s`, clamped to the
    /// table's ends. A NaN `x` or `s`, or a description with fewer than two sections, gives
    /// NaN.
    pub fn shape_at(&self, x: f64, s: f64) -> (f64, f64) {
        let Some((a, b, w)) = self.bracket(x) else {
            return (f64::NAN, f64::NAN);
        };
        let f = interp(&self.chord_fractions, &a.camber, s);
        let g = interp(&self.chord_fractions, &b.camber, s);
        let t = interp(&self.chord_fractions, &a.thickness, s);
        let u = interp(&self.chord_fractions, &b.thickness, s);
        (f + w * (g - f), t + w * (u - t))
    }

    /// Leading-edge radius over chord at r/R = `x`, from the thickness table: the parabola
    /// `y^2 = 2 rho (s + s0)` through the half-thickness at the edge, `t0 / 2`, and at
    /// `s1`, the table's first chord fraction past the edge but at most 0.01,
    /// `rho / c = (t1^2 - t0^2) / (8 s1)` (a NACA four-digit section of thickness tau, whose
    /// radius is 1.10 tau^2, gives 1.01 tau^2 at s1 = 0.01 and 1.08 tau^2 at 7e-4, the
    /// sampling of [`BladeDescription::from_propeller`]). A blunt edge counts as a nose of at
    /// least its half-thickness, and the radius is at least [`MIN_LEADING_EDGE_RADIUS`] of
    /// the chord. NaN as [`shape_at`](Self::shape_at).
    pub fn leading_edge_radius_over_chord(&self, x: f64) -> f64 {
        let s1 = self
            .chord_fractions
            .get(1)
            .copied()
            .unwrap_or(1.0)
            .min(0.01);
        let (_, t0) = self.shape_at(x, 0.0);
        let (_, t1) = self.shape_at(x, s1);
        if !(t0.is_finite() && t1.is_finite()) {
            return f64::NAN;
        }
        let parabola = (t1 * t1 - t0 * t0) / (8.0 * s1);
        parabola.max(0.5 * t0).max(MIN_LEADING_EDGE_RADIUS)
    }

    /// Expanded area ratio AE/A0 = Z / (pi R^2) * integral of c dr (trapezoid over stations).
    pub fn expanded_area_ratio(&self) -> f64 {
        let r = self.radius();
        let area: f64 = self
            .sections
            .windows(2)
            .map(|w| {
                0.5 * (w[0].chord_over_d + w[1].chord_over_d)
                    * self.diameter
                    * (w[1].r_over_r - w[0].r_over_r)
                    * r
            })
            .sum();
        self.blades as f64 * area / (std::f64::consts::PI * r * r)
    }

    /// Point on the mean surface (x, y, z), m, of blade 0 at radius fraction `x_r` and chord
    /// fraction `s` (0 = leading edge), lifted by `offset` (m) along the section normal
    /// toward the back. Kerwin's helicoidal geometry (module doc). A NaN argument gives NaN
    /// coordinates.
    pub fn surface_point(&self, x_r: f64, s: f64, offset: f64) -> [f64; 3] {
        let rv = self.at(x_r);
        let (camber, _) = self.shape_at(x_r, s);
        let r = x_r * self.radius();
        let c = rv.chord_over_d * self.diameter;
        let phi = (rv.pitch_over_d * self.diameter / (2.0 * std::f64::consts::PI * r)).atan();
        let sc = (s - 0.5) * c;
        let f = camber * c + offset;
        let x = rv.rake_over_d * self.diameter + sc * phi.sin() - f * phi.cos();
        let theta = -rv.skew_rad - (sc * phi.cos() + f * phi.sin()) / r;
        [x, r * theta.sin(), r * theta.cos()]
    }
}

/// Piecewise-linear interpolation of `ys` over increasing `xs`, clamped at the ends.
///
/// Never panics: a NaN `x` gives NaN, and so do empty or unequal-length tables (callers that
/// take tables from outside check them first, e.g. [`super::PressureField::validate`]). A
/// single point is a constant.
pub(crate) fn interp(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    if n == 0 || ys.len() != n || x.is_nan() {
        return f64::NAN;
    }
    if n == 1 || x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    // xs[0] < x < xs[n - 1]: the clamp only matters for unsorted tables, where it keeps the
    // interval inside the table.
    let i = xs.partition_point(|&v| v <= x).clamp(1, n - 1) - 1;
    let w = (x - xs[i]) / (xs[i + 1] - xs[i]);
    ys[i] + w * (ys[i + 1] - ys[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_description_read_from_data_is_validated() {
        let b = blade();
        let json = serde_json::to_string(&b).unwrap();
        assert_eq!(serde_json::from_str::<BladeDescription>(&json).unwrap(), b);
        let mut v: serde_json::Value = serde_json::from_str(&json).unwrap();
        v["sections"] = serde_json::json!([]);
        let err = serde_json::from_value::<BladeDescription>(v).unwrap_err();
        assert!(err.to_string().contains("sections"), "{err}");
    }

    #[test]
    fn accessors_of_a_hand_built_description_without_two_sections_give_nan() {
        let mut b = blade();
        for keep in [1, 0] {
            b.sections.truncate(keep);
            assert!(b.validate().is_err());
            assert!(b.at(0.5).chord_over_d.is_nan());
            let (f, t) = b.shape_at(0.5, 0.5);
            assert!(f.is_nan() && t.is_nan());
            assert!(b.surface_point(0.5, 0.5, 0.0).iter().all(|v| v.is_nan()));
        }
    }

    fn blade() -> BladeDescription {
        uniform_blade(
            vec![0.0, 0.5, 1.0],
            vec![0.0, 0.02, 0.0],
            vec![0.0, 0.04, 0.0],
        )
    }

    /// A blade of constant chord 0.25 D and P/D 1, every section of this camber and
    /// thickness at `fractions`.
    fn uniform_blade(
        fractions: Vec<f64>,
        camber: Vec<f64>,
        thickness: Vec<f64>,
    ) -> BladeDescription {
        let sections = [0.2, 0.6, 1.0]
            .iter()
            .map(|&x| BladeSection {
                r_over_r: x,
                chord_over_d: 0.25,
                pitch_over_d: 1.0,
                skew_rad: 0.0,
                rake_over_d: 0.0,
                camber: camber.clone(),
                thickness: thickness.clone(),
            })
            .collect();
        BladeDescription::new(4, 0.22, 0.2, fractions, sections).unwrap()
    }

    #[test]
    fn interp_is_linear_inside_and_clamped_outside() {
        let (xs, ys) = ([0.0, 1.0, 3.0], [1.0, 3.0, 7.0]);
        assert_eq!(interp(&xs, &ys, 0.5), 2.0);
        assert_eq!(interp(&xs, &ys, 2.0), 5.0);
        assert_eq!(interp(&xs, &ys, -1.0), 1.0);
        assert_eq!(interp(&xs, &ys, 9.0), 7.0);
        assert_eq!(interp(&[2.0], &[4.0], 0.0), 4.0);
    }

    #[test]
    fn interp_of_nan_or_bad_tables_is_nan_not_a_panic() {
        let (xs, ys) = ([0.0, 1.0, 3.0], [1.0, 3.0, 7.0]);
        assert!(interp(&xs, &ys, f64::NAN).is_nan());
        assert!(interp(&[], &[], 0.5).is_nan());
        assert!(interp(&xs, &ys[..2], 0.5).is_nan());
        // Unsorted abscissae give a value from inside the table, not an index past it.
        let v = interp(&[0.0, 5.0, 5.0, 5.0, 1.0], &[0.0, 1.0, 2.0, 3.0, 4.0], 0.5);
        assert!(v.is_finite(), "{v}");
    }

    #[test]
    fn nan_radius_or_chord_fraction_gives_nan_geometry() {
        let b = blade();
        assert!(
            b.surface_point(0.7, f64::NAN, 0.0)
                .iter()
                .all(|v| v.is_nan())
        );
        assert!(
            b.surface_point(f64::NAN, 0.5, 0.0)
                .iter()
                .all(|v| v.is_nan())
        );
        let (f, t) = b.shape_at(0.7, f64::NAN);
        assert!(f.is_nan() && t.is_nan());
        let (f, t) = b.shape_at(f64::NAN, 0.5);
        assert!(f.is_nan() && t.is_nan());
        assert!(b.at(f64::NAN).chord_over_d.is_nan());
        // Finite arguments are unaffected.
        assert!((b.shape_at(0.7, 0.5).0 - 0.02).abs() < 1e-15);
        assert!(b.surface_point(0.7, 0.3, 0.0).iter().all(|v| v.is_finite()));
    }

    /// A blade of NACA four-digit thickness `tau`, sampled at `fractions`, blunt-edged by
    /// `edge` (t/c added everywhere).
    fn naca_blade(tau: f64, edge: f64, fractions: Vec<f64>) -> BladeDescription {
        let t = |u: f64| {
            10.0 * tau
                * (0.2969 * u.sqrt() - 0.126 * u - 0.3516 * u * u + 0.2843 * u.powi(3)
                    - 0.1036 * u.powi(4))
                + edge
        };
        let thickness = fractions.iter().map(|&u| t(u).max(0.0)).collect();
        uniform_blade(fractions.clone(), vec![0.0; fractions.len()], thickness)
    }

    #[test]
    fn leading_edge_radius_of_naca_sections_and_blunt_edges() {
        // NACA four-digit: rho / c = 1.1019 tau^2. The parabola through s1 = 0.01 gives
        // 1.007 tau^2, through the from_propeller sampling's 6.85e-4 1.077 tau^2.
        let tau = 0.1;
        let cosine: Vec<f64> = (0..61)
            .map(|i| 0.5 * (1.0 - (std::f64::consts::PI * i as f64 / 60.0).cos()))
            .collect();
        let fine = naca_blade(tau, 0.0, cosine).leading_edge_radius_over_chord(0.7);
        assert!((fine / (tau * tau) - 1.077).abs() < 0.005, "{fine}");
        let even: Vec<f64> = [0.0, 0.01]
            .into_iter()
            .chain((1..=20).map(|i| i as f64 / 20.0))
            .collect();
        let coarse = naca_blade(tau, 0.0, even).leading_edge_radius_over_chord(0.7);
        assert!((coarse / (tau * tau) - 1.007).abs() < 0.005, "{coarse}");
        // A blunt edge 0.02 thick is a nose of radius 0.01 at least.
        let blunt = naca_blade(0.0, 0.02, vec![0.0, 0.5, 1.0]).leading_edge_radius_over_chord(0.7);
        assert!((blunt - 0.01).abs() < 1e-15, "{blunt}");
        // A sharp, thin edge gets the floor; NaN stays NaN.
        let b = blade();
        assert!(b.leading_edge_radius_over_chord(0.7) >= MIN_LEADING_EDGE_RADIUS);
        assert!(b.leading_edge_radius_over_chord(f64::NAN).is_nan());
    }
}
