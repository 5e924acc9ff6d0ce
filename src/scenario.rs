//! Scenario files: everything a `brash run` needs, as validated TOML.
//!
//! A scenario names the propeller, the water, the operating points, the ice condition and
//! its injector, the fidelity, the FEM options, the blade material, the polar class of the
//! rule check and the outputs. Every table rejects unknown keys, so a misspelt key is an
//! error that names it instead of a silently ignored setting.
//!
//! The default scenario ([`Scenario::seed_default`]) is the seed paper's case: the P1489R
//! surrogate (D 0.22 m) at 10 rps, J = 0.4, 0.5, 0.6 and bollard, 5 mm ice spheres per the
//! seed's Tables 4 and 5 and section 3.1, injected over the UR I3 load-case-2 patch.

use cfd_core::potential::vlm::VlmSettings;
use propeller_geom::SolidMeshOptions;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;
use std::path::{Path, PathBuf};

/// The default scenario, embedded so that `brash run` needs no file.
pub const SEED_DEFAULT_TOML: &str = include_str!("../data/scenarios/seed-default.toml");

/// Errors in a scenario file.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("cannot read scenario file {path}: {source}")]
    Io {
        /// The path that failed.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The TOML is malformed or has an unknown key.
    #[error("scenario is not valid: {0}")]
    Parse(#[from] toml::de::Error),
    /// A value is out of its admissible range.
    #[error("scenario field `{field}` = {value} is invalid: {limit}")]
    Invalid {
        /// The dotted path of the field.
        field: &'static str,
        /// The value found.
        value: String,
        /// What the value must satisfy.
        limit: Cow<'static, str>,
    },
}

/// How much modelling a run may spend; the planner maps it to tiers (DESIGN.md, "Fidelity").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Fidelity {
    /// Minutes on a laptop: coarse grids, short ice windows, TET10 coarse.
    Quick,
    /// Tens of minutes: medium grids, the seed's ice window.
    Standard,
    /// Fine grids and the FEM convergence study.
    Fine,
}

/// A complete scenario.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Short name, used for the run folder.
    pub name: String,
    /// One-line description for the report.
    #[serde(default)]
    pub description: String,
    /// The propeller.
    pub propeller: PropellerSource,
    /// The water.
    #[serde(default)]
    pub water: Water,
    /// Operating points.
    pub operation: Operation,
    /// The ice condition; absent or `enabled = false` means open water only.
    #[serde(default)]
    pub ice: Option<Ice>,
    /// Fidelity and grids.
    #[serde(default)]
    pub fidelity: FidelitySettings,
    /// Finite-element options.
    #[serde(default)]
    pub fem: FemSettings,
    /// Blade material.
    #[serde(default)]
    pub material: MaterialChoice,
    /// UR I3 rule check.
    #[serde(default)]
    pub rules: RuleSettings,
    /// Outputs.
    #[serde(default)]
    pub output: OutputSettings,
}

/// Where the propeller comes from.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PropellerSource {
    /// `builtin:p1489r-surrogate`, `builtin:b4-60`, `b-series:Z:EAR:PD:D`, or a path to an
    /// offset file (relative to the scenario file).
    pub spec: String,
    /// The propeller of `spec` scaled to this diameter, m: every offset is a fraction of D,
    /// so the blade keeps its shape (a full-scale run of a model's file, for example
    /// `data/scenarios/seed-full-scale.toml`). Left out, the diameter of `spec`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diameter_m: Option<f64>,
    /// Fraction of the sections' camber the flow sees in the hydrodynamic tiers
    /// (`cfd_core::potential::BladeDescription::with_camber_effectiveness`); 1 by default
    /// (thin-aerofoil theory). 0.75 is the calibration for Wageningen B-series sections
    /// (`cfd_core::potential::section::WAGENINGEN_CAMBER_EFFECTIVENESS`, docs/hydrodynamics.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camber_effectiveness: Option<f64>,
    /// Tier 1 with the Wageningen B-series calibration
    /// (`cfd_core::potential::vlm::VlmSettings::wageningen`: the wake aligned to the computed
    /// inflow angle and the section polar `WAGENINGEN_POLAR`, docs/hydrodynamics.md), for
    /// the open-water sweep and the actuator line's calibration alike; the plan's tier-0
    /// thrust estimate then uses tier 0's own calibration
    /// (`cfd_core::bem::BemSettings::wageningen`). With it `camber_effectiveness` defaults to
    /// 0.75 (0.82 for tier 0). Off by default.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub wageningen_calibration: bool,
    /// Tier 1 with the hub modelled (`cfd_core::potential::vlm::VlmSettings::hub_image`: the
    /// lattice and wake imaged in the hub cylinder, docs/hydrodynamics.md), for the
    /// open-water sweep and the actuator line's calibration alike. Off by default.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub hub_image: bool,
    /// Tier 1 with the wake aligned to the computed inflow angle and the sections as given
    /// (`cfd_core::potential::vlm::VlmSettings::aligned_wake`), for the open-water sweep and
    /// the actuator line's calibration alike. With `camber_effectiveness = 0.75` it is the
    /// setting that matches DTMB 4119 (thin NACA sections, docs/hydrodynamics.md).
    /// `wageningen_calibration` aligns the wake already. Off by default.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub aligned_wake: bool,
}

/// Water properties (SI).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Water {
    /// Density, kg/m³.
    pub density: f64,
    /// Dynamic viscosity, Pa s.
    pub viscosity: f64,
    /// Gravitational acceleration, m/s².
    pub gravity: f64,
    /// Pressure at the free surface, Pa; the standard atmosphere by default.
    #[serde(default = "standard_atmosphere")]
    pub ambient_pressure: f64,
    /// Vapour pressure, Pa; by default 2339 Pa, water at 20 °C (Wagner & Pruß 2002,
    /// IAPWS-95), the temperature of the default viscosity. Tier 1's pressure is floored at
    /// `vapour_pressure - (ambient_pressure + density gravity shaft_depth)`
    /// (`cfd_core::potential::cavitation_floor`).
    #[serde(default = "vapour_pressure_20c")]
    pub vapour_pressure: f64,
}

