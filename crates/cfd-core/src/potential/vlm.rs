//! Tier 1: steady vortex-lattice lifting-surface solution with thickness sources.
//!
//! Method (PUF-2 / MPUF-3A family: Kerwin & Lee 1978; Greeley & Kerwin 1982, "Numerical
//! methods for propeller design and analysis in steady flow", SNAME Trans. 90):
//!
//! 1. Lattice on the key blade's mean surface (module `lattice`: Lan spacing, quarter-strip tip inset), horseshoes of unknown
//!    circulation Gamma_ij, thickness line sources of known strength V_s dt.
//! 2. Flow tangency at every control point, n . (V_A e_x - Omega x r + v_Gamma + v_sigma) = 0,
//!    with the induced velocities of all Z blades (the others are rotated copies of the key
//!    blade carrying the same circulation: steady open-water symmetry).
//! 3. Helical wake of constant radius: the trailing vortex from radius r leaves the trailing
//!    edge on a helix of constant pitch angle beta_w(r), an estimate of the hydrodynamic
//!    inflow angle beta_i. By default (`wake_iterations = 0`) it is the classical estimate
//!    beta_w = (beta + phi) / 2, halfway between the undisturbed inflow angle
//!    beta = atan(V_A / omega r) and the blade pitch angle phi (beta_i always lies between
//!    them). With `wake_iterations > 0` the wake is re-aligned, until it converges, to
//!    tan(beta_i) = (V_A + u_a) / (omega r - u_t) at each wake line's own radius, with u_a,
//!    u_t induced at the strips' mid-chords by everything except the key blade's bound
//!    vortices (the lifting-line induced velocity), interpolated to the strip boundaries.
//!    With thin-aerofoil sections the aligned wake over-predicts the B-series' KT by 26 % on
//!    average; the prescribed pitch's denser wake offsets the sections' missing viscous
//!    lift loss. [`VlmSettings::wageningen`] combines the aligned wake with a calibrated
//!    [`SectionPolar`] (docs/hydrodynamics.md). The reported `RadialLoad::beta_i` is always
//!    the computed one.
//! 4. Forces by Kutta-Joukowski, F = rho Gamma (V x l), on every bound segment and on the
//!    trailing legs lying on the blade, with the full local velocity (which includes the
//!    leading-edge suction of the lattice).
//! 5. Viscous correction: section drag 0.5 rho W^2 c C_D along the local relative velocity,
//!    C_D from the ITTC-57 friction line with Hoerner's form factor at the strip's Reynolds
//!    number ([`super::section`]), plus the polar's lift-dependent part k (C_L - C_L0)^2.
//!    The polar's lift slope a 2 pi enters the tangency condition: the key blade's bound
//!    vortices, the two-dimensional part of the problem, count 1 / a times. Optionally
//!    ([`ViscousCorrection::BoundaryLayer`]) the lift is corrected for the boundary layer's
//!    displacement effect (Preston's displacement-surface Kutta condition, strip by strip).
//! 6. Face and back pressure from Bernoulli in the rotating frame,
//!    p - p_inf = rho (V_A^2 + omega^2 r^2 - |V_mean +- gamma/2 e_c|^2) / 2,
//!    with gamma the chordwise vortex-sheet strength (back +, face -), every speed
//!    multiplied by Lighthill's (1951) leading-edge factor sqrt(X / (X + rho_LE / 2))
//!    ([`super::leading_edge`]), so that the suction peak at the nose is finite and, tabulated
//!    at fixed stations ahead of the first control point, converges with the chordwise count.
//!
//! 7. Hub (optional, [`VlmSettings::hub_image`]): the lattice and its wake inverted in the
//!    hub cylinder, r -> r_h^2 / r, with the opposite circulation (the circle theorem's image
//!    of a line vortex parallel to the axis, as in propeller lifting-line theory: Kerwin &
//!    Hadler 2010, Principles of Naval Architecture: Propulsion, ch. 4).
//!    The root trailing vortex meets its own image and vanishes, so the circulation need not
//!    fall to zero at the hub; the residual radial velocity on the hub is about 3 % of the
//!    advance speed (the helical and bound segments' inversion is not an exact image). The
//!    thickness sources are not imaged. Off by default: docs/hydrodynamics.md has what it
//!    changes against the B-series.
//!
//! Limits: no hub unless asked for, full leading-edge suction, linear sections (no stall): at the
//! bollard point J = 0 the solution is finite but over-predicts KT (documented in
//! docs/openwater-accuracy.md); past zero thrust the answer is flagged
//! [`Regime::Windmilling`], and past a -15 degree angle of attack at 0.7 R it is refused.
//! Discretisation: the wake converges in its segments per turn (the default 36 leaves KT
//! about 0.8 % low), the strips more slowly: KT falls by about 1 % per doubling of the
//! spanwise count, while the mid-span circulation converges. The default 14 x 8 lattice's
//! inviscid KT lies about 3 % above the extrapolated limit; the B-series calibration was
//! fitted on that lattice and absorbs it (docs/hydrodynamics.md, lattice convergence).
//!
//! Threads: the influence rows and every velocity evaluation (forces, pressures, wake
//! re-alignment) run on rayon's pool; the sums keep their serial order, so the result does not
//! depend on the thread count.

use std::f64::consts::PI;

use faer::Mat;
use faer::prelude::Solve;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::boundary_layer::{self, Transition};
use super::lattice::{Lattice, Singularities, WakeShape};
use super::leading_edge;
use super::section::{SectionPolar, WAGENINGEN_POLAR, zero_lift_angle};
use super::singularity::{V3, add, cross, dot, norm, scale, sub};
use super::{BladeDescription, Conditions, HydroError, PressureField, RadialLoad};
use crate::bseries::OpenWaterPoint;

/// Discretisation of the lifting surface.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct VlmSettings {
    /// Spanwise strips M (equal width, tip inset a quarter strip).
    pub spanwise: usize,
    /// Chordwise elements N (Lan's spacing).
    pub chordwise: usize,
    /// Turns of helical wake kept behind each trailing edge.
    pub wake_turns: f64,
    /// Straight segments per wake turn.
    pub wake_steps_per_turn: usize,
    /// Wake re-alignments to the hydrodynamic inflow angle, at most (0: the prescribed
    /// pitch (beta + phi) / 2). They stop once no pitch angle changes by more than 1e-4 rad.
    pub wake_iterations: usize,
    /// Relaxation of each re-alignment, 0.05 <= w <= 1: the new pitch is the old plus w times
    /// the change. Full steps (the default) converge within 12 re-alignments on all 60
    /// B-series points of docs/openwater-accuracy.md and at bollard; w = 0.5 takes up to 15
    /// and at bollard still moves the hub lines by 5e-3 rad after 20.
    #[serde(default = "default_wake_relaxation")]
    pub wake_relaxation: f64,
    /// Section lift slope and lift-dependent drag (thin-aerofoil lift by default).
    #[serde(default)]
    pub polar: SectionPolar,
    /// Whether thickness sources are included.
    pub thickness: bool,
    /// Whether the hub is modelled, as the image of the lattice and wake in the hub
    /// cylinder (off: the circulation falls to zero at the root).
    #[serde(default)]
    pub hub_image: bool,
    /// Viscous correction of the lift (the ITTC-57 section drag is always applied).
    #[serde(default)]
    pub viscous: ViscousCorrection,
}

