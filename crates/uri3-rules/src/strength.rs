//! Blade strength checks: safety factor, simplified root stress and blade failure load
//! (UR I3 2007, I3.4.4.5, I3.6.3). Edge and tip thickness (I3.6.5) are in `edge`.

use serde::{Deserialize, Serialize};

use crate::edition::Edition;
use crate::error::{Result, Uri3Error, positive, within};

/// The blade stress check sigma_ref / sigma >= 1.5 (UR I3 2007, I3.6.3), sigma being the
/// equivalent (von Mises) stress under a load case.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StressCheck {
    /// sigma_ref \[MPa\].
    pub sigma_ref_mpa: f64,
    /// The stress checked \[MPa\].
    pub sigma_mpa: f64,
    /// sigma_ref / sigma.
    pub safety_factor: f64,
    /// The rule's required safety factor (1.5).
    pub required_sf: f64,
    /// The sigma_ref the material needs for this stress, required_sf sigma \[MPa\].
    pub required_sigma_ref_mpa: f64,
    /// Whether safety_factor >= required_sf.
    pub passes: bool,
}

impl StressCheck {
    /// Checks `sigma_mpa` against `sigma_ref_mpa` (UR I3 2007, I3.6.3).
    pub fn new(edition: Edition, sigma_ref_mpa: f64, sigma_mpa: f64) -> Result<Self> {
        positive("sigma_ref_mpa", sigma_ref_mpa)?;
        positive("sigma_mpa", sigma_mpa)?;
        let required_sf = edition.tables().strength.required_sf;
        let safety_factor = sigma_ref_mpa / sigma_mpa;
        Ok(Self {
            sigma_ref_mpa,
            sigma_mpa,
            safety_factor,
            required_sf,
            required_sigma_ref_mpa: required_sf * sigma_mpa,
            passes: safety_factor >= required_sf,
        })
    }
}

/// A blade section near the root, outside the fillet, in rule units.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RootSection {
    /// Radius fraction r/R of the section.
    pub r_over_r: f64,
    /// Chord length c \[m\].
    pub chord_m: f64,
    /// Maximum thickness t \[m\].
    pub thickness_m: f64,
}

impl RootSection {
    /// A validated section: r/R in (0, 1), c > 0, t > 0, t < c.
    pub fn new(r_over_r: f64, chord_m: f64, thickness_m: f64) -> Result<Self> {
        let s = Self {
            r_over_r,
            chord_m,
            thickness_m,
        };
        s.validate()?;
        Ok(s)
    }

    /// Checks the fields (see [`RootSection::new`]).
    pub fn validate(&self) -> Result<()> {
        within("r_over_r", self.r_over_r, 0.0, 1.0, true, "in (0, 1)")?;
        positive("chord_m", self.chord_m)?;
        positive("thickness_m", self.thickness_m)?;
        if self.thickness_m >= self.chord_m {
            return Err(Uri3Error::NotBelow {
                field: "thickness_m",
                value: self.thickness_m,
                other: "chord_m",
                other_value: self.chord_m,
            });
        }
        Ok(())
    }

    /// The simplified root-section stress sigma_st = C1 M_bl / (100 c t^2) \[MPa\] with
    /// M_bl = (0.75 - r/R) R F \[kNm\] (UR I3 2007, I3.6.3), valid for r/R < 0.5.
    ///
    /// `force_kn` is the larger of |Fb| and Ff, `radius_m` the propeller radius R, `c1` the
    /// ratio of actual to beam stress (the rule's default 1.6 when `None`).
    /// With M in kNm and c, t in m, M / (c t^2) is in kPa; the divisor 100 is the airfoil
    /// section modulus 0.1 c t^2 together with kPa -> MPa.
    pub fn simplified_stress_mpa(
        &self,
        edition: Edition,
        radius_m: f64,
        force_kn: f64,
        c1: Option<f64>,
    ) -> Result<f64> {
        self.validate()?;
        positive("radius_m", radius_m)?;
        positive("force_kn", force_kn)?;
        let s = &edition.tables().strength;
        if self.r_over_r >= s.root_r_over_r_max {
            return Err(Uri3Error::OutOfRange {
                field: "r_over_r",
                value: self.r_over_r,
                limit: "< 0.5 for the simplified root stress",
            });
        }
        let c1 = match c1 {
            Some(c) => positive("c1", c)?,
            None => s.root_c1_default,
        };
        let moment_knm = (s.root_moment_arm - self.r_over_r) * radius_m * force_kn;
        Ok(c1 * moment_knm / (s.root_divisor * self.chord_m * self.thickness_m.powi(2)))
    }

    /// The blade failure load Fex = 300 c t^2 sigma_ref / (0.8 D - 2 r) \[kN\] with
    /// sigma_ref = 0.6 s0.2 + 0.4 su of this root section, acting at 0.8R
    /// (UR I3 2007, I3.4.4.5).
    pub fn blade_failure_load_kn(
        &self,
        edition: Edition,
        diameter_m: f64,
        sigma_ref_fex_mpa: f64,
    ) -> Result<f64> {
        self.validate()?;
        positive("diameter_m", diameter_m)?;
        positive("sigma_ref_fex_mpa", sigma_ref_fex_mpa)?;
        let s = &edition.tables().strength;
        let r_m = self.r_over_r * 0.5 * diameter_m;
        let arm_m = s.fex_arm * diameter_m - 2.0 * r_m;
        if arm_m <= 0.0 {
            return Err(Uri3Error::OutOfRange {
                field: "r_over_r",
                value: self.r_over_r,
                limit: "< 0.8 (Fex acts at 0.8R)",
            });
        }
        Ok(s.fex_coef * self.chord_m * self.thickness_m.powi(2) * sigma_ref_fex_mpa / arm_m)
    }
}