fn standard_atmosphere() -> f64 {
    101_325.0
}

fn vapour_pressure_20c() -> f64 {
    2339.0
}

impl Default for Water {
    fn default() -> Self {
        Self {
            density: 1000.0,
            viscosity: 1.0e-3,
            gravity: 9.81,
            ambient_pressure: standard_atmosphere(),
            vapour_pressure: vapour_pressure_20c(),
        }
    }
}

/// Operating points.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Operation {
    /// Shaft speed, rev/s.
    pub rps: f64,
    /// Advance coefficients of the open-water sweep (seed Table 6).
    pub open_water_j: Vec<f64>,
    /// Advance coefficients of the ice-flow runs (seed Table 7).
    pub ice_j: Vec<f64>,
    /// Also run the bollard condition J = 0 (seed section 4.3).
    #[serde(default)]
    pub bollard: bool,
    /// Depth of the shaft axis below the free surface, m; one propeller diameter by
    /// default ([`Operation::shaft_depth_for`]). It sets the static pressure, and so the
    /// cavitation floor of tier 1's pressure.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shaft_depth: Option<f64>,
}

impl Operation {
    /// The shaft depth, m: [`Operation::shaft_depth`] or one `diameter`.
    pub fn shaft_depth_for(&self, diameter: f64) -> f64 {
        self.shaft_depth.unwrap_or(diameter)
    }
}

/// Contact properties of one material pair (seed Table 5).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactPair {
    /// Coulomb friction coefficient.
    pub friction: f64,
    /// Normal coefficient of restitution.
    pub restitution_normal: f64,
    /// Tangential coefficient of restitution.
    pub restitution_tangential: f64,
}

/// The ice condition (seed Tables 4 and 5, section 3.1).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Ice {
    /// Whether ice is present at all.
    #[serde(default = "yes")]
    pub enabled: bool,
    /// Sphere diameter, m.
    pub particle_diameter: f64,
    /// Ice density, kg/m³.
    pub density: f64,
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Poisson ratio.
    pub poisson: f64,
    /// Ice–ice contact.
    pub particle_particle: ContactPair,
    /// Ice–blade contact.
    pub particle_wall: ContactPair,
    /// Where and when the ice is released.
    pub injector: Injector,
    /// Independent runs of each ice point (1..=[`MAX_REALISATIONS`]). Run k releases the ice k / (N Z n) later,
    /// so the N runs meet the blades at phases spread over one blade passage: the report
    /// gives each run's eta drop and largest stress, and the strength stage takes its
    /// critical instant from all of them (docs/workflow.md).
    #[serde(default = "one")]
    pub realisations: usize,
}

fn yes() -> bool {
    true
}

fn one() -> usize {
    1
}

/// Largest ice volume fraction of the stream layout: spheres one diameter apart in all
/// three directions pack to pi/6 = 0.52.
pub const MAX_STREAM_CONCENTRATION: f64 = 0.5;

/// A lattice injector upstream of the propeller.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Injector {
    /// Lattice rows (along the radius).
    pub rows: usize,
    /// Lattice columns (across the chord).
    pub columns: usize,
    /// Radial extent of the patch, r/R.
    pub r_over_r: [f64; 2],
    /// Distance upstream of the propeller plane, in diameters.
    pub distance_diameters: f64,
    /// Release rate, particles per second.
    pub rate_per_s: f64,
    /// Release window, s (after the open-water run-in).
    pub window_s: [f64; 2],
    /// Initial particle speed along +x, m/s; `None` means the advance speed.
    #[serde(default)]
    pub initial_speed: Option<f64>,
    /// Ice volume fraction of the released stream (seed section 3.1: "close to 20 %").
    /// `None`: the `rows` x `columns` lattice over the patch, skipping points still covered
    /// by an earlier sphere. Set: a stream layout that passes `rate_per_s` at this volume
    /// fraction at the release speed, spheres never overlapping: rows one diameter apart
    /// across the patch's radial band, columns one diameter apart along the arc at the
    /// band's middle, the arc widened (centred on the patch) until it carries the rate.
    #[serde(default)]
    pub concentration: Option<f64>,
}

/// Fidelity and grids.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FidelitySettings {
    /// The fidelity level; `brash run --fidelity` overrides it.
    pub level: Fidelity,
    /// Tier-1 panels per blade, chordwise x spanwise (default: the level's).
    #[serde(default)]
    pub panels: Option<[usize; 2]>,
    /// Fluid cells per propeller diameter of the ice-flow box (default: the level's).
    #[serde(default)]
    pub cells_per_diameter: Option<usize>,
    /// Open-water run-in before the ice is released, s (default: the level's).
    #[serde(default)]
    pub run_in_s: Option<f64>,
    /// FEM blade grid, span x chord x thickness (default: the level's).
    #[serde(default)]
    pub fem_grid: Option<[usize; 3]>,
    /// The edge windows' size and cells, every field given, lengths in contact footprint
    /// radii (`crate::submodel::WindowSettings`; default: the level's), e.g.
    /// `{ half_span = 6.0, chord_extent = 6.0, finest_cell = 0.125, coarsest_cell = 0.5,
    /// growth = 1.2, thickness_cells = 6 }` for the quick window 1.5 times as wide.
    #[serde(default)]
    pub edge_window: Option<crate::submodel::WindowSettings>,
    /// What the ice-flow rotor is trimmed to during the run-in: `"force"` (default), tier
    /// 1's strip forces, which keeps the rotor's thrust and torque consistent with tier 1, or
    /// `"circulation"`, tier 1's circulation, whose torque is 14-20 % low
    /// (`cfd_core::rotor::TrimTarget`, docs/hydrodynamics.md).
    #[serde(default)]
    pub rotor_trim: RotorTrim,
}

/// The ice-flow rotor's trim target (`fidelity.rotor_trim`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RotorTrim {
    /// Tier 1's circulation per strip.
    Circulation,
    /// Tier 1's force per strip, magnitude and direction.
    #[default]
    Force,
}

