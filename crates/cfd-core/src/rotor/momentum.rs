//! Momentum theory of the propeller slipstream, and its measurement in a flow field.
//!
//! Rankine-Froude actuator disk (e.g. Carlton 2012, "Marine Propellers and Propulsion",
//! 3rd ed., sect. 8.2): a disk of area A = pi R^2 with thrust T in a uniform stream V has
//!
//! ```text
//! C_T = T / (0.5 rho A V^2),   u_w = V sqrt(1 + C_T),   u_d = (V + u_w) / 2,
//! T = rho A u_d (u_w - V)
//! ```
//!
//! with u_w the far-wake axial velocity of the contracted slipstream and u_d the velocity
//! through the disk (Froude's theorem). In a channel of cross-section A_c (the flow box with
//! free-slip sides) the bypass stream is slowed to u_o < V and the far-wake pressure drops
//! to p_w; mass, the Bernoulli equations of core and bypass and the momentum balance of the
//! whole channel (Garrett & Cummins 2007, "The efficiency of a turbine in a tidal channel",
//! J. Fluid Mech. 588, eqs. 2.1-2.6, with the sign of the force reversed for a thruster) give
//!
//! ```text
//! A_c V = A_w u_w + (A_c - A_w) u_o,     0.5 rho (u_w^2 - u_o^2) = T / A,
//! T = rho A_w u_w^2 + rho (A_c - A_w) u_o^2 - rho A_c V^2 - 0.5 rho (u_o^2 - V^2) A_c
//! ```
//!
//! ([`confined_disk`]), which tends to the free-stream disk as A / A_c -> 0 and measures the
//! blockage of a box.
//!
//! The slipstream of a flow field is measured by [`StreamTube::trace`]: the volume flow Q
//! through the rotor disk (r <= R) at the rotor plane, the radius r_w of the axisymmetric
//! tube that carries the same Q through a plane downstream (mass conservation), and the
//! mass-flux-weighted axial velocity of that tube, `u_w = int u^2 dA / int u dA`, which is the
//! momentum flux over the mass flux: for a top-hat wake it is the wake velocity itself.
//!
//! A rotor modelled by body forces spread with a Gaussian of width eps does not load the
//! disk r <= R alone: averaged over a revolution, each force point becomes a ring whose
//! force per unit area is
//!
//! ```text
//! f(r) = T_i / (pi eps^2) * (1 / 2 pi) int exp(-(r^2 + r_i^2 - 2 r r_i cos theta) / eps^2) dtheta
//!      = T_i / (pi eps^2) * exp(-(r - r_i)^2 / eps^2) * exp(-x) I_0(x),   x = 2 r r_i / eps^2
//! ```
//!
//! (the 3-D kernel `exp(-d^2 / eps^2) / (eps^3 pi^1.5)` integrated along the axis, then around
//! it; I_0 the modified Bessel function, Abramowitz & Stegun 9.6.16), and part of the thrust acts outside r = R. [`smeared_disk`] applies the actuator
//! disk annulus by annulus to that loading (Glauert's annular momentum theory, Glauert 1935,
//! "Airplane propellers", in Durand, Aerodynamic Theory IV, div. L, ch. VII; each annulus
//! an independent stream tube, `f = rho u_d (u_w - V) = rho (u_w^2 - V^2) / 2`): it is the
//! momentum theory of the thrust as the flow receives it, and predicts the tube of r <= R
//! that [`StreamTube::trace`] measures.

use serde::{Deserialize, Serialize};

use crate::potential::HydroError;

/// The free-stream actuator disk for a thrust.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ActuatorDisk {
    /// Thrust loading coefficient C_T = T / (0.5 rho A V^2).
    pub thrust_loading: f64,
    /// Far-wake axial velocity u_w = V sqrt(1 + C_T), m/s.
    pub wake_velocity: f64,
    /// Velocity through the disk u_d = (V + u_w) / 2, m/s.
    pub disk_velocity: f64,
    /// Far-wake radius R sqrt(u_d / u_w), m.
    pub wake_radius: f64,
}