/// Viscous correction of the lift in tier 1.
///
/// [`ViscousCorrection::BoundaryLayer`] is Preston's displacement-surface Kutta condition
/// (Preston 1943, "The calculation of lift taking account of the boundary layer", ARC R&M
/// 2725) applied strip by strip, as van Oossanen (1974, NSMB publ. 457) does for B-series
/// sections:
///
/// 1. the boundary layer on face and back of every strip is marched from the leading-edge
///    stagnation point along the chord with the lattice's own chordwise edge velocity
///    `u_c +- gamma/2` ([`super::boundary_layer`]: Thwaites, Michel, Head), the
///    trailing-edge value held at the last interior control point's (the inviscid
///    finite-angle trailing-edge stagnation is not reached in viscous flow);
/// 2. the displacement body's mean line moves by `Delta f = (delta*_back - delta*_face) / 2`,
///    whose zero-lift angle by thin-aerofoil theory is the strip's shift `Delta alpha_0`
///    (Abbott & von Doenhoff 1959, eq. 4.24): a thicker back layer lifts the trailing edge
///    toward the back, an effective decambering;
/// 3. the shift enters the tangency condition as the transpiration of a uniform mean-line
///    slope `Delta alpha_0`, `n . V = u_c Delta alpha_0` (Lighthill 1958, "On displacement
///    thickness", J. Fluid Mech. 4: `v = d(U delta*)/dx`, here in its integrated,
///    zero-lift form);
/// 4. layer and circulation are iterated to a fixed point, under-relaxed. The shift depends
///    on the loading, so the correction moves the zero-lift angle and lowers the lift slope.
///
/// The point-wise transpiration `d(U delta*)/dx` at every control point was tried first:
/// at the trailing-edge control point (Lan's scheme puts one there) it acts on the discrete
/// Kutta condition and the coupling diverged, so only its zero-lift effect is kept. Strips
/// beyond r/R = 0.95, or whose edge velocity collapses, are left uncorrected
/// ([`StripBoundaryLayer::applied`]). Not modelled: the wake's displacement thickness, the
/// radial cross-flow in the layer, separated flow (Head's layer is held at H = 2.4 past
/// separation, which the back layer reaches near the trailing edge on most strips at model
/// Reynolds numbers, so there the shift is a lower estimate). Measured against the
/// B-series (docs/hydrodynamics.md), the shift at 0.7 R is below 0.1 degree from light to
/// heavy loading (up to 2 degrees at the root at heavy loading), an order of magnitude below
/// the 1.3 degrees by which the lattice's zero-thrust point is off, so the correction is off
/// by default.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum ViscousCorrection {
    /// Inviscid lift.
    #[default]
    None,
    /// Boundary-layer displacement (transpiration) on face and back.
    BoundaryLayer(BoundaryLayerSettings),
}

/// Settings of [`ViscousCorrection::BoundaryLayer`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoundaryLayerSettings {
    /// Laminar-turbulent transition model.
    pub transition: Transition,
    /// Most boundary-layer / circulation passes.
    pub iterations: usize,
    /// Under-relaxation of the transpiration velocity between passes, 0 < w <= 1.
    pub relaxation: f64,
    /// Stop when the largest change of a strip's circulation is below this fraction of the
    /// largest strip circulation.
    pub tolerance: f64,
}

impl Default for BoundaryLayerSettings {
    fn default() -> Self {
        Self {
            transition: Transition::Michel,
            iterations: 12,
            relaxation: 0.6,
            tolerance: 1e-4,
        }
    }
}

/// The boundary layer of one strip at its trailing edge (viscous correction on).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StripBoundaryLayer {
    /// Strip radius r/R.
    pub r_over_r: f64,
    /// Chord Reynolds number W c / nu on the mid-chord relative speed.
    pub reynolds: f64,
    /// Trailing-edge displacement thickness over chord, back.
    pub delta_star_back: f64,
    /// Trailing-edge displacement thickness over chord, face.
    pub delta_star_face: f64,
    /// Transition chord fraction on the back (1 if laminar to the trailing edge).
    pub transition_back: f64,
    /// Transition chord fraction on the face.
    pub transition_face: f64,
    /// Whether the back layer separates before the trailing edge (H reaches 2.4).
    pub separated_back: bool,
    /// Change of the section's zero-lift angle, rad, of the displacement body's mean line
    /// `(delta*_back - delta*_face) / 2` by thin-aerofoil theory (positive: less lift).
    pub zero_lift_shift: f64,
    /// Whether the shift was applied. It is not beyond r/R = 0.95 (tip region), where the
    /// strip's edge velocity falls below a tenth of its mid-chord speed past the
    /// stagnation point, or where the shift exceeds 0.1 rad: the layer is then outside the
    /// attached two-dimensional model.
    pub applied: bool,
}

fn default_wake_relaxation() -> f64 {
    1.0
}

/// Smallest root radius r/R for which the hub image is built.
const MIN_HUB_RATIO: f64 = 0.05;

/// Pitch-angle change (rad) below which the wake re-alignment has converged.
const WAKE_TOLERANCE: f64 = 1e-4;

impl Default for VlmSettings {
    fn default() -> Self {
        Self {
            spanwise: 14,
            chordwise: 8,
            wake_turns: 8.0,
            wake_steps_per_turn: 36,
            wake_iterations: 0,
            wake_relaxation: default_wake_relaxation(),
            polar: SectionPolar::default(),
            thickness: true,
            hub_image: false,
            viscous: ViscousCorrection::None,
        }
    }
}

impl VlmSettings {
    /// Accepted spanwise strip counts.
    pub const SPANWISE: std::ops::RangeInclusive<usize> = 3..=80;
    /// Accepted chordwise element counts.
    pub const CHORDWISE: std::ops::RangeInclusive<usize> = 2..=40;

    /// Tier 1 as calibrated for the Wageningen B-series: the wake aligned to the computed
    /// inflow angle (up to 20 re-alignments) and the section polar [`WAGENINGEN_POLAR`], on the
    /// default 14 x 8 lattice. Use it with blades carrying
    /// [`super::section::WAGENINGEN_CAMBER_EFFECTIVENESS`]; the fit and its out-of-sample test
    /// are in docs/hydrodynamics.md.
    pub fn wageningen() -> Self {
        Self {
            polar: WAGENINGEN_POLAR,
            ..Self::aligned_wake()
        }
    }

    /// The default lattice and sections with the wake aligned to the computed inflow angle
    /// (up to 20 re-alignments) instead of the prescribed (beta + phi) / 2. For thin sections:
    /// on DTMB 4119 (NACA 66 / a = 0.8), with blades carrying the camber effectiveness
    /// [`super::section::WAGENINGEN_CAMBER_EFFECTIVENESS`], KT is within 5 % and 10KQ within
    /// 7 % of the open-water test from J 0.5 to 1.1 (docs/hydrodynamics.md).
    pub fn aligned_wake() -> Self {
        Self {
            wake_iterations: 20,
            ..Self::default()
        }
    }

    /// A coarse lattice of `spanwise` x `chordwise` with the default wake.
    pub fn with_panels(spanwise: usize, chordwise: usize) -> Self {
        Self {
            spanwise,
            chordwise,
            ..Self::default()
        }
    }