impl RotorTrim {
    /// The rotor's trim target.
    pub fn target(self) -> cfd_core::rotor::TrimTarget {
        match self {
            RotorTrim::Circulation => cfd_core::rotor::TrimTarget::Circulation,
            RotorTrim::Force => cfd_core::rotor::TrimTarget::Force,
        }
    }
}

impl Default for FidelitySettings {
    fn default() -> Self {
        Self {
            level: Fidelity::Quick,
            panels: None,
            cells_per_diameter: None,
            run_in_s: None,
            fem_grid: None,
            edge_window: None,
            rotor_trim: RotorTrim::Force,
        }
    }
}

/// Chordwise panels per blade the tier-1 vortex lattice accepts
/// (`cfd_core::potential::vlm::VlmSettings::CHORDWISE`).
pub const CHORDWISE_PANELS: [usize; 2] = [
    *VlmSettings::CHORDWISE.start(),
    *VlmSettings::CHORDWISE.end(),
];
/// Spanwise panels per blade the tier-1 vortex lattice accepts
/// (`VlmSettings::SPANWISE`).
pub const SPANWISE_PANELS: [usize; 2] =
    [*VlmSettings::SPANWISE.start(), *VlmSettings::SPANWISE.end()];
/// Largest cell counts of the blade mesher, span x chord x thickness
/// (`propeller_geom::SolidMeshOptions`).
pub const MESHER_MAX_CELLS: [usize; 3] = [
    *SolidMeshOptions::SPAN.end(),
    *SolidMeshOptions::CHORD.end(),
    *SolidMeshOptions::THICKNESS.end(),
];
/// Smallest `fidelity.fem_grid` counts, span x chord x thickness.
pub const FEM_GRID_MIN: [usize; 3] = [2, 2, 1];
/// Most cells (span x chord x thickness) of `fidelity.fem_grid`.
pub const MAX_FEM_CELLS: usize = 200_000;

/// Largest `fidelity.fem_grid` counts: the mesher's ([`MESHER_MAX_CELLS`]) over the mesh
/// study's finest scale ([`crate::studies::MESH_SCALES`]), so that every mesh of the study,
/// and the UR I3 check's finer blade ([`crate::rules::finer_grid`]), can be built. The study runs above quick fidelity and `brash run --fidelity` can raise
/// the level after parsing, so the bound holds at every level.
pub fn fem_grid_max() -> [usize; 3] {
    let finest = crate::studies::finest_mesh_scale();
    MESHER_MAX_CELLS.map(|m| (m as f64 / finest).floor() as usize)
}

impl FidelitySettings {
    fn validate(&self) -> Result<(), ScenarioError> {
        if let Some([c, s]) = self.panels {
            let within = |n: usize, [lo, hi]: [usize; 2]| (lo..=hi).contains(&n);
            if !(within(c, CHORDWISE_PANELS) && within(s, SPANWISE_PANELS)) {
                let [c0, c1] = CHORDWISE_PANELS;
                let [s0, s1] = SPANWISE_PANELS;
                return invalid(
                    "fidelity.panels",
                    format!("[{c}, {s}]"),
                    format!(
                        "[chordwise, spanwise] with chordwise in {c0}..={c1} and spanwise in \
                         {s0}..={s1} (the tier-1 vortex lattice's limits)"
                    ),
                );
            }
        }
        if let Some(n) = self.cells_per_diameter
            && !(4..=200).contains(&n)
        {
            return invalid("fidelity.cells_per_diameter", n, "must be in 4..=200");
        }
        if let Some(t) = self.run_in_s {
            positive("fidelity.run_in_s", t)?;
        }
        if let Some(w) = &self.edge_window
            && let Err(e) = w.validate()
        {
            return invalid("fidelity.edge_window", format!("{w:?}"), e.to_string());
        }
        if let Some(grid) = self.fem_grid {
            let max = fem_grid_max();
            let per_axis = (0..3).all(|k| (FEM_GRID_MIN[k]..=max[k]).contains(&grid[k]));
            // Checked: a product that overflows is simply too many cells.
            let cells = grid
                .iter()
                .try_fold(1usize, |acc, &n| acc.checked_mul(n))
                .unwrap_or(usize::MAX);
            if !(per_axis && cells <= MAX_FEM_CELLS) {
                let [a, b, c] = grid;
                return invalid(
                    "fidelity.fem_grid",
                    format!("[{a}, {b}, {c}]"),
                    format!(
                        "[span, chord, thickness] with span in {}..={}, chord in {}..={}, \
                         thickness in {}..={} (the blade mesher's {:?} cells over the mesh \
                         study's finest scale) and at most {MAX_FEM_CELLS} cells in all",
                        FEM_GRID_MIN[0],
                        max[0],
                        FEM_GRID_MIN[1],
                        max[1],
                        FEM_GRID_MIN[2],
                        max[2],
                        MESHER_MAX_CELLS
                    ),
                );
            }
        }
        Ok(())
    }
}

/// Finite-element options.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FemSettings {
    /// Element order: 1 (TET4) or 2 (TET10).
    pub order: u8,
    /// Radial strips of the seed's strip method (Table 9: 3, 7 or 11).
    pub strips: usize,
    /// Also solve the full-field load (no strip averaging), open water and ice.
    pub full_field: bool,
    /// Radius of the patch over which each DEM contact force is spread on the FEM surface,
    /// m; default: the ice particle's radius (see [`crate::ice::IceFlowOutcome::contact_pressure_on`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_footprint_radius: Option<f64>,
    /// How many of an ice run's most loaded instants (one per impact event) the strength
    /// stage tries as the critical one, taking the one of the largest full-field stress;
    /// 1 loads the blade at the most loaded instant alone (docs/workflow.md, "The ice
    /// stresses are one realisation").
    #[serde(default = "default_critical_candidates")]
    pub critical_candidates: usize,
    /// Re-solve each full-field ice case on a finer window of the blade about its contact at
    /// the leading or trailing edge under which the whole blade is most stressed, driven by
    /// the whole blade at its cuts, where that stress could be the blade's peak
    /// ([`crate::submodel::edge_case`]); the window's cells follow the fidelity level.
    #[serde(default = "yes")]
    pub edge_submodel: bool,
    /// With `edge_submodel`: window every candidate instant of an ice run while the critical
    /// one is picked, and pick by the larger of its whole-blade and window stress; `false`
    /// windows only the instant picked on the whole blade. About a window's cost (4 s quick)
    /// per candidate that passes the screen. On the default case the whole blade's pick
    /// missed a contact at J = 0.6 that its window puts at 4.27 MPa, 2.2 times the picked
    /// instant's 1.94 (docs/workflow.md, "Edge submodel").
    #[serde(default = "yes")]
    pub edge_submodel_every_candidate: bool,
}

