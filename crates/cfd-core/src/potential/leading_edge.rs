//! Lighthill's leading-edge correction of the linear surface speed.
//!
//! Linear (thin-aerofoil) theory puts a square-root singularity at the leading edge: the
//! vortex sheet's strength grows like `A0 sqrt(c / X)` at a distance `X` from the edge, and
//! the tabulated pressure then grows without bound as the first control point moves towards
//! the edge. Lighthill (1951, "A new approach to thin aerofoil theory", Aero. Quart. 3)
//! showed that multiplying the linear surface speed by
//!
//! ```text
//! f(X) = sqrt(X / (X + rho / 2))            (rho: leading-edge radius)
//! ```
//!
//! makes it uniformly valid round a rounded nose. For a parabolic nose it is exact, lift
//! included: the speed `(U sqrt(X) +- U A0 sqrt(c)) / sqrt(X + rho / 2)` of potential flow
//! round the parabola `y^2 = 2 rho X` is `f` times the linear `U (1 +- A0 sqrt(c / X))`. It
//! puts the stagnation point on the face at `X = A0^2 c` and the suction peak
//! `q_max / U = sqrt(1 + 2 A0^2 c / rho)` just behind the nose. On a swept edge it acts on
//! the velocity normal to the edge; the component along the edge passes the nose unchanged
//! (infinite swept wing).
//!
//! ```
//! use cfd_core::potential::leading_edge::{lighthill_factor, sheet_times_factor};
//! // Far from the nose the correction vanishes, at the nose the speed stagnates.
//! assert!((lighthill_factor(0.1, 1e-3) - 1.0).abs() < 0.01);
//! assert_eq!(lighthill_factor(0.0, 1e-3), 0.0);
//! // The singular sheet times the factor stays finite at the nose: h sqrt(2 c / rho).
//! let at_nose = sheet_times_factor(2.0, 0.0, 0.1, 1e-3);
//! assert!((at_nose - 2.0 * (2.0f64 * 0.1 / 1e-3).sqrt()).abs() < 1e-12);
//! ```

use super::singularity::{V3, add, dot, scale, sub};

/// Chord fractions between the leading edge and the first control point at which the
/// pressure is tabulated, so that the corrected suction peak, about `rho / c` wide (1e-4 to
/// 1e-2 of the chord on propeller sections), is resolved whatever the lattice.
pub const STATIONS: [f64; 8] = [0.0, 0.0005, 0.001, 0.002, 0.004, 0.008, 0.016, 0.032];

/// The stations of [`STATIONS`] that lie ahead of `first_control` by at least a quarter of
/// its distance from the edge, so the table keeps increasing strictly.
pub fn stations_before(first_control: f64) -> Vec<f64> {
    STATIONS
        .iter()
        .copied()
        .filter(|&s| s < 0.75 * first_control)
        .collect()
}

/// Lighthill's factor `sqrt(X / (X + rho / 2))` at distance `x_from_edge` (m) behind a
/// nose of radius `rho` (m); 0 at the nose (and ahead of it), 1 far from it; NaN for a NaN
/// argument.
pub fn lighthill_factor(x_from_edge: f64, rho: f64) -> f64 {
    let x = if x_from_edge < 0.0 { 0.0 } else { x_from_edge };
    (x / (x + 0.5 * rho)).sqrt()
}

/// The vortex-sheet strength times Lighthill's factor at chord fraction `s`, for a sheet
/// written as `gamma = h / sqrt(s)` (h is smooth at the edge, `2 U A0` in thin-aerofoil
/// theory): `h sqrt(c / (s c + rho / 2))`, finite at the nose (`s` below 0 counts as the
/// nose); NaN for a NaN argument.
pub fn sheet_times_factor(h: f64, s: f64, chord: f64, rho: f64) -> f64 {
    let s = if s < 0.0 { 0.0 } else { s };
    h * (chord / (s * chord + 0.5 * rho)).sqrt()
}