    fn validate(&self) -> Result<(), HydroError> {
        let bad = |field, value: usize, limit| HydroError::OutOfRange {
            field,
            value: value as f64,
            limit,
        };
        if !Self::SPANWISE.contains(&self.spanwise) {
            return Err(bad("spanwise", self.spanwise, "3..=80"));
        }
        if !Self::CHORDWISE.contains(&self.chordwise) {
            return Err(bad("chordwise", self.chordwise, "2..=40"));
        }
        if !(6..=360).contains(&self.wake_steps_per_turn) {
            return Err(bad(
                "wake_steps_per_turn",
                self.wake_steps_per_turn,
                "6..=360",
            ));
        }
        if self.wake_iterations > 20 {
            return Err(bad("wake_iterations", self.wake_iterations, "0..=20"));
        }
        super::error::check_range("wake_turns", self.wake_turns, 0.5, 50.0, "0.5..=50")?;
        super::error::check_range(
            "wake_relaxation",
            self.wake_relaxation,
            0.05,
            1.0,
            "0.05..=1",
        )?;
        self.polar.validate()?;
        if let ViscousCorrection::BoundaryLayer(b) = self.viscous {
            if !(1..=100).contains(&b.iterations) {
                return Err(bad("viscous.iterations", b.iterations, "1..=100"));
            }
            super::error::check_range("viscous.relaxation", b.relaxation, 0.01, 1.0, "0.01..=1")?;
            super::error::check_range("viscous.tolerance", b.tolerance, 1e-12, 0.1, "1e-12..=0.1")?;
        }
        Ok(())
    }
}

/// Operating regime of a solved point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Regime {
    /// J = 0: the bollard condition (known KT over-prediction, see module docs).
    Bollard,
    /// Positive thrust at J > 0.
    Propelling,
    /// KT <= 0: past zero thrust; eta is reported as 0.
    Windmilling,
}

/// Tier-1 result at one advance coefficient.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VlmResult {
    /// KT, KQ, eta (inviscid plus ITTC-57 section drag).
    pub point: OpenWaterPoint,
    /// KT and KQ of the inviscid solution alone.
    pub inviscid: OpenWaterPoint,
    /// Regime of the point.
    pub regime: Regime,
    /// Per-strip circulation and loads, hub to tip.
    pub radial: Vec<RadialLoad>,
    /// Face and back pressure on the blade.
    pub pressure: PressureField,
    /// Trailing-edge boundary layer per strip, hub to tip (empty without the viscous
    /// correction).
    #[serde(default)]
    pub boundary_layer: Vec<StripBoundaryLayer>,
    /// Wake re-alignments made (0 with the prescribed pitch).
    #[serde(default)]
    pub wake_iterations: usize,
    /// Largest pitch-angle change (rad) of the last re-alignment: below 1e-4 when the wake
    /// converged, 0 with the prescribed pitch.
    #[serde(default)]
    pub wake_change: f64,
}

/// Solves one open-water point with the vortex-lattice lifting surface.
pub fn solve(
    blade: &BladeDescription,
    cond: &Conditions,
    settings: &VlmSettings,
) -> Result<VlmResult, HydroError> {
    blade.validate()?;
    cond.validate()?;
    settings.validate()?;
    check_operating_point(blade, cond)?;
    check_hub(blade, settings)?;
    let omega = 2.0 * PI * cond.rps;
    let v_a = cond.j * cond.rps * blade.diameter;
    let polar = &settings.polar;
    let mut wake = initial_wake(blade, settings, v_a, omega);
    let mut lattice = build(blade, settings, &wake, v_a, omega)?;
    let viscous = match settings.viscous {
        ViscousCorrection::BoundaryLayer(b) => Some(b),
        ViscousCorrection::None => None,
    };
    let wants_chordwise = |last: bool| last && viscous.is_some();
    let mut system = System::assemble(
        &lattice,
        polar,
        v_a,
        omega,
        wants_chordwise(settings.wake_iterations == 0),
    );
    let mut gamma = system.solve(&system.rhs)?;
    let (mut iterations, mut change) = (0, 0.0_f64);
    for k in 0..settings.wake_iterations {
        let target = wake_pitch_at_boundaries(&lattice, &gamma, v_a, omega, blade.radius());
        let w = settings.wake_relaxation;
        change = 0.0;
        for (tb, t) in wake.tan_beta.iter_mut().zip(&target) {
            let next = *tb + w * (t - *tb);
            change = change.max((next.atan() - tb.atan()).abs());
            *tb = next;
        }
        let last = k + 1 == settings.wake_iterations || change < WAKE_TOLERANCE;
        lattice = build(blade, settings, &wake, v_a, omega)?;
        system = System::assemble(&lattice, polar, v_a, omega, wants_chordwise(last));
        gamma = system.solve(&system.rhs)?;
        iterations = k + 1;
        if last {
            break;
        }
    }
    let mut layers = Vec::new();
    if let Some(b) = viscous {
        (gamma, layers) = viscous_coupling(&lattice, &system, blade, cond, gamma, &b)?;
    }
    let mid_chord = mid_chord_velocities(&lattice, &gamma, v_a, omega);
    let tan_beta_i = inflow_angles(&lattice, &mid_chord, v_a, omega, blade.radius());
    let loads = Loads::compute(
        &lattice,
        blade,
        cond,
        polar,
        &gamma,
        &tan_beta_i,
        &mid_chord,
    )?;
    let pressure = pressure_field(&lattice, blade, &gamma, v_a, omega, cond.density);
    let mut result = loads.into_result(cond, blade, pressure);
    result.boundary_layer = layers;
    result.wake_iterations = iterations;
    result.wake_change = change;
    Ok(result)
}

/// Refuses points where a linear section model is meaningless (deep windmilling).
fn check_operating_point(blade: &BladeDescription, cond: &Conditions) -> Result<(), HydroError> {
    let rv = blade.at(0.7);
    let phi = (rv.pitch_over_d / (0.7 * PI)).atan();
    let beta = (cond.j / (0.7 * PI)).atan();
    let alpha = phi - beta;
    if alpha < (-15.0_f64).to_radians() {
        return Err(HydroError::OutsideModel {
            reason: format!(
                "J = {} gives a geometric angle of attack of {:.1} deg at 0.7 R, below the \
                 -15 deg limit of the linear lifting surface (deep windmilling, face-side \
                 separation)",
                cond.j,
                alpha.to_degrees()
            ),
        });
    }
    Ok(())
}

/// The hub image needs a hub: a blade root at r/R >= [`MIN_HUB_RATIO`].
fn check_hub(blade: &BladeDescription, s: &VlmSettings) -> Result<(), HydroError> {
    let root = super::lattice::boundary_radii(blade, s.spanwise)[0];
    if s.hub_image && root < MIN_HUB_RATIO {
        return Err(HydroError::OutsideModel {
            reason: format!(
                "hub_image with the blade root at r/R = {root}: the hub image needs a hub of \
                 r/R >= {MIN_HUB_RATIO}"
            ),
        });
    }
    Ok(())
}

