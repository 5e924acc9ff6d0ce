//! The results of a run, as plain serialisable data: what `brash run --json` prints and
//! what the report tabulates.

use crate::blade::PeakLocation;
use crate::plan::Plan;
use serde::Serialize;

/// Bins on each side of a spectral line that set its background level.
pub const BACKGROUND_BINS: usize = 10;

/// The open-water sweep (seed Table 6).
#[derive(Debug, Clone, Default, Serialize)]
pub struct OpenWater {
    /// The model that produced it.
    pub model: String,
    /// Advance coefficients.
    pub j: Vec<f64>,
    /// Thrust coefficients.
    pub kt: Vec<f64>,
    /// Torque coefficients.
    pub kq: Vec<f64>,
    /// Open-water efficiencies.
    pub eta: Vec<f64>,
}

impl OpenWater {
    /// Linear interpolation of (KT, KQ, eta) at `j` inside the swept range.
    pub fn at(&self, j: f64) -> Option<(f64, f64, f64)> {
        let k = self.j.windows(2).position(|w| w[0] <= j && j <= w[1])?;
        let t = (j - self.j[k]) / (self.j[k + 1] - self.j[k]);
        let lerp = |v: &[f64]| v[k] + t * (v[k + 1] - v[k]);
        Some((lerp(&self.kt), lerp(&self.kq), lerp(&self.eta)))
    }
}

/// Mean shaft loads of an ice-flow run over its open-water window and in ice, and the
/// batch-means standard errors of their ratios.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShaftLoads {
    /// Mean thrust over the open-water window, N.
    pub thrust_open_water_n: f64,
    /// Mean thrust over the interaction window, N.
    pub thrust_n: f64,
    /// Mean torque over the open-water window, N m.
    pub torque_open_water_nm: f64,
    /// Mean torque over the interaction window, N m.
    pub torque_nm: f64,
    /// Standard error of thrust_n / thrust_open_water_n (batch means).
    pub thrust_change_error: f64,
    /// Standard error of torque_nm / torque_open_water_nm (batch means).
    pub torque_change_error: f64,
}

/// One ice-flow run (seed Table 7): means over the interaction window.
#[derive(Debug, Clone, Serialize)]
pub struct IceFlowPoint {
    /// Advance coefficient.
    pub j: f64,
    /// Mean thrust and torque in open water and in ice, and the errors of their ratios.
    #[serde(flatten)]
    pub shaft: ShaftLoads,
    /// Where the ice is at the end of the run (count, mean axial velocity, mean r/R, how
    /// near the rotor plane the nearest upstream sphere came).
    pub ice_at_end: String,
    /// Mean thrust coefficient in ice.
    pub kt: f64,
    /// Mean torque coefficient in ice.
    pub kq: f64,
    /// Efficiency in ice.
    pub eta: f64,
    /// Mean thrust coefficient over the open-water run-in of the same run.
    pub kt_open_water: f64,
    /// Mean torque coefficient over the open-water run-in of the same run.
    pub kq_open_water: f64,
    /// Efficiency in open water (same run, before the ice).
    pub eta_open_water: f64,
    /// Relative efficiency drop |eta_ice − eta_ow| / eta_ow.
    pub eta_drop: f64,
    /// Standard error of `eta_drop` from the batch-means errors of the four window means
    /// (thrust and torque, in ice and in open water), combined to first order; NaN when a
    /// window is too short to batch.
    pub eta_drop_error: f64,
    /// The contact's share of the thrust change: the ice-window mean of the contact thrust
    /// over the open-water thrust. The rest of `kt / kt_open_water - 1` is the flow's.
    pub kt_contact_change: f64,
    /// The contact's share of the torque change, as `kt_contact_change`.
    pub kq_contact_change: f64,
    /// Ice impacts on the blades during the window.
    pub impacts: usize,
    /// Share of impacts on the face (pressure side).
    pub face_share: f64,
    /// Share of impacts in the leading 30 % of the chord.
    pub leading_edge_share: f64,
    /// Spheres the injector was asked for: rate times window.
    pub particles_requested: usize,
    /// Blade-passing frequency Z n, Hz.
    pub blade_passing_hz: f64,
    /// Frequency of the largest thrust oscillation after the run-in, Hz (the FFT peak;
    /// seed Fig. 13 finds Z n).
    pub thrust_peak_hz: Option<f64>,
    /// Frequency of the largest oscillation of the contact thrust alone, Hz; `None` when the
    /// contact thrust does not vary (no ice reached the blades).
    pub contact_peak_hz: Option<f64>,
    /// The thrust's line at Z n after the run-in, N, against the median of the
    /// [`BACKGROUND_BINS`] bins on each side.
    pub thrust_blade_passing: Option<cfd_core::rotor::SpectralLine>,
    /// The same for the contact thrust alone: the periodic loading of seed Fig. 13, one blade
    /// after another through the ice stream, shows as a line well above its background.
    pub contact_blade_passing: Option<cfd_core::rotor::SpectralLine>,
    /// Most spheres in the scene at once. The injector skips a lattice point still covered
    /// by an earlier sphere, so a rate the patch cannot pass at the release speed is not met.
    pub particles_released: usize,
}

