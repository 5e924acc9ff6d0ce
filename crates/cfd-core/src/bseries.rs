//! Wageningen B-series open-water regression (the tier-free reference).
//!
//! KT and KQ polynomials of Oosterveld & van Oossanen (1975), "Further computer-analyzed data
//! of the Wageningen B-screw series", Int. Shipbuilding Progress 22(251), at Rn = 2e6,
//! with their Reynolds-number correction ΔKT(Rn), ΔKQ(Rn). Coefficients and terms are the
//! tables in `data/reference/wageningen-b-{kt,kq}.csv` (the test suite checks that the two
//! agree term by term).
//!
//! ```
//! use cfd_core::bseries::BSeries;
//! let b = BSeries::new(4, 0.60, 0.9)?;
//! // The seed paper's note: B4-60 P/D 0.9 gives KT = 0.2194 at J = 0.5.
//! assert!((b.kt(0.5) - 0.2194).abs() < 5e-4);
//! # Ok::<(), cfd_core::potential::HydroError>(())
//! ```

use serde::{Deserialize, Serialize};

use crate::potential::HydroError;
use crate::potential::error::check_range;

/// One regression term `C J^s (P/D)^t (AE/A0)^u Z^v`.
#[derive(Debug, Clone, Copy)]
struct Term {
    c: f64,
    s: i32,
    t: i32,
    u: i32,
    v: i32,
}

const fn t(c: f64, s: i32, t: i32, u: i32, v: i32) -> Term {
    Term { c, s, t, u, v }
}

/// KT terms, Oosterveld & van Oossanen (1975) Table 1 (39 terms).
const KT_TERMS: [Term; 39] = [
    t(0.00880496, 0, 0, 0, 0),
    t(-0.204554, 1, 0, 0, 0),
    t(0.166351, 0, 1, 0, 0),
    t(0.158114, 0, 2, 0, 0),
    t(-0.147581, 2, 0, 1, 0),
    t(-0.481497, 1, 1, 1, 0),
    t(0.415437, 0, 2, 1, 0),
    t(0.0144043, 0, 0, 0, 1),
    t(-0.0530054, 2, 0, 0, 1),
    t(0.0143481, 0, 1, 0, 1),
    t(0.0606826, 1, 1, 0, 1),
    t(-0.0125894, 0, 0, 1, 1),
    t(0.0109689, 1, 0, 1, 1),
    t(-0.133698, 0, 3, 0, 0),
    t(0.00638407, 0, 6, 0, 0),
    t(-0.00132718, 2, 6, 0, 0),
    t(0.168496, 3, 0, 1, 0),
    t(-0.0507214, 0, 0, 2, 0),
    t(0.0854559, 2, 0, 2, 0),
    t(-0.0504475, 3, 0, 2, 0),
    t(0.010465, 1, 6, 2, 0),
    t(-0.00648272, 2, 6, 2, 0),
    t(-0.00841728, 0, 3, 0, 1),
    t(0.0168424, 1, 3, 0, 1),
    t(-0.00102296, 3, 3, 0, 1),
    t(-0.0317791, 0, 3, 1, 1),
    t(0.018604, 1, 0, 2, 1),
    t(-0.00410798, 0, 2, 2, 1),
    t(-0.000606848, 0, 0, 0, 2),
    t(-0.0049819, 1, 0, 0, 2),
    t(0.0025983, 2, 0, 0, 2),
    t(-0.000560528, 3, 0, 0, 2),
    t(-0.00163652, 1, 2, 0, 2),
    t(-0.000328787, 1, 6, 0, 2),
    t(0.000116502, 2, 6, 0, 2),
    t(0.000690904, 0, 0, 1, 2),
    t(0.00421749, 0, 3, 1, 2),
    t(5.65229e-05, 3, 6, 1, 2),
    t(-0.00146564, 0, 3, 2, 2),
];
/// KQ terms, Oosterveld & van Oossanen (1975) Table 1 (47 terms).
const KQ_TERMS: [Term; 47] = [
    t(0.00379368, 0, 0, 0, 0),
    t(0.00886523, 2, 0, 0, 0),
    t(-0.032241, 1, 1, 0, 0),
    t(0.00344778, 0, 2, 0, 0),
    t(-0.0408811, 0, 1, 1, 0),
    t(-0.108009, 1, 1, 1, 0),
    t(-0.0885381, 2, 1, 1, 0),
    t(0.188561, 0, 2, 1, 0),
    t(-0.00370871, 1, 0, 0, 1),
    t(0.00513696, 0, 1, 0, 1),
    t(0.0209449, 1, 1, 0, 1),
    t(0.00474319, 2, 1, 0, 1),
    t(-0.00723408, 2, 0, 1, 1),
    t(0.00438388, 1, 1, 1, 1),
    t(-0.0269403, 0, 2, 1, 1),
    t(0.0558082, 3, 0, 1, 0),
    t(0.0161886, 0, 3, 1, 0),
    t(0.00318086, 1, 3, 1, 0),
    t(0.015896, 0, 0, 2, 0),
    t(0.0471729, 1, 0, 2, 0),
    t(0.0196283, 3, 0, 2, 0),
    t(-0.0502782, 0, 1, 2, 0),
    t(-0.030055, 3, 1, 2, 0),
    t(0.0417122, 2, 2, 2, 0),
    t(-0.0397722, 0, 3, 2, 0),
    t(-0.00350024, 0, 6, 2, 0),
    t(-0.0106854, 3, 0, 0, 1),
    t(0.00110903, 3, 3, 0, 1),
    t(-0.000313912, 0, 6, 0, 1),
    t(0.0035985, 3, 0, 1, 1),
    t(-0.00142121, 0, 6, 1, 1),
    t(-0.00383637, 1, 0, 2, 1),
    t(0.0126803, 0, 2, 2, 1),
    t(-0.00318278, 2, 3, 2, 1),
    t(0.00334268, 0, 6, 2, 1),
    t(-0.00183491, 1, 1, 0, 2),
    t(0.000112451, 3, 2, 0, 2),
    t(-2.97228e-05, 3, 6, 0, 2),
    t(0.000269551, 1, 0, 1, 2),
    t(0.00083265, 2, 0, 1, 2),
    t(0.00155334, 0, 2, 1, 2),
    t(0.000302683, 0, 6, 1, 2),
    t(-0.0001843, 0, 0, 2, 2),
    t(-0.000425399, 0, 3, 2, 2),
    t(8.69243e-05, 3, 3, 2, 2),
    t(-0.0004659, 0, 6, 2, 2),
    t(5.54194e-05, 1, 6, 2, 2),
];
/// Chord at 0.75 R in the B-series outline, `K = c Z / (D AE/A0)` for Z >= 4
/// (mean of the tabulated 0.7 R and 0.8 R values 2.144 and 1.970, Kuiper 1992).
const K_075_Z4: f64 = 2.057;
/// Same for Z = 3 (2.168 and 2.127).
const K_075_Z3: f64 = 2.1475;