/// Squared corrected speeds (back, face) of one surface point: the mean velocity `v` and
/// the sheet's jump `+- gamma f / 2` along the chord direction `e_c`, with the part of `v`
/// normal to the edge direction `e_s` (a unit vector) scaled by the factor `f` and the
/// part along it kept.
pub fn side_speeds2(v: V3, e_c: V3, e_s: V3, factor: f64, gamma_factor: f64) -> (f64, f64) {
    let along = scale(e_s, dot(v, e_s));
    let mean = add(along, scale(sub(v, along), factor));
    let jump = scale(e_c, 0.5 * gamma_factor);
    let (back, face) = (add(mean, jump), sub(mean, jump));
    (dot(back, back), dot(face, face))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact surface speed over U of potential flow past an ellipse of semi-axes a > b at
    /// incidence alpha with the Kutta condition at the trailing edge (x = a), at the
    /// parameter nu of the point (a cos nu, b sin nu): the Joukowski map of a circle of
    /// radius (a + b) / 2, |dW/dzeta| = 2 U |sin(nu - alpha) + sin(alpha)|.
    fn ellipse_speed(a: f64, b: f64, alpha: f64, nu: f64) -> f64 {
        let r0 = 0.5 * (a + b);
        let k2 = 0.25 * (a * a - b * b);
        let w = 2.0 * ((nu - alpha).sin() + alpha.sin()).abs();
        // |1 - (k^2 / r0^2) e^{-2 i nu}|
        let e = k2 / (r0 * r0);
        let (re, im) = (1.0 - e * (2.0 * nu).cos(), e * (2.0 * nu).sin());
        w / (re * re + im * im).sqrt()
    }

    #[test]
    fn corrected_linear_speed_matches_the_exact_ellipse_round_the_nose() {
        // A 10 % ellipse at 4 degrees: the thickness speed is 1 + tau (uniform on an
        // ellipse), the nose radius b^2 / a, and the sheet that of a flat plate carrying the
        // ellipse's lift, (1 + tau) times linear theory's. The correction then follows the
        // exact speed to 0.1 % at every point (0.5 % at 8 degrees), where the uncorrected
        // sheet is infinite at the nose. (With the linear lift it is 9 % low, tau's share.)
        let (a, tau, alpha) = (0.5_f64, 0.1_f64, 4.0_f64.to_radians());
        let (b, c) = (tau * a, 2.0 * a);
        let rho = b * b / a;
        let mut worst: f64 = 0.0;
        let mut peak = (0.0_f64, 0.0_f64);
        for k in 0..=400 {
            // Upper (suction) side from the nose (nu = pi) back to 0.2 c.
            let nu = std::f64::consts::PI - 0.93 * k as f64 / 400.0;
            let x = a * (1.0 + nu.cos());
            if x > 0.2 * c {
                break;
            }
            let exact = ellipse_speed(a, b, alpha, nu);
            // Flat-plate sheet gamma / 2 = U alpha (1 + tau) sqrt((1 - s) / s).
            let h = 2.0 * alpha * (1.0 + tau) * (1.0 - x / c).sqrt();
            let gf = sheet_times_factor(h, x / c, c, rho);
            let f = lighthill_factor(x, rho);
            let corrected = (1.0 + tau) * f + 0.5 * gf;
            assert!(corrected.is_finite());
            worst = worst.max((corrected - exact).abs() / exact.max(0.2));
            peak = (peak.0.max(exact), peak.1.max(corrected));
        }
        assert!(worst < 0.005, "worst relative error {worst}");
        assert!((peak.1 / peak.0 - 1.0).abs() < 0.002, "peaks {peak:?}");
    }

    #[test]
    fn swept_edge_keeps_the_spanwise_speed() {
        let (e_c, e_s) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]);
        let (b, f) = side_speeds2([3.0, 4.0, 0.0], e_c, e_s, 0.0, 0.0);
        assert_eq!((b, f), (16.0, 16.0));
        let (b, f) = side_speeds2([3.0, 0.0, 0.0], e_c, e_s, 1.0, 2.0);
        assert_eq!((b, f), (16.0, 4.0));
    }

    #[test]
    fn nan_gives_nan_and_ahead_of_the_nose_is_the_nose() {
        assert!(lighthill_factor(f64::NAN, 1e-3).is_nan());
        assert!(lighthill_factor(0.1, f64::NAN).is_nan());
        assert!(sheet_times_factor(1.0, f64::NAN, 0.1, 1e-3).is_nan());
        assert_eq!(lighthill_factor(-1.0, 1e-3), 0.0);
        assert_eq!(
            sheet_times_factor(1.0, -0.5, 0.1, 1e-3),
            sheet_times_factor(1.0, 0.0, 0.1, 1e-3)
        );
    }

    #[test]
    fn stations_stay_ahead_of_the_first_control_point() {
        let s = stations_before(0.0096);
        assert_eq!(s, vec![0.0, 0.0005, 0.001, 0.002, 0.004]);
        assert!(stations_before(0.0).is_empty());
    }
}