impl IceFlowPoint {
    /// The point as the mean of all its runs when it ran several times
    /// (`ice.realisations` > 1; `runs` are [`RunResults::realisations`]): KT, KQ and eta in
    /// open water and in ice, the contact's shares, the impacts and the spheres released are
    /// the runs' means (counts rounded), the impact shares weighted by each run's impacts;
    /// the other fields stay this run's. The eta drop is the mean of the runs' drops, and
    /// its error the larger of the runs' standard error and their own batch-means errors
    /// combined for a mean: a handful of runs gives too uncertain a scatter (two degrees of
    /// freedom for three runs). With fewer than two runs at this J, the point as it is.
    pub fn mean_of_runs(&self, runs: &[RealisationRow]) -> IceFlowPoint {
        let own: Vec<&RealisationRow> = runs.iter().filter(|r| r.j == self.j).collect();
        if own.len() < 2 {
            return self.clone();
        }
        let n = own.len() as f64;
        let mean = |f: fn(&RealisationRow) -> f64| own.iter().map(|r| f(r)).sum::<f64>() / n;
        let drops: Vec<f64> = own.iter().map(|r| r.eta_drop).collect();
        let (drop, sd) = mean_and_sd(&drops);
        let batch = own
            .iter()
            .map(|r| r.eta_drop_error.powi(2))
            .sum::<f64>()
            .sqrt()
            / n;
        // A ratio's error as the eta drop's: the larger of the runs' standard error and
        // their batch-means errors combined for a mean.
        let ratio_error = |ratio: fn(&RealisationRow) -> f64, error: fn(&RealisationRow) -> f64| {
            let ratios: Vec<f64> = own.iter().map(|r| ratio(r)).collect();
            let batch = own.iter().map(|r| error(r).powi(2)).sum::<f64>().sqrt() / n;
            (mean_and_sd(&ratios).1 / n.sqrt()).max(batch)
        };
        let impacts: usize = own.iter().map(|r| r.impacts).sum();
        let share = |f: fn(&RealisationRow) -> f64| {
            own.iter().map(|r| f(r) * r.impacts as f64).sum::<f64>() / impacts.max(1) as f64
        };
        IceFlowPoint {
            kt_open_water: mean(|r| r.kt_open_water),
            kt: mean(|r| r.kt),
            kq_open_water: mean(|r| r.kq_open_water),
            kq: mean(|r| r.kq),
            eta_open_water: mean(|r| r.eta_open_water),
            eta: mean(|r| r.eta),
            kt_contact_change: mean(|r| r.kt_contact_change),
            kq_contact_change: mean(|r| r.kq_contact_change),
            eta_drop: drop,
            eta_drop_error: (sd / n.sqrt()).max(batch),
            impacts: (impacts as f64 / n).round() as usize,
            face_share: share(|r| r.face_share),
            leading_edge_share: share(|r| r.leading_edge_share),
            particles_released: mean(|r| r.particles_released as f64).round() as usize,
            shaft: ShaftLoads {
                thrust_open_water_n: mean(|r| r.shaft.thrust_open_water_n),
                thrust_n: mean(|r| r.shaft.thrust_n),
                torque_open_water_nm: mean(|r| r.shaft.torque_open_water_nm),
                torque_nm: mean(|r| r.shaft.torque_nm),
                thrust_change_error: ratio_error(
                    |r| r.shaft.thrust_n / r.shaft.thrust_open_water_n,
                    |r| r.shaft.thrust_change_error,
                ),
                torque_change_error: ratio_error(
                    |r| r.shaft.torque_nm / r.shaft.torque_open_water_nm,
                    |r| r.shaft.torque_change_error,
                ),
            },
            ..self.clone()
        }
    }
}

/// The mean of `v` and its sample standard deviation (NaN for fewer than two values).
pub(crate) fn mean_and_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
    (mean, if v.len() > 1 { var.sqrt() } else { f64::NAN })
}