fn initial_wake(blade: &BladeDescription, s: &VlmSettings, v_a: f64, omega: f64) -> WakeShape {
    let tan_beta = super::lattice::boundary_radii(blade, s.spanwise)
        .into_iter()
        .map(|rho| {
            let r = rho.max(0.05) * blade.radius();
            let phi = (blade.at(rho).pitch_over_d * blade.diameter / (2.0 * PI * r)).atan();
            let beta = v_a.atan2(omega * r);
            (0.5 * (beta + phi)).tan()
        })
        .collect();
    WakeShape {
        tan_beta,
        turns: s.wake_turns,
        steps_per_turn: s.wake_steps_per_turn,
    }
}

/// Builds the lattice and checks its panels (tip panels included).
fn build(
    blade: &BladeDescription,
    s: &VlmSettings,
    wake: &WakeShape,
    v_a: f64,
    omega: f64,
) -> Result<Lattice, HydroError> {
    let lattice = Lattice::new(
        blade,
        s.spanwise,
        s.chordwise,
        wake,
        v_a,
        omega,
        Singularities {
            thickness: s.thickness,
            hub_image: s.hub_image,
        },
    );
    check_panels(&lattice, blade)?;
    Ok(lattice)
}

/// Every control strip needs a real chord and finite geometry: a collapsed tip panel
/// (zero chord at a control radius) makes the tangency equations singular.
fn check_panels(lattice: &Lattice, blade: &BladeDescription) -> Result<(), HydroError> {
    let min_chord = 1e-3 * blade.diameter;
    for (j, &rho) in lattice.rho_c.iter().enumerate() {
        let chord = blade.at(rho).chord_over_d * blade.diameter;
        if chord < min_chord {
            return Err(HydroError::OutsideModel {
                reason: format!(
                    "panel strip {j} at r/R = {rho:.4} has chord {chord:.3e} m, below the \
                     limit 1e-3 D = {min_chord:.3e} m (collapsed tip panel): use fewer \
                     spanwise strips or a blade outline with chord at the tip strip"
                ),
            });
        }
    }
    let finite = |v: &V3| v.iter().all(|x| x.is_finite());
    if !lattice.cps.iter().all(finite) || !lattice.normals.iter().all(finite) {
        return Err(HydroError::Breakdown {
            stage: "lattice",
            reason: "non-finite control point or normal (degenerate panel)".into(),
        });
    }
    Ok(())
}

/// Undisturbed relative inflow in the blade frame, V_A e_x - Omega x p (Omega = -omega e_x).
fn inflow(p: V3, v_a: f64, omega: f64) -> V3 {
    [v_a, -omega * p[2], omega * p[1]]
}

/// The factored tangency system of one lattice: A Gamma = rhs, and (when asked) the
/// chordwise velocity at every control point as an affine function of Gamma,
/// `u_c = u0 + T Gamma`, for the boundary layer.
struct System {
    lu: faer::linalg::solvers::PartialPivLu<f64>,
    rhs: Vec<f64>,
    /// Chordwise velocity at the control points without vortices (inflow and sources).
    u0: Vec<f64>,
    /// Chordwise velocity per unit circulation, row-major (control point, unknown).
    t: Vec<f64>,
}

impl System {
    fn assemble(
        lattice: &Lattice,
        polar: &SectionPolar,
        v_a: f64,
        omega: f64,
        chordwise: bool,
    ) -> Self {
        let nu = lattice.unknowns();
        // A section lift slope a 2 pi: the key blade's own bound vortices, the chordwise
        // (two-dimensional) part of the problem, act as if 1 / a times stronger.
        let key_bound_weight = 1.0 / polar.lift_slope_factor;
        // Unit-circulation velocities at every control point, one row per point, in parallel.
        // Also the velocity without vortices (inflow and sources), v0.
        let mut rows = vec![[0.0; 3]; nu * nu];
        let mut v0s = vec![[0.0; 3]; nu];
        rows.par_chunks_mut(nu)
            .zip(v0s.par_iter_mut())
            .zip(&lattice.cps)
            .for_each_init(
                || Work::new(lattice),
                |work, ((row, v0), &p)| {
                    lattice.unit_velocities(p, key_bound_weight, &mut work.lines, row);
                    *v0 = add(inflow(p, v_a, omega), lattice.source_velocity(p));
                },
            );
        let mut a = Mat::<f64>::zeros(nu, nu);
        let mut rhs = vec![0.0; nu];
        let (mut u0, mut t) = (Vec::new(), Vec::new());
        if chordwise {
            u0.reserve(nu);
            t.reserve(nu * nu);
        }
        for (r, (&v0, &n)) in v0s.iter().zip(&lattice.normals).enumerate() {
            let row = &rows[r * nu..(r + 1) * nu];
            for (c, v) in row.iter().enumerate() {
                a[(r, c)] = dot(*v, n);
            }
            rhs[r] = -dot(v0, n);
            if chordwise {
                let e_c = chord_direction(lattice, r / lattice.n, r % lattice.n);
                u0.push(dot(v0, e_c));
                t.extend(row.iter().map(|v| dot(*v, e_c)));
            }
        }
        Self {
            lu: a.partial_piv_lu(),
            rhs,
            u0,
            t,
        }
    }

    fn solve(&self, rhs: &[f64]) -> Result<Vec<f64>, HydroError> {
        let b = Mat::<f64>::from_fn(rhs.len(), 1, |i, _| rhs[i]);
        let x = self.lu.solve(&b);
        let gamma: Vec<f64> = (0..rhs.len()).map(|i| x[(i, 0)]).collect();
        if gamma.iter().any(|g| !g.is_finite()) {
            return Err(HydroError::Breakdown {
                stage: "circulation solve",
                reason: "singular influence matrix (non-finite circulation)".into(),
            });
        }
        Ok(gamma)
    }

    /// Chordwise velocity at every control point for circulation `gamma`.
    fn chordwise_velocity(&self, gamma: &[f64]) -> Vec<f64> {
        let nu = gamma.len();
        (0..nu)
            .map(|r| {
                self.u0[r]
                    + self.t[r * nu..(r + 1) * nu]
                        .iter()
                        .zip(gamma)
                        .map(|(a, g)| a * g)
                        .sum::<f64>()
            })
            .collect()
    }
}

/// Work buffers of the velocity evaluation, allocated once per thread of a sweep over points.
struct Work {
    lines: Vec<V3>,
    row: Vec<V3>,
}

impl Work {
    fn new(lattice: &Lattice) -> Self {
        Self {
            lines: vec![[0.0; 3]; (lattice.m + 1) * lattice.n],
            row: vec![[0.0; 3]; lattice.unknowns()],
        }
    }
}

/// Total velocity at `p`: inflow, thickness sources and all vortices.
fn velocity_at(
    lattice: &Lattice,
    gamma: &[f64],
    p: V3,
    v_a: f64,
    omega: f64,
    skip_key_bound: bool,
    work: &mut Work,
) -> V3 {
    let key_bound_weight = if skip_key_bound { 0.0 } else { 1.0 };
    lattice.unit_velocities(p, key_bound_weight, &mut work.lines, &mut work.row);
    let induced = work
        .row
        .iter()
        .zip(gamma)
        .fold([0.0; 3], |acc, (v, &g)| add(acc, scale(*v, g)));
    add(
        add(inflow(p, v_a, omega), induced),
        lattice.source_velocity(p),
    )
}

