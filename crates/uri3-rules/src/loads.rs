//! Propeller ice loads: Fb, Ff, Qmax, ice thrust, spindle torque (UR I3 2007, I3.4.4).
//!
//! All forces in kN, torques in kNm, lengths in m, speeds in rps, as the rule writes them.
//! Forces are returned as magnitudes; the rule writes Fb with a minus sign for its direction
//! (backwards, on the blade back), which [`crate::Side`] carries instead.

use serde::{Deserialize, Serialize};

use crate::class::IceClass;
use crate::edition::{BackwardForceCoeffs, ClassParams, Edition, ForwardForceCoeffs, TorqueCoeffs};
use crate::error::{Result, Uri3Error, positive};
use crate::load_case::LoadCase;
use crate::propeller::{Arrangement, PropellerData};

/// Which diameter branch of a two-branch formula applied.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Branch {
    /// D below Dlimit (the rule's first formula).
    SmallDiameter,
    /// D above Dlimit (the rule's second formula).
    LargeDiameter,
}

/// A value from a two-branch formula, with the branch and Dlimit that produced it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BranchValue {
    /// The value (kN or kNm).
    pub value: f64,
    /// The branch used.
    pub branch: Branch,
    /// Dlimit \[m\].
    pub d_limit_m: f64,
}

fn branch_of(d_m: f64, d_limit_m: f64, limit_in_small: bool) -> Branch {
    let small = if limit_in_small {
        d_m <= d_limit_m
    } else {
        d_m < d_limit_m
    };
    if small {
        Branch::SmallDiameter
    } else {
        Branch::LargeDiameter
    }
}

impl BackwardForceCoeffs {
    /// Dlimit of Fb \[m\] (UR I3 2007, I3.4.4.1: 0.85 Hice^1.4 open; I3.4.4.2: 4 Hice ducted).
    pub fn d_limit_m(&self, class: &ClassParams) -> f64 {
        self.d_limit_coef * class.hice_m.powf(self.d_limit_hice_exp)
    }

    /// The formula of `branch` for |Fb| \[kN\] (UR I3 2007, I3.4.4.1 open,
    /// I3.4.4.2 ducted), at n \[rps\] and D \[m\]; no validation (see [`IceLoads::compute`]).
    pub fn branch_kn(
        &self,
        branch: Branch,
        class: &ClassParams,
        n_rps: f64,
        d_m: f64,
        ear: f64,
        z: f64,
    ) -> f64 {
        let common = class.sice * (n_rps * d_m).powf(self.exp_nd) * (ear / z).powf(self.exp_area);
        match branch {
            Branch::SmallDiameter => self.c_small * common * d_m.powf(self.exp_d_small),
            Branch::LargeDiameter => {
                self.c_large
                    * common
                    * class.hice_m.powf(self.exp_hice)
                    * d_m.powf(self.exp_d_large)
            }
        }
    }

    /// |Fb| \[kN\] with the branch the rule selects by D against Dlimit (I3.4.4.1/2).
    pub fn evaluate(
        &self,
        class: &ClassParams,
        n_rps: f64,
        d_m: f64,
        ear: f64,
        z: f64,
    ) -> BranchValue {
        let d_limit_m = self.d_limit_m(class);
        let branch = branch_of(d_m, d_limit_m, self.limit_in_small);
        BranchValue {
            value: self.branch_kn(branch, class, n_rps, d_m, ear, z),
            branch,
            d_limit_m,
        }
    }
}

impl ForwardForceCoeffs {
    /// Dlimit of Ff \[m\] (UR I3 2007, I3.4.4.1: 2 Hice / (1 - d/D)).
    pub fn d_limit_m(&self, class: &ClassParams, hub_ratio: f64) -> f64 {
        self.d_limit_coef * class.hice_m / (1.0 - hub_ratio)
    }

    /// The formula of `branch` for Ff \[kN\] (UR I3 2007, I3.4.4.1, also for ducted
    /// propellers by I3.4.4.2); no validation.
    pub fn branch_kn(
        &self,
        branch: Branch,
        class: &ClassParams,
        d_m: f64,
        hub_ratio: f64,
        ear: f64,
        z: f64,
    ) -> f64 {
        let area = ear / z;
        match branch {
            Branch::SmallDiameter => self.c_small * area * d_m * d_m,
            Branch::LargeDiameter => self.c_large * class.hice_m * area * d_m / (1.0 - hub_ratio),
        }
    }