/// One strength case: a load set applied to the FEM blade.
#[derive(Debug, Clone, Serialize)]
pub struct StrengthCase {
    /// Name of the case, e.g. `J=0.6 ice, 7 strips`.
    pub case: String,
    /// Maximum von Mises stress, MPa.
    pub max_von_mises_mpa: f64,
    /// Where that maximum lies (r/R, chord fraction, surface).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_at: Option<PeakLocation>,
    /// Safety factor sigma_ref / sigma_max (seed eq. 19).
    pub safety_factor: f64,
    /// Maximum displacement, m.
    pub max_displacement_m: f64,
    /// Relative equilibrium residual |reactions + applied| / |applied|.
    pub equilibrium_residual: f64,
    /// Ice cases: the critical instant the blade is loaded at, s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_time_s: Option<f64>,
    /// Ice cases of a point run several times (`ice.realisations` > 1): the run the critical
    /// instant comes from, 0 for the first.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_run: Option<usize>,
    /// Ice cases: the full-field peak von Mises stress at each candidate instant (the run's
    /// most loaded, [`crate::ice::IceFlowOutcome::instants`]), MPa; the critical instant is
    /// the one of the largest.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub candidate_stresses_mpa: Vec<f64>,
    /// Cases re-solved on an edge window ([`crate::submodel`]): where it was cut, how fine,
    /// and the whole-blade peak it refines.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub edge_submodel: Option<crate::submodel::SubmodelInfo>,
}

/// One of a point's independent ice runs (`ice.realisations` > 1).
#[derive(Debug, Clone, Serialize)]
pub struct RealisationRow {
    /// Advance coefficient.
    pub j: f64,
    /// Run index, 0 for the first.
    pub index: usize,
    /// Release delay against the first run, s.
    pub release_delay_s: f64,
    /// eta drop of this run, fraction.
    pub eta_drop: f64,
    /// Its standard error (batch means), fraction.
    pub eta_drop_error: f64,
    /// Impacts on the blades.
    pub impacts: usize,
    /// Share of this run's impacts on the face.
    pub face_share: f64,
    /// Share of this run's impacts in the leading 30 % of the chord.
    pub leading_edge_share: f64,
    /// Most spheres in this run's scene at once.
    pub particles_released: usize,
    /// Mean thrust coefficient over this run's open-water run-in.
    pub kt_open_water: f64,
    /// Mean thrust coefficient in ice.
    pub kt: f64,
    /// Mean torque coefficient over this run's open-water run-in.
    pub kq_open_water: f64,
    /// Mean torque coefficient in ice.
    pub kq: f64,
    /// Efficiency in open water (this run, before the ice).
    pub eta_open_water: f64,
    /// Efficiency in ice.
    pub eta: f64,
    /// The contact's share of this run's thrust change ([`IceFlowPoint::kt_contact_change`]).
    pub kt_contact_change: f64,
    /// The contact's share of this run's torque change.
    pub kq_contact_change: f64,
    /// This run's mean thrust and torque in open water and in ice.
    #[serde(flatten)]
    pub shaft: ShaftLoads,
    /// The largest full-field von Mises stress over this run's candidate instants, MPa,
    /// their edge windows' included with `fem.edge_submodel_every_candidate` (NaN until the
    /// strength stage has run).
    pub largest_full_field_mpa: f64,
    /// The same with the load averaged over `fem.strips` strips, MPa (NaN until the
    /// strength stage has run).
    pub largest_strips_mpa: f64,
}

impl RealisationRow {
    /// The row of one run, before the strength stage.
    pub fn of(o: &crate::ice::IceFlowOutcome) -> Self {
        Self {
            j: o.point.j,
            index: o.realisation.index,
            release_delay_s: o.release_delay_s,
            eta_drop: o.point.eta_drop,
            eta_drop_error: o.point.eta_drop_error,
            impacts: o.point.impacts,
            face_share: o.point.face_share,
            leading_edge_share: o.point.leading_edge_share,
            particles_released: o.point.particles_released,
            kt_open_water: o.point.kt_open_water,
            kt: o.point.kt,
            kq_open_water: o.point.kq_open_water,
            kq: o.point.kq,
            eta_open_water: o.point.eta_open_water,
            eta: o.point.eta,
            kt_contact_change: o.point.kt_contact_change,
            kq_contact_change: o.point.kq_contact_change,
            shaft: o.point.shaft,
            largest_full_field_mpa: f64::NAN,
            largest_strips_mpa: f64::NAN,
        }
    }
}

