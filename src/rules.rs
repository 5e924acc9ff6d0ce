//! The UR I3 standard check on the FEM blade: the rule's load cases at full scale, each a
//! uniform pressure on its patch (I3.4.4.3), the blade clamped at the root, SF per case
//! against sigma_ref (I3.6.3, seed eq. 19), and the case that governs; the fatigue stress
//! amplitude of the forward-backward case pairs (I3.6.4), each case's spindle torque
//! (I3.4.4.6), and the edge and tip thickness the rule asks of the same blade (I3.6.5).

use crate::blade::{BladeFem, WettedFace};
use crate::error::BrashError;
use crate::results::StrengthCase;
use fem_tet::{ElementOrder, Material};
use propeller_geom::{ChordFrom, Patch, Propeller};
use serde::Serialize;
use uri3_rules::{
    Edge, EdgeCheck, Edition, FromEdge, IceClass, IceLoads, PropellerData, Side, TipThickness,
};

/// The full-scale rule check of one blade.
#[derive(Debug, Clone, Serialize)]
pub struct RuleCheck {
    /// Polar class.
    pub class: String,
    /// Full-scale diameter, m.
    pub diameter_m: f64,
    /// Shaft speed used for the loads, rps.
    pub rps: f64,
    /// Fixed or controllable pitch.
    pub pitch: uri3_rules::PitchType,
    /// Open or ducted.
    pub arrangement: uri3_rules::Arrangement,
    /// Fb, kN.
    pub fb_kn: f64,
    /// Ff, kN.
    pub ff_kn: f64,
    /// sigma_ref, MPa.
    pub sigma_ref_mpa: f64,
    /// One FEM result per load case.
    pub cases: Vec<StrengthCase>,
    /// Uniform patch pressure per case, MPa.
    pub patch_pressure_mpa: Vec<f64>,
    /// The governing case (lowest SF).
    pub governing_case: String,
    /// Required SF (1.5).
    pub required_safety_factor: f64,
    /// The rule's own simplified root stress sigma_st = C1 M_bl / (100 c t^2) with the
    /// default C1 = 1.6 (I3.6.3) on the same blade's root section, MPa: the beam estimate
    /// the FEM peak is judged against.
    pub beam_root_stress_mpa: f64,
    /// Edge and tip thickness of the full-scale blade against I3.6.5.
    pub edges: EdgeCheck,
    /// The fatigue stress amplitude of the load-case pairs (I3.6.4).
    pub fatigue: Option<FatigueAmplitude>,
    /// The number of ice loads over the service life, N_ice (I3.4.3), of the inputs'
    /// location and the nominal shaft speed.
    pub n_ice: f64,
    /// The full fatigue check on that amplitude (I3.6.4), when the inputs give the
    /// material's fatigue data ([`RuleInputs::fatigue`]).
    pub fatigue_check: Option<uri3_rules::FatigueCheck>,
    /// The fatigue exemption of the material (I3.6.4), decided when the fatigue data give
    /// its sigma_Exp; [`uri3_rules::FatigueExemption::requirement_met`] joins it with the
    /// full check.
    pub fatigue_exemption: uri3_rules::FatigueExemption,
    /// The same cases on a finer blade mesh.
    pub mesh_check: RuleMeshCheck,
    /// Qsmax of a controllable-pitch propeller (I3.4.4.6), from the cases' torques about
    /// the spindle axis, at least 0.25 F c0.7.
    pub spindle_torque: Option<uri3_rules::SpindleTorque>,
    /// The spindle axis the torques are taken about: parallel to z through (x, y), m.
    pub spindle_axis_m: [f64; 2],
}

/// Inputs of the rule check.
#[derive(Debug, Clone)]
pub struct RuleInputs<'a> {
    /// The model-scale (or any-scale) propeller; it is scaled to `diameter_m`.
    pub propeller: &'a Propeller,
    /// Polar class name, `PC1`…`PC7`.
    pub class: &'a str,
    /// Full-scale diameter, m.
    pub diameter_m: f64,
    /// Full-scale shaft speed, rps.
    pub rps: f64,
    /// Fixed or controllable pitch.
    pub pitch: uri3_rules::PitchType,
    /// Open or ducted.
    pub arrangement: uri3_rules::Arrangement,
    /// Blade material strength (sigma_ref).
    pub strength: &'a uri3_rules::Material,
    /// The FEM blade.
    pub fem: FemBlade,
    /// Where to write the load cases' stress fields (VTU), if anywhere.
    pub vtu: Option<&'a std::path::Path>,
    /// A controllable-pitch blade's spindle axis, parallel to blade 0's reference line
    /// (z), through (x, y) = this, m at full scale; `[0.0, 0.0]` is the reference line
    /// itself, through the shaft centre.
    pub spindle_axis_m: [f64; 2],
    /// Where the propeller sits: the location factor k1 of N_ice (I3.4.3).
    pub location: uri3_rules::PropellerLocation,
    /// The material's fatigue data for the full fatigue check (I3.6.4), none of them
    /// confirmed from the rule text; `None` gives the amplitude alone.
    pub fatigue: Option<uri3_rules::FatigueInputs>,
}