    /// Ff \[kN\] with the branch the rule selects (I3.4.4.1).
    pub fn evaluate(
        &self,
        class: &ClassParams,
        d_m: f64,
        hub_ratio: f64,
        ear: f64,
        z: f64,
    ) -> BranchValue {
        let d_limit_m = self.d_limit_m(class, hub_ratio);
        let branch = branch_of(d_m, d_limit_m, self.limit_in_small);
        BranchValue {
            value: self.branch_kn(branch, class, d_m, hub_ratio, ear, z),
            branch,
            d_limit_m,
        }
    }
}

/// The inputs of Qmax beyond the class (UR I3 2007, I3.4.4.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TorqueInputs {
    /// Design rotational speed n \[rps\].
    pub n_rps: f64,
    /// Diameter D \[m\].
    pub d_m: f64,
    /// Hub ratio d/D.
    pub hub_ratio: f64,
    /// P0.7/D as the rule defines it for CP and FP propellers.
    pub pitch_ratio: f64,
    /// t0.7/D.
    pub thickness_ratio: f64,
}

impl TorqueCoeffs {
    /// Dlimit of Qmax \[m\] (UR I3 2007, I3.4.4.1: 1.81 Hice open; I3.4.4.2: 1.8 Hice ducted).
    pub fn d_limit_m(&self, class: &ClassParams) -> f64 {
        self.d_limit_coef * class.hice_m
    }

    /// The formula of `branch` for Qmax \[kNm\] (UR I3 2007, I3.4.4.1 open, I3.4.4.2
    /// ducted); no validation.
    pub fn branch_knm(&self, branch: Branch, class: &ClassParams, q: &TorqueInputs) -> f64 {
        let common = (1.0 - q.hub_ratio)
            * class.sqice
            * q.pitch_ratio.powf(self.exp_pitch)
            * q.thickness_ratio.powf(self.exp_thickness)
            * (q.n_rps * q.d_m).powf(self.exp_nd);
        match branch {
            Branch::SmallDiameter => self.c_small * common * q.d_m.powf(self.exp_d_small),
            Branch::LargeDiameter => {
                self.c_large
                    * common
                    * class.hice_m.powf(self.exp_hice)
                    * q.d_m.powf(self.exp_d_large)
            }
        }
    }

    /// Qmax \[kNm\] with the branch the rule selects (I3.4.4.1/2).
    pub fn evaluate(&self, class: &ClassParams, q: &TorqueInputs) -> BranchValue {
        let d_limit_m = self.d_limit_m(class);
        let branch = branch_of(q.d_m, d_limit_m, self.limit_in_small);
        BranchValue {
            value: self.branch_knm(branch, class, q),
            branch,
            d_limit_m,
        }
    }
}

/// The blade spindle torque of a CP propeller (UR I3 2007, I3.4.4.6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpindleTorque {
    /// max |F arm| over the load cases whose lever arms were given \[kNm\], if any.
    pub from_load_cases_knm: Option<f64>,
    /// The rule's default minimum 0.25 F c0.7, F = max(|Fb|, |Ff|) \[kNm\].
    pub minimum_knm: f64,
    /// Qsmax = max(from the load cases, minimum) \[kNm\].
    pub qsmax_knm: f64,
}

/// The rule's design ice loads for one propeller (UR I3 2007, I3.4.4).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IceLoads {
    /// The edition applied.
    pub edition: Edition,
    /// The polar class.
    pub class: IceClass,
    /// Open or ducted.
    pub arrangement: Arrangement,
    /// Design n \[rps\] (I3.4.4.1).
    pub design_rps: f64,
    /// |Fb|, maximum backward blade force \[kN\] (I3.4.4.1/2), acting on the back.
    pub fb_kn: f64,
    /// The Fb branch used.
    pub fb_branch: Branch,
    /// Dlimit of Fb \[m\].
    pub fb_d_limit_m: f64,
    /// Ff, maximum forward blade force \[kN\] (I3.4.4.1/2), acting on the face.
    pub ff_kn: f64,
    /// The Ff branch used.
    pub ff_branch: Branch,
    /// Dlimit of Ff \[m\].
    pub ff_d_limit_m: f64,
    /// |Tb| = 1.1 |Fb|, ice thrust in the backward direction \[kN\] (I3.4.4.4).
    pub tb_kn: f64,
    /// Tf = 1.1 Ff, ice thrust in the forward direction \[kN\] (I3.4.4.4).
    pub tf_kn: f64,
    /// Maximum propeller ice torque \[kNm\] (I3.4.4.1/2); `None` without P0.7/D and t0.7/D.
    pub qmax_knm: Option<f64>,
    /// The Qmax branch used.
    pub qmax_branch: Option<Branch>,
    /// Dlimit of Qmax \[m\].
    pub qmax_d_limit_m: f64,
    /// Default spindle torque 0.25 F c0.7 \[kNm\] (I3.4.4.6); `None` without c0.7.
    pub qsmax_min_knm: Option<f64>,
    /// The load cases with their forces (I3.4.4.3).
    pub load_cases: Vec<LoadCase>,
}

