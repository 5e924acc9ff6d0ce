//! Blade section families: non-dimensional thickness and camber shapes along the chord.
//!
//! Chord fraction `u` runs from 0 at the leading edge to 1 at the trailing edge. Offsets
//! are measured from the section's pitch (nose-tail reference) line, positive towards the
//! back (suction side), in units of the local maximum thickness or camber.

use crate::spline::Akima;
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// The family that gives a section its shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SectionFamily {
    /// NACA 66 (DTRC modified) thickness (Brockett 1966, DTMB report 1780, as tabulated
    /// in OpenProp `GeometryFoil2D.m`) on the NACA a = 0.8 meanline (Abbott and von
    /// Doenhoff 1959, eq. 4.26). Needs `camber_over_c`.
    #[serde(rename = "naca66-a08")]
    Naca66A08,
    /// Wageningen B-series sections: face and back ordinates from the V1/V2 tables
    /// (Kuiper 1992; see `data/reference/wageningen-b-sections.md`). Needs `tmax_position`.
    #[serde(rename = "wageningen-b")]
    WageningenB,
}

impl SectionFamily {
    /// The name used in offset files.
    pub fn name(self) -> &'static str {
        match self {
            SectionFamily::Naca66A08 => "naca66-a08",
            SectionFamily::WageningenB => "wageningen-b",
        }
    }
}

/// Chord fractions of the NACA 66 (DTRC modified) thickness table.
const NACA66_X: [f64; 18] = [
    0.0, 0.0125, 0.025, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.4, 0.45, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95,
    1.0,
];
/// t / t_max of the NACA 66 (DTRC modified) thickness table.
const NACA66_T: [f64; 18] = [
    0.0, 0.2088, 0.2932, 0.4132, 0.5050, 0.5814, 0.7042, 0.8000, 0.9274, 0.9904, 1.0, 0.9924,
    0.9306, 0.8070, 0.6220, 0.3754, 0.2286, 0.0666,
];

/// NACA 66 (DTRC modified) thickness shape t / t_max at chord fraction `u`.
///
/// Interpolated in the variable sqrt(u) near the nose so that the round leading edge
/// (t ~ sqrt(u)) is reproduced, with Akima between the tabulated points.
pub fn naca66_thickness(u: f64) -> f64 {
    static SHAPE: OnceLock<Akima> = OnceLock::new();
    let shape = SHAPE.get_or_init(|| {
        let s: Vec<f64> = NACA66_X.iter().map(|x| x.sqrt()).collect();
        Akima::new(&s, &NACA66_T)
    });
    shape.eval(u.clamp(0.0, 1.0).sqrt()).max(0.0)
}

/// NACA a = 0.8 meanline normalised to a maximum of 1 (Abbott and von Doenhoff 1959,
/// eq. 4.26, with the ideal lift coefficient scaled out).
pub fn naca_a08_camber(u: f64) -> f64 {
    static PEAK: OnceLock<f64> = OnceLock::new();
    let peak = *PEAK.get_or_init(|| {
        (1..2000)
            .map(|i| naca_a08_ordinate(i as f64 / 2000.0))
            .fold(0.0, f64::max)
    });
    naca_a08_ordinate(u.clamp(0.0, 1.0)) / peak
}

/// y_c / c of the a = 0.8 meanline for an ideal lift coefficient of 1 at chord fraction
/// `x` in [0, 1].
///
/// Abbott and von Doenhoff eq. 4.26: y/c = c_li / (2 pi (a + 1)) [ 1/(1 - a)
/// (1/2 (a - x)^2 ln|a - x| - 1/2 (1 - x)^2 ln(1 - x) + 1/4 (1 - x)^2 - 1/4 (a - x)^2)
/// - x ln x + g - h x ].
pub fn naca_a08_ordinate(x: f64) -> f64 {
    const A: f64 = 0.8;
    let xlnx = |v: f64| if v <= 0.0 { 0.0 } else { v * v * v.ln() };
    let g = -1.0 / (1.0 - A) * (A * A * (0.5 * A.ln() - 0.25) + 0.25);
    let h =
        1.0 / (1.0 - A) * (0.5 * (1.0 - A).powi(2) * (1.0 - A).ln() - 0.25 * (1.0 - A).powi(2)) + g;
    let am = (A - x).abs();
    let one_m = 1.0 - x;
    let bracket = (0.5 * xlnx(am) - 0.5 * xlnx(one_m) + 0.25 * one_m * one_m - 0.25 * am * am)
        / (1.0 - A)
        - if x <= 0.0 { 0.0 } else { x * x.ln() }
        + g
        - h * x;
    bracket / (2.0 * std::f64::consts::PI * (A + 1.0))
}