/// Runs every load case of the class on the full-scale FEM blade.
pub fn check(inputs: &RuleInputs<'_>) -> Result<RuleCheck, BrashError> {
    let full = scaled(inputs.propeller, inputs.diameter_m)?;
    let class: IceClass = inputs.class.parse()?;
    let edition = Edition::Ur2007Corr1;
    let r07 = full.section(0.7);
    let data = PropellerData::new(
        class,
        inputs.diameter_m,
        full.hub_ratio(),
        full.expanded_area_ratio(),
        full.blades() as u32,
        inputs.rps,
    )?
    .with_section_07(
        r07.pitch_m / inputs.diameter_m,
        r07.thickness_max_m / inputs.diameter_m,
    )
    .with_chord_07_m(r07.chord_m)
    .with_pitch_type(inputs.pitch)
    .with_arrangement(inputs.arrangement);
    let loads = IceLoads::compute(&data, edition)?;
    let sigma_ref = inputs.strength.sigma_ref_mpa(edition);
    let run = load_cases(&full, &loads, sigma_ref, &inputs.fem, inputs.vtu)?;
    let mesh_check = mesh_check(&full, &loads, sigma_ref, &inputs.fem, &run)?;
    let spindle_torque = match inputs.pitch {
        uri3_rules::PitchType::Controllable => Some(loads.spindle_torque(
            r07.chord_m,
            &spindle_arms(&loads, &run.spindle_torque_about_knm(inputs.spindle_axis_m)),
        )?),
        uri3_rules::PitchType::Fixed => None,
    };
    let open = inputs.arrangement == uri3_rules::Arrangement::Open;
    let n_ice = uri3_rules::n_ice(edition, class, inputs.rps, inputs.location)?;
    let fatigue_exemption = uri3_rules::FatigueExemption::new(
        edition,
        inputs.arrangement,
        sigma_ref,
        n_ice,
        inputs.fatigue.map(|f| f.sigma_exp_mpa),
    )?;
    let fatigue_check = match (&inputs.fatigue, &run.fatigue) {
        (Some(data), Some(amplitude)) => {
            let spectrum = uri3_rules::WeibullSpectrum::new(edition, inputs.arrangement, n_ice)?;
            Some(uri3_rules::FatigueCheck::new(
                &spectrum,
                amplitude.sigma_ice_max_mpa,
                data,
            )?)
        }
        _ => None,
    };
    let RuleCases {
        cases,
        patch_pressure_mpa,
        fatigue,
        ..
    } = run;
    Ok(RuleCheck {
        class: inputs.class.to_uppercase(),
        diameter_m: inputs.diameter_m,
        rps: inputs.rps,
        pitch: inputs.pitch,
        arrangement: inputs.arrangement,
        fb_kn: loads.fb_kn,
        ff_kn: loads.ff_kn,
        sigma_ref_mpa: sigma_ref,
        governing_case: governing(&cases),
        cases,
        patch_pressure_mpa,
        fatigue,
        n_ice,
        fatigue_check,
        fatigue_exemption,
        required_safety_factor: edition.tables().strength.required_sf,
        beam_root_stress_mpa: beam_root_stress_mpa(&full, &loads)?,
        edges: edge_check(&full, class, sigma_ref, open)?,
        mesh_check,
        spindle_torque,
        spindle_axis_m: inputs.spindle_axis_m,
    })
}

/// The FEM model of a blade for the rule's load cases.
#[derive(Debug, Clone, Copy)]
pub struct FemBlade {
    /// Blade elastic constants.
    pub elastic: Material,
    /// Mapped grid, span × chord × thickness.
    pub grid: [usize; 3],
    /// Element order.
    pub order: ElementOrder,
}

/// The blade load cases on the FEM blade (I3.4.4.3, I3.6.3) and the fatigue stress amplitude
/// of their forward-backward pairs (I3.6.4).
#[derive(Debug, Clone, Serialize)]
pub struct RuleCases {
    /// One result per load case; `case` names it.
    pub cases: Vec<StrengthCase>,
    /// Each case's uniform pressure on its patch of the FEM blade's wetted surface, MPa.
    pub patch_pressure_mpa: Vec<f64>,
    /// The largest fatigue stress amplitude of the pairs the arrangement has.
    pub fatigue: Option<FatigueAmplitude>,
    /// Each case's torque about the z axis through the shaft centre, kNm (see
    /// [`spindle_torque_knm`]; [`RuleCases::spindle_torque_about_knm`] moves the axis).
    pub spindle_torque_knm: Vec<f64>,
    /// Each case's resultant force on the blade, kN, in blade 0's frame ([`patch_force_kn`]).
    pub patch_force_kn: Vec<[f64; 3]>,
    /// Each case's peak von Mises stress in the root area (r/R < 0.5), MPa; `None` for a
    /// blade with no element there (a hub above 0.5 R).
    pub root_area_von_mises_mpa: Vec<Option<f64>>,
}

impl RuleCases {
    /// The largest peak von Mises stress over the cases, MPa (the governing case's).
    pub fn peak_von_mises_mpa(&self) -> f64 {
        self.cases
            .iter()
            .map(|c| c.max_von_mises_mpa)
            .fold(0.0, f64::max)
    }

    /// The largest root-area (r/R < 0.5) peak over the cases, MPa; 0 without root-area
    /// elements.
    pub fn root_area_peak_mpa(&self) -> f64 {
        self.root_area_von_mises_mpa
            .iter()
            .flatten()
            .copied()
            .fold(0.0, f64::max)
    }

    /// Each case's torque about a spindle axis parallel to z (blade 0's reference line)
    /// through (x, y) = `axis_m`, m, at the blade's scale: M = M0 - x F_y + y F_x, with M0
    /// the torque about the z axis through the shaft centre and F the case's resultant. An
    /// axis `x` downstream of the shaft centre sees the ice force's tangential part F_y
    /// with that much shorter a lever.
    pub fn spindle_torque_about_knm(&self, axis_m: [f64; 2]) -> Vec<f64> {
        let [x, y] = axis_m;
        self.spindle_torque_knm
            .iter()
            .zip(&self.patch_force_kn)
            .map(|(m0, f)| m0 - x * f[1] + y * f[0])
            .collect()
    }
}