/// The actuator disk in a channel (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ConfinedDisk {
    /// Far-wake core velocity u_w, m/s.
    pub wake_velocity: f64,
    /// Far-wake bypass velocity u_o, m/s.
    pub bypass_velocity: f64,
    /// Velocity through the disk u_d = A_w u_w / A, m/s.
    pub disk_velocity: f64,
    /// Far-wake core radius, m.
    pub wake_radius: f64,
}

fn check_disk(thrust: f64, density: f64, radius: f64, speed: f64) -> Result<(), HydroError> {
    let pos = |field, v: f64| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(HydroError::OutOfRange {
                field,
                value: v,
                limit: "finite and > 0",
            })
        }
    };
    pos("density", density)?;
    pos("radius", radius)?;
    pos("speed", speed)?;
    if !(thrust.is_finite() && thrust >= 0.0) {
        return Err(HydroError::OutOfRange {
            field: "thrust",
            value: thrust,
            limit: "finite and >= 0 (a thrusting disk)",
        });
    }
    Ok(())
}

/// The free-stream actuator disk of `thrust` (N) and `radius` (m) in a stream `speed` (m/s).
pub fn actuator_disk(
    thrust: f64,
    density: f64,
    radius: f64,
    speed: f64,
) -> Result<ActuatorDisk, HydroError> {
    check_disk(thrust, density, radius, speed)?;
    let area = std::f64::consts::PI * radius * radius;
    let ct = thrust / (0.5 * density * area * speed * speed);
    let u_w = speed * (1.0 + ct).sqrt();
    let u_d = 0.5 * (speed + u_w);
    Ok(ActuatorDisk {
        thrust_loading: ct,
        wake_velocity: u_w,
        disk_velocity: u_d,
        wake_radius: radius * (u_d / u_w).sqrt(),
    })
}

/// The actuator disk of `thrust` in a channel of cross-section `channel_area` (m^2), solved
/// for the bypass velocity by bisection (module doc).
pub fn confined_disk(
    thrust: f64,
    density: f64,
    radius: f64,
    speed: f64,
    channel_area: f64,
) -> Result<ConfinedDisk, HydroError> {
    check_disk(thrust, density, radius, speed)?;
    let area = std::f64::consts::PI * radius * radius;
    if !(channel_area.is_finite() && channel_area > area) {
        return Err(HydroError::OutOfRange {
            field: "channel_area",
            value: channel_area,
            limit: "finite and larger than the disk",
        });
    }
    let (rho, v, ac) = (density, speed, channel_area);
    let ct = thrust / (0.5 * rho * area * v * v);
    // For a bypass speed u_o: the core speed from the Bernoulli jump, the core area from
    // mass, and the residual of the channel momentum balance (positive at u_o = V).
    let state = |u_o: f64| {
        let u_w = (u_o * u_o + ct * v * v).sqrt();
        let a_w = ac * (v - u_o) / (u_w - u_o);
        let balance = rho * a_w * u_w * u_w + rho * (ac - a_w) * u_o * u_o
            - rho * ac * v * v
            - 0.5 * rho * (u_o * u_o - v * v) * ac;
        (u_w, a_w, thrust - balance)
    };
    if thrust == 0.0 {
        return Ok(ConfinedDisk {
            wake_velocity: v,
            bypass_velocity: v,
            disk_velocity: v,
            wake_radius: radius,
        });
    }
    let (mut lo, mut hi) = (0.0, v);
    if state(lo).2 > 0.0 {
        return Err(HydroError::OutsideModel {
            reason: format!(
                "no confined actuator-disk state: C_T {ct:.3} in a channel {:.2} times the disk",
                ac / area
            ),
        });
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if state(mid).2 > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let u_o = 0.5 * (lo + hi);
    let (u_w, a_w, _) = state(u_o);
    Ok(ConfinedDisk {
        wake_velocity: u_w,
        bypass_velocity: u_o,
        disk_velocity: a_w * u_w / area,
        wake_radius: (a_w / std::f64::consts::PI).sqrt(),
    })
}

/// One strip of a rotating line averaged over a revolution: a ring of axial force spread by
/// a Gaussian of width `width` (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ForceRing {
    /// Radius of the force points, m.
    pub radius: f64,
    /// Thrust of the ring (all blades), N.
    pub thrust: f64,
    /// Gaussian width eps, m.
    pub width: f64,
}