/// Columns P of the V1/V2 tables: -1 at the trailing edge, 0 at maximum thickness, +1 at
/// the leading edge.
const V_P: [f64; 20] = [
    -1.0, -0.95, -0.9, -0.8, -0.7, -0.6, -0.5, -0.4, -0.2, 0.0, 0.2, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85,
    0.9, 0.95, 1.0,
];
/// Rows r/R of the V1/V2 tables, increasing.
const V_R: [f64; 13] = [
    0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1.0,
];
const ZERO20: [f64; 20] = [0.0; 20];
/// V1 (face ordinate / (t_max - t_edge)), rows as `V_R`.
const V1: [[f64; 20]; 13] = [
    [
        0.3000, 0.2824, 0.2650, 0.2300, 0.1950, 0.1610, 0.1280, 0.0955, 0.0365, 0.0, 0.0096,
        0.0384, 0.0615, 0.0920, 0.1320, 0.1870, 0.2230, 0.2642, 0.3150, 0.3860,
    ],
    [
        0.2826, 0.2630, 0.2400, 0.1967, 0.1570, 0.1207, 0.0880, 0.0592, 0.0172, 0.0, 0.0049,
        0.0304, 0.0520, 0.0804, 0.1180, 0.1685, 0.2000, 0.2353, 0.2821, 0.3560,
    ],
    [
        0.2598, 0.2372, 0.2115, 0.1651, 0.1246, 0.0899, 0.0579, 0.0350, 0.0084, 0.0, 0.0031,
        0.0224, 0.0417, 0.0669, 0.1008, 0.1465, 0.1747, 0.2068, 0.2513, 0.3256,
    ],
    [
        0.2306, 0.2040, 0.1790, 0.1333, 0.0943, 0.0623, 0.0376, 0.0202, 0.0033, 0.0, 0.0027,
        0.0148, 0.0300, 0.0503, 0.0790, 0.1191, 0.1445, 0.1760, 0.2186, 0.2923,
    ],
    [
        0.1467, 0.1200, 0.0972, 0.0630, 0.0395, 0.0214, 0.0116, 0.0044, 0.0, 0.0, 0.0, 0.0033,
        0.0090, 0.0189, 0.0357, 0.0637, 0.0833, 0.1088, 0.1467, 0.2181,
    ],
    [
        0.0522, 0.0420, 0.0330, 0.0190, 0.0100, 0.0040, 0.0012, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0008,
        0.0034, 0.0085, 0.0211, 0.0328, 0.0500, 0.0778, 0.1278,
    ],
    [
        0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0006, 0.0022,
        0.0067, 0.0169, 0.0382,
    ],
    ZERO20,
    ZERO20,
    ZERO20,
    ZERO20,
    ZERO20,
    ZERO20,
];
const V2_TIP: [f64; 20] = [
    0.0, 0.0975, 0.1900, 0.3600, 0.5100, 0.6400, 0.7500, 0.8400, 0.9600, 1.0, 0.9600, 0.8400,
    0.7500, 0.6400, 0.5100, 0.3600, 0.2775, 0.1900, 0.0975, 0.0,
];
/// V2 (thickness / (t_max - t_edge)), rows as `V_R`.
const V2: [[f64; 20]; 13] = [
    [
        0.0, 0.0540, 0.1325, 0.2870, 0.4280, 0.5585, 0.6770, 0.7805, 0.9360, 1.0, 0.9760, 0.8825,
        0.8055, 0.7105, 0.5995, 0.4520, 0.3665, 0.2600, 0.1300, 0.0,
    ],
    [
        0.0, 0.0640, 0.1455, 0.3060, 0.4535, 0.5842, 0.6995, 0.7984, 0.9446, 1.0, 0.9750, 0.8875,
        0.8170, 0.7277, 0.6190, 0.4777, 0.3905, 0.2840, 0.1560, 0.0,
    ],
    [
        0.0, 0.0725, 0.1567, 0.3228, 0.4740, 0.6050, 0.7184, 0.8139, 0.9519, 1.0, 0.9751, 0.8899,
        0.8259, 0.7415, 0.6359, 0.4982, 0.4108, 0.3042, 0.1758, 0.0,
    ],
    [
        0.0, 0.0800, 0.1670, 0.3360, 0.4885, 0.6195, 0.7335, 0.8265, 0.9583, 1.0, 0.9750, 0.8920,
        0.8315, 0.7520, 0.6505, 0.5130, 0.4265, 0.3197, 0.1890, 0.0,
    ],
    [
        0.0, 0.0905, 0.1810, 0.3500, 0.5040, 0.6353, 0.7525, 0.8415, 0.9645, 1.0, 0.9725, 0.8933,
        0.8345, 0.7593, 0.6590, 0.5220, 0.4335, 0.3235, 0.1935, 0.0,
    ],
    [
        0.0, 0.0950, 0.1865, 0.3569, 0.5140, 0.6439, 0.7580, 0.8456, 0.9639, 1.0, 0.9710, 0.8880,
        0.8275, 0.7478, 0.6430, 0.5039, 0.4135, 0.3056, 0.1750, 0.0,
    ],
    [
        0.0, 0.0965, 0.1885, 0.3585, 0.5110, 0.6415, 0.7530, 0.8426, 0.9613, 1.0, 0.9690, 0.8790,
        0.8090, 0.7200, 0.6060, 0.4620, 0.3775, 0.2720, 0.1485, 0.0,
    ],
    [
        0.0, 0.0975, 0.1900, 0.3600, 0.5100, 0.6400, 0.7500, 0.8400, 0.9600, 1.0, 0.9675, 0.8660,
        0.7850, 0.6840, 0.5615, 0.4140, 0.3300, 0.2337, 0.1240, 0.0,
    ],
    [
        0.0, 0.0975, 0.1900, 0.3600, 0.5100, 0.6400, 0.7500, 0.8400, 0.9600, 1.0, 0.9635, 0.8520,
        0.7635, 0.6545, 0.5265, 0.3765, 0.2925, 0.2028, 0.1050, 0.0,
    ],
    [
        0.0, 0.0975, 0.1900, 0.3600, 0.5100, 0.6400, 0.7500, 0.8400, 0.9600, 1.0, 0.9615, 0.8450,
        0.7550, 0.6455, 0.5160, 0.3660, 0.2830, 0.1950, 0.1000, 0.0,
    ],
    V2_TIP,
    V2_TIP,
    V2_TIP,
];