/// [`velocity_at`] at every point of `points`, in parallel (one work buffer per thread).
fn velocities_at(
    lattice: &Lattice,
    gamma: &[f64],
    points: &[V3],
    v_a: f64,
    omega: f64,
    skip_key_bound: bool,
) -> Vec<V3> {
    points
        .par_iter()
        .map_init(
            || Work::new(lattice),
            |work, &p| velocity_at(lattice, gamma, p, v_a, omega, skip_key_bound, work),
        )
        .collect()
}

/// tan(beta_i) per strip from the velocities at the mid-chords ([`mid_chord_velocities`]).
fn inflow_angles(
    lattice: &Lattice,
    mid_chord: &[V3],
    v_a: f64,
    omega: f64,
    radius: f64,
) -> Vec<f64> {
    induced_at_mid_chords(lattice, mid_chord, v_a, omega, radius)
        .into_iter()
        .map(|(r, u_a, u_t)| tan_inflow_angle(v_a, omega, r, u_a, u_t))
        .collect()
}

/// tan(beta_i) at the strip boundaries, where the wake lines leave: the strips' induced
/// velocities (u_a, u_t) interpolated to each boundary radius r (held beyond the outer strips),
/// tan(beta_i) = (V_A + u_a) / (omega r - u_t) there.
fn wake_pitch_at_boundaries(
    lattice: &Lattice,
    gamma: &[f64],
    v_a: f64,
    omega: f64,
    radius: f64,
) -> Vec<f64> {
    let mid_chord = mid_chord_velocities(lattice, gamma, v_a, omega);
    let (ua, ut): (Vec<f64>, Vec<f64>) =
        induced_at_mid_chords(lattice, &mid_chord, v_a, omega, radius)
            .into_iter()
            .map(|(_, u_a, u_t)| (u_a, u_t))
            .unzip();
    let (ua, ut) = (at_boundaries(lattice, &ua), at_boundaries(lattice, &ut));
    lattice
        .rho_b
        .iter()
        .zip(ua.iter().zip(&ut))
        .map(|(&rho, (&a, &t))| tan_inflow_angle(v_a, omega, rho * radius, a, t))
        .collect()
}

/// Velocity at every strip's mid-chord point from everything but the key blade's bound
/// vortices: the lifting-line inflow of the strip.
fn mid_chord_velocities(lattice: &Lattice, gamma: &[f64], v_a: f64, omega: f64) -> Vec<V3> {
    let points: Vec<V3> = (0..lattice.m)
        .map(|j| mid_chord_point(lattice, j))
        .collect();
    velocities_at(lattice, gamma, &points, v_a, omega, true)
}

/// Per strip: the radius of its mid-chord point and the lifting-line induced velocities
/// there, from its [`mid_chord_velocities`] (u_a downstream, u_t with the rotation).
fn induced_at_mid_chords(
    lattice: &Lattice,
    mid_chord: &[V3],
    v_a: f64,
    omega: f64,
    radius: f64,
) -> Vec<(f64, f64, f64)> {
    mid_chord
        .iter()
        .enumerate()
        .map(|(j, &v)| {
            let p = mid_chord_point(lattice, j);
            let r = (p[1] * p[1] + p[2] * p[2]).sqrt().max(1e-6 * radius);
            let e_theta = [0.0, p[2] / r, -p[1] / r];
            // The relative tangential speed toward the blade, -v . e_theta, is omega r - u_t.
            (r, v[0] - v_a, omega * r + dot(v, e_theta))
        })
        .collect()
}

/// tan(beta_i) = (V_A + u_a) / (omega r - u_t), kept positive.
fn tan_inflow_angle(v_a: f64, omega: f64, r: f64, u_a: f64, u_t: f64) -> f64 {
    ((v_a + u_a) / (omega * r - u_t).max(1e-9 * omega * r)).max(1e-6)
}

/// Mid-chord point of strip j, on the mean surface (between the two middle control points).
fn mid_chord_point(lattice: &Lattice, j: usize) -> V3 {
    let n = lattice.n;
    let k = lattice.s_c.partition_point(|&s| s < 0.5).min(n - 1);
    lattice.cps[j * n + k]
}

/// Linear interpolation of strip values to the strip boundaries (held at the ends).
fn at_boundaries(lattice: &Lattice, strip_values: &[f64]) -> Vec<f64> {
    lattice
        .rho_b
        .iter()
        .map(|&rho| super::blade::interp(&lattice.rho_c, strip_values, rho))
        .collect()
}

/// Integrated and per-strip forces.
struct Loads {
    inviscid: [f64; 2],
    total: [f64; 2],
    radial: Vec<RadialLoad>,
}

impl Loads {
    fn compute(
        lattice: &Lattice,
        blade: &BladeDescription,
        cond: &Conditions,
        polar: &SectionPolar,
        gamma: &[f64],
        tan_beta_i: &[f64],
        mid_chord: &[V3],
    ) -> Result<Self, HydroError> {
        let omega = 2.0 * PI * cond.rps;
        let v_a = cond.j * cond.rps * blade.diameter;
        let (m, n) = (lattice.m, lattice.n);
        let mut strip_inv = vec![[0.0_f64; 2]; m];
        let mut add_force = |strip: usize, p: V3, f: V3| {
            // Thrust is -F_x; torque about +x opposing the rotation is (p x F)_x.
            strip_inv[strip][0] += -f[0];
            strip_inv[strip][1] += p[1] * f[2] - p[2] * f[1];
        };
        let midpoint = |(a, b): (V3, V3)| scale(add(a, b), 0.5);
        // Bound segments, strip by strip: the velocities first (in parallel), then the forces.
        let bound: Vec<(V3, V3)> = (0..m)
            .flat_map(|j| (0..n).map(move |i| lattice.bound(i, j)))
            .collect();
        let mids: Vec<V3> = bound.iter().copied().map(midpoint).collect();
        let velocities = velocities_at(lattice, gamma, &mids, v_a, omega, false);
        for (k, ((a, b), v)) in bound.iter().zip(&velocities).enumerate() {
            let f = scale(cross(*v, sub(*b, *a)), cond.density * gamma[k]);
            add_force(k / n, mids[k], f);
        }
        // Trailing legs on the blade: half of each leg's force to each neighbouring strip.
        // With the hub image the root leg lies on its own image: no vortex is left.
        let legs: Vec<(usize, f64, (V3, V3))> = (0..=m)
            .flat_map(|k| (0..n).map(move |mi| (k, mi)))
            .map(|(k, mi)| {
                let ends = (lattice.lines[k][mi], lattice.lines[k][mi + 1]);
                (k, lattice.leg_circulation(gamma, k, mi), ends)
            })
            .filter(|&(k, g, _)| g != 0.0 && (k != 0 || lattice.image_lines.is_empty()))
            .collect();
        let mids: Vec<V3> = legs.iter().map(|&(_, _, ends)| midpoint(ends)).collect();
        let velocities = velocities_at(lattice, gamma, &mids, v_a, omega, false);
        for ((&(k, g, (a, b)), &mid), v) in legs.iter().zip(&mids).zip(&velocities) {
            let f = scale(cross(*v, sub(b, a)), cond.density * g);
            let half = scale(f, if k == 0 || k == m { 1.0 } else { 0.5 });
            if k > 0 {
                add_force(k - 1, mid, half);
            }
            if k < m {
                add_force(k, mid, half);
            }
        }
        let radius = blade.radius();
        let mut radial = Vec::with_capacity(m);
        let (mut inv, mut tot) = ([0.0; 2], [0.0; 2]);
        for j in 0..m {
            let dr = (lattice.rho_b[j + 1] - lattice.rho_b[j]) * radius;
            let drag = strip_drag(lattice, blade, cond, polar, gamma, j, mid_chord[j]);
            let strip_total = [strip_inv[j][0] + drag[0], strip_inv[j][1] + drag[1]];
            for c in 0..2 {
                inv[c] += strip_inv[j][c];
                tot[c] += strip_total[c];
            }
            let circulation: f64 = gamma[j * n..(j + 1) * n].iter().sum();
            radial.push(RadialLoad {
                r_over_r: lattice.rho_c[j],
                circulation,
                thrust_per_length: blade.blades as f64 * strip_total[0] / dr,
                torque_per_length: blade.blades as f64 * strip_total[1] / dr,
                beta_i: tan_beta_i[j].atan(),
            });
        }
        let z = blade.blades as f64;
        if !(tot.iter().chain(&inv)).all(|x| x.is_finite()) {
            return Err(HydroError::Breakdown {
                stage: "forces",
                reason: "non-finite force".into(),
            });
        }
        Ok(Self {
            inviscid: [z * inv[0], z * inv[1]],
            total: [z * tot[0], z * tot[1]],
            radial,
        })
    }