/// Annular momentum theory of a disk loaded by [`ForceRing`]s, for the stream tube through
/// r <= R (module doc).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SmearedDisk {
    /// Total thrust of the rings, N.
    pub thrust: f64,
    /// Fraction of the thrust applied within r <= R.
    pub thrust_inside: f64,
    /// Mean axial velocity through r <= R, m/s.
    pub disk_velocity: f64,
    /// Mass-flux-weighted far-wake velocity of the tube through r <= R, m/s.
    pub wake_velocity: f64,
}

/// Radial bins over 0 <= r <= R of [`smeared_disk`].
const DISK_BINS: usize = 2000;

/// exp(-x) I_0(x) for x >= 0, by the polynomials of Abramowitz & Stegun 9.8.1 (x <= 3.75,
/// |error| < 1.6e-7 relative) and 9.8.2 (x >= 3.75, < 1.9e-7 relative).
fn scaled_bessel_i0(x: f64) -> f64 {
    if x <= 3.75 {
        let t = (x / 3.75).powi(2);
        let p = [
            1.0, 3.5156229, 3.0899424, 1.2067492, 0.2659732, 0.0360768, 0.0045813,
        ];
        (-x).exp() * p.iter().rev().fold(0.0, |acc, c| acc * t + c)
    } else {
        let t = 3.75 / x;
        let p = [
            0.39894228,
            0.01328592,
            0.00225319,
            -0.00157565,
            0.00916281,
            -0.02057706,
            0.02635537,
            -0.01647633,
            0.00392377,
        ];
        p.iter().rev().fold(0.0, |acc, c| acc * t + c) / x.sqrt()
    }
}

impl ForceRing {
    /// Force per unit area of the ring at radius `r`, N/m^2 (module doc).
    pub fn load_at(&self, r: f64) -> f64 {
        let e2 = self.width * self.width;
        let x = 2.0 * r * self.radius / e2;
        let radial = (-(r - self.radius).powi(2) / e2).exp();
        self.thrust / (std::f64::consts::PI * e2) * radial * scaled_bessel_i0(x)
    }

    fn validate(&self) -> Result<(), HydroError> {
        let bad = |field, value: f64, limit| {
            Err(HydroError::OutOfRange {
                field,
                value,
                limit,
            })
        };
        if !(self.radius.is_finite() && self.radius >= 0.0) {
            return bad("ring radius", self.radius, "finite and >= 0");
        }
        if !self.thrust.is_finite() {
            return bad("ring thrust", self.thrust, "finite");
        }
        if !(self.width.is_finite() && self.width > 0.0) {
            return bad("ring width", self.width, "finite and > 0");
        }
        Ok(())
    }
}

