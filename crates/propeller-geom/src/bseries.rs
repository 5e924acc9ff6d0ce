//! The Wageningen B-series (Oosterveld and van Oossanen 1975; dimensions after Kuiper
//! 1992, as in `data/reference/wageningen-b-sections.md`).

use crate::description::{
    DEFAULT_EDGE_THICKNESS_RATIO, PropellerDescription, RadialDistribution, Rotation,
};
use crate::error::GeomError;
use crate::propeller::Propeller;
use crate::section::SectionFamily;
use std::f64::consts::PI;

/// Hub diameter ratio of the generated B-series propellers. The dimension tables start at
/// r/R = 0.2, so the blade root is placed there instead of extrapolating the sections
/// down to the d/D = 0.167 quoted by one public source.
pub const BSERIES_HUB_RATIO: f64 = 0.2;

/// Rake angle of the generator line, 15 degrees aft.
pub const BSERIES_RAKE_DEG: f64 = 15.0;

/// Tabulated stations r/R.
const R: [f64; 9] = [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0];
/// K = c Z / (D A_E/A_0), Z = 3 and Z >= 4 (the last entry, 0, is the closed tip).
const K3: [f64; 9] = [1.633, 1.832, 2.000, 2.120, 2.186, 2.168, 2.127, 1.657, 0.0];
const K4: [f64; 9] = [1.662, 1.882, 2.050, 2.152, 2.187, 2.144, 1.970, 1.582, 0.0];
/// a/c: leading edge to generator line over chord.
const A3: [f64; 9] = [0.616, 0.611, 0.599, 0.583, 0.558, 0.526, 0.481, 0.400, 0.0];
const A4: [f64; 9] = [0.617, 0.613, 0.601, 0.586, 0.561, 0.524, 0.463, 0.351, 0.0];
/// b/c: leading edge to maximum thickness over chord (0.5 at the tip, where the
/// sections are symmetric arcs).
const B3: [f64; 9] = [0.350, 0.350, 0.350, 0.355, 0.389, 0.442, 0.478, 0.500, 0.5];
const B4: [f64; 9] = [0.350, 0.350, 0.351, 0.355, 0.389, 0.443, 0.479, 0.500, 0.5];
/// t/D = A_r - B_r Z.
const TA: [f64; 9] = [0.0526, 0.0464, 0.0402, 0.0340, 0.0278, 0.0216, 0.0154, 0.0092, 0.0030];
const TB: [f64; 9] = [0.0040, 0.0035, 0.0030, 0.0025, 0.0020, 0.0015, 0.0010, 0.0005, 0.0];
/// Local over nominal pitch of the four-bladed series (root pitch reduction).
const PITCH4: [f64; 9] = [0.822, 0.887, 0.950, 0.992, 1.0, 1.0, 1.0, 1.0, 1.0];

/// Validity ranges of the series (Oosterveld and van Oossanen 1975).
const Z_RANGE: std::ops::RangeInclusive<u32> = 2..=7;
const EAR_RANGE: std::ops::RangeInclusive<f64> = 0.30..=1.05;
const PD_RANGE: std::ops::RangeInclusive<f64> = 0.5..=1.4;

impl Propeller {
    /// A Wageningen B-series propeller `B{z}-{ear}` of pitch ratio `p_over_d` and
    /// diameter `diameter` (m).
    ///
    /// Chords from the K table (the Z = 3 outline also for Z = 2), skew from the a/c
    /// generator-line distances, thickness t/D = A - B Z, 15 degree rake aft, the
    /// four-blade root pitch reduction, B-series V1/V2 sections. The tip is closed like
    /// an ellipse (c ~ sqrt(1 - r/R)) through an extra station at r/R = 0.95 whose chord
    /// is solved so that the expanded area ratio equals `ear` (the tabulated points alone
    /// give only 0.94-0.96 of it).
    pub fn wageningen_b(
        z: u32,
        ear: f64,
        p_over_d: f64,
        diameter: f64,
    ) -> Result<Propeller, GeomError> {
        Propeller::new(wageningen_b_description(z, ear, p_over_d, diameter)?)
    }
}

fn check_range(
    name: &str,
    v: f64,
    range: &std::ops::RangeInclusive<f64>,
) -> Result<(), GeomError> {
    if v.is_finite() && range.contains(&v) {
        Ok(())
    } else {
        Err(GeomError::field(
            name,
            format!(
                "must lie in the B-series range [{}, {}], got {v}",
                range.start(),
                range.end()
            ),
        ))
    }
}