/// A Wageningen B-series propeller for the open-water regression.
///
/// Validity of the polynomials: Z 2..7, AE/A0 0.30..1.05, P/D 0.5..1.4, 0 <= J < J(KT = 0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BSeries {
    /// Number of blades Z.
    pub blades: usize,
    /// Expanded area ratio AE/A0.
    pub ear: f64,
    /// Pitch ratio P/D (at 0.7 R for the four-bladed series).
    pub p_over_d: f64,
}

/// KT, KQ and efficiency at one advance coefficient.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OpenWaterPoint {
    /// Advance coefficient J = VA / (n D).
    pub j: f64,
    /// Thrust coefficient KT = T / (rho n^2 D^4).
    pub kt: f64,
    /// Torque coefficient KQ = Q / (rho n^2 D^5).
    pub kq: f64,
    /// Open-water efficiency eta = J KT / (2 pi KQ).
    pub eta: f64,
}

impl OpenWaterPoint {
    /// Builds the point from J, KT, KQ; eta is 0 where KQ is not positive.
    pub fn new(j: f64, kt: f64, kq: f64) -> Self {
        let eta = if kq > 0.0 {
            j * kt / (2.0 * std::f64::consts::PI * kq)
        } else {
            0.0
        };
        Self { j, kt, kq, eta }
    }
}

impl BSeries {
    /// A B-series propeller; errors if Z, AE/A0 or P/D leave the regression's range.
    pub fn new(blades: usize, ear: f64, p_over_d: f64) -> Result<Self, HydroError> {
        if !(2..=7).contains(&blades) {
            return Err(HydroError::OutOfRange {
                field: "blades",
                value: blades as f64,
                limit: "2..=7 (B-series regression)",
            });
        }
        check_range("ear", ear, 0.30, 1.05, "0.30..=1.05 (B-series regression)")?;
        check_range(
            "p_over_d",
            p_over_d,
            0.5,
            1.4,
            "0.5..=1.4 (B-series regression)",
        )?;
        Ok(Self {
            blades,
            ear,
            p_over_d,
        })
    }

    fn sum(&self, terms: &[Term], j: f64) -> f64 {
        let z = self.blades as f64;
        terms
            .iter()
            .map(|k| k.c * j.powi(k.s) * self.p_over_d.powi(k.t) * self.ear.powi(k.u) * z.powi(k.v))
            .sum()
    }

    /// KT at Rn = 2e6 (Oosterveld & van Oossanen 1975, eq. for KT with Table 1).
    pub fn kt(&self, j: f64) -> f64 {
        self.sum(&KT_TERMS, j)
    }