/// The slipstream of the disk r <= `radius` (m) loaded by `rings` in a stream `speed`
/// (m/s), by annular momentum theory (module doc). Refuses a loading that would stop an
/// annulus (u_w^2 = V^2 + 2 f / rho <= 0).
pub fn smeared_disk(
    rings: &[ForceRing],
    density: f64,
    radius: f64,
    speed: f64,
) -> Result<SmearedDisk, HydroError> {
    // The disk's own checks; the thrust is the rings', checked ring by ring below.
    check_disk(0.0, density, radius, speed)?;
    if rings.is_empty() {
        return Err(HydroError::BadTable {
            field: "rings",
            reason: "no force rings".into(),
        });
    }
    for ring in rings {
        ring.validate()?;
    }
    let dr = radius / DISK_BINS as f64;
    let (mut flow, mut momentum, mut inside) = (0.0, 0.0, 0.0);
    for b in 0..DISK_BINS {
        let r = (b as f64 + 0.5) * dr;
        let area = 2.0 * std::f64::consts::PI * r * dr;
        let load: f64 = rings.iter().map(|ring| ring.load_at(r)).sum();
        let u_w2 = speed * speed + 2.0 * load / density;
        if u_w2 <= 0.0 {
            return Err(HydroError::OutsideModel {
                reason: format!(
                    "a load of {load:.3e} N/m^2 at r = {r:.4} m stops its annulus in a stream \
                     of {speed} m/s"
                ),
            });
        }
        let u_w = u_w2.sqrt();
        let u_d = 0.5 * (speed + u_w);
        flow += u_d * area;
        momentum += u_d * u_w * area;
        inside += load * area;
    }
    let thrust: f64 = rings.iter().map(|ring| ring.thrust).sum();
    Ok(SmearedDisk {
        thrust,
        thrust_inside: if thrust == 0.0 { 1.0 } else { inside / thrust },
        disk_velocity: flow / (std::f64::consts::PI * radius * radius),
        wake_velocity: momentum / flow,
    })
}

/// Axial velocity on a plane normal to the shaft, sampled on a regular lattice of square
/// cells (the flow grid's faces).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxialPlane {
    /// Cell centres (y, z) relative to the shaft axis, m.
    pub points: Vec<[f64; 2]>,
    /// Cell side lengths (h_y, h_z), m.
    pub spacing: [f64; 2],
    /// Axial velocity at every cell, m/s.
    pub axial: Vec<f64>,
}

/// The slipstream tube traced from the rotor disk to a downstream plane.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StreamTube {
    /// Volume flow through the disk r <= R at the rotor plane, m^3/s.
    pub flow: f64,
    /// Mean axial velocity through the disk, Q / (pi R^2), m/s.
    pub disk_velocity: f64,
    /// Radius of the tube carrying Q through the downstream plane, m.
    pub wake_radius: f64,
    /// Mass-flux-weighted axial velocity of the tube, int u^2 dA / int u dA, m/s.
    pub wake_velocity: f64,
}

/// Sub-cells per side for the fraction of a cell inside a circle.
const SUB: usize = 16;

impl AxialPlane {
    /// Checks the lengths and values.
    fn validate(&self) -> Result<(), HydroError> {
        if self.points.is_empty() || self.points.len() != self.axial.len() {
            return Err(HydroError::BadTable {
                field: "plane",
                reason: format!(
                    "{} points against {} velocities",
                    self.points.len(),
                    self.axial.len()
                ),
            });
        }
        if !self.spacing.iter().all(|h| h.is_finite() && *h > 0.0) {
            return Err(HydroError::OutOfRange {
                field: "plane spacing",
                value: self.spacing[0].min(self.spacing[1]),
                limit: "finite and > 0",
            });
        }
        if let Some(bad) = self.axial.iter().find(|v| !v.is_finite()) {
            return Err(HydroError::OutOfRange {
                field: "plane velocity",
                value: *bad,
                limit: "finite",
            });
        }
        Ok(())
    }

    /// Fraction of cell `i` inside the circle of radius `r` about the axis.
    fn fraction(&self, i: usize, r: f64) -> f64 {
        let [y, z] = self.points[i];
        let [hy, hz] = self.spacing;
        let far = (y.abs() + 0.5 * hy).hypot(z.abs() + 0.5 * hz);
        let near = (y.abs() - 0.5 * hy)
            .max(0.0)
            .hypot((z.abs() - 0.5 * hz).max(0.0));
        if far <= r {
            return 1.0;
        }
        if near >= r {
            return 0.0;
        }
        let mut inside = 0;
        for a in 0..SUB {
            for b in 0..SUB {
                let py = y + hy * ((a as f64 + 0.5) / SUB as f64 - 0.5);
                let pz = z + hz * ((b as f64 + 0.5) / SUB as f64 - 0.5);
                inside += usize::from(py.hypot(pz) <= r);
            }
        }
        inside as f64 / (SUB * SUB) as f64
    }