/// The rule's load cases on the run's blade mesh and on a finer one: how far the peaks
/// move with the mesh. On the straight-sided TET10 blade they rise with the mesh from
/// below, so the finer blade's are the closer; the root area's settle first
/// (docs/workflow.md).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RuleMeshCheck {
    /// The run's grid, span × chord × thickness.
    pub grid: [usize; 3],
    /// The finer grid ([`finer_grid`]).
    pub finer_grid: [usize; 3],
    /// Each case's peak von Mises stress on the run's grid, MPa.
    pub peak_mpa: Vec<f64>,
    /// The same on the finer grid, MPa.
    pub finer_peak_mpa: Vec<f64>,
    /// Each case's peak in the root area (r/R < 0.5) on the run's grid, MPa.
    pub root_area_peak_mpa: Vec<Option<f64>>,
    /// The same on the finer grid, MPa.
    pub finer_root_area_peak_mpa: Vec<Option<f64>>,
}

impl RuleMeshCheck {
    /// The lowest safety factor `sigma_ref_mpa / peak` on the finer grid and the index of
    /// its case; `None` without cases.
    pub fn finer_lowest_safety_factor(&self, sigma_ref_mpa: f64) -> Option<(usize, f64)> {
        self.finer_peak_mpa
            .iter()
            .map(|p| sigma_ref_mpa / p)
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(&b.1))
    }
}

/// Solves `loads`' cases on `blade` again on the [`finer_grid`] of `fem` and sets the peaks
/// of both meshes side by side; `run` is the solve on `fem` itself.
pub fn mesh_check(
    blade: &Propeller,
    loads: &IceLoads,
    sigma_ref_mpa: f64,
    fem: &FemBlade,
    run: &RuleCases,
) -> Result<RuleMeshCheck, BrashError> {
    let finer_fem = FemBlade {
        grid: finer_grid(fem.grid),
        ..*fem
    };
    let finer = load_cases(blade, loads, sigma_ref_mpa, &finer_fem, None)?;
    let peaks = |c: &RuleCases| c.cases.iter().map(|c| c.max_von_mises_mpa).collect();
    Ok(RuleMeshCheck {
        grid: fem.grid,
        finer_grid: finer_fem.grid,
        peak_mpa: peaks(run),
        finer_peak_mpa: peaks(&finer),
        root_area_peak_mpa: run.root_area_von_mises_mpa.clone(),
        finer_root_area_peak_mpa: finer.root_area_von_mises_mpa,
    })
}

/// The finer blade grid of the mesh check: the mesh study's finest scale, 1.5 times the
/// cells along each axis (36×10×2 becomes 54×15×3), which the scenario's grid limits keep
/// within the mesher's.
pub fn finer_grid(grid: [usize; 3]) -> [usize; 3] {
    crate::studies::scaled_grid(grid, crate::studies::finest_mesh_scale())
}

/// The backward-forward load-case pairs of the fatigue amplitude (UR I3 2007, I3.6.4): cases
/// 1 and 3, or 2 and 4; case 5 is left out.
pub const FATIGUE_PAIRS: [[u8; 2]; 2] = [[1, 3], [2, 4]];

/// The stress amplitude (sigma_ice)max = 0.5 ((sigma_ice)f,max - (sigma_ice)b,max) of one
/// pair of load cases (UR I3 2007, I3.6.4): half the range of the principal stress at the
/// same point between the forward and the backward load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FatigueAmplitude {
    /// The backward load case (Fb on the back).
    pub backward_case: u8,
    /// The forward load case (Ff on the face).
    pub forward_case: u8,
    /// The amplitude, MPa: the largest over the elements of the root area (r/R < 0.5).
    pub sigma_ice_max_mpa: f64,
    /// Radius of the element where it is largest, r/R.
    pub r_over_r: f64,
}

/// Solves each of `loads`' blade load cases on `blade` as it is (at its own diameter): a
/// uniform pressure on the case's patch of the wetted surface, sized so that it carries the
/// case's force (I3.4.4.3), the blade clamped at the root, the peak von Mises stress
/// against `sigma_ref_mpa` (I3.6.3); and the fatigue amplitude of the case pairs (I3.6.4).
/// With `vtu`, writes every case's displacement and stress fields there, prefixed `case1_`
/// to `case5_`, for ParaView.
pub fn load_cases(
    blade: &Propeller,
    loads: &IceLoads,
    sigma_ref_mpa: f64,
    fem: &FemBlade,
    vtu: Option<&std::path::Path>,
) -> Result<RuleCases, BrashError> {
    let model = BladeFem::new(blade, fem.grid, fem.order)?;
    let analysis = model.analysis(fem.elastic)?;
    let mut cases = Vec::new();
    let mut pressures = Vec::new();
    let mut solutions = Vec::new();
    let mut spindle = Vec::new();
    let mut forces = Vec::new();
    let mut root_peaks = Vec::new();
    for case in &loads.load_cases {
        let share_of = |f: &WettedFace| share(case, f);
        let p_mpa = case.uniform_pressure_mpa(model.weighted_area(share_of))?;
        let field = model
            .wetted
            .iter()
            .map(|f| share_of(f) * p_mpa * 1e6)
            .collect();
        let sol = analysis.solve(&[model.face_pressures(field)])?;
        let s_max = BladeFem::peak_von_mises_mpa(&sol);
        cases.push(StrengthCase {
            case: format!("UR I3 case {}", case.id),
            max_von_mises_mpa: s_max,
            peak_at: model.peak_location(&sol),
            safety_factor: sigma_ref_mpa / s_max,
            max_displacement_m: sol.max_displacement().0,
            equilibrium_residual: sol.equilibrium_error,
            critical_time_s: None,
            critical_run: None,
            candidate_stresses_mpa: Vec::new(),
            edge_submodel: None,
        });
        pressures.push(p_mpa);
        spindle.push(spindle_torque_knm(&model, p_mpa, share_of));
        forces.push(patch_force_kn(&model, p_mpa, share_of));
        root_peaks.push(root_area_von_mises_mpa(&model, &sol));
        solutions.push((case.id, sol));
    }
    if let Some(path) = vtu {
        let names: Vec<String> = solutions
            .iter()
            .map(|(id, _)| format!("case{id}"))
            .collect();
        let cases: Vec<(&str, &fem_tet::StaticSolution)> = names
            .iter()
            .zip(&solutions)
            .map(|(name, (_, sol))| (name.as_str(), sol))
            .collect();
        fem_tet::io::write_vtu_cases(path, &model.mesh, &cases)?;
    }
    Ok(RuleCases {
        cases,
        patch_pressure_mpa: pressures,
        fatigue: largest_fatigue_amplitude(&model, &solutions),
        spindle_torque_knm: spindle,
        patch_force_kn: forces,
        root_area_von_mises_mpa: root_peaks,
    })
}