/// The default of [`FemSettings::critical_candidates`].
fn default_critical_candidates() -> usize {
    6
}

impl Default for FemSettings {
    fn default() -> Self {
        Self {
            order: 2,
            strips: 7,
            full_field: true,
            contact_footprint_radius: None,
            critical_candidates: default_critical_candidates(),
            edge_submodel: true,
            edge_submodel_every_candidate: true,
        }
    }
}

/// The blade material: strength by `uri3_rules` library name, elastic constants given
/// here (defaults: NAB, seed Table 3).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialChoice {
    /// Library key of the strength data, e.g. `nab` (seed Table 3).
    pub name: String,
    /// Young's modulus, Pa.
    #[serde(default = "nab_young")]
    pub youngs_modulus: f64,
    /// Poisson ratio.
    #[serde(default = "nab_poisson")]
    pub poisson: f64,
    /// Density, kg/m³.
    #[serde(default = "nab_density")]
    pub density: f64,
}

fn nab_young() -> f64 {
    117.6e9
}

fn nab_poisson() -> f64 {
    0.34
}

fn nab_density() -> f64 {
    7600.0
}

impl Default for MaterialChoice {
    fn default() -> Self {
        Self {
            name: "nab".into(),
            youngs_modulus: nab_young(),
            poisson: nab_poisson(),
            density: nab_density(),
        }
    }
}

/// The UR I3 rule check at full scale.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RuleSettings {
    /// Polar class, `PC1` … `PC7`.
    pub class: String,
    /// Full-scale diameter, m (seed Table 2: 3.19 m).
    pub full_scale_diameter: f64,
    /// Full-scale shaft speed, rev/s; `None` scales the model speed by Froude similarity.
    #[serde(default)]
    pub full_scale_rps: Option<f64>,
    /// `"fixed"` (default) or `"controllable"` pitch: the rule's design speed (FP 85 % of
    /// the nominal, CP the nominal) and, for CP, the spindle torque (I3.4.4.1, I3.4.4.6).
    #[serde(default)]
    pub pitch: uri3_rules::PitchType,
    /// `"open"` (default) or `"ducted"`: the rule's loads and load cases (I3.4.4.1-3), and
    /// whether the trailing edge is checked (I3.6.5).
    #[serde(default)]
    pub arrangement: uri3_rules::Arrangement,
    /// A controllable-pitch blade's spindle axis, `[x, y]` in m at full scale: the axis runs
    /// parallel to blade 0's reference line (z) through (x, y), x along the shaft
    /// (downstream), y across it. The default `[0.0, 0.0]` is the reference line itself,
    /// through the shaft centre. Each component lies within half the full-scale diameter.
    #[serde(default)]
    pub spindle_axis: [f64; 2],
    /// Where the propeller sits, for N_ice (I3.4.3): `"centre_bow_first"` (default, k1 1),
    /// `"wing_bow_first"` (2), `"pulling_or_stern_first"` (3), or `{ custom = k1 }`. The
    /// defaults of k1 are not confirmed against the rule text.
    #[serde(default = "centre_bow_first")]
    pub location: uri3_rules::PropellerLocation,
    /// The material's fatigue data for the full fatigue check (I3.6.4), as a table
    /// `[rules.fatigue]` with `sigma_exp_mpa`, `reduction_factor`, `sn_slope_m` and
    /// `required_sf`, none of them confirmed from the rule text; without it the run gives
    /// the fatigue amplitude alone.
    #[serde(default)]
    pub fatigue: Option<uri3_rules::FatigueInputs>,
}

fn centre_bow_first() -> uri3_rules::PropellerLocation {
    uri3_rules::PropellerLocation::CentreBowFirst
}

impl Default for RuleSettings {
    fn default() -> Self {
        Self {
            class: "PC5".into(),
            full_scale_diameter: 3.19,
            full_scale_rps: None,
            pitch: uri3_rules::PitchType::Fixed,
            arrangement: uri3_rules::Arrangement::Open,
            spindle_axis: [0.0, 0.0],
            location: centre_bow_first(),
            fatigue: None,
        }
    }
}

/// Outputs.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSettings {
    /// Write VTU/VTP files for ParaView.
    pub vtk: bool,
    /// Write SVG plots.
    pub plots: bool,
    /// ParaView frames per ice-flow run (0..=[`MAX_FRAMES`], default 0): evenly spaced over
    /// the run, each the spheres, the propeller at its pose (with each triangle's impulse
    /// and its mean contact force since the frame before) and the two flow planes in
    /// `frames_{tag}/`, collected in `frames_{tag}.pvd` for ParaView's animation.
    #[serde(default)]
    pub frames: usize,
}

impl Default for OutputSettings {
    fn default() -> Self {
        Self {
            vtk: true,
            plots: true,
            frames: 0,
        }
    }
}

/// Most ParaView frames per ice-flow run (`output.frames`): a frame of the default scene is
/// about 1 MB, so 1000 frames of four points are a few GB.
pub const MAX_FRAMES: usize = 1000;

impl Scenario {
    /// The embedded default: the seed paper's case.
    pub fn seed_default() -> Self {
        Self::from_toml_str(SEED_DEFAULT_TOML).expect("the embedded default scenario is valid")
    }

    /// Parses and validates a scenario from TOML text. A propeller file named by a relative
    /// path is read relative to the working folder, as a run would read it.
    pub fn from_toml_str(text: &str) -> Result<Self, ScenarioError> {
        let scenario = Self::parse(text)?;
        scenario.validate_propeller()?;
        Ok(scenario)
    }

