//! Stage 3: the crushed-ice flow at one advance coefficient (seed sections 3.1 and 4.2–4.3).
//!
//! The scene, as the seed sets it up: the propeller turns at n in a uniform inflow V_A = J n D
//! (bollard: V_A = 0); after an open-water run-in, ice spheres are released from a lattice one
//! diameter upstream over the UR I3 load-case-2 patch (0.9–1.0 R, the whole chord); the flow
//! carries them to the blades, some hit, and the blades' loads are recorded.
//!
//! The models: the finite-volume flow of `cfd-core` with its actuator-line rotor, calibrated
//! to tier 1 (the fluid sees the blades as body forces); `dem-hertz` spheres and the whole
//! propeller as a rotating rigid triangle mesh (the ice sees the blades as walls); the
//! `fsi-coupling` driver between them (drag, pressure gradient, virtual mass, void fraction,
//! sub-cycling).
//!
//! What comes out, per J: mean KT, KQ and eta over the run-in (open water) and over the
//! interaction window (ice) with the eta drop (seed Table 7); time histories of thrust and
//! torque (Figs. 9–11, 17); the impact map (Fig. 16 and the conclusion: pressure side near
//! the leading edge); the per-strip load ratio ice/open water and the contact pressure on
//! the blade at the run's most loaded instants, of which the superposition (workflow step
//! 4) applies the one of the largest stress.

use crate::blade::BladeFem;
use crate::results::IceFlowPoint;
use propeller_geom::BoundaryTag;
use serde::Serialize;

/// One sample of the time histories.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct HistorySample {
    /// Time, s.
    pub time: f64,
    /// Thrust on the propeller (hydrodynamic + contact), N, positive ahead.
    pub thrust: f64,
    /// Torque absorbed by the propeller (hydrodynamic + contact), N m.
    pub torque: f64,
    /// Contact part of the thrust, N.
    pub contact_thrust: f64,
    /// Contact part of the torque, N m.
    pub contact_torque: f64,
    /// Particles in the domain.
    pub particles: usize,
}

/// Contact pressure on one blade-surface triangle at the critical instant, in blade-0
/// coordinates (every blade is blade 0 turned by 2 pi k / Z).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ContactSample {
    /// Surface.
    pub tag: BoundaryTag,
    /// r/R of the triangle.
    pub r_over_r: f64,
    /// Chord fraction from the LE.
    pub chord_fraction: f64,
    /// Normal contact pressure, Pa, positive into the blade.
    pub pressure: f64,
    /// Normal contact force on the triangle, N, positive into the blade.
    pub force: f64,
    /// Centroid of the triangle in blade-0 coordinates, m.
    pub position: [f64; 3],
}

/// An impact in blade coordinates.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ImpactSample {
    /// Time, s.
    pub time: f64,
    /// Surface hit.
    pub tag: BoundaryTag,
    /// r/R.
    pub r_over_r: f64,
    /// Chord fraction from the LE.
    pub chord_fraction: f64,
    /// Normal approach speed, m/s.
    pub normal_speed: f64,
}

/// The outcome of one ice-flow run.
#[derive(Debug, Clone, Serialize)]
pub struct IceFlowOutcome {
    /// The Table 7 row.
    pub point: IceFlowPoint,
    /// Which run of the point this is.
    pub realisation: Realisation,
    /// The release's delay against the point's first run, s.
    pub release_delay_s: f64,
    /// Strip centres r/R of the rotor's force points.
    pub strip_r_over_r: Vec<f64>,
    /// The candidate critical instants: the most loaded instants of the run, one per impact
    /// event, most loaded first (without contact, the one instant of the largest blade
    /// thrust in ice). Never empty.
    pub instants: Vec<CriticalInstant>,
    /// Index in `instants` of the critical instant the superposition loads the blade at:
    /// 0 (the most loaded) until the strength stage picks the one of the largest stress.
    pub critical: usize,
    /// The full-field peak von Mises stress of each of `instants`, MPa, or with
    /// `fem.edge_submodel_every_candidate` the larger of that and its edge window's: empty
    /// until the strength stage solves them.
    pub candidate_stresses_mpa: Vec<f64>,
    /// The same with the load averaged over `fem.strips` strips (the seed's strip method),
    /// MPa: empty until the strength stage solves them.
    pub candidate_strip_stresses_mpa: Vec<f64>,
    /// Impacts.
    pub impacts: Vec<ImpactSample>,
    /// Thrust and torque histories.
    pub history: Vec<HistorySample>,
    /// Per coupling step (as `history`), the thrust of each actuator-line strip of blade
    /// 0, N, hub to tip at `strip_r_over_r`.
    pub strip_history: Vec<Vec<f64>>,
    /// The open-water reference window of the run, s: after the run-in, before the ice.
    pub open_water_window: [f64; 2],
    /// Cost and sizes of the run.
    pub notes: String,
    /// Wall time of the run, s.
    pub wall_time_s: f64,
}

/// One of a point's independent ice runs (`ice.realisations`): which scene a run is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Realisation {
    /// Advance coefficient of the point.
    pub j: f64,
    /// Index, 0 for the first run.
    pub index: usize,
    /// How many runs the point has.
    pub count: usize,
}