/// The largest fatigue amplitude of the [`FATIGUE_PAIRS`] among `solutions` (by case
/// number), if the arrangement has a pair and the blade a root area.
fn largest_fatigue_amplitude(
    model: &BladeFem,
    solutions: &[(u8, fem_tet::StaticSolution)],
) -> Option<FatigueAmplitude> {
    let stress_of = |id: u8| {
        solutions
            .iter()
            .find(|(i, _)| *i == id)
            .map(|(_, s)| &s.element_stress)
    };
    FATIGUE_PAIRS
        .iter()
        .filter_map(|&[b, f]| {
            let (amplitude, r) = fatigue_amplitude(model, stress_of(b)?, stress_of(f)?)?;
            Some(FatigueAmplitude {
                backward_case: b,
                forward_case: f,
                sigma_ice_max_mpa: amplitude,
                r_over_r: r,
            })
        })
        .max_by(|a, b| a.sigma_ice_max_mpa.total_cmp(&b.sigma_ice_max_mpa))
}

/// The largest half range of the principal stress between two load cases over the
/// elements of the root area, MPa, and that element's r/R (`None` without such elements). At each element centroid the
/// range is the principal value of largest magnitude of the difference of the two stress
/// tensors: the difference of the principal stresses when the two loads share principal
/// axes, as the forward and backward bending of a blade does.
///
/// The root area is where the rule's simplified root stress applies, r/R below 0.5
/// (I3.6.3). Over the whole blade the largest amplitude lies at the tip under the tip
/// cases (about 0.92 R), away from the root the rule's fatigue check is written for
/// (docs/workflow.md).
fn fatigue_amplitude(
    model: &BladeFem,
    backward: &[[f64; 6]],
    forward: &[[f64; 6]],
) -> Option<(f64, f64)> {
    let centroid_r_over_r = |e: usize| {
        let c = model.mesh.cell_centroid(e);
        c[1].hypot(c[2]) / model.radius
    };
    backward
        .iter()
        .zip(forward)
        .enumerate()
        .filter(|&(e, _)| in_root_area(model, e))
        .map(|(e, (b, f))| (principal_half_range(b, f) / 1e6, centroid_r_over_r(e)))
        .max_by(|a, b| a.0.total_cmp(&b.0))
}

/// Whether element `e`'s centroid lies in the root area, r/R below 0.5, where the rule's
/// simplified root stress applies (I3.6.3).
fn in_root_area(model: &BladeFem, e: usize) -> bool {
    let c = model.mesh.cell_centroid(e);
    c[1].hypot(c[2]) / model.radius < Edition::Ur2007Corr1.tables().strength.root_r_over_r_max
}

/// The peak element von Mises stress of `sol` in the root area, MPa, if any element lies
/// there.
fn root_area_von_mises_mpa(model: &BladeFem, sol: &fem_tet::StaticSolution) -> Option<f64> {
    sol.element_stress
        .iter()
        .enumerate()
        .filter(|&(e, _)| in_root_area(model, e))
        .map(|(_, s)| fem_tet::material::von_mises(s) / 1e6)
        .max_by(f64::total_cmp)
}

/// Half the principal stress range between two stress states (Voigt): half the principal
/// value of largest magnitude of `forward - backward`.
fn principal_half_range(backward: &[f64; 6], forward: &[f64; 6]) -> f64 {
    let d: [f64; 6] = std::array::from_fn(|k| forward[k] - backward[k]);
    let p = fem_tet::material::principal_stresses(&d);
    0.5 * p[0].abs().max(p[2].abs())
}

/// The torque about the spindle axis of a uniform pressure `p_mpa` on the wetted faces,
/// each with its `share` of the patch (1 inside, 0 outside), kNm (UR I3 2007, I3.4.4.6:
/// the spindle torque of a load case on its area). The spindle axis is blade 0's reference line, the z axis through the shaft
/// centre; positive turns the blade from +x toward +y. A face carries -p A n, n its unit
/// outward normal.
pub fn spindle_torque_knm(model: &BladeFem, p_mpa: f64, share: impl Fn(&WettedFace) -> f64) -> f64 {
    let torque_nm: f64 = face_forces_n(model, p_mpa, share)
        .map(|(x, force)| x[0] * force[1] - x[1] * force[0])
        .sum();
    torque_nm / 1e3
}

/// The resultant of a uniform pressure `p_mpa` on each wetted face's `share` of it, kN, in
/// blade 0's frame; each face carries -p A n as in [`spindle_torque_knm`].
pub fn patch_force_kn(
    model: &BladeFem,
    p_mpa: f64,
    share: impl Fn(&WettedFace) -> f64,
) -> [f64; 3] {
    face_forces_n(model, p_mpa, share).fold([0.0; 3], |sum, (_, force)| {
        std::array::from_fn(|k| sum[k] + force[k] / 1e3)
    })
}

/// Each loaded face's centroid and its force -p s A n (s its share), N.
fn face_forces_n(
    model: &BladeFem,
    p_mpa: f64,
    share: impl Fn(&WettedFace) -> f64,
) -> impl Iterator<Item = ([f64; 3], [f64; 3])> {
    model
        .wetted
        .iter()
        .map(move |f| (f, share(f)))
        .filter(|&(_, s)| s > 0.0)
        .map(move |(f, s)| (f.centroid, f.normal.map(|n| -p_mpa * 1e6 * s * f.area * n)))
}