    /// Reads, parses and validates a scenario file. Relative propeller paths are resolved
    /// against the file's folder.
    pub fn from_file(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|source| ScenarioError::Io {
            path: path.to_owned(),
            source,
        })?;
        let mut scenario = Self::parse(&text)?;
        let spec = &scenario.propeller.spec;
        if !spec.contains(':') {
            let base = path.parent().unwrap_or(Path::new("."));
            scenario.propeller.spec = base.join(spec).to_string_lossy().into_owned();
        }
        scenario.validate_propeller()?;
        Ok(scenario)
    }

    /// The TOML parsed and its field ranges checked ([`Scenario::validate`]).
    fn parse(text: &str) -> Result<Self, ScenarioError> {
        let scenario: Scenario = toml::from_str(text)?;
        scenario.validate()?;
        Ok(scenario)
    }

    /// Resolves `propeller.spec` and checks the limits that depend on the propeller
    /// ([`Scenario::validate_for`]).
    fn validate_propeller(&self) -> Result<(), ScenarioError> {
        if let Some(d) = self.propeller.diameter_m {
            positive("propeller.diameter_m", d)?;
        }
        let prop = self.propeller().or_else(|e| {
            invalid(
                "propeller.spec",
                format!("{:?}", self.propeller.spec),
                format!("must name a propeller Brash can build: {e}"),
            )
        })?;
        self.validate_for(&prop)
    }

    /// The scenario's propeller: `propeller.spec` resolved
    /// ([`crate::workflow::resolve_propeller`]), scaled to `propeller.diameter_m` when given.
    pub fn propeller(&self) -> Result<propeller_geom::Propeller, crate::error::BrashError> {
        let prop = crate::workflow::resolve_propeller(&self.propeller.spec)?;
        match self.propeller.diameter_m {
            Some(d) => crate::rules::scaled(&prop, d),
            None => Ok(prop),
        }
    }

    /// The ice condition, if ice is present.
    pub fn active_ice(&self) -> Option<&Ice> {
        self.ice.as_ref().filter(|ice| ice.enabled)
    }

    /// The blade as the hydrodynamic tiers see it: `prop` sampled, with
    /// `propeller.camber_effectiveness` applied (0.75 by default with
    /// `propeller.wageningen_calibration`).
    pub fn hydro_blade(
        &self,
        prop: &propeller_geom::Propeller,
    ) -> Result<cfd_core::potential::BladeDescription, cfd_core::potential::HydroError> {
        let blade = cfd_core::potential::BladeDescription::from_propeller(prop)?;
        let calibrated = self
            .propeller
            .wageningen_calibration
            .then_some(cfd_core::potential::section::WAGENINGEN_CAMBER_EFFECTIVENESS);
        match self.propeller.camber_effectiveness.or(calibrated) {
            Some(eta) => blade.with_camber_effectiveness(eta),
            None => Ok(blade),
        }
    }

    /// The contact footprint radius, m: `fem.contact_footprint_radius`, or the ice particle's
    /// radius; 0 without ice (no contact load to spread).
    pub fn contact_footprint_radius(&self) -> f64 {
        self.fem.contact_footprint_radius.unwrap_or_else(|| {
            self.active_ice()
                .map_or(0.0, |ice| 0.5 * ice.particle_diameter)
        })
    }

    /// Checks every range that does not depend on the propeller; the error names the field
    /// and its limit. [`Scenario::validate_for`] checks the rest.
    pub fn validate(&self) -> Result<(), ScenarioError> {
        positive("water.density", self.water.density)?;
        positive("water.viscosity", self.water.viscosity)?;
        finite("water.gravity", self.water.gravity)?;
        positive("water.ambient_pressure", self.water.ambient_pressure)?;
        non_negative("water.vapour_pressure", self.water.vapour_pressure)?;
        if self.water.vapour_pressure >= self.water.ambient_pressure {
            return invalid(
                "water.vapour_pressure",
                self.water.vapour_pressure,
                "must be below water.ambient_pressure (the water would boil)",
            );
        }
        if let Some(depth) = self.operation.shaft_depth {
            non_negative("operation.shaft_depth", depth)?;
        }
        positive("operation.rps", self.operation.rps)?;
        if let Some(eta) = self.propeller.camber_effectiveness
            && !(eta.is_finite() && (0.05..=1.5).contains(&eta))
        {
            return invalid(
                "propeller.camber_effectiveness",
                eta,
                "must be in [0.05, 1.5]",
            );
        }
        for (field, js) in [
            ("operation.open_water_j", &self.operation.open_water_j),
            ("operation.ice_j", &self.operation.ice_j),
        ] {
            if let Some(&j) = js
                .iter()
                .find(|j| !(j.is_finite() && (0.0..=2.0).contains(*j)))
            {
                return invalid(field, j, "each J must be in [0, 2]");
            }
        }
        if self.operation.open_water_j.is_empty() {
            return invalid("operation.open_water_j", "[]", "at least one J is needed");
        }
        if let Some(ice) = self.active_ice() {
            validate_ice(ice)?;
        }
        self.fidelity.validate()?;
        if !(1..=2).contains(&self.fem.order) {
            return invalid("fem.order", self.fem.order, "must be 1 (TET4) or 2 (TET10)");
        }
        if !(1..=40).contains(&self.fem.strips) {
            return invalid("fem.strips", self.fem.strips, "must be in 1..=40");
        }
        if !(1..=50).contains(&self.fem.critical_candidates) {
            return invalid(
                "fem.critical_candidates",
                self.fem.critical_candidates,
                "must be in 1..=50",
            );
        }
        if let Some(a) = self.fem.contact_footprint_radius {
            positive("fem.contact_footprint_radius", a)?;
        }
        solid_stiffness("material.youngs_modulus", self.material.youngs_modulus)?;
        solid_density("material.density", self.material.density)?;
        if !(self.material.poisson.is_finite() && (0.0..0.5).contains(&self.material.poisson)) {
            return invalid(
                "material.poisson",
                self.material.poisson,
                "must be in [0, 0.5)",
            );
        }
        // The strength data and the class come from uri3-rules' own tables, so a name the
        // rule check would refuse is refused here, before any stage runs.
        if let Err(e) = uri3_rules::Material::from_library(&self.material.name) {
            return invalid(
                "material.name",
                format!("{:?}", self.material.name),
                e.to_string(),
            );
        }
        if let Err(e) = self.rules.class.parse::<uri3_rules::IceClass>() {
            return invalid(
                "rules.class",
                format!("{:?}", self.rules.class),
                e.to_string(),
            );
        }
        if self.output.frames > MAX_FRAMES {
            return invalid(
                "output.frames",
                self.output.frames,
                format!("must be in 0..={MAX_FRAMES}"),
            );
        }
        positive("rules.full_scale_diameter", self.rules.full_scale_diameter)?;
        if let Some(n) = self.rules.full_scale_rps {
            positive("rules.full_scale_rps", n)?;
        }
        if let uri3_rules::PropellerLocation::Custom(k1) = self.rules.location {
            positive("rules.location.custom", k1)?;
        }
        if let Some(f) = &self.rules.fatigue {
            positive("rules.fatigue.sigma_exp_mpa", f.sigma_exp_mpa)?;
            positive("rules.fatigue.reduction_factor", f.reduction_factor)?;
            positive("rules.fatigue.sn_slope_m", f.sn_slope_m)?;
            positive("rules.fatigue.required_sf", f.required_sf)?;
        }
        let radius = 0.5 * self.rules.full_scale_diameter;
        for (field, v) in ["rules.spindle_axis[0]", "rules.spindle_axis[1]"]
            .into_iter()
            .zip(self.rules.spindle_axis)
        {
            if !(v.is_finite() && v.abs() <= radius) {
                return invalid(
                    field,
                    v,
                    format!("must be finite and within half the full-scale diameter, {radius} m"),
                );
            }
        }
        Ok(())
    }

    /// Checks the limits that depend on the propeller `prop` or on the shaft speed checked
    /// against it: the tip speed ([`MAX_TIP_SPEED`]), the release window in revolutions
    /// ([`MAX_WINDOW_REVOLUTIONS`]) and the spheres it asks for ([`MAX_REQUESTED_SPHERES`]),
    /// and the ice particle's size against the diameter ([`MAX_PARTICLE_DIAMETER_RATIO`]). The constructors call it with the propeller of
    /// `propeller.spec`.
    pub fn validate_for(&self, prop: &propeller_geom::Propeller) -> Result<(), ScenarioError> {
        let d = prop.diameter();
        let tip_speed = std::f64::consts::PI * self.operation.rps * d;
        if tip_speed > MAX_TIP_SPEED {
            return invalid(
                "operation.rps",
                self.operation.rps,
                format!(
                    "the tip speed pi n D must be at most {MAX_TIP_SPEED} m/s (a tenth of the \
                     speed of sound in water; the flow solver is incompressible): n <= {:.1} \
                     rev/s for D = {d} m, where this gives {tip_speed:.3e} m/s",
                    MAX_TIP_SPEED / (std::f64::consts::PI * d)
                ),
            );
        }
        if let Some(ice) = self.active_ice() {
            // After the tip speed: a shaft speed beyond it would make any window too long.
            let rps = self.operation.rps;
            let [t0, t1] = ice.injector.window_s;
            let revolutions = (t1 - t0) * rps;
            if revolutions > MAX_WINDOW_REVOLUTIONS {
                return invalid(
                    "ice.injector.window_s",
                    format!("[{t0}, {t1}]"),
                    format!(
                        "the window t1 - t0 must last at most {MAX_WINDOW_REVOLUTIONS} shaft \
                         revolutions, t1 - t0 <= {:.4} s at operation.rps = {rps} (this one \
                         lasts {revolutions:.3e} revolutions)",
                        MAX_WINDOW_REVOLUTIONS / rps
                    ),
                );
            }
            let spheres = ice.injector.rate_per_s * (t1 - t0);
            if spheres > MAX_REQUESTED_SPHERES {
                return invalid(
                    "ice.injector.rate_per_s",
                    ice.injector.rate_per_s,
                    format!(
                        "rate_per_s x (t1 - t0) must ask for at most {MAX_REQUESTED_SPHERES:.0e} \
                         spheres, here {spheres:.3e}"
                    ),
                );
            }
            let max = MAX_PARTICLE_DIAMETER_RATIO * d;
            if ice.particle_diameter > max {
                return invalid(
                    "ice.particle_diameter",
                    ice.particle_diameter,
                    format!(
                        "must be at most D / 9 = {max:.4} m for this propeller (D = {d} m): \
                         the coupling grid's cells span three particle diameters, and the \
                         rotor disk needs at least three of them across"
                    ),
                );
            }
        }
        Ok(())
    }
}