/// The description behind [`Propeller::wageningen_b`].
pub fn wageningen_b_description(
    z: u32,
    ear: f64,
    p_over_d: f64,
    diameter: f64,
) -> Result<PropellerDescription, GeomError> {
    if !Z_RANGE.contains(&z) {
        return Err(GeomError::field(
            "blades",
            format!("the B-series covers Z = 2..7, got {z}"),
        ));
    }
    check_range("ear", ear, &EAR_RANGE)?;
    check_range("pitch_ratio", p_over_d, &PD_RANGE)?;
    if !(diameter.is_finite() && diameter > 0.0) {
        return Err(GeomError::field(
            "diameter_m",
            format!("must be finite and > 0, got {diameter}"),
        ));
    }
    let tip_k = solve_tip_station(z, ear, p_over_d, diameter)?;
    Ok(build(z, ear, p_over_d, diameter, tip_k))
}

/// The K value at r/R = 0.95 that makes the computed EAR equal the nominal one
/// (secant iteration; the EAR is almost linear in it).
fn solve_tip_station(z: u32, ear: f64, pd: f64, d: f64) -> Result<f64, GeomError> {
    let ratio = |k95: f64| -> Result<f64, GeomError> {
        let p = Propeller::new(build(z, ear, pd, d, k95))?;
        Ok(p.expanded_area_ratio() / ear - 1.0)
    };
    let k90 = if z == 3 || z == 2 { K3[7] } else { K4[7] };
    let (mut k0, mut k1) = (0.7 * k90, 0.9 * k90);
    let (mut f0, mut f1) = (ratio(k0)?, ratio(k1)?);
    for _ in 0..40 {
        if f1.abs() < 1e-12 || (f1 - f0).abs() < 1e-300 {
            break;
        }
        let k2 = k1 - f1 * (k1 - k0) / (f1 - f0);
        (k0, f0) = (k1, f1);
        k1 = k2;
        f1 = ratio(k1)?;
    }
    if f1.abs() > 1e-9 || !(k1 > 0.0) {
        return Err(GeomError::Mesh(format!(
            "B-series tip closure did not recover EAR {ear} (residual {f1:e})"
        )));
    }
    Ok(k1)
}

fn build(z: u32, ear: f64, pd: f64, d: f64, k95: f64) -> PropellerDescription {
    let three = z <= 3;
    let (k, a, b) = if three { (K3, A3, B3) } else { (K4, A4, B4) };
    let zf = z as f64;
    // Stations 0.2..0.9, the closure station 0.95, the tip.
    let mut x: Vec<f64> = R[..8].to_vec();
    x.extend([0.95, 1.0]);
    let at = |t: &[f64; 9]| -> Vec<f64> {
        let mut v = t[..8].to_vec();
        v.push(0.5 * (t[7] + t[8]));
        v.push(t[8]);
        v
    };
    let mut kk = k[..8].to_vec();
    kk.extend([k95, 0.0]);
    let chord: Vec<f64> = kk.iter().map(|k| k * ear / zf).collect();
    let pitch_factor = if z == 4 { at(&PITCH4) } else { vec![1.0; 10] };
    let pitch: Vec<f64> = pitch_factor.iter().map(|f| f * pd).collect();
    let thickness: Vec<f64> = at(&TA)
        .iter()
        .zip(at(&TB))
        .map(|(ta, tb)| ta - tb * zf)
        .collect();
    // a/c extrapolated linearly to 0.95; irrelevant at the tip, where the chord is 0.
    let mut ac = a[..8].to_vec();
    ac.extend([a[7] + 0.5 * (a[7] - a[6]), 0.0]);
    let skew: Vec<f64> = (0..10)
        .map(|i| {
            let phi = (pitch[i] / (PI * x[i])).atan();
            let r_over_d = 0.5 * x[i];
            ((0.5 - ac[i]) * chord[i] * phi.cos() / r_over_d).to_degrees()
        })
        .collect();
    let rake_tan = BSERIES_RAKE_DEG.to_radians().tan();
    let rake = x.iter().map(|xi| 0.5 * (xi - R[0]) * rake_tan).collect();
    let mut bb = b[..8].to_vec();
    bb.extend([0.5, 0.5]);
    PropellerDescription {
        name: format!("B{z}-{:.0} P/D {pd:.3}", ear * 100.0),
        blades: z,
        diameter_m: d,
        hub_ratio: BSERIES_HUB_RATIO,
        rotation: Rotation::Right,
        section: SectionFamily::WageningenB,
        edge_thickness_ratio: DEFAULT_EDGE_THICKNESS_RATIO,
        ear_nominal: Some(ear),
        radial: RadialDistribution {
            r_over_r: x,
            chord_over_d: chord,
            pitch_over_d: pitch,
            skew_deg: skew,
            rake_over_d: rake,
            thickness_over_d: thickness,
            camber_over_c: None,
            tmax_position: Some(bb),
        },
    }
}