    /// KQ at Rn = 2e6 (Oosterveld & van Oossanen 1975, eq. for KQ with Table 1).
    pub fn kq(&self, j: f64) -> f64 {
        self.sum(&KQ_TERMS, j)
    }

    /// KT, KQ, eta at Rn = 2e6.
    pub fn point(&self, j: f64) -> OpenWaterPoint {
        OpenWaterPoint::new(j, self.kt(j), self.kq(j))
    }

    /// KT, KQ, eta at Reynolds number `rn` (ΔKT, ΔKQ added; see [`Self::delta_kt`]).
    pub fn point_at_rn(&self, j: f64, rn: f64) -> Result<OpenWaterPoint, HydroError> {
        let dkt = self.delta_kt(j, rn)?;
        let dkq = self.delta_kq(j, rn)?;
        Ok(OpenWaterPoint::new(j, self.kt(j) + dkt, self.kq(j) + dkq))
    }

    /// Chord at 0.75 R of the B-series outline, as a fraction of D.
    pub fn chord_075_over_d(&self) -> f64 {
        let k = if self.blades == 3 { K_075_Z3 } else { K_075_Z4 };
        k * self.ear / self.blades as f64
    }

    /// Reynolds number of the 0.75 R section, `c_0.75 sqrt(VA^2 + (0.75 pi n D)^2) / nu`
    /// (the definition of Oosterveld & van Oossanen 1975).
    pub fn reynolds_075(&self, j: f64, rps: f64, diameter: f64, nu: f64) -> f64 {
        let va = j * rps * diameter;
        let vt = 0.75 * std::f64::consts::PI * rps * diameter;
        self.chord_075_over_d() * diameter * (va * va + vt * vt).sqrt() / nu
    }

    fn log_rn(rn: f64) -> Result<f64, HydroError> {
        check_range(
            "rn",
            rn,
            1.0e5,
            1.0e10,
            "1e5..=1e10 (correction fitted for 2e6..2e9)",
        )?;
        Ok(rn.log10() - 0.301)
    }

    /// ΔKT(Rn), the Reynolds correction of Oosterveld & van Oossanen (1975), fitted for
    /// 2e6 < Rn < 2e9. Note it is not zero at Rn = 2e6 (the regression's own offset).
    pub fn delta_kt(&self, j: f64, rn: f64) -> Result<f64, HydroError> {
        let l = Self::log_rn(rn)?;
        let (a, p, z) = (self.ear, self.p_over_d, self.blades as f64);
        let j2 = j * j;
        Ok(0.000353485 - 0.00333758 * a * j2 - 0.00478125 * a * p * j
            + 0.000257792 * l * l * a * j2
            + 0.0000643192 * l * p.powi(6) * j2
            - 0.0000110636 * l * l * p.powi(6) * j2
            - 0.0000276305 * l * l * z * a * j2
            + 0.0000954 * l * z * a * p * j
            + 0.0000032049 * l * z * z * a * p.powi(3) * j)
    }

    /// ΔKQ(Rn), the Reynolds correction of Oosterveld & van Oossanen (1975).
    pub fn delta_kq(&self, j: f64, rn: f64) -> Result<f64, HydroError> {
        let l = Self::log_rn(rn)?;
        let (a, p, z) = (self.ear, self.p_over_d, self.blades as f64);
        let (p2, p6) = (p * p, p.powi(6));
        Ok(
            -0.000591412 + 0.00696898 * p - 0.0000666654 * z * p6 + 0.0160818 * a * a
                - 0.000938091 * l * p
                - 0.00059593 * l * p2
                + 0.0000782099 * l * l * p2
                + 0.0000052199 * l * z * a * j * j
                - 0.00000088528 * l * l * z * a * p * j
                + 0.0000230171 * l * z * p6
                - 0.00000184341 * l * l * z * p6
                - 0.00400252 * l * a * a
                + 0.000220915 * l * l * a * a,
        )
    }

    /// Advance coefficient of zero thrust, J(KT = 0), by bisection on [0, 2].
    pub fn j_zero_thrust(&self) -> Result<f64, HydroError> {
        let (mut lo, mut hi) = (0.0_f64, 2.0_f64);
        if self.kt(lo) <= 0.0 || self.kt(hi) >= 0.0 {
            return Err(HydroError::OutsideModel {
                reason: "KT(J) of the regression has no zero crossing on 0 <= J <= 2".into(),
            });
        }
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if self.kt(mid) > 0.0 {
                lo = mid
            } else {
                hi = mid
            }
        }
        Ok(0.5 * (lo + hi))
    }

    /// The regression's coefficient table as (C, s, t, u, v) rows, KT first if `thrust`.
    pub fn terms(thrust: bool) -> Vec<(f64, i32, i32, i32, i32)> {
        let table: &[Term] = if thrust { &KT_TERMS } else { &KQ_TERMS };
        table.iter().map(|k| (k.c, k.s, k.t, k.u, k.v)).collect()
    }
}