/// Largest blade tip speed pi n D, m/s: a tenth of the speed of sound in water (1480 m/s),
/// below which the incompressible flow of every tier holds. Ice-class ship propellers turn
/// at 30-45 m/s, the seed's model at 6.9 m/s.
pub const MAX_TIP_SPEED: f64 = 148.0;

/// Largest ice particle diameter over the propeller diameter: the coupling grid's cells are
/// three particle diameters (the seed's "cell cluster"), and three of them across the rotor
/// disk are the fewest that still resolve the ice loading over it, so d <= D / 9. The seed's
/// ice is D / 44.
pub const MAX_PARTICLE_DIAMETER_RATIO: f64 = 1.0 / 9.0;

/// Longest release window, in shaft revolutions (`ice.injector.window_s` times
/// `operation.rps`). The seed releases over 1.2 revolutions; at the quick grid's 57 coupling
/// steps per revolution, 100 revolutions already take hours per point on two cores.
pub const MAX_WINDOW_REVOLUTIONS: f64 = 100.0;

/// Most spheres one release may ask for (`ice.injector.rate_per_s` times the window
/// length). The seed asks for 1152; a million is beyond what the DEM finishes on a
/// workstation within the window limit.
pub const MAX_REQUESTED_SPHERES: f64 = 1.0e6;

/// Most independent runs of one ice point (`ice.realisations`).
pub const MAX_REALISATIONS: usize = 8;