    fn into_result(
        self,
        cond: &Conditions,
        blade: &BladeDescription,
        pressure: PressureField,
    ) -> VlmResult {
        let (n, d) = (cond.rps, blade.diameter);
        let kt_of = |t: f64| t / (cond.density * n * n * d.powi(4));
        let kq_of = |q: f64| q / (cond.density * n * n * d.powi(5));
        let mut point = OpenWaterPoint::new(cond.j, kt_of(self.total[0]), kq_of(self.total[1]));
        let inviscid =
            OpenWaterPoint::new(cond.j, kt_of(self.inviscid[0]), kq_of(self.inviscid[1]));
        let regime = if point.kt <= 0.0 {
            point.eta = 0.0;
            Regime::Windmilling
        } else if cond.j == 0.0 {
            Regime::Bollard
        } else {
            Regime::Propelling
        };
        VlmResult {
            point,
            inviscid,
            regime,
            radial: self.radial,
            pressure,
            boundary_layer: Vec::new(),
            wake_iterations: 0,
            wake_change: 0.0,
        }
    }
}

/// Section drag force of strip j (thrust, torque contributions of the key blade), from the
/// velocity `v` at its mid-chord point without the key blade's bound vortices.
fn strip_drag(
    lattice: &Lattice,
    blade: &BladeDescription,
    cond: &Conditions,
    polar: &SectionPolar,
    gamma: &[f64],
    j: usize,
    v: V3,
) -> [f64; 2] {
    let p = mid_chord_point(lattice, j);
    let rv = blade.at(lattice.rho_c[j]);
    let chord = rv.chord_over_d * blade.diameter;
    let w = norm(v);
    let circulation: f64 = gamma[j * lattice.n..(j + 1) * lattice.n].iter().sum();
    let cl = 2.0 * circulation / (w * chord);
    let camber: Vec<f64> = blade
        .chord_fractions
        .iter()
        .map(|&s| blade.shape_at(lattice.rho_c[j], s).0)
        .collect();
    let alpha_0 = zero_lift_angle(&blade.chord_fractions, &camber);
    let cd = polar.drag(w * chord / cond.viscosity, rv.max_thickness, cl, alpha_0);
    let dr = (lattice.rho_b[j + 1] - lattice.rho_b[j]) * blade.radius();
    let f = scale(v, 0.5 * cond.density * w * chord * cd * dr);
    [-f[0], p[1] * f[2] - p[2] * f[1]]
}

/// Face and back pressure from the vortex-sheet strength, at the control points and at the
/// leading-edge stations ahead of them ([`leading_edge::stations_before`]), every surface
/// speed corrected by Lighthill's factor for the section's nose radius
/// ([`leading_edge`]; [`BladeDescription::leading_edge_radius_over_chord`]). Ahead of the
/// first control point the mean velocity is held at its value there; the sheet's
/// singular part is carried by `h = gamma sqrt(s)` ([`StripSheet`]).
fn pressure_field(
    lattice: &Lattice,
    blade: &BladeDescription,
    gamma: &[f64],
    v_a: f64,
    omega: f64,
    density: f64,
) -> PressureField {
    let (m, n) = (lattice.m, lattice.n);
    let velocities = velocities_at(lattice, gamma, &lattice.cps, v_a, omega, false);
    // (chord fraction, control point whose mean velocity it takes)
    let stations: Vec<(f64, usize)> = leading_edge::stations_before(lattice.s_c[0])
        .into_iter()
        .map(|s| (s, 0))
        .chain(lattice.s_c.iter().enumerate().map(|(i, &s)| (s, i)))
        .collect();
    let mut face = Vec::with_capacity(m * stations.len());
    let mut back = Vec::with_capacity(m * stations.len());
    for j in 0..m {
        let chord = panel_chord(lattice, blade, j);
        let nose = blade.leading_edge_radius_over_chord(lattice.rho_c[j]) * chord;
        let sheet = StripSheet::new(lattice, chord, &gamma[j * n..(j + 1) * n]);
        let e_s = edge_direction(lattice, j);
        for &(s, i) in &stations {
            let p = lattice.cps[j * n + i];
            let r2 = p[1] * p[1] + p[2] * p[2];
            let p_ref = v_a * v_a + omega * omega * r2;
            let factor = leading_edge::lighthill_factor(s * chord, nose);
            let gamma_factor = leading_edge::sheet_times_factor(sheet.h_at(s), s, chord, nose);
            let (qb2, qf2) = leading_edge::side_speeds2(
                velocities[j * n + i],
                chord_direction(lattice, j, i),
                e_s,
                factor,
                gamma_factor,
            );
            back.push(0.5 * density * (p_ref - qb2));
            face.push(0.5 * density * (p_ref - qf2));
        }
    }
    PressureField {
        r_over_r: lattice.rho_c.clone(),
        chord_fractions: stations.iter().map(|&(s, _)| s).collect(),
        face,
        back,
    }
}

/// Unit vector along strip j's leading edge: from its inner to its outer boundary line's
/// first vortex point.
fn edge_direction(lattice: &Lattice, j: usize) -> V3 {
    let d = sub(lattice.lines[j + 1][0], lattice.lines[j][0]);
    scale(d, 1.0 / norm(d))
}

/// Chord of strip j's panels, m: the mean of its two edges' chords, as its control points
/// are the means of its two edges' points.
fn panel_chord(lattice: &Lattice, blade: &BladeDescription, j: usize) -> f64 {
    0.5 * (blade.at(lattice.rho_b[j]).chord_over_d + blade.at(lattice.rho_b[j + 1]).chord_over_d)
        * blade.diameter
}