impl IceLoads {
    /// Validates `p` and computes its design ice loads by `edition`.
    pub fn compute(p: &PropellerData, edition: Edition) -> Result<Self> {
        p.validate()?;
        let tables = edition.tables();
        let class = tables.class(p.class);
        let arr = tables.arrangement(p.arrangement == Arrangement::Ducted);
        let n = p.design_rps(edition);
        let z = f64::from(p.blades);
        let fb = arr.backward.evaluate(class, n, p.diameter_m, p.ear, z);
        let ff = arr
            .forward
            .evaluate(class, p.diameter_m, p.hub_ratio, p.ear, z);
        let qmax = match (p.qmax_pitch_ratio(edition), p.thickness_ratio_07) {
            (Some(pitch_ratio), Some(thickness_ratio)) => Some(arr.torque.evaluate(
                class,
                &TorqueInputs {
                    n_rps: n,
                    d_m: p.diameter_m,
                    hub_ratio: p.hub_ratio,
                    pitch_ratio,
                    thickness_ratio,
                },
            )),
            _ => None,
        };
        let load_cases = arr
            .load_cases
            .iter()
            .map(|spec| LoadCase::new(spec, fb.value, ff.value))
            .collect();
        let max_force = fb.value.max(ff.value);
        Ok(Self {
            edition,
            class: p.class,
            arrangement: p.arrangement,
            design_rps: n,
            fb_kn: fb.value,
            fb_branch: fb.branch,
            fb_d_limit_m: fb.d_limit_m,
            ff_kn: ff.value,
            ff_branch: ff.branch,
            ff_d_limit_m: ff.d_limit_m,
            tb_kn: tables.thrust_factor * fb.value,
            tf_kn: tables.thrust_factor * ff.value,
            qmax_knm: qmax.map(|q| q.value),
            qmax_branch: qmax.map(|q| q.branch),
            qmax_d_limit_m: arr.torque.d_limit_m(class),
            qsmax_min_knm: p
                .chord_07_m
                .map(|c| tables.spindle_min_factor * max_force * c),
            load_cases,
        })
    }

    /// The evaluated load case number `id`.
    pub fn load_case(&self, id: u8) -> Result<&LoadCase> {
        self.load_cases
            .iter()
            .find(|c| c.id == id)
            .ok_or(Uri3Error::UnknownLoadCase {
                id,
                arrangement: self.arrangement.name(),
            })
    }

    /// The larger of |Fb| and Ff \[kN\].
    pub fn max_blade_force_kn(&self) -> f64 {
        self.fb_kn.max(self.ff_kn)
    }

    /// The spindle torque Qsmax \[kNm\] (UR I3 2007, I3.4.4.6): the largest |F arm| over the
    /// load cases in `arms_m` (case number, lever arm of the patch force about the spindle
    /// axis \[m\], from the blade geometry), but at least 0.25 F c0.7.
    pub fn spindle_torque(&self, chord_07_m: f64, arms_m: &[(u8, f64)]) -> Result<SpindleTorque> {
        positive("chord_07_m", chord_07_m)?;
        let mut from_cases: Option<f64> = None;
        for &(id, arm) in arms_m {
            crate::error::finite("spindle arm_m", arm)?;
            let q = (self.load_case(id)?.force_kn * arm).abs();
            from_cases = Some(from_cases.map_or(q, |m| m.max(q)));
        }
        let minimum_knm =
            self.edition.tables().spindle_min_factor * self.max_blade_force_kn() * chord_07_m;
        Ok(SpindleTorque {
            from_load_cases_knm: from_cases,
            minimum_knm,
            qsmax_knm: from_cases.map_or(minimum_knm, |q| q.max(minimum_knm)),
        })
    }
}