/// Each case's lever arm about the spindle axis, torque over force (m), the input of
/// [`IceLoads::spindle_torque`].
pub fn spindle_arms(loads: &IceLoads, torques_knm: &[f64]) -> Vec<(u8, f64)> {
    loads
        .load_cases
        .iter()
        .zip(torques_knm)
        .map(|(c, q)| (c.id, q / c.force_kn))
        .collect()
}

/// The name of the case with the lowest safety factor.
pub fn governing(cases: &[StrengthCase]) -> String {
    cases
        .iter()
        .min_by(|a, b| a.safety_factor.total_cmp(&b.safety_factor))
        .map(|c| c.case.clone())
        .unwrap_or_default()
}

/// The rule's simplified root stress sigma_st = C1 M_bl / (100 c t^2) with the default
/// C1 = 1.6 (I3.6.3) on `blade`'s root section, under the larger of |Fb| and Ff, MPa.
pub fn beam_root_stress_mpa(blade: &Propeller, loads: &IceLoads) -> Result<f64, BrashError> {
    let root = blade.section(blade.hub_ratio());
    Ok(
        uri3_rules::RootSection::new(blade.hub_ratio(), root.chord_m, root.thickness_max_m)?
            .simplified_stress_mpa(
                Edition::Ur2007Corr1,
                blade.radius(),
                loads.fb_kn.abs().max(loads.ff_kn),
                None,
            )?,
    )
}

/// Radii at which the edge thickness is read, root to 0.975R inclusive.
pub const EDGE_STATIONS: usize = 32;
/// Radii sampled above 0.975R for the tip's largest thickness.
const TIP_SAMPLES: usize = 26;

/// The edge and tip thickness check (UR I3 2007, I3.6.5) of `blade` as it is, at its own
/// diameter: the thickness at x from each edge along the chord line at [`EDGE_STATIONS`]
/// radii from the root to 0.975R, and the largest section thickness above 0.975R for the
/// tip. `trailing` adds the trailing edge, which the rule asks of open propellers whose
/// rotation reverses (the blade load case 5 assumes one).
pub fn edge_check(
    blade: &Propeller,
    class: IceClass,
    sigma_ref_mpa: f64,
    trailing: bool,
) -> uri3_rules::Result<EdgeCheck> {
    let edge = Edition::Ur2007Corr1.tables().edge;
    let (root, top) = (blade.hub_ratio(), edge.tip_r_over_r);
    let stations: Vec<f64> = (0..EDGE_STATIONS)
        .map(|i| root + (top - root) * i as f64 / (EDGE_STATIONS - 1) as f64)
        .collect();
    let thickness = |r: f64, side: Edge, x_m: f64| {
        let from_le = x_m / blade.chord(r);
        let u = if side == Edge::Trailing {
            1.0 - from_le
        } else {
            from_le
        };
        blade.thickness_at(r, u)
    };
    let tip = (0..TIP_SAMPLES)
        .map(|i| top + (1.0 - top) * i as f64 / (TIP_SAMPLES - 1) as f64)
        .map(|r| TipThickness {
            r_over_r: r,
            thickness_m: blade.thickness_max(r),
        })
        .max_by(|a, b| a.thickness_m.total_cmp(&b.thickness_m))
        .unwrap_or(TipThickness {
            r_over_r: top,
            thickness_m: blade.thickness_max(top),
        });
    EdgeCheck::measure(
        Edition::Ur2007Corr1,
        class,
        sigma_ref_mpa,
        &stations,
        trailing,
        |r| blade.chord(r),
        thickness,
        tip,
    )
}

/// The share of a wetted face inside a load case's patch (side, r/R range, chord fraction
/// from the named edge), from its corners ([`propeller_geom::Patch::area_fraction`]): the
/// rule's patch outline (0.6 R, 0.9 R, 0.2 c) is loaded where it lies, not where the face
/// centroids of one mesh happen to fall.
fn share(case: &uri3_rules::LoadCase, f: &WettedFace) -> f64 {
    patch_of(case).area_fraction(f.tag, f.corner_params)
}

/// A load case's patch in the blade's (r/R, chord fraction) parameters.
fn patch_of(case: &uri3_rules::LoadCase) -> Patch {
    Patch {
        r_over_r: case.r_over_r,
        chord_from: match case.from_edge {
            FromEdge::Leading => ChordFrom::LeadingEdge,
            FromEdge::Trailing => ChordFrom::TrailingEdge,
        },
        chord_fraction: [0.0, case.chord_fraction],
        side: match case.side {
            Side::Back => propeller_geom::Side::Back,
            Side::Face => propeller_geom::Side::Face,
        },
    }
}