fn validate_ice(ice: &Ice) -> Result<(), ScenarioError> {
    if !(1..=MAX_REALISATIONS).contains(&ice.realisations) {
        return invalid(
            "ice.realisations",
            ice.realisations,
            format!("must be in 1..={MAX_REALISATIONS}"),
        );
    }
    positive("ice.particle_diameter", ice.particle_diameter)?;
    solid_density("ice.density", ice.density)?;
    solid_stiffness("ice.youngs_modulus", ice.youngs_modulus)?;
    if !(ice.poisson.is_finite() && (0.0..0.5).contains(&ice.poisson)) {
        return invalid("ice.poisson", ice.poisson, "must be in [0, 0.5)");
    }
    for (field, pair) in [
        ("ice.particle_particle", &ice.particle_particle),
        ("ice.particle_wall", &ice.particle_wall),
    ] {
        let ok = |v: f64, hi: f64| v.is_finite() && v > 0.0 && v <= hi;
        let valid = pair.friction.is_finite()
            && pair.friction >= 0.0
            && ok(pair.restitution_normal, 1.0)
            && ok(pair.restitution_tangential, 1.0);
        if !valid {
            return invalid(
                field,
                format!("{pair:?}"),
                "friction >= 0 and restitutions in (0, 1]",
            );
        }
    }
    let inj = &ice.injector;
    if inj.rows == 0 || inj.columns == 0 {
        return invalid(
            "ice.injector.rows/columns",
            format!("{}x{}", inj.rows, inj.columns),
            "must be >= 1",
        );
    }
    let [r0, r1] = inj.r_over_r;
    if !(r0.is_finite() && r1.is_finite() && 0.0 < r0 && r0 < r1 && r1 <= 1.0) {
        return invalid(
            "ice.injector.r_over_r",
            format!("[{r0}, {r1}]"),
            "0 < r0 < r1 <= 1",
        );
    }
    positive("ice.injector.distance_diameters", inj.distance_diameters)?;
    positive("ice.injector.rate_per_s", inj.rate_per_s)?;
    let [t0, t1] = inj.window_s;
    if !(t0.is_finite() && t1.is_finite() && 0.0 <= t0 && t0 < t1) {
        return invalid(
            "ice.injector.window_s",
            format!("[{t0}, {t1}]"),
            "0 <= t0 < t1",
        );
    }
    if let Some(v) = inj.initial_speed {
        finite("ice.injector.initial_speed", v)?;
    }
    if let Some(c) = inj.concentration
        && !(c.is_finite() && 0.0 < c && c <= MAX_STREAM_CONCENTRATION)
    {
        return invalid(
            "ice.injector.concentration",
            c,
            "0 < concentration <= 0.5 (spheres one diameter apart pack to pi/6 = 0.52)",
        );
    }
    Ok(())
}

fn invalid<T>(
    field: &'static str,
    value: impl ToString,
    limit: impl Into<Cow<'static, str>>,
) -> Result<T, ScenarioError> {
    Err(ScenarioError::Invalid {
        field,
        value: value.to_string(),
        limit: limit.into(),
    })
}

fn positive(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        invalid(field, v, "must be finite and > 0")
    }
}

/// A Young's modulus, Pa: > 0 and at most fem-tet's [`fem_tet::Material::MAX_YOUNG`],
/// above any solid's.
fn solid_stiffness(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    positive(field, v)?;
    if v > fem_tet::Material::MAX_YOUNG {
        return invalid(field, v, "must be at most 1e13 Pa, above any solid's");
    }
    Ok(())
}

/// A density, kg/m^3: > 0 and at most [`fem_tet::Material::MAX_DENSITY`], above any
/// solid's.
fn solid_density(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    positive(field, v)?;
    if v > fem_tet::Material::MAX_DENSITY {
        return invalid(field, v, "must be at most 1e5 kg/m^3, above any solid's");
    }
    Ok(())
}

fn non_negative(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        invalid(field, v, "must be finite and >= 0")
    }
}