impl Realisation {
    /// The single run of the point at `j`.
    pub fn only(j: f64) -> Self {
        Self {
            j,
            index: 0,
            count: 1,
        }
    }

    /// How much later than the first run this one releases the ice, s: `index / count` of a
    /// blade passage 1 / (Z n), so the runs meet the blades at evenly spread phases.
    pub fn release_delay(&self, blades: usize, rps: f64) -> f64 {
        self.index as f64 / (self.count.max(1) as f64 * blades as f64 * rps)
    }

    /// The run's name in figure titles: `J = 0.6`, and `J = 0.6, run 2 of 3` when the point
    /// runs several times.
    pub fn label(&self) -> String {
        match self.count {
            1 => format!("J = {}", self.j),
            n => format!("J = {}, run {} of {n}", self.j, self.index + 1),
        }
    }

    /// The file-name tag of the run: `j0_60`, and `j0_60_r1` for later runs.
    pub fn tag(&self) -> String {
        let base = crate::figures::tag(self.j);
        match self.index {
            0 => base,
            k => format!("{base}_r{k}"),
        }
    }
}

/// One instant the superposition can load the blade at.
#[derive(Debug, Clone, Serialize)]
pub struct CriticalInstant {
    /// The run it belongs to ([`Realisation::index`]).
    pub realisation: usize,
    /// Time, s.
    pub time: f64,
    /// The blade whose loads are taken (every blade maps onto blade 0).
    pub blade: usize,
    /// Total normal contact force on that blade, N (0 without contact).
    pub contact_load_n: f64,
    /// Per strip: the blade's load at this instant over its open-water mean.
    pub strip_ratio: Vec<f64>,
    /// Contact pressure on the blade at this instant.
    pub contact: Vec<ContactSample>,
}

impl IceFlowOutcome {
    /// The critical instant (`instants[critical]`).
    pub fn critical_instant(&self) -> &CriticalInstant {
        &self.instants[self.critical.min(self.instants.len().saturating_sub(1))]
    }

    /// The strip load ratio of `instant` at r/R (linear between strip centres, constant
    /// beyond; 1 without strips).
    pub fn strip_scale_of(&self, instant: &CriticalInstant, r_over_r: f64) -> f64 {
        interp(&self.strip_r_over_r, &instant.strip_ratio, r_over_r).unwrap_or(1.0)
    }

    /// The strip load ratio of the critical instant at r/R.
    pub fn strip_scale(&self, r_over_r: f64) -> f64 {
        self.strip_scale_of(self.critical_instant(), r_over_r)
    }

    /// The contact pressure of the critical instant on each wetted FEM face, every force
    /// spread over a footprint of radius `footprint_radius` (m): see
    /// [`BladeFem::contact_pressures`].
    pub fn contact_pressure_on(&self, fem: &BladeFem, footprint_radius: f64) -> Vec<f64> {
        fem.contact_pressures(&self.critical_instant().contact, footprint_radius)
    }
}

fn interp(x: &[f64], y: &[f64], t: f64) -> Option<f64> {
    let (first, last) = (x.first()?, x.last()?);
    if t <= *first {
        return y.first().copied();
    }
    if t >= *last {
        return y.last().copied();
    }
    let k = x.windows(2).position(|w| w[0] <= t && t <= w[1])?;
    let s = (t - x[k]) / (x[k + 1] - x[k]);
    Some(y[k] + s * (y[k + 1] - y[k]))
}

/// Means of thrust and torque over `[t0, t1]`.
pub fn window_means(history: &[HistorySample], t0: f64, t1: f64) -> Option<(f64, f64)> {
    Some((
        window_mean(history, t0, t1, |h| h.thrust)?,
        window_mean(history, t0, t1, |h| h.torque)?,
    ))
}

/// `value` of every sample in `[t0, t1]`, in time order.
fn window_values(
    history: &[HistorySample],
    t0: f64,
    t1: f64,
    value: impl Fn(&HistorySample) -> f64,
) -> Vec<f64> {
    history
        .iter()
        .filter(|h| h.time >= t0 && h.time <= t1)
        .map(value)
        .collect()
}

/// Mean of `value` over the samples in `[t0, t1]`; `None` if there are none.
pub fn window_mean(
    history: &[HistorySample],
    t0: f64,
    t1: f64,
    value: impl Fn(&HistorySample) -> f64,
) -> Option<f64> {
    let inside = window_values(history, t0, t1, value);
    (!inside.is_empty()).then(|| inside.iter().sum::<f64>() / inside.len() as f64)
}

/// Batches of the batch-means error estimate.
pub const BATCHES: usize = 5;