/// One strip's chordwise vortex-sheet strength (m/s) as `gamma(s) = h(s) / sqrt(s)`, with
/// `h` smooth at the leading edge (thin-aerofoil theory: `2 U A0 + O(s)` there). At the
/// vortex points `gamma_i = Gamma_i / (c ds_i)`; the Kutta condition closes it with
/// `gamma = 0` at the trailing edge; `h` is linear between. Over the vortices within
/// [`NOSE_FIT`] of the edge (at least the first two) `h` is the least-squares line through
/// them, extended to the edge: on fine lattices the first element, far shorter than its
/// strip is wide, carries a ripple (B-series-like surrogate at 0.82 R, bollard, 24 elements:
/// h 0.50 / 0.35 / 0.39 / 0.42 at the first four vortices) that extrapolated from the first
/// two vortices alone would set the nose's suction.
struct StripSheet {
    /// Chord fractions of the vortices, then 1.
    s: Vec<f64>,
    /// `h` there.
    h: Vec<f64>,
}

/// Chord fraction from the leading edge within which the sheet's `h` is fitted by a line
/// ([`StripSheet`]).
const NOSE_FIT: f64 = 0.1;

/// Intercept and slope of the least-squares line through (x, y); `None` for fewer than two
/// distinct abscissae.
fn least_squares_line(x: &[f64], y: &[f64]) -> Option<(f64, f64)> {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let sxx: f64 = x.iter().map(|v| (v - mx) * (v - mx)).sum();
    let sxy: f64 = x.iter().zip(y).map(|(u, v)| (u - mx) * (v - my)).sum();
    (x.len() >= 2 && sxx > 0.0).then(|| (my - sxy / sxx * mx, sxy / sxx))
}

impl StripSheet {
    fn new(lattice: &Lattice, chord: f64, strip_gamma: &[f64]) -> Self {
        let mut s = lattice.s_v.clone();
        let mut h: Vec<f64> = (0..lattice.n)
            .map(|i| {
                let s0 = if i == 0 { 0.0 } else { lattice.s_c[i - 1] };
                strip_gamma[i] / (chord * (lattice.s_c[i] - s0)) * s[i].sqrt()
            })
            .collect();
        let fitted = s
            .iter()
            .filter(|&&v| v <= NOSE_FIT)
            .count()
            .max(2)
            .min(s.len());
        if let Some((a, b)) = least_squares_line(&s[..fitted], &h[..fitted]) {
            for k in 0..fitted {
                h[k] = a + b * s[k];
            }
        }
        s.push(1.0);
        h.push(0.0);
        Self { s, h }
    }

    /// `h` at chord fraction `s`.
    fn h_at(&self, s: f64) -> f64 {
        if s < self.s[0] && self.s.len() > 1 {
            // On the fitted line (or, with one vortex, the line to the Kutta point).
            let w = (s - self.s[0]) / (self.s[1] - self.s[0]);
            return self.h[0] + w * (self.h[1] - self.h[0]);
        }
        super::blade::interp(&self.s, &self.h, s)
    }

    /// The sheet's strength at chord fractions `fractions` (all past the edge).
    fn at(&self, fractions: &[f64]) -> Vec<f64> {
        fractions.iter().map(|&s| self.h_at(s) / s.sqrt()).collect()
    }
}

/// Lowest edge velocity, as a fraction of the strip's mid-chord speed, passed to the layer:
/// below it (near a linear-theory stagnation point off the leading edge) Thwaites' and
/// Head's thicknesses, which scale with negative powers of U, lose meaning.
const EDGE_VELOCITY_FLOOR: f64 = 0.1;
/// Largest zero-lift shift (rad) the correction applies to a strip; beyond it the strip's
/// layer is far outside the attached-flow model (seen only at the tip strip) and the strip
/// is left uncorrected.
const MAX_ZERO_LIFT_SHIFT: f64 = 0.1;

/// Strips beyond this r/R are left uncorrected: there the chord closes and the tip vortex's
/// radial cross-flow dominates, outside a two-dimensional strip boundary layer (the lattice's
/// tip-strip edge velocities give trailing-edge displacement thicknesses of 2 to 7 % of the
/// chord and zero-lift shifts of +-5 degrees, an order of magnitude beyond the inner strips).
const MAX_CORRECTED_RADIUS: f64 = 0.95;

/// Fine chordwise stations of the boundary layer per lattice chord element.
const BL_REFINE: usize = 12;

/// Iterates boundary layer and circulation to a fixed point (see [`ViscousCorrection`]).
fn viscous_coupling(
    lattice: &Lattice,
    system: &System,
    blade: &BladeDescription,
    cond: &Conditions,
    mut gamma: Vec<f64>,
    settings: &BoundaryLayerSettings,
) -> Result<(Vec<f64>, Vec<StripBoundaryLayer>), HydroError> {
    let (m, n) = (lattice.m, lattice.n);
    let nu = lattice.unknowns();
    let mut w = vec![0.0; nu];
    let mut layers = Vec::new();
    let strip_sum = |g: &[f64]| -> Vec<f64> { g.chunks(n).map(|c| c.iter().sum()).collect() };
    for _ in 0..settings.iterations {
        let (target, strips) = transpiration(lattice, system, blade, cond, &gamma, settings)?;
        layers = strips;
        for (wi, ti) in w.iter_mut().zip(&target) {
            *wi += settings.relaxation * (ti - *wi);
        }
        let rhs: Vec<f64> = system.rhs.iter().zip(&w).map(|(r, q)| r + q).collect();
        let next = system.solve(&rhs)?;
        let (old, new) = (strip_sum(&gamma), strip_sum(&next));
        let scale_g = new.iter().fold(0.0_f64, |a, g| a.max(g.abs())).max(1e-30);
        let change = old
            .iter()
            .zip(&new)
            .fold(0.0_f64, |a, (p, q)| a.max((p - q).abs()));
        gamma = next;
        if change <= settings.tolerance * scale_g {
            break;
        }
    }
    debug_assert_eq!(layers.len(), m);
    Ok((gamma, layers))
}

/// The transpiration velocity at every control point for the current circulation, and the
/// trailing-edge layer of every strip.
fn transpiration(
    lattice: &Lattice,
    system: &System,
    blade: &BladeDescription,
    cond: &Conditions,
    gamma: &[f64],
    settings: &BoundaryLayerSettings,
) -> Result<(Vec<f64>, Vec<StripBoundaryLayer>), HydroError> {
    let (m, n) = (lattice.m, lattice.n);
    let u_c = system.chordwise_velocity(gamma);
    let mut w = vec![0.0; m * n];
    let mut strips = Vec::with_capacity(m);
    for j in 0..m {
        let chord = panel_chord(lattice, blade, j);
        let sheet = StripSheet::new(lattice, chord, &gamma[j * n..(j + 1) * n]).at(&lattice.s_c);
        let u = &u_c[j * n..(j + 1) * n];
        // Edge velocities; the trailing-edge value is held at the last interior control
        // point's: the finite-angle trailing edge is an inviscid stagnation point (linear
        // theory: a logarithmic deceleration) that the viscous flow, leaving the edge with a
        // finite speed, does not reach (Preston 1943).
        let mut back: Vec<f64> = (0..n).map(|i| u[i] + 0.5 * sheet[i]).collect();
        let mut face: Vec<f64> = (0..n).map(|i| u[i] - 0.5 * sheet[i]).collect();
        back[n - 1] = back[n - 2];
        face[n - 1] = face[n - 2];
        let speed = u[n / 2].abs().max(1e-9);
        let b = side_layer(&back, chord, speed, cond.viscosity, settings.transition)?;
        let f = side_layer(&face, chord, speed, cond.viscosity, settings.transition)?;
        let dz: Vec<f64> = b
            .delta_star
            .iter()
            .zip(&f.delta_star)
            .map(|(p, q)| 0.5 * (p - q) / chord)
            .collect();
        let s_fine = fine_chord_fractions(n);
        let raw = super::section::zero_lift_angle(&s_fine, &dz);
        let applied = !(b.clamped || f.clamped)
            && raw.abs() <= MAX_ZERO_LIFT_SHIFT
            && lattice.rho_c[j] <= MAX_CORRECTED_RADIUS;
        let shift = if applied { raw } else { 0.0 };
        // A zero-lift shift is a uniform mean-line slope of the same size (thin-aerofoil
        // theory), i.e. the transpiration w = U_c d(Delta f)/dx = U_c Delta alpha_0.
        for i in 0..n {
            w[j * n + i] = u[i] * shift;
        }
        strips.push(StripBoundaryLayer {
            r_over_r: lattice.rho_c[j],
            reynolds: speed * chord / cond.viscosity,
            delta_star_back: b.delta_star[b.delta_star.len() - 1] / chord,
            delta_star_face: f.delta_star[f.delta_star.len() - 1] / chord,
            transition_back: b.transition,
            transition_face: f.transition,
            separated_back: b.separated,
            zero_lift_shift: raw,
            applied,
        });
    }
    Ok((w, strips))
}