    /// (int u dA, int u^2 dA) over the circle of radius `r`.
    fn fluxes(&self, r: f64) -> (f64, f64) {
        let area = self.spacing[0] * self.spacing[1];
        (0..self.points.len()).fold((0.0, 0.0), |(q, m), i| {
            let w = self.fraction(i, r) * area;
            let u = self.axial[i];
            (q + w * u, m + w * u * u)
        })
    }
}

impl StreamTube {
    /// Traces the tube of the disk of `radius` at the rotor plane `disk` to the plane `wake`
    /// (module doc). Refuses a disk without through-flow or a wake plane too small to carry
    /// the disk's flow.
    pub fn trace(disk: &AxialPlane, wake: &AxialPlane, radius: f64) -> Result<Self, HydroError> {
        disk.validate()?;
        wake.validate()?;
        if !(radius.is_finite() && radius > 0.0) {
            return Err(HydroError::OutOfRange {
                field: "radius",
                value: radius,
                limit: "finite and > 0",
            });
        }
        let (flow, _) = disk.fluxes(radius);
        if flow.is_nan() || flow <= 0.0 {
            return Err(HydroError::OutsideModel {
                reason: format!("no through-flow at the rotor disk (Q = {flow:.3e} m^3/s)"),
            });
        }
        let r_max = wake
            .points
            .iter()
            .map(|p| p[0].abs().min(p[1].abs()))
            .fold(0.0_f64, f64::max);
        let (mut lo, mut hi) = (0.0, r_max);
        if wake.fluxes(hi).0 < flow {
            return Err(HydroError::OutsideModel {
                reason: format!(
                    "the wake plane carries less than the disk's flow {flow:.3e} m^3/s inside r = {r_max:.3} m"
                ),
            });
        }
        // int u dA grows with r wherever u > 0 (no reversed flow in a thrusting slipstream).
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if wake.fluxes(mid).0 < flow {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let wake_radius = 0.5 * (lo + hi);
        let (q, m) = wake.fluxes(wake_radius);
        Ok(Self {
            flow,
            disk_velocity: flow / (std::f64::consts::PI * radius * radius),
            wake_radius,
            wake_velocity: m / q,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_confined_disk_tends_to_the_free_disk() {
        let free = actuator_disk(100.0, 1000.0, 0.1, 1.0).unwrap();
        let wide = confined_disk(100.0, 1000.0, 0.1, 1.0, 1e4).unwrap();
        assert!((wide.wake_velocity / free.wake_velocity - 1.0).abs() < 1e-4);
        assert!((wide.disk_velocity / free.disk_velocity - 1.0).abs() < 1e-3);
        // Froude: T = rho A u_d (u_w - V).
        let a = std::f64::consts::PI * 0.01;
        let t = 1000.0 * a * free.disk_velocity * (free.wake_velocity - 1.0);
        assert!((t / 100.0 - 1.0).abs() < 1e-12);
    }

    /// Rings of thrust proportional to their area, narrow against the disk but twice as wide
    /// as their spacing (a smooth loading): the uniform disk. The tip ring's outer half lies
    /// outside R, an error of order eps / R.
    fn uniform_rings(n: usize, radius: f64, thrust: f64, width: f64) -> Vec<ForceRing> {
        (0..n)
            .map(|i| {
                let (a, b) = (i as f64 / n as f64, (i + 1) as f64 / n as f64);
                ForceRing {
                    radius: radius * 0.5 * (a + b),
                    thrust: thrust * (b * b - a * a),
                    width,
                }
            })
            .collect()
    }

    #[test]
    fn narrow_rings_of_uniform_loading_are_the_actuator_disk() {
        let (t, rho, r, v) = (100.0, 1000.0, 0.1, 1.0);
        let disk = actuator_disk(t, rho, r, v).unwrap();
        let rings = uniform_rings(500, r, t, 4e-4);
        let s = smeared_disk(&rings, rho, r, v).unwrap();
        assert!((s.thrust / t - 1.0).abs() < 1e-12);
        // Half a width of the tip ring's load falls outside R: 1 - thrust_inside ~ eps / R.
        assert!(s.thrust_inside > 0.995 && s.thrust_inside <= 1.0, "{s:?}");
        assert!(
            (s.disk_velocity / disk.disk_velocity - 1.0).abs() < 5e-3,
            "{s:?}"
        );
        assert!(
            (s.wake_velocity / disk.wake_velocity - 1.0).abs() < 5e-3,
            "{s:?}"
        );
    }

    #[test]
    fn the_scaled_bessel_function_matches_its_series() {
        // I_0(x) = sum (x / 2)^(2k) / (k!)^2 (A&S 9.6.12), summed to convergence.
        for x in [0.0_f64, 0.5, 2.0, 3.75, 5.0, 12.0, 30.0] {
            let (mut term, mut sum) = (1.0_f64, 1.0_f64);
            for k in 1..200 {
                term *= (0.5 * x).powi(2) / (k * k) as f64;
                sum += term;
            }
            let exact = (-x).exp() * sum;
            let got = scaled_bessel_i0(x);
            assert!((got / exact - 1.0).abs() < 3e-7, "x {x}: {got} vs {exact}");
        }
    }

    #[test]
    fn a_ring_spreads_its_whole_thrust() {
        // int f dA over a plane large enough for the kernel is the ring's thrust.
        let ring = ForceRing {
            radius: 0.08,
            thrust: 7.0,
            width: 0.02,
        };
        let (n, r_max) = (4000, 0.2);
        let dr = r_max / n as f64;
        let total: f64 = (0..n)
            .map(|b| {
                let r = (b as f64 + 0.5) * dr;
                ring.load_at(r) * 2.0 * std::f64::consts::PI * r * dr
            })
            .sum();
        assert!((total / 7.0 - 1.0).abs() < 1e-6, "{total}");
    }

    #[test]
    fn wider_rings_slow_the_tube_through_the_disk() {
        let (t, rho, r, v) = (100.0, 1000.0, 0.1, 1.0);
        let mut last = actuator_disk(t, rho, r, v).unwrap().wake_velocity;
        for width in [0.005, 0.01, 0.02, 0.04] {
            let s = smeared_disk(&uniform_rings(40, r, t, width), rho, r, v).unwrap();
            assert!(
                s.wake_velocity < last && s.thrust_inside < 1.0,
                "{width}: {s:?}"
            );
            last = s.wake_velocity;
        }
    }

    #[test]
    fn bad_rings_are_refused_by_name() {
        let ring = |radius, thrust, width| ForceRing {
            radius,
            thrust,
            width,
        };
        let err = |rings: &[ForceRing]| smeared_disk(rings, 1000.0, 0.1, 1.0).unwrap_err();
        assert!(err(&[]).to_string().contains("rings"));
        assert!(
            err(&[ring(f64::NAN, 1.0, 0.01)])
                .to_string()
                .contains("ring radius")
        );
        assert!(
            err(&[ring(0.05, f64::INFINITY, 0.01)])
                .to_string()
                .contains("ring thrust")
        );
        assert!(
            err(&[ring(0.05, 1.0, 0.0)])
                .to_string()
                .contains("ring width")
        );
        // A drag that would stop the stream.
        assert!(
            err(&[ring(0.05, -1e3, 0.01)])
                .to_string()
                .contains("stops its annulus")
        );
        let speed = smeared_disk(&[ring(0.05, 1.0, 0.01)], 1000.0, 0.1, -1.0).unwrap_err();
        assert!(speed.to_string().contains("speed"));
    }
}