/// The same blade geometry at another diameter (every length scales with D).
pub fn scaled(prop: &Propeller, diameter_m: f64) -> Result<Propeller, BrashError> {
    let mut desc = prop.description().clone();
    desc.diameter_m = diameter_m;
    Ok(Propeller::new(desc)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIGMA_REF_NAB: f64 = 364.04;

    fn b4_60(diameter_m: f64) -> Propeller {
        let model = Propeller::from_spec("b-series:4:0.60:0.80:0.22").unwrap();
        scaled(&model, diameter_m).unwrap()
    }

    /// A massless NAB TET10 blade on `grid`, as the rule's static cases need it.
    fn nab_fem(grid: [usize; 3]) -> FemBlade {
        FemBlade {
            elastic: Material::new(117.6e9, 0.34, 0.0).unwrap(),
            grid,
            order: ElementOrder::Quadratic,
        }
    }

    /// The rule's cases of `loads` on the NAB TET10 blade `grid`.
    fn nab_cases(blade: &Propeller, loads: &IceLoads, grid: [usize; 3]) -> RuleCases {
        load_cases(blade, loads, SIGMA_REF_NAB, &nab_fem(grid), None).unwrap()
    }

    /// The PC5 loads of `blade` (open, FP) at the seed's full-scale 2.63 rps.
    fn pc5_loads(blade: &Propeller) -> IceLoads {
        let data = PropellerData::new(
            IceClass::PC5,
            blade.diameter(),
            blade.hub_ratio(),
            blade.expanded_area_ratio(),
            4,
            2.63,
        )
        .unwrap();
        IceLoads::compute(&data, Edition::Ur2007Corr1).unwrap()
    }

    fn ratios(check: &EdgeCheck) -> Vec<f64> {
        check.stations().map(|s| s.ratio).collect()
    }

    /// Below the 45 mm cap on x every length of the check scales with D, so the ratios do
    /// not depend on the diameter; above it x stops growing and the ratios rise.
    #[test]
    fn edge_ratios_are_independent_of_the_diameter_until_x_is_capped() {
        let small = edge_check(&b4_60(0.22), IceClass::PC5, SIGMA_REF_NAB, true).unwrap();
        let full = edge_check(&b4_60(3.19), IceClass::PC5, SIGMA_REF_NAB, true).unwrap();
        for (a, b) in ratios(&small).iter().zip(ratios(&full)) {
            assert!((a - b).abs() < 1e-9 * a, "{a} against {b}");
        }
        // At D 12 m the chord passes 1.8 m near 0.6R, where x = 45 mm caps it.
        let big = edge_check(&b4_60(12.0), IceClass::PC5, SIGMA_REF_NAB, true).unwrap();
        for (a, b) in small.leading.iter().zip(&big.leading) {
            if b.requirement.x_m < 0.045 {
                assert!((a.ratio - b.ratio).abs() < 1e-9 * a.ratio);
            } else {
                assert!(b.ratio > a.ratio, "r/R {}", b.r_over_r);
            }
        }
        assert!(big.leading.iter().any(|s| s.requirement.x_m == 0.045));
    }

    /// The requirement does not see the thickness, so a blade twice as thick has twice
    /// every ratio.
    #[test]
    fn edge_ratios_scale_with_the_blade_thickness() {
        let blade = b4_60(3.19);
        let mut desc = blade.description().clone();
        desc.radial
            .thickness_over_d
            .iter_mut()
            .for_each(|t| *t *= 2.0);
        let thick = Propeller::new(desc).unwrap();
        let one = edge_check(&blade, IceClass::PC5, SIGMA_REF_NAB, true).unwrap();
        let two = edge_check(&thick, IceClass::PC5, SIGMA_REF_NAB, true).unwrap();
        for (a, b) in ratios(&one).iter().zip(ratios(&two)) {
            assert!((b - 2.0 * a).abs() < 1e-9 * a);
        }
    }

    #[test]
    fn the_half_range_is_half_the_principal_stress_difference() {
        // Uniaxial bending stress reversing from -100 to +300: half the range is 200.
        let b = [-100.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        let f = [300.0, 0.0, 0.0, 0.0, 0.0, 0.0];
        assert!((principal_half_range(&b, &f) - 200.0).abs() < 1e-9);
        assert!((principal_half_range(&f, &b) - 200.0).abs() < 1e-9);
        assert_eq!(principal_half_range(&f, &f), 0.0);
        // The same pair turned 30 degrees about z: the range does not see the axes.
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let turn = |v: f64| [v * c * c, v * s * s, 0.0, v * c * s, 0.0, 0.0];
        assert!((principal_half_range(&turn(-100.0), &turn(300.0)) - 200.0).abs() < 1e-9);
        // A hydrostatic part of the range counts in full, which von Mises would hide.
        let h = [50.0, 50.0, 50.0, 0.0, 0.0, 0.0];
        assert!((principal_half_range(&[0.0; 6], &h) - 25.0).abs() < 1e-9);
    }

    /// On the straight-sided TET10 blade, with each patch loaded by its faces' shares, the
    /// governing peak rises with the mesh, step by step, and the root-area peak settles
    /// (surrogate: 604 / 690 / 732 and 523 / 566 / 572 MPa on 12×10×2 / 18×15×3 / 24×20×4).
    /// The curved mesh put spurious leading-edge peaks of 962 / 1517 / 1365 MPa on the
    /// same grids, which the monotone rise would catch.
    #[test]
    fn the_rule_peaks_rise_with_the_mesh_and_the_root_area_settles() {
        let blade = b4_60(3.19);
        let loads = pc5_loads(&blade);
        let peaks = |grid: [usize; 3]| {
            let cases = nab_cases(&blade, &loads, grid);
            (cases.peak_von_mises_mpa(), cases.root_area_peak_mpa())
        };
        let runs: Vec<(f64, f64)> = [[12, 10, 2], [18, 15, 3], [24, 20, 4]]
            .into_iter()
            .map(peaks)
            .collect();
        assert!(runs.windows(2).all(|w| w[1].0 > w[0].0), "{runs:?}");
        // Each step gains less than the one before, and the root area's last under 5 %.
        let gains: Vec<f64> = runs.windows(2).map(|w| w[1].0 / w[0].0 - 1.0).collect();
        assert!(gains[1] < gains[0], "{gains:?}");
        assert!((runs[2].1 / runs[1].1 - 1.0).abs() < 0.05, "{runs:?}");
    }

    /// The peaks converge with the span cells more than with the chord cells, which is why
    /// the fidelity levels' blades are span-heavy: twice the span cells of 12×10×2 gain
    /// more than twice its chord cells, and the quick 36×10×2 blade comes closer (from
    /// below) than 18×15×3 at about its cost (709 against 666 MPa from 604, then 737
    /// against 690; a 96×40×4 blade gives 828).
    #[test]
    fn span_cells_converge_the_rule_peak_and_the_quick_blade_has_them() {
        let blade = b4_60(3.19);
        let loads = pc5_loads(&blade);
        let peak = |grid: [usize; 3]| nab_cases(&blade, &loads, grid).peak_von_mises_mpa();
        let (span, chord) = (peak([24, 10, 2]), peak([12, 20, 2]));
        assert!(span > 1.04 * chord, "span {span} against chord {chord}");
        let quick = crate::plan::Resolution::of(crate::scenario::Fidelity::Quick).fem_grid;
        let (quick, alike) = (peak(quick), peak([18, 15, 3]));
        assert!(
            quick > 1.03 * alike,
            "quick {quick} against 18x15x3 {alike}"
        );
    }

    /// Each case reports where its peak lies: case 2 (back, outside 0.9 R) in the
    /// leading-edge row just outside its patch, case 5 (face, 0.2 c from the trailing edge,
    /// outside 0.6 R) in the trailing-edge row at its patch's inner edge (on the quick
    /// blade: r/R 0.92 at 1 % chord, and r/R 0.58 at 99 %).
    #[test]
    fn each_rule_case_says_where_its_peak_lies() {
        let blade = b4_60(3.19);
        let loads = pc5_loads(&blade);
        let quick = crate::plan::Resolution::of(crate::scenario::Fidelity::Quick).fem_grid;
        let cases = nab_cases(&blade, &loads, quick);
        let at = |id: usize| cases.cases[id - 1].peak_at.unwrap();
        let (tip, trailing) = (at(2), at(5));
        assert!(tip.r_over_r > 0.88 && tip.chord_fraction < 0.05, "{tip}");
        assert!(
            (0.55..0.68).contains(&trailing.r_over_r) && trailing.chord_fraction > 0.95,
            "{trailing}"
        );
    }

    /// In the root area the amplitude settles with the mesh, within 8 % from 20×16×3 to
    /// 24×20×4 TET10 (on the seed's surrogate, a B4-60 of this form: 377 / 396 / 422 MPa
    /// on 12×10×2 / 20×16×3 / 24×20×4).
    #[test]
    fn the_fatigue_amplitude_of_the_root_area_settles_with_the_mesh() {
        let blade = b4_60(3.19);
        let loads = pc5_loads(&blade);
        let amplitude = |grid: [usize; 3]| nab_cases(&blade, &loads, grid).fatigue.unwrap();
        let (medium, fine) = (amplitude([20, 16, 3]), amplitude([24, 20, 4]));
        for a in [medium, fine] {
            assert_eq!([a.backward_case, a.forward_case], [1, 3]);
            assert!(a.r_over_r < 0.5);
        }
        let change = (fine.sigma_ice_max_mpa - medium.sigma_ice_max_mpa).abs();
        assert!(
            change < 0.08 * fine.sigma_ice_max_mpa,
            "{medium:?} {fine:?}"
        );
    }

    /// The scenario's pitch and arrangement reach the rule: a CP propeller's design speed is
    /// the nominal one (an FP's 85 % of it), so its Fb is 0.85^-0.7 times larger, and it has
    /// a spindle torque; a ducted one has cases 1, 3 and 5 and no trailing-edge check.
    #[test]
    fn pitch_and_arrangement_reach_the_rule_check() {
        let model = b4_60(0.22);
        let strength = uri3_rules::Material::from_library("nab").unwrap();
        let check_at = |pitch, arrangement, location, fatigue| {
            check(&RuleInputs {
                propeller: &model,
                class: "PC5",
                diameter_m: 3.19,
                rps: 2.63,
                pitch,
                arrangement,
                strength: &strength,
                fem: nab_fem([12, 10, 2]),
                vtu: None,
                spindle_axis_m: [0.0, 0.0],
                location,
                fatigue,
            })
            .unwrap()
        };
        use uri3_rules::{Arrangement, PitchType, PropellerLocation};
        let check = |pitch, arrangement| {
            check_at(pitch, arrangement, PropellerLocation::CentreBowFirst, None)
        };
        let fp = check(PitchType::Fixed, Arrangement::Open);
        let cp = check(PitchType::Controllable, Arrangement::Open);
        assert!((cp.fb_kn / fp.fb_kn - 0.85_f64.powf(-0.7)).abs() < 1e-9);
        assert!(fp.spindle_torque.is_none());
        let q = cp.spindle_torque.unwrap();
        assert!(q.qsmax_knm >= q.minimum_knm && q.from_load_cases_knm.is_some());
        assert_eq!(fp.cases.len(), 5);
        assert_eq!(fp.edges.trailing.len(), EDGE_STATIONS);
        let ducted = check(PitchType::Fixed, Arrangement::Ducted);
        let names: Vec<&str> = ducted.cases.iter().map(|c| c.case.as_str()).collect();
        assert_eq!(names, ["UR I3 case 1", "UR I3 case 3", "UR I3 case 5"]);
        assert!(ducted.edges.trailing.is_empty());

        // N_ice = k1 Nclass n (I3.4.3), k1 = 1 for a centre propeller, 2 on a wing; with the
        // material's fatigue data the full check runs on the root-area amplitude.
        let edition = Edition::Ur2007Corr1;
        let nclass = edition.tables().class(IceClass::PC5).nclass;
        assert!((fp.n_ice - nclass * 2.63).abs() < 1e-6 * fp.n_ice);
        assert!(fp.fatigue_check.is_none());
        let data = uri3_rules::FatigueInputs {
            sigma_exp_mpa: 120.0,
            reduction_factor: 0.6,
            sn_slope_m: 10.0,
            required_sf: 1.5,
        };
        let wing = check_at(
            PitchType::Fixed,
            Arrangement::Open,
            PropellerLocation::WingBowFirst,
            Some(data),
        );
        assert!((wing.n_ice - 2.0 * fp.n_ice).abs() < 1e-6 * fp.n_ice);
        let spectrum =
            uri3_rules::WeibullSpectrum::new(edition, Arrangement::Open, wing.n_ice).unwrap();
        let amplitude = wing.fatigue.unwrap().sigma_ice_max_mpa;
        let expected = uri3_rules::FatigueCheck::new(&spectrum, amplitude, &data).unwrap();
        assert_eq!(wing.fatigue_check, Some(expected));
        // sigma_Exp 120 MPa is above the wing propeller's exemption limit: no check needed.
        let exemption = wing.fatigue_exemption;
        assert!(exemption.required_sigma_exp_mpa < 120.0 && exemption.exempt == Some(true));
        assert_eq!(
            exemption.requirement_met(wing.fatigue_check.as_ref()),
            Some(true)
        );
        assert_eq!(fp.fatigue_exemption.exempt, None);
    }

    #[test]
    fn the_finer_grid_is_the_mesh_studys_finest() {
        assert_eq!(finer_grid([12, 10, 2]), [18, 15, 3]);
        assert_eq!(finer_grid([20, 16, 3]), [30, 24, 5]);
        assert_eq!(finer_grid([2, 2, 1]), [3, 3, 2]);
        // The largest grid a scenario takes still meshes at this scale (scenario tests).
        let max = crate::scenario::fem_grid_max();
        let finest = finer_grid(max);
        assert!((0..3).all(|k| finest[k] <= crate::scenario::MESHER_MAX_CELLS[k]));
    }

    /// A [`RuleCases`] with no case.
    fn empty_cases() -> RuleCases {
        RuleCases {
            cases: Vec::new(),
            patch_pressure_mpa: Vec::new(),
            fatigue: None,
            spindle_torque_knm: Vec::new(),
            patch_force_kn: Vec::new(),
            root_area_von_mises_mpa: Vec::new(),
        }
    }

    /// Each case's spindle torque, summed over its faces, is the moment about the spindle
    /// axis that the FEM's root reactions balance. On the straight-sided TET10 faces the
    /// resultant of a uniform pressure is p A n at the centroid, so the two agree to the
    /// solve's residual (measured 5e-10 to 1.6e-9; on curved faces it was 0.12 to 0.47 %).
    #[test]
    fn the_spindle_torque_is_balanced_by_the_root_reactions() {
        let blade = b4_60(3.19);
        let loads = pc5_loads(&blade);
        let model = BladeFem::new(&blade, [12, 10, 2], ElementOrder::Quadratic).unwrap();
        let analysis = model
            .analysis(Material::new(117.6e9, 0.34, 0.0).unwrap())
            .unwrap();
        // A spindle axis off the reference line, through x 0.4 m (downstream), y -0.25 m.
        let axis = [0.4, -0.25];
        for case in &loads.load_cases {
            let share_of = |f: &WettedFace| share(case, f);
            let p = case
                .uniform_pressure_mpa(model.weighted_area(share_of))
                .unwrap();
            let torque = spindle_torque_knm(&model, p, share_of);
            let force = patch_force_kn(&model, p, share_of);
            let field = model.wetted.iter().map(|f| share_of(f) * p * 1e6).collect();
            let sol = analysis.solve(&[model.face_pressures(field)]).unwrap();
            let points = model.mesh.points();
            let reaction: f64 = sol
                .reactions
                .iter()
                .zip(points)
                .map(|(r, x)| x[0] * r[1] - x[1] * r[0])
                .sum();
            let balance = (torque + reaction / 1e3).abs() / torque.abs();
            assert!(
                balance < 1e-6,
                "case {}: {torque} kNm against {} kNm",
                case.id,
                -reaction / 1e3
            );
            // The resultant is the force the reactions balance, and the torque about the
            // moved axis, M0 - x F_y + y F_x, the moment of the reactions about that axis.
            let reaction_kn: [f64; 3] =
                std::array::from_fn(|k| sol.reactions.iter().map(|r| r[k]).sum::<f64>() / 1e3);
            let norm = force.iter().map(|f| f * f).sum::<f64>().sqrt();
            assert!((0..3).all(|k| (force[k] + reaction_kn[k]).abs() < 1e-6 * norm));
            let moved = RuleCases {
                spindle_torque_knm: vec![torque],
                patch_force_kn: vec![force],
                ..empty_cases()
            }
            .spindle_torque_about_knm(axis)[0];
            let moved_reaction: f64 = sol
                .reactions
                .iter()
                .zip(points)
                .map(|(r, x)| (x[0] - axis[0]) * r[1] - (x[1] - axis[1]) * r[0])
                .sum();
            assert!(
                (moved + moved_reaction / 1e3).abs() < 1e-6 * moved.abs(),
                "case {}: {moved} kNm about the moved axis against {} kNm",
                case.id,
                -moved_reaction / 1e3
            );
            // The lever arm is a fraction of the chord (0.17 to 0.47 m; c0.7 is 1.06 m).
            let arm = torque / case.force_kn;
            assert!(
                arm.abs() < blade.chord(0.7),
                "case {}: arm {arm} m",
                case.id
            );
        }
    }

    /// The stations span the blade from its root to 0.975R, and the leading edge reads the
    /// section at x from the leading edge, the trailing edge at x from the trailing edge.
    #[test]
    fn edge_stations_read_the_blade_at_x_from_each_edge() {
        let blade = b4_60(3.19);
        let check = edge_check(&blade, IceClass::PC5, SIGMA_REF_NAB, true).unwrap();
        assert_eq!(check.leading.len(), EDGE_STATIONS);
        assert_eq!(check.leading[0].r_over_r, blade.hub_ratio());
        assert!((check.leading[EDGE_STATIONS - 1].r_over_r - 0.975).abs() < 1e-12);
        for (le, te) in check.leading.iter().zip(&check.trailing) {
            let c = blade.chord(le.r_over_r);
            let u = le.requirement.x_m / c;
            assert_eq!(le.actual_m, blade.thickness_at(le.r_over_r, u));
            assert_eq!(te.actual_m, blade.thickness_at(te.r_over_r, 1.0 - u));
        }
        assert!(check.tip.r_over_r >= 0.975);
        let without = edge_check(&blade, IceClass::PC5, SIGMA_REF_NAB, false).unwrap();
        assert!(without.trailing.is_empty());
        assert_eq!(without.leading, check.leading);
    }
}