/// Chord fractions of the fine boundary-layer grid, uniform in t, s = (1 - cos t) / 2; the
/// lattice's control points s_c[i] = (1 - cos((i + 1) pi / N)) / 2 are every BL_REFINE-th.
fn fine_chord_fractions(n: usize) -> Vec<f64> {
    let k = n * BL_REFINE;
    (0..=k)
        .map(|i| 0.5 * (1.0 - (PI * i as f64 / k as f64).cos()))
        .collect()
}

/// One side's layer on the fine grid.
struct SideLayer {
    /// Whether the edge velocity fell below the floor past the stagnation point.
    clamped: bool,
    /// delta* on the fine grid, m.
    delta_star: Vec<f64>,
    /// Transition chord fraction (1 if none).
    transition: f64,
    /// Turbulent separation before the trailing edge.
    separated: bool,
}

/// Marches one side. `u_ctrl` is the edge velocity at the lattice control points; the
/// leading edge is a stagnation point (U = 0), the edge velocity is linear in t between, and
/// where the linear theory puts the stagnation point behind the leading edge (U <= 0) the
/// layer starts at the last such station.
fn side_layer(
    u_ctrl: &[f64],
    chord: f64,
    speed: f64,
    nu: f64,
    transition: Transition,
) -> Result<SideLayer, HydroError> {
    let n = u_ctrl.len();
    let s = fine_chord_fractions(n);
    let k = s.len() - 1;
    let floor = EDGE_VELOCITY_FLOOR * speed;
    let u_fine: Vec<f64> = (0..=k)
        .map(|i| {
            let t = i as f64 / BL_REFINE as f64; // in control-point units, 0 = LE
            let c = (t.floor() as usize).min(n - 1);
            let w = t - c as f64;
            let u0 = if c == 0 { 0.0 } else { u_ctrl[c - 1] };
            u0 + w * (u_ctrl[c] - u0)
        })
        .collect();
    let start = u_fine
        .iter()
        .rposition(|&v| v <= 0.0)
        .unwrap_or(0)
        .min(k - 1);
    let x: Vec<f64> = s[start..].iter().map(|&v| (v - s[start]) * chord).collect();
    // Control points past the stagnation point whose edge velocity is below the floor
    // (the ramp from U = 0 at the stagnation point is not counted).
    let clamped = (1..=n).any(|c| c * BL_REFINE > start + BL_REFINE && u_ctrl[c - 1] < floor);
    let mut ue: Vec<f64> = u_fine[start..].iter().map(|&v| v.max(floor)).collect();
    ue[0] = 0.0;
    let layer = boundary_layer::march(&x, &ue, nu, transition)?;
    let mut delta_star = vec![0.0; start];
    delta_star.extend(layer.iter().map(|st| st.delta_star));
    let transition = layer
        .iter()
        .position(|st| st.turbulent)
        .map_or(1.0, |i| s[start + i]);
    let separated = layer.iter().any(|st| st.separated);
    Ok(SideLayer {
        clamped,
        delta_star,
        transition,
        separated,
    })
}

/// Unit chordwise direction (leading to trailing edge) at control point (i, j).
fn chord_direction(lattice: &Lattice, j: usize, i: usize) -> V3 {
    let n = lattice.n;
    let (a, b) = if i == 0 {
        (lattice.cps[j * n], lattice.cps[j * n + 1])
    } else {
        (lattice.cps[j * n + i - 1], lattice.cps[j * n + i])
    };
    let d = sub(b, a);
    scale(d, 1.0 / norm(d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use propeller_geom::Propeller;

    /// Radial velocity on the hub cylinder (rms over points from 0.2 R ahead of the blade to
    /// 1 R behind it, all around), over omega r_h.
    fn hub_radial_velocity(hub_image: bool) -> f64 {
        let prop = Propeller::wageningen_b(4, 0.55, 1.0, 0.25).unwrap();
        let blade = BladeDescription::from_propeller(&prop).unwrap();
        let s = VlmSettings {
            spanwise: 10,
            chordwise: 6,
            thickness: false,
            hub_image,
            ..VlmSettings::default()
        };
        let (n, j) = (10.0, 0.5);
        let (omega, v_a) = (2.0 * PI * n, j * n * blade.diameter);
        let wake = initial_wake(&blade, &s, v_a, omega);
        let lattice = build(&blade, &s, &wake, v_a, omega).unwrap();
        let system = System::assemble(&lattice, &s.polar, v_a, omega, false);
        let gamma = system.solve(&system.rhs).unwrap();
        let r_h = lattice.rho_b[0] * blade.radius();
        let mut work = Work::new(&lattice);
        let (mut sum, mut count) = (0.0, 0);
        for ix in 0..=12 {
            let x = blade.radius() * (-0.2 + 1.2 * ix as f64 / 12.0);
            for it in 0..36 {
                let theta = 2.0 * PI * (it as f64 + 0.5) / 36.0;
                let p = [x, r_h * theta.sin(), r_h * theta.cos()];
                let v = velocity_at(&lattice, &gamma, p, v_a, omega, false, &mut work);
                let v_r = (v[1] * p[1] + v[2] * p[2]) / r_h;
                sum += v_r * v_r;
                count += 1;
            }
        }
        (sum / count as f64).sqrt() / (omega * r_h)
    }

    #[test]
    fn the_hub_image_makes_the_hub_nearly_a_stream_surface() {
        let (without, with) = (hub_radial_velocity(false), hub_radial_velocity(true));
        eprintln!("rms radial velocity on the hub / omega r_h: {without:.4} -> {with:.4}");
        // Without it the root trailing vortex lies on the hub itself (measured 2.07); with
        // it what is left comes from the helical and bound segments, whose inversion is not
        // an exact image (measured 0.026, about 3 % of the advance speed).
        assert!(with < 0.05 && with < 0.05 * without, "{without} -> {with}");
    }
}