fn finite(field: &'static str, v: f64) -> Result<(), ScenarioError> {
    if v.is_finite() {
        Ok(())
    } else {
        invalid(field, v, "must be finite")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_scenario_is_the_seed_case() {
        let s = Scenario::seed_default();
        assert_eq!(s.operation.rps, 10.0);
        assert_eq!(s.operation.ice_j, vec![0.4, 0.5, 0.6]);
        assert!(s.operation.bollard);
        let ice = s.active_ice().expect("ice is on");
        assert_eq!(ice.particle_diameter, 0.005);
        assert_eq!((ice.injector.rows, ice.injector.columns), (4, 30));
        assert_eq!(ice.particle_wall.friction, 0.05);
    }

    #[test]
    fn camber_effectiveness_reaches_the_hydrodynamic_blade_and_is_checked() {
        let spec = r#"spec = "builtin:p1489r-surrogate""#;
        let text = SEED_DEFAULT_TOML.replace(spec, &format!("{spec}\ncamber_effectiveness = 0.75"));
        let s = Scenario::from_toml_str(&text).unwrap();
        let prop = crate::workflow::resolve_propeller(&s.propeller.spec).unwrap();
        let (plain, seen) = (
            Scenario::seed_default().hydro_blade(&prop).unwrap(),
            s.hydro_blade(&prop).unwrap(),
        );
        for (a, b) in plain.sections.iter().zip(&seen.sections) {
            for (f, g) in a.camber.iter().zip(&b.camber) {
                assert!((g - 0.75 * f).abs() < 1e-15);
            }
        }
        let bad = SEED_DEFAULT_TOML.replace(spec, &format!("{spec}\ncamber_effectiveness = 0.0"));
        let err = Scenario::from_toml_str(&bad).unwrap_err().to_string();
        assert!(err.contains("propeller.camber_effectiveness"), "{err}");
    }

    #[test]
    fn wageningen_calibration_sets_tier_1_and_the_camber_effectiveness() {
        let spec = r#"spec = "builtin:p1489r-surrogate""#;
        let on = |extra: &str| {
            let text = SEED_DEFAULT_TOML.replace(
                spec,
                &format!("{spec}\nwageningen_calibration = true{extra}"),
            );
            Scenario::from_toml_str(&text).unwrap()
        };
        let prop =
            crate::workflow::resolve_propeller(&Scenario::seed_default().propeller.spec).unwrap();
        let plain = Scenario::seed_default().hydro_blade(&prop).unwrap();
        for (s, eta) in [(on(""), 0.75), (on("\ncamber_effectiveness = 0.9"), 0.9)] {
            assert!(s.propeller.wageningen_calibration);
            let seen = s.hydro_blade(&prop).unwrap();
            for (a, b) in plain.sections.iter().zip(&seen.sections) {
                for (f, g) in a.camber.iter().zip(&b.camber) {
                    assert!((g - eta * f).abs() < 1e-15);
                }
            }
        }
        assert!(!Scenario::seed_default().propeller.wageningen_calibration);
    }

    #[test]
    fn hub_image_is_read_and_checked() {
        let spec = r#"spec = "builtin:p1489r-surrogate""#;
        let with = |line: &str| SEED_DEFAULT_TOML.replace(spec, &format!("{spec}\n{line}"));
        assert!(!Scenario::seed_default().propeller.hub_image);
        let s = Scenario::from_toml_str(&with("hub_image = true")).unwrap();
        assert!(s.propeller.hub_image);
        let err = Scenario::from_toml_str(&with("hub_image = 1"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("hub_image"), "{err}");
    }

    #[test]
    fn aligned_wake_is_read_and_checked() {
        let spec = r#"spec = "builtin:p1489r-surrogate""#;
        let with = |line: &str| SEED_DEFAULT_TOML.replace(spec, &format!("{spec}\n{line}"));
        assert!(!Scenario::seed_default().propeller.aligned_wake);
        let s = Scenario::from_toml_str(&with("aligned_wake = true")).unwrap();
        assert!(s.propeller.aligned_wake);
        let err = Scenario::from_toml_str(&with("aligned_wake = \"yes\""))
            .unwrap_err()
            .to_string();
        assert!(err.contains("aligned_wake"), "{err}");
    }

    #[test]
    fn rotor_trim_is_read_and_checked() {
        assert_eq!(
            Scenario::seed_default().fidelity.rotor_trim,
            RotorTrim::Force
        );
        let text =
            SEED_DEFAULT_TOML.replace("[fidelity]", "[fidelity]\nrotor_trim = \"circulation\"");
        let s = Scenario::from_toml_str(&text).unwrap();
        assert_eq!(
            s.fidelity.rotor_trim.target(),
            cfd_core::rotor::TrimTarget::Circulation
        );
        let bad = SEED_DEFAULT_TOML.replace("[fidelity]", "[fidelity]\nrotor_trim = \"lift\"");
        let err = Scenario::from_toml_str(&bad).unwrap_err().to_string();
        assert!(err.contains("rotor_trim") || err.contains("lift"), "{err}");
    }

    #[test]
    fn unknown_key_is_named() {
        let text = SEED_DEFAULT_TOML.replace("[water]", "[water]\ntemprature = 4.0");
        let err = Scenario::from_toml_str(&text).unwrap_err().to_string();
        assert!(err.contains("temprature"), "{err}");
    }

    #[test]
    fn bad_values_name_the_field() {
        let text = SEED_DEFAULT_TOML.replace("rps = 10.0", "rps = -1.0");
        let err = Scenario::from_toml_str(&text).unwrap_err().to_string();
        assert!(err.contains("operation.rps"), "{err}");
        let text =
            SEED_DEFAULT_TOML.replace("particle_diameter = 0.005", "particle_diameter = nan");
        let err = Scenario::from_toml_str(&text).unwrap_err().to_string();
        assert!(err.contains("ice.particle_diameter"), "{err}");
        let text = SEED_DEFAULT_TOML.replace("concentration = 0.2", "concentration = 0.7");
        let err = Scenario::from_toml_str(&text).unwrap_err().to_string();
        assert!(err.contains("ice.injector.concentration"), "{err}");
    }

    #[test]
    fn cavitation_inputs_default_and_are_checked() {
        let s = Scenario::seed_default();
        assert_eq!(
            (s.water.ambient_pressure, s.water.vapour_pressure),
            (101_325.0, 2339.0)
        );
        assert_eq!(s.operation.shaft_depth_for(0.22), 0.22);
        let floor = crate::workflow::cavitation_floor(&s, 0.22).unwrap();
        assert!((floor - (2339.0 - 101_325.0 - 1000.0 * 9.81 * 0.22)).abs() < 1e-9);
        for (from, to, field) in [
            (
                "vapour_pressure = 2339.0",
                "vapour_pressure = 2e5",
                "water.vapour_pressure",
            ),
            (
                "vapour_pressure = 2339.0",
                "vapour_pressure = -1.0",
                "water.vapour_pressure",
            ),
            (
                "ambient_pressure = 101325.0",
                "ambient_pressure = nan",
                "water.ambient_pressure",
            ),
            (
                "# shaft_depth = 0.22",
                "shaft_depth = -0.5",
                "operation.shaft_depth",
            ),
        ] {
            assert!(SEED_DEFAULT_TOML.contains(from), "{from}");
            let text = SEED_DEFAULT_TOML.replace(from, to);
            let err = Scenario::from_toml_str(&text).unwrap_err().to_string();
            assert!(err.contains(field), "{to}: {err}");
        }
        let text = SEED_DEFAULT_TOML.replace("# shaft_depth = 0.22", "shaft_depth = 0.5");
        let deep = Scenario::from_toml_str(&text).unwrap();
        assert_eq!(deep.operation.shaft_depth_for(0.22), 0.5);
    }

    #[test]
    fn scenario_files_parse_and_the_default_is_the_embedded_one() {
        for name in ["seed-default", "seed-patch"] {
            let path = format!("{}/data/scenarios/{name}.toml", env!("CARGO_MANIFEST_DIR"));
            let s = Scenario::from_file(Path::new(&path)).unwrap();
            let c = s.ice.as_ref().unwrap().injector.concentration;
            assert_eq!(c.is_some(), name == "seed-default", "{name}");
        }
        let embedded = Scenario::seed_default();
        assert_eq!(embedded.ice.unwrap().injector.concentration, Some(0.2));
    }
}