/// Akima interpolants of the V1 and V2 rows along P.
struct VTables {
    v1: Vec<Akima>,
    v2: Vec<Akima>,
}

fn v_tables() -> &'static VTables {
    static TABLES: OnceLock<VTables> = OnceLock::new();
    TABLES.get_or_init(|| VTables {
        v1: V1.iter().map(|row| Akima::new(&V_P, row)).collect(),
        v2: V2.iter().map(|row| Akima::new(&V_P, row)).collect(),
    })
}

/// The B-series chordwise coordinate P for chord fraction `u` (from the LE) when the
/// maximum thickness lies at `b` (Kuiper 1992): x = b (1 - P) on the LE side,
/// x = b - P (1 - b) on the TE side.
pub fn wageningen_p(u: f64, b: f64) -> f64 {
    if u <= b {
        1.0 - u / b
    } else {
        -(u - b) / (1.0 - b)
    }
}

/// (V1, V2) of the Wageningen B-series at `r_over_r` and chord fraction `u`, for the
/// maximum-thickness position `b`: Akima along P, linear between the tabulated radii,
/// held constant outside 0.15 <= r/R <= 1.
pub fn wageningen_v(r_over_r: f64, u: f64, b: f64) -> (f64, f64) {
    let p = wageningen_p(u.clamp(0.0, 1.0), b).clamp(-1.0, 1.0);
    let t = v_tables();
    let r = r_over_r.clamp(V_R[0], V_R[V_R.len() - 1]);
    let i = V_R.partition_point(|&x| x <= r).clamp(1, V_R.len() - 1) - 1;
    let w = (r - V_R[i]) / (V_R[i + 1] - V_R[i]);
    let lerp = |rows: &[Akima]| (1.0 - w) * rows[i].eval(p) + w * rows[i + 1].eval(p);
    (lerp(&t.v1).max(0.0), lerp(&t.v2).clamp(0.0, 1.0))
}