/// Standard error of the mean of `value` over `[t0, t1]` by batch means: the window cut
/// into [`BATCHES`] equal batches, the sample standard deviation of their means over
/// sqrt(batches) (Law & Kelton, *Simulation Modeling and Analysis*, batch-means method).
/// Batches a blade passage or longer keep correlated samples inside one batch, where a
/// per-sample estimate would count them as independent. `None` with fewer than two samples per batch.
pub fn window_mean_error(
    history: &[HistorySample],
    t0: f64,
    t1: f64,
    value: impl Fn(&HistorySample) -> f64,
) -> Option<f64> {
    let inside = window_values(history, t0, t1, value);
    let per = inside.len() / BATCHES;
    if per < 2 {
        return None;
    }
    let means: Vec<f64> = inside
        .chunks_exact(per)
        .take(BATCHES)
        .map(|c| c.iter().sum::<f64>() / per as f64)
        .collect();
    let mean = means.iter().sum::<f64>() / BATCHES as f64;
    let var = means.iter().map(|m| (m - mean).powi(2)).sum::<f64>() / (BATCHES - 1) as f64;
    Some((var / BATCHES as f64).sqrt())
}

/// KT, KQ and eta from mean thrust and torque (seed eqs. 20–23).
pub fn coefficients(thrust: f64, torque: f64, j: f64, rho: f64, n: f64, d: f64) -> (f64, f64, f64) {
    let kt = thrust / (rho * n * n * d.powi(4));
    let kq = torque / (rho * n * n * d.powi(5));
    let eta = if kq > 0.0 && kt > 0.0 {
        j * kt / (2.0 * std::f64::consts::PI * kq)
    } else {
        0.0
    };
    (kt, kq, eta)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_of_a_point_spread_their_releases_over_one_blade_passage() {
        // Four blades at 10 rps: a passage of 25 ms, split into thirds.
        let runs: Vec<Realisation> = (0..3)
            .map(|index| Realisation {
                j: 0.5,
                index,
                count: 3,
            })
            .collect();
        let delays: Vec<f64> = runs.iter().map(|r| r.release_delay(4, 10.0)).collect();
        approx::assert_relative_eq!(delays[1], 0.025 / 3.0, max_relative = 1e-12);
        approx::assert_relative_eq!(delays[2], 2.0 * 0.025 / 3.0, max_relative = 1e-12);
        assert_eq!(delays[0], 0.0);
        assert_eq!(runs[0].tag(), "j0_50");
        assert_eq!(runs[2].tag(), "j0_50_r2");
        assert_eq!(runs[1].label(), "J = 0.5, run 2 of 3");
        let only = Realisation::only(0.5);
        assert_eq!(
            (only.tag(), only.label()),
            ("j0_50".into(), "J = 0.5".into())
        );
        assert_eq!(only.release_delay(4, 10.0), 0.0);
    }

    #[test]
    fn coefficients_follow_the_seed_definitions() {
        // Seed Table 7, J = 0.6 open water: KT 0.1196, 10KQ 0.1881 give eta 0.6072.
        let (rho, n, d) = (1000.0_f64, 10.0_f64, 0.22_f64);
        let t = 0.1196 * rho * n * n * d.powi(4);
        let q = 0.01881 * rho * n * n * d.powi(5);
        let (kt, kq, eta) = coefficients(t, q, 0.6, rho, n, d);
        approx::assert_relative_eq!(kt, 0.1196, max_relative = 1e-12);
        approx::assert_relative_eq!(kq, 0.01881, max_relative = 1e-12);
        approx::assert_relative_eq!(eta, 0.6072, max_relative = 1e-3);
    }

    #[test]
    fn window_means_average_only_inside() {
        let h = |t: f64, v: f64| HistorySample {
            time: t,
            thrust: v,
            torque: 2.0 * v,
            contact_thrust: 0.0,
            contact_torque: 0.0,
            particles: 0,
        };
        let hist = [h(0.0, 100.0), h(1.0, 1.0), h(2.0, 3.0), h(3.0, 100.0)];
        assert_eq!(window_means(&hist, 0.5, 2.5), Some((2.0, 4.0)));
        assert_eq!(window_means(&hist, 5.0, 6.0), None);
    }

    #[test]
    fn batch_means_error_of_a_steady_signal_is_zero_and_of_a_step_is_its_spread() {
        let h = |t: f64, v: f64| HistorySample {
            time: t,
            thrust: v,
            torque: 0.0,
            contact_thrust: 0.0,
            contact_torque: 0.0,
            particles: 0,
        };
        let steady: Vec<HistorySample> = (0..100).map(|k| h(k as f64, 7.0)).collect();
        assert_eq!(
            window_mean_error(&steady, 0.0, 99.0, |s| s.thrust),
            Some(0.0)
        );
        // Batch means 0, 0, 1, 1, 1 (20 samples each): mean 0.6, sample variance 0.3,
        // standard error sqrt(0.3 / 5).
        let step: Vec<HistorySample> = (0..100)
            .map(|k| h(k as f64, if k < 40 { 0.0 } else { 1.0 }))
            .collect();
        let e = window_mean_error(&step, 0.0, 99.0, |s| s.thrust).unwrap();
        approx::assert_relative_eq!(e, (0.3f64 / 5.0).sqrt(), max_relative = 1e-12);
        assert_eq!(window_mean_error(&step[..9], 0.0, 99.0, |s| s.thrust), None);
    }
}