/// One line of a run's verdict ([`crate::output::verdict_rows`]): the check, what the run
/// found, and whether the blade meets it (`None` for a figure that is reported, not
/// judged).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VerdictRow {
    /// The check, e.g. `crushed-ice flow (seed eq. 19)`.
    pub check: String,
    /// What the run found.
    pub result: String,
    /// Whether the blade meets the check.
    pub passes: Option<bool>,
}

/// Everything a run produced.
#[derive(Debug, Clone, Serialize)]
pub struct RunResults {
    /// The scenario's name.
    pub scenario: String,
    /// The plan that was followed.
    pub plan: Plan,
    /// Open-water sweep.
    pub open_water: OpenWater,
    /// Ice-flow runs (the first run of each point when `ice.realisations` > 1; Table 7,
    /// the mean of the runs, is [`RunResults::ice_flow_table`]).
    pub ice_flow: Vec<IceFlowPoint>,
    /// Every run of every point when `ice.realisations` > 1, else empty.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub realisations: Vec<RealisationRow>,
    /// Superposition strength cases.
    pub strength: Vec<StrengthCase>,
    /// UR I3 load cases on the same blade at full scale.
    pub uri3: Vec<StrengthCase>,
    /// The UR I3 check's governing case and the rule's own beam estimate of the root
    /// stress on the same blade, MPa.
    pub uri3_governing: Option<(String, f64)>,
    /// The whole UR I3 check (`uri3.json`): besides the cases above, the fatigue amplitude,
    /// the spindle torque, the mesh check and the edge and tip thickness.
    pub uri3_check: Option<crate::rules::RuleCheck>,
    /// Does the blade survive? The verdict `report.md` opens with
    /// ([`crate::output::verdict_rows`]), set when the run ends.
    pub verdict: Vec<VerdictRow>,
    /// Stages that did not complete, with the reason.
    pub missing: Vec<String>,
    /// Wall time of each step of the plan that ran, against its estimate.
    pub step_times: Vec<StepTime>,
    /// Edge windows the strength step solved, and the factorisations they took
    /// ([`crate::submodel::WindowCache`]); `None` without edge submodels.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub edge_windows: Option<EdgeWindowCounts>,
    /// Total wall time, s.
    pub wall_time_s: f64,
}

/// How many edge windows a run solved, on how many factorisations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct EdgeWindowCounts {
    /// Windows solved.
    pub solved: usize,
    /// Factorisations they took: the others reused a window station's factor.
    pub factorisations: usize,
}

/// The wall time of one step of the plan, against the plan's estimate.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StepTime {
    /// The step, as [`crate::plan::PlannedStep::step`] names it.
    pub step: String,
    /// The plan's estimate, s (`None` when the plan could not size it).
    pub estimated_s: Option<f64>,
    /// Measured wall time, s.
    pub wall_s: f64,
}

impl RunResults {
    /// Seed Table 7 as the report gives it: each ice-flow point, as the mean of its runs
    /// when it ran several times ([`IceFlowPoint::mean_of_runs`]).
    pub fn ice_flow_table(&self) -> Vec<IceFlowPoint> {
        self.ice_flow
            .iter()
            .map(|p| p.mean_of_runs(&self.realisations))
            .collect()
    }

    /// The results of a run of `scenario` by `plan` before any stage: empty tables.
    pub fn new(scenario: String, plan: Plan) -> Self {
        Self {
            scenario,
            plan,
            open_water: OpenWater::default(),
            ice_flow: Vec::new(),
            realisations: Vec::new(),
            strength: Vec::new(),
            uri3: Vec::new(),
            uri3_governing: None,
            uri3_check: None,
            verdict: Vec::new(),
            missing: Vec::new(),
            step_times: Vec::new(),
            edge_windows: None,
            wall_time_s: 0.0,
        }
    }

    /// Records the wall time of the plan's `step` since `start`, with the plan's estimate
    /// (the sum over its entries of that name).
    pub fn record_step(&mut self, step: &str, start: std::time::Instant) {
        let planned: Vec<Option<f64>> = self
            .plan
            .steps
            .iter()
            .filter(|p| p.step == step)
            .map(|p| p.estimated_s)
            .collect();
        let estimated_s = (!planned.is_empty())
            .then(|| planned.iter().copied().sum::<Option<f64>>())
            .flatten();
        self.step_times.push(StepTime {
            step: step.to_string(),
            estimated_s,
            wall_s: start.elapsed().as_secs_f64(),
        });
    }
}
