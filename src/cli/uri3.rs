//! `brash uri3`: the IACS UR I3 (2007 Corr.1) ice loads, load cases and blade checks of one
//! propeller, from plain numbers or from its geometry (`--propeller`: patch pressures and
//! edge thickness; with `--fem` the load cases on the FEM blade, the fatigue amplitude, the
//! spindle torque and the mesh check), as a table ending in a verdict, or JSON.

use serde::Serialize;
use std::error::Error;
use std::time::Instant;
use uri3_rules::{
    Arrangement, Assessment, Edge, EdgeCheck, Edition, FatigueCheck, FatigueInputs, IceClass,
    IceLoads, Material, PitchType, PropellerData, PropellerLocation, RootSection, Uri3Error,
    WeibullSpectrum, assess,
};

use super::{CliResult, significant};

/// Arguments of `brash uri3` (rule units: m, rps, MPa).
#[derive(clap::Args, Debug)]
#[command(allow_negative_numbers = true)]
pub struct Args {
    /// Polar class, PC1 to PC7.
    #[arg(long)]
    pub class: String,
    /// Propeller diameter D (m). Required unless --propeller is given.
    #[arg(
        long,
        required_unless_present = "propeller",
        conflicts_with = "propeller"
    )]
    pub diameter: Option<f64>,
    /// Hub diameter ratio d/D. Required unless --propeller is given.
    #[arg(
        long,
        required_unless_present = "propeller",
        conflicts_with = "propeller"
    )]
    pub hub_ratio: Option<f64>,
    /// Expanded blade area ratio EAR. Required unless --propeller is given.
    #[arg(
        long,
        required_unless_present = "propeller",
        conflicts_with = "propeller"
    )]
    pub ear: Option<f64>,
    /// Number of blades Z. Required unless --propeller is given.
    #[arg(
        long,
        required_unless_present = "propeller",
        conflicts_with = "propeller"
    )]
    pub blades: Option<u32>,
    /// Propeller geometry: an offset file (TOML/JSON) or `b-series:Z:EAR:PD:D`. Fills in D,
    /// d/D, EAR, Z, P0.7/D, t0.7/D, c0.7 and the root section, and adds the uniform pressure
    /// of each load case on its patch (expanded area) and the edge and tip thickness check
    /// (I3.6.5; the trailing edge for open propellers, whose rotation load case 5 reverses).
    #[arg(long)]
    pub propeller: Option<String>,
    /// Scale the --propeller geometry to this diameter (m) first: every length with D, as
    /// `brash run` takes a model to full scale.
    #[arg(long)]
    pub scale_to: Option<f64>,
    /// Nominal rotational speed at MCR in free running (rps).
    #[arg(long)]
    pub rps: f64,
    /// Bollard rotational speed (rps); replaces the rule's CP/FP definition of n.
    #[arg(long)]
    pub bollard_rps: Option<f64>,
    /// Ducted (nozzle) propeller instead of open.
    #[arg(long)]
    pub ducted: bool,
    /// Controllable-pitch propeller (n = nominal speed).
    #[arg(long, conflicts_with = "fp")]
    pub cp: bool,
    /// Fixed-pitch propeller (n = 85 % of nominal; the default).
    #[arg(long)]
    pub fp: bool,
    /// Pitch ratio at 0.7R, P0.7/D (CP: nominal pitch); with --thickness-ratio-07 gives Qmax.
    #[arg(long, requires = "thickness_ratio_07", conflicts_with = "propeller")]
    pub pitch_ratio_07: Option<f64>,
    /// Maximum thickness ratio at 0.7R, t0.7/D.
    #[arg(long, requires = "pitch_ratio_07", conflicts_with = "propeller")]
    pub thickness_ratio_07: Option<f64>,
    /// Chord at 0.7R (m); gives the default spindle torque 0.25 F c0.7.
    #[arg(long, conflicts_with = "propeller")]
    pub chord_07: Option<f64>,
    /// Root section r/R (outside the fillet and the hub, < 0.5); with --root-chord and
    /// --root-thickness
    /// (or --propeller, default 0.3) gives the simplified root stress and the blade failure
    /// load Fex.
    #[arg(long)]
    pub root_r_over_r: Option<f64>,
    /// Root section chord (m).
    #[arg(long, requires = "root_r_over_r", conflicts_with = "propeller")]
    pub root_chord: Option<f64>,
    /// Root section maximum thickness (m).
    #[arg(long, requires = "root_r_over_r", conflicts_with = "propeller")]
    pub root_thickness: Option<f64>,
    /// Blade material key (nab, mn-bronze, ni-mn-bronze, ni-al-bronze, mn-al-bronze,
    /// ss-12cr1ni, ss-13cr4ni, ss-16cr5ni, ss-19cr11ni, cast-steel).
    #[arg(long, default_value = "nab")]
    pub material: String,
    /// Mean fatigue strength sigma_Exp of the material at 1e8 cycles (MPa) for the fatigue
    /// exemption (the rule's default per material is not confirmed, so it is an input).
    #[arg(long)]
    pub sigma_exp: Option<f64>,
    /// With --fem, write each load case's displacement and stress fields to this .vtu
    /// (fields prefixed case1_ to case5_).
    #[arg(long)]
    pub vtu: Option<std::path::PathBuf>,
    /// S-N slope m of the full fatigue check with --fem (not confirmed from the rule text).
    #[arg(long)]
    pub sn_slope: Option<f64>,
    /// Product of the reduction factors on sigma_Exp for the full fatigue check with --fem
    /// (not confirmed from the rule text).
    #[arg(long)]
    pub fatigue_reduction: Option<f64>,
    /// Required sigma_fat / sigma_eq of the full fatigue check with --fem (not confirmed
    /// from the rule text).
    #[arg(long)]
    pub fatigue_sf: Option<f64>,
    /// Propeller location for N_ice: centre, wing or pulling (k1 = 1, 2, 3).
    #[arg(long, default_value = "centre")]
    pub location: String,
    /// Also solve the blade load cases on the FEM blade of --propeller, clamped at the root:
    /// the peak von Mises stress and sigma_ref / sigma of each case against 1.5 (I3.6.3).
    #[arg(long)]
    pub fem: bool,
    /// Mapped FEM grid of the blade with --fem: cells span,chord,thickness.
    #[arg(long, value_delimiter = ',', default_values_t = [36, 10, 2])]
    pub fem_grid: Vec<usize>,
    /// With --fem, skip solving the cases again on a 1.5 times finer blade (the mesh check
    /// that shows how far each peak moves with the mesh).
    #[arg(long)]
    pub no_mesh_check: bool,
    /// Element order with --fem: 1 (TET4) or 2 (TET10).
    #[arg(long, default_value_t = 2)]
    pub fem_order: u8,
    /// Young's modulus with --fem (Pa); the default is NAB's (seed Table 3).
    #[arg(long, default_value_t = 117.6e9)]
    pub young: f64,
    /// Poisson ratio with --fem; the default is NAB's.
    #[arg(long, default_value_t = 0.34)]
    pub poisson: f64,
    /// With --fem: the spindle axis X,Y (m, at the blade's scale, after --scale-to) the
    /// spindle torque is taken about, parallel to the blade's reference line through
    /// (x, y); x along the shaft, downstream. The default 0,0 is the reference line.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    pub spindle_axis: Option<Vec<f64>>,
    /// Print JSON instead of a table (with `wall_time_s`, the command's wall time in s).
    #[arg(long)]
    pub json: bool,
}

/// The uniform pressure of one load case on its patch (UR I3 2007, I3.4.4.3).
#[derive(Serialize, Debug, Clone, Copy)]
struct CasePressure {
    id: u8,
    /// Patch area on the expanded blade (m^2).
    patch_area_m2: f64,
    pressure_mpa: f64,
}

/// What `brash uri3` computes: the rule assessment, plus the patch pressures when a
/// geometry was given.
struct Report {
    assessment: Assessment,
    pressures: Option<Vec<CasePressure>>,
    edges: Option<EdgeCheck>,
    fem: Option<FemCases>,
    geometry: Option<String>,
}

/// The JSON document: the loads at the top level (`fb_kn`, `ff_kn`, `tb_kn`, `tf_kn`,
/// `qmax_knm`, `load_cases`, ...) next to the material and checks.
#[derive(Serialize)]
struct Output<'a> {
    #[serde(flatten)]
    loads: &'a IceLoads,
    sigma_ref_mpa: f64,
    required_sf: f64,
    material: &'a Material,
    root: Option<&'a uri3_rules::RootCheck>,
    n_ice: f64,
    fatigue_exemption: &'a uri3_rules::FatigueExemption,
    load_case_pressures: Option<&'a [CasePressure]>,
    /// Edge and tip thickness of the blade given by --propeller (I3.6.5).
    edge_thickness: Option<&'a EdgeCheck>,
    /// The load cases on the FEM blade, with --fem.
    fem: Option<&'a FemCases>,
    /// Whether the blade meets each check the command made (`null` for one not made).
    verdict: Verdict,
    geometry: Option<&'a str>,
    propeller: &'a PropellerData,
    /// Wall time of the command, s.
    wall_time_s: f64,
}

impl<'a> Output<'a> {
    fn new(r: &'a Report, wall_time_s: f64) -> Self {
        let a = &r.assessment;
        Self {
            loads: &a.loads,
            sigma_ref_mpa: a.sigma_ref_mpa,
            required_sf: a.required_sf,
            material: &a.material,
            root: a.root.as_ref(),
            n_ice: a.n_ice,
            fatigue_exemption: &a.fatigue_exemption,
            load_case_pressures: r.pressures.as_deref(),
            verdict: Verdict::of(r),
            edge_thickness: r.edges.as_ref(),
            fem: r.fem.as_ref(),
            geometry: r.geometry.as_deref(),
            propeller: &a.propeller,
            wall_time_s,
        }
    }
}

/// Runs `brash uri3`.
pub fn run(args: Args) -> CliResult {
    let start = Instant::now();
    let report = report(&args)?;
    let output = Output::new(&report, start.elapsed().as_secs_f64());
    super::check_finite(&output)?;
    if args.json {
        super::print_json(&output)
    } else {
        print!("{}", table(&report.assessment, report.pressures.as_deref()));
        if let Some(edges) = &report.edges {
            print!("{}", edge_table(edges));
        }
        if let Some(fem) = &report.fem {
            print!("{}", fem_table(fem));
        }
        print!("{}", verdict(&report));
        Ok(())
    }
}

/// Whether the blade meets each check the command made; `None` for a check not made.
#[derive(Serialize, Debug, Clone, Copy)]
struct Verdict {
    /// The simplified root stress against the required SF (I3.6.3).
    root_stress: Option<bool>,
    /// Every FEM load case against the required SF (I3.6.3).
    fem_load_cases: Option<bool>,
    /// The same on the mesh check's 1.5 times finer blade (`null` with --no-mesh-check): a
    /// verdict that differs from `fem_load_cases` is not converged with the mesh.
    fem_load_cases_finer_mesh: Option<bool>,
    /// The fatigue requirement (I3.6.4): met by an exempt material, else by the full check.
    fatigue: Option<bool>,
    /// Every edge and tip station (I3.6.5).
    edge_thickness: Option<bool>,
    /// Every check made passes (and at least one was made).
    passes: bool,
}

impl Verdict {
    fn of(r: &Report) -> Self {
        let root_stress = r.assessment.root.as_ref().map(|c| c.stress_check.passes);
        let fem_load_cases = r.fem.as_ref().map(|f| f.passes);
        let fem_load_cases_finer_mesh =
            finer_lowest(r).map(|(_, sf)| sf >= r.assessment.required_sf);
        let check = r.fem.as_ref().and_then(|f| f.fatigue_check.as_ref());
        let fatigue = r.assessment.fatigue_exemption.requirement_met(check);
        let edge_thickness = r.edges.as_ref().map(EdgeCheck::passes);
        let made = [
            root_stress,
            fem_load_cases,
            fem_load_cases_finer_mesh,
            fatigue,
            edge_thickness,
        ];
        Self {
            root_stress,
            fem_load_cases,
            fem_load_cases_finer_mesh,
            fatigue,
            edge_thickness,
            passes: made.iter().any(Option::is_some) && made.iter().flatten().all(|&ok| ok),
        }
    }
}

/// The lowest safety factor on the mesh check's finer blade and its case's name, when the
/// mesh check ran.
fn finer_lowest(r: &Report) -> Option<(String, f64)> {
    let fem = r.fem.as_ref()?;
    let (k, sf) = fem
        .mesh_check
        .as_ref()?
        .finer_lowest_safety_factor(r.assessment.sigma_ref_mpa)?;
    Some((fem.rule.cases.get(k)?.case.clone(), sf))
}

/// One line per check the command made: whether the blade meets it.
fn verdict(report: &Report) -> String {
    use std::fmt::Write;
    let word = |ok: bool| if ok { "passes" } else { "FAILS" };
    if report.assessment.root.is_none() && report.edges.is_none() {
        return "\nverdict: no blade check; give --propeller, or the root section \
                (--root-r-over-r, --root-chord, --root-thickness)\n"
            .into();
    }
    let mut s = String::from("\nverdict:\n");
    if let Some(root) = &report.assessment.root {
        let c = &root.stress_check;
        let _ = writeln!(
            s,
            "  simplified root stress (I3.6.3)   {}: SF {:.2} against {}",
            word(c.passes),
            c.safety_factor,
            c.required_sf
        );
    }
    if let Some(fem) = &report.fem {
        let lowest = fem
            .rule
            .cases
            .iter()
            .map(|c| c.safety_factor)
            .fold(f64::INFINITY, f64::min);
        let _ = writeln!(
            s,
            "  FEM load cases (I3.6.3)           {}: {} SF {lowest:.2} against {}",
            word(fem.passes),
            fem.governing_case,
            report.assessment.required_sf
        );
        if let Some((case, sf)) = finer_lowest(report) {
            let _ = writeln!(
                s,
                "  the same, 1.5 times finer blade   {}: {case} SF {sf:.2} against {}",
                word(sf >= report.assessment.required_sf),
                report.assessment.required_sf
            );
        }
    }
    let exemption = &report.assessment.fatigue_exemption;
    let full_check = report.fem.as_ref().and_then(|f| f.fatigue_check.as_ref());
    if let Some(met) = exemption.requirement_met(full_check) {
        let limit = exemption.required_sigma_exp_mpa;
        let how = match (exemption.exempt, full_check) {
            (Some(true), Some(c)) => format!(
                "exempt, sigma_Exp >= {limit:.1} MPa (the full check would give SF {:.2})",
                c.safety_factor
            ),
            (Some(true), None) => format!("exempt, sigma_Exp >= {limit:.1} MPa"),
            (_, Some(c)) => format!("SF {:.2}", c.safety_factor),
            (_, None) => String::new(),
        };
        let _ = writeln!(
            s,
            "  fatigue (I3.6.4)                  {}: {how}",
            word(met)
        );
    }
    if let Some(edges) = &report.edges {
        let failing = edges.stations().filter(|st| !st.passes()).count();
        let _ = writeln!(
            s,
            "  edge and tip thickness (I3.6.5)   {}: {failing} of {} stations below the requirement",
            word(edges.passes()),
            edges.stations().count()
        );
    }
    s
}

/// Root section radius used with --propeller when --root-r-over-r is not given.
const DEFAULT_ROOT_R_OVER_R: f64 = 0.3;
/// Radial intervals of the patch-area quadrature (trapezoid on the expanded chord).
const PATCH_INTERVALS: usize = 400;

/// The propeller's plain numbers from the command line, or from its geometry.
struct Geometry {
    diameter_m: f64,
    hub_ratio: f64,
    ear: f64,
    blades: u32,
    section_07: Option<(f64, f64)>,
    chord_07_m: Option<f64>,
    root: Option<RootSection>,
    blade: Option<propeller_geom::Propeller>,
}

/// The command-line words for an input field of uri3-rules: the option that gave it, or,
/// for a value taken from `--propeller`, the geometry and the quantity.
fn option_of(field: &str, args: &Args) -> String {
    let own = match field {
        "nominal_rps" => Some("--rps"),
        "bollard_rps" => Some("--bollard-rps"),
        "sigma_exp_mpa" => Some("--sigma-exp"),
        "r_over_r" if args.root_r_over_r.is_some() => Some("--root-r-over-r"),
        "r_over_r" => {
            return format!(
                "the default root section r/R {DEFAULT_ROOT_R_OVER_R} (give --root-r-over-r)"
            );
        }
        _ => None,
    };
    if let Some(flag) = own {
        return flag.to_owned();
    }
    let (flag, quantity) = match field {
        "diameter_m" => ("--diameter", "diameter D"),
        "hub_ratio" => ("--hub-ratio", "hub ratio d/D"),
        "ear" => ("--ear", "expanded area ratio EAR"),
        "blades" => ("--blades", "blade count Z"),
        "pitch_ratio_07" => ("--pitch-ratio-07", "pitch ratio P0.7/D"),
        "thickness_ratio_07" => ("--thickness-ratio-07", "thickness ratio t0.7/D"),
        "chord_07_m" => ("--chord-07", "chord c0.7"),
        "chord_m" => ("--root-chord", "root section chord"),
        "thickness_m" => ("--root-thickness", "root section thickness"),
        other => return other.to_owned(),
    };
    match &args.propeller {
        Some(spec) => format!("--propeller {spec}: its {quantity}"),
        None => flag.to_owned(),
    }
}

/// A uri3-rules input error in the words of the command line (see [`option_of`]).
fn in_options(e: Uri3Error, args: &Args) -> String {
    match e {
        Uri3Error::OutOfRange {
            field,
            value,
            limit,
        } => format!(
            "{} {value} is out of range: it must be {limit}",
            option_of(field, args)
        ),
        Uri3Error::NotBelow {
            field,
            value,
            other,
            other_value,
        } => format!(
            "{} {value} is out of range: it must be below {} {other_value}",
            option_of(field, args),
            option_of(other, args)
        ),
        Uri3Error::NotFinite { field, value } => format!(
            "{} is {value}: it must be a finite number",
            option_of(field, args)
        ),
        other => other.to_string(),
    }
}

/// Refuses a root section at or inside the hub radius: the rule's root section lies on the
/// blade, outside the fillet.
fn check_root_outside_hub(args: &Args, hub_ratio: f64, root: &RootSection) -> CliResult {
    let r = root.r_over_r;
    if r > hub_ratio {
        return Ok(());
    }
    let section = match args.root_r_over_r {
        Some(_) => format!("--root-r-over-r {r}"),
        None => format!("the default root section r/R {r} (give --root-r-over-r)"),
    };
    let hub = match &args.propeller {
        Some(spec) => format!(
            "the hub of --propeller {spec} (d/D {})",
            significant(hub_ratio, 4)
        ),
        None => format!("the hub (--hub-ratio {hub_ratio})"),
    };
    Err(
        format!("{section} lies inside {hub}: the root section must lie on the blade, r/R > d/D")
            .into(),
    )
}

fn geometry(args: &Args) -> Result<Geometry, Box<dyn Error>> {
    let Some(spec) = &args.propeller else {
        if args.scale_to.is_some() {
            return Err("--scale-to needs --propeller: it scales that geometry".into());
        }
        let missing = |name: &str| format!("--{name} is required without --propeller");
        let root = match (args.root_r_over_r, args.root_chord, args.root_thickness) {
            (Some(r), Some(c), Some(t)) => Some(RootSection::new(r, c, t)?),
            (Some(_), _, _) => {
                return Err("--root-r-over-r needs --root-chord and --root-thickness".into());
            }
            _ => None,
        };
        return Ok(Geometry {
            diameter_m: args.diameter.ok_or_else(|| missing("diameter"))?,
            hub_ratio: args.hub_ratio.ok_or_else(|| missing("hub-ratio"))?,
            ear: args.ear.ok_or_else(|| missing("ear"))?,
            blades: args.blades.ok_or_else(|| missing("blades"))?,
            section_07: args.pitch_ratio_07.zip(args.thickness_ratio_07),
            chord_07_m: args.chord_07,
            root,
            blade: None,
        });
    };
    let mut blade = propeller_geom::Propeller::from_spec(spec)?;
    if let Some(d) = args.scale_to {
        blade = crate::rules::scaled(&blade, d).map_err(|e| format!("--scale-to {d}: {e}"))?;
    }
    let d = blade.diameter();
    let root_r = args.root_r_over_r.unwrap_or(DEFAULT_ROOT_R_OVER_R);
    let root = RootSection::new(root_r, blade.chord(root_r), blade.thickness_max(root_r))?;
    Ok(Geometry {
        diameter_m: d,
        hub_ratio: blade.hub_ratio(),
        ear: blade.expanded_area_ratio(),
        blades: u32::try_from(blade.blades())?,
        section_07: Some((blade.pitch(0.7) / d, blade.thickness_max(0.7) / d)),
        chord_07_m: Some(blade.chord(0.7)),
        root: Some(root),
        blade: Some(blade),
    })
}

/// Expanded area of a load-case patch: the chord fraction of the chord, integrated from
/// the patch's inner radius to the tip (trapezoid rule).
fn patch_area_m2(blade: &propeller_geom::Propeller, case: &uri3_rules::LoadCase) -> f64 {
    let radius = blade.radius();
    let [r0, r1] = case.r_over_r;
    let h = (r1 - r0) / PATCH_INTERVALS as f64;
    let chord = |i: usize| blade.chord(r0 + i as f64 * h);
    let inner: f64 = (1..PATCH_INTERVALS).map(chord).sum();
    case.chord_fraction * radius * h * (inner + 0.5 * (chord(0) + chord(PATCH_INTERVALS)))
}

/// The assessment, with the rule's input errors in the words of the command line.
fn report(args: &Args) -> Result<Report, Box<dyn Error>> {
    build_report(args).map_err(|e| match e.downcast::<Uri3Error>() {
        Ok(rule) => in_options(*rule, args).into(),
        Err(other) => other,
    })
}

fn build_report(args: &Args) -> Result<Report, Box<dyn Error>> {
    let class: IceClass = args.class.parse()?;
    let g = geometry(args)?;
    let mut p = PropellerData::new(class, g.diameter_m, g.hub_ratio, g.ear, g.blades, args.rps)?;
    if let Some(root) = &g.root {
        check_root_outside_hub(args, p.hub_ratio, root)?;
    }
    if args.ducted {
        p = p.with_arrangement(Arrangement::Ducted);
    }
    if args.cp {
        p = p.with_pitch_type(PitchType::Controllable);
    }
    p.bollard_rps = args.bollard_rps;
    p.pitch_ratio_07 = g.section_07.map(|s| s.0);
    p.thickness_ratio_07 = g.section_07.map(|s| s.1);
    p.chord_07_m = g.chord_07_m;
    let material = Material::from_library(&args.material)?;
    let location = match args.location.to_ascii_lowercase().as_str() {
        "centre" | "center" => PropellerLocation::CentreBowFirst,
        "wing" => PropellerLocation::WingBowFirst,
        "pulling" | "stern-first" => PropellerLocation::PullingOrSternFirst,
        other => {
            return Err(format!("--location {other:?}: expected centre, wing or pulling").into());
        }
    };
    let assessment = assess(
        &p,
        &material,
        Edition::Ur2007Corr1,
        g.root,
        location,
        args.sigma_exp,
    )?;
    let pressures = match &g.blade {
        Some(blade) => Some(
            assessment
                .loads
                .load_cases
                .iter()
                .map(|c| {
                    let area = patch_area_m2(blade, c);
                    Ok(CasePressure {
                        id: c.id,
                        patch_area_m2: area,
                        pressure_mpa: c.uniform_pressure_mpa(area)?,
                    })
                })
                .collect::<Result<Vec<_>, uri3_rules::Uri3Error>>()?,
        ),
        None => None,
    };
    let trailing = p.arrangement == Arrangement::Open;
    let edges = g
        .blade
        .as_ref()
        .map(|b| crate::rules::edge_check(b, class, assessment.sigma_ref_mpa, trailing))
        .transpose()?;
    let fem = match (&g.blade, args.fem) {
        (Some(blade), true) => Some(fem_cases(args, blade, &assessment)?),
        (None, true) => {
            return Err("--fem needs --propeller: the load cases are solved on its blade".into());
        }
        (_, false) => {
            let vtu = args.vtu.as_ref().map(|_| 0.0);
            let axis = args.spindle_axis.as_ref().map(|_| 0.0);
            let fatigue = [
                ("--vtu", vtu),
                ("--spindle-axis", axis),
                ("--sn-slope", args.sn_slope),
                ("--fatigue-reduction", args.fatigue_reduction),
                ("--fatigue-sf", args.fatigue_sf),
            ];
            if let Some((name, _)) = fatigue.iter().find(|(_, v)| v.is_some()) {
                return Err(
                    format!("{name} needs --fem: it is about the FEM blade's stress").into(),
                );
            }
            None
        }
    };
    Ok(Report {
        assessment,
        pressures,
        edges,
        fem,
        geometry: args.propeller.clone(),
    })
}

fn table(a: &Assessment, pressures: Option<&[CasePressure]>) -> String {
    use std::fmt::Write;
    let l = &a.loads;
    let p = &a.propeller;
    let mut s = String::new();
    let pitch = match p.pitch_type {
        PitchType::Controllable => "CP",
        PitchType::Fixed => "FP",
    };
    let _ = writeln!(
        s,
        "IACS UR I3 (2007 Corr.1), {} {} {pitch} propeller: D {} m, d/D {}, EAR {}, Z {}",
        l.class,
        l.arrangement.name(),
        significant(p.diameter_m, 4),
        significant(p.hub_ratio, 4),
        significant(p.ear, 4),
        p.blades
    );
    let _ = writeln!(
        s,
        "design n {:.3} rps (nominal {} rps)\n",
        l.design_rps,
        significant(p.nominal_rps, 4)
    );
    let _ = writeln!(s, "{:<34} {:>12} {:>10}  note", "quantity", "value", "unit",);
    let row = |s: &mut String, name: &str, v: f64, unit: &str, note: String| {
        let _ = writeln!(s, "{name:<34} {v:>12.2} {unit:>10}  {note}");
    };
    let branch = |b: uri3_rules::Branch, limit: f64| {
        let side = match b {
            uri3_rules::Branch::SmallDiameter => "small-D",
            uri3_rules::Branch::LargeDiameter => "large-D",
        };
        format!("{side} branch, Dlimit {limit:.3} m")
    };
    row(
        &mut s,
        "Fb  backward blade force",
        l.fb_kn,
        "kN",
        branch(l.fb_branch, l.fb_d_limit_m),
    );
    row(
        &mut s,
        "Ff  forward blade force",
        l.ff_kn,
        "kN",
        branch(l.ff_branch, l.ff_d_limit_m),
    );
    row(
        &mut s,
        "Tb  backward ice thrust",
        l.tb_kn,
        "kN",
        "1.1 Fb".into(),
    );
    row(
        &mut s,
        "Tf  forward ice thrust",
        l.tf_kn,
        "kN",
        "1.1 Ff".into(),
    );
    match (l.qmax_knm, l.qmax_branch) {
        (Some(q), Some(b)) => row(
            &mut s,
            "Qmax ice torque",
            q,
            "kNm",
            branch(b, l.qmax_d_limit_m),
        ),
        _ => {
            let _ = writeln!(
                s,
                "{:<34} {:>12} {:>10}  needs --pitch-ratio-07 and --thickness-ratio-07",
                "Qmax ice torque", "-", "kNm"
            );
        }
    }
    if let Some(q) = l.qsmax_min_knm {
        row(
            &mut s,
            "Qsmax spindle torque (minimum)",
            q,
            "kNm",
            "0.25 F c0.7".into(),
        );
    }
    row(
        &mut s,
        "sigma_ref",
        a.sigma_ref_mpa,
        "MPa",
        format!("{} ({})", a.material.key, a.material.name),
    );
    if let Some(r) = &a.root {
        row(
            &mut s,
            "sigma_st simplified root stress",
            r.sigma_st_mpa,
            "MPa",
            format!("r/R {}, C1 1.6", significant(r.section.r_over_r, 4)),
        );
        row(
            &mut s,
            "required sigma_ref (1.5 sigma_st)",
            r.stress_check.required_sigma_ref_mpa,
            "MPa",
            format!(
                "SF {:.2}: {}",
                r.stress_check.safety_factor,
                if r.stress_check.passes {
                    "passes"
                } else {
                    "FAILS"
                }
            ),
        );
        row(
            &mut s,
            "Fex blade failure load",
            r.fex_kn,
            "kN",
            "at 0.8R".into(),
        );
    }
    let _ = writeln!(
        s,
        "{:<34} {:>12.4e} {:>10}  k1 Nclass n",
        "N_ice", a.n_ice, "loads"
    );
    let f = &a.fatigue_exemption;
    let verdict = match f.exempt {
        Some(true) => "exempt from the fatigue check".to_string(),
        Some(false) => "full fatigue check needed".to_string(),
        None => "give --sigma-exp to decide".to_string(),
    };
    row(
        &mut s,
        "fatigue exemption: sigma_Exp >=",
        f.required_sigma_exp_mpa,
        "MPa",
        verdict,
    );
    let _ = writeln!(
        s,
        "\n{:<5} {:>10} {:<5} {:<12} {:<16} {:>12} {:>12}",
        "case", "force kN", "side", "r/R", "chord", "area m^2", "p MPa"
    );
    for c in &l.load_cases {
        let edge = match c.from_edge {
            uri3_rules::FromEdge::Leading => "LE",
            uri3_rules::FromEdge::Trailing => "TE",
        };
        let side = match c.side {
            uri3_rules::Side::Back => "back",
            uri3_rules::Side::Face => "face",
        };
        let radial = format!("{:.1}-{:.1}", c.r_over_r[0], c.r_over_r[1]);
        let chord = format!("{:.0} % from {edge}", 100.0 * c.chord_fraction);
        let patch = pressures
            .and_then(|ps| ps.iter().find(|p| p.id == c.id))
            .map_or_else(
                || format!("{:>12} {:>12}", "-", "-"),
                |p| format!("{:>12.4} {:>12.3}", p.patch_area_m2, p.pressure_mpa),
            );
        let _ = writeln!(
            s,
            "{:<5} {:>10.2} {:<5} {:<12} {:<16} {patch}",
            c.id, c.force_kn, side, radial, chord
        );
    }
    s
}

/// The blade load cases on the FEM blade (`--fem`).
#[derive(Serialize, Debug)]
struct FemCases {
    /// Mapped grid, span × chord × thickness cells.
    grid: [usize; 3],
    /// 4 (TET4) or 10 (TET10).
    nodes_per_element: usize,
    /// The cases, their patch pressures and the fatigue amplitude.
    #[serde(flatten)]
    rule: crate::rules::RuleCases,
    /// The full fatigue check on that amplitude, when its four inputs are given.
    fatigue_check: Option<uri3_rules::FatigueCheck>,
    /// Qsmax from the load cases' torques about the spindle axis, at least 0.25 F c0.7
    /// (I3.4.4.6).
    spindle_torque: uri3_rules::SpindleTorque,
    /// The spindle axis of those torques, (x, y) in m (--spindle-axis); the flattened
    /// `spindle_torque_knm` are about the reference line, (0, 0), and
    /// M = M0 - x F_y + y F_x with each case's `patch_force_kn` moves them.
    spindle_axis_m: [f64; 2],
    /// The same cases on a finer blade, unless --no-mesh-check.
    mesh_check: Option<crate::rules::RuleMeshCheck>,
    /// The case with the lowest safety factor.
    governing_case: String,
    /// The rule's simplified root stress on the same root section (I3.6.3, C1 1.6), MPa.
    beam_root_stress_mpa: f64,
    /// Whether every case reaches the required safety factor.
    passes: bool,
}

/// Solves the assessment's load cases on `blade`, with the options' FEM model.
fn fem_cases(
    args: &Args,
    blade: &propeller_geom::Propeller,
    a: &Assessment,
) -> Result<FemCases, Box<dyn Error>> {
    let order = match args.fem_order {
        1 => fem_tet::ElementOrder::Linear,
        2 => fem_tet::ElementOrder::Quadratic,
        o => return Err(format!("--fem-order {o}: must be 1 or 2").into()),
    };
    let grid: [usize; 3] =
        args.fem_grid.as_slice().try_into().map_err(|_| {
            "--fem-grid: expected three cell counts span,chord,thickness".to_string()
        })?;
    let elastic = fem_tet::Material::new(args.young, args.poisson, 0.0).map_err(|e| match e {
        fem_tet::FemError::InvalidParameter {
            field: field @ ("young" | "poisson"),
            value,
            limit,
        } => format!("--{field} {value}: must be {limit}"),
        other => other.to_string(),
    })?;
    let fem = crate::rules::FemBlade {
        elastic,
        grid,
        order,
    };
    let vtu = args.vtu.as_deref();
    let rule =
        crate::rules::load_cases(blade, &a.loads, a.sigma_ref_mpa, &fem, vtu).map_err(|e| {
            let [s, c, t] = grid;
            let spec = args.propeller.as_deref().unwrap_or_default();
            format!("--fem with --fem-grid {s},{c},{t} on --propeller {spec}: {e}")
        })?;
    let fatigue_check = match (fatigue_inputs(args)?, &rule.fatigue) {
        (Some(inputs), Some(amplitude)) => {
            let spectrum =
                WeibullSpectrum::new(Edition::Ur2007Corr1, a.loads.arrangement, a.n_ice)?;
            Some(FatigueCheck::new(
                &spectrum,
                amplitude.sigma_ice_max_mpa,
                &inputs,
            )?)
        }
        _ => None,
    };
    let mesh_check = if args.no_mesh_check {
        None
    } else {
        Some(crate::rules::mesh_check(
            blade,
            &a.loads,
            a.sigma_ref_mpa,
            &fem,
            &rule,
        )?)
    };
    let spindle_axis_m = spindle_axis(args, blade.diameter())?;
    let arms = crate::rules::spindle_arms(&a.loads, &rule.spindle_torque_about_knm(spindle_axis_m));
    let spindle_torque = a.loads.spindle_torque(blade.chord(0.7), &arms)?;
    Ok(FemCases {
        spindle_torque,
        spindle_axis_m,
        mesh_check,
        grid,
        nodes_per_element: if args.fem_order == 1 { 4 } else { 10 },
        governing_case: crate::rules::governing(&rule.cases),
        passes: rule.cases.iter().all(|c| c.safety_factor >= a.required_sf),
        beam_root_stress_mpa: crate::rules::beam_root_stress_mpa(blade, &a.loads)?,
        rule,
        fatigue_check,
    })
}

/// The spindle axis of --spindle-axis, `[0, 0]` without it: two finite numbers within
/// half the blade's diameter `d`.
fn spindle_axis(args: &Args, d: f64) -> Result<[f64; 2], String> {
    let Some(v) = &args.spindle_axis else {
        return Ok([0.0, 0.0]);
    };
    let text = || {
        v.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(",")
    };
    match *v.as_slice() {
        [x, y] if [x, y].iter().all(|c| c.is_finite() && c.abs() <= 0.5 * d) => Ok([x, y]),
        [_, _] => Err(format!(
            "--spindle-axis {}: each of x, y must be finite and within half the blade's \
             diameter, {} m",
            text(),
            0.5 * d
        )),
        _ => Err(format!(
            "--spindle-axis {}: expected two numbers x,y (m)",
            text()
        )),
    }
}

/// The full fatigue check's inputs: all four options, or none.
fn fatigue_inputs(args: &Args) -> Result<Option<FatigueInputs>, String> {
    let given = [
        ("--sigma-exp", args.sigma_exp),
        ("--sn-slope", args.sn_slope),
        ("--fatigue-reduction", args.fatigue_reduction),
        ("--fatigue-sf", args.fatigue_sf),
    ];
    match given {
        [
            (_, Some(sigma_exp_mpa)),
            (_, Some(sn_slope_m)),
            (_, Some(reduction_factor)),
            (_, Some(required_sf)),
        ] => Ok(Some(FatigueInputs {
            sigma_exp_mpa,
            reduction_factor,
            sn_slope_m,
            required_sf,
        })),
        _ if given[1..].iter().all(|(_, v)| v.is_none()) => Ok(None),
        _ => {
            let missing: Vec<&str> = given
                .iter()
                .filter(|(_, v)| v.is_none())
                .map(|(name, _)| *name)
                .collect();
            Err(format!(
                "the full fatigue check needs --sigma-exp, --sn-slope, --fatigue-reduction and \
                 --fatigue-sf together; missing {}",
                missing.join(", ")
            ))
        }
    }
}

/// The FEM load cases: peak stress and safety factor of each.
fn fem_table(fem: &FemCases) -> String {
    use std::fmt::Write;
    let [s, c, t] = fem.grid;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "\nFEM blade, TET{} {s}x{c}x{t}, clamped at the root (I3.6.3, required SF 1.5):\n{:<14} {:>12} {:>16} {:>8}  {:<8} where",
        fem.nodes_per_element, "case", "p MPa", "von Mises MPa", "SF", ""
    );
    for (case, p) in fem.rule.cases.iter().zip(&fem.rule.patch_pressure_mpa) {
        let verdict = if case.safety_factor >= 1.5 {
            "passes"
        } else {
            "FAILS"
        };
        let place = case.peak_at.map_or("-".into(), |p| p.to_string());
        let _ = writeln!(
            out,
            "{:<14} {p:>12.3} {:>16.1} {:>8.2}  {verdict:<8} {place}",
            case.case, case.max_von_mises_mpa, case.safety_factor
        );
    }
    let _ = writeln!(
        out,
        "governing: {}; the rule's simplified root stress on the same root section is {:.1} MPa. \
         The peaks at the thin edges rise with the span cells toward their converged value \
         (docs/workflow.md, \"How the FEM peak converges\"): compare at equal grids.",
        fem.governing_case, fem.beam_root_stress_mpa
    );
    if let Some(m) = &fem.mesh_check {
        let [s, c, t] = m.finer_grid;
        let _ = writeln!(out, "mesh check, the same cases on {s}x{c}x{t}:");
        for (i, case) in fem.rule.cases.iter().enumerate() {
            let root = |v: Option<f64>| v.map_or("-".to_owned(), |v| format!("{v:.1}"));
            let _ = writeln!(
                out,
                "  {:<14} peak {:.1} -> {:.1} MPa ({:+.0} %), root area {} -> {} MPa",
                case.case,
                m.peak_mpa[i],
                m.finer_peak_mpa[i],
                100.0 * (m.finer_peak_mpa[i] / m.peak_mpa[i] - 1.0),
                root(m.root_area_peak_mpa[i]),
                root(m.finer_root_area_peak_mpa[i])
            );
        }
    }
    let q = &fem.spindle_torque;
    let _ = writeln!(
        out,
        "spindle torque (I3.4.4.6) about the axis through x {} m, y {} m: largest of the \
         cases on the blade {:.1} kNm, minimum 0.25 F c0.7 {:.1} kNm, Qsmax {:.1} kNm",
        fem.spindle_axis_m[0],
        fem.spindle_axis_m[1],
        q.from_load_cases_knm.unwrap_or(f64::NAN),
        q.minimum_knm,
        q.qsmax_knm
    );
    if let Some(f) = &fem.rule.fatigue {
        let _ = writeln!(
            out,
            "fatigue (I3.6.4): (sigma_ice)max {:.1} MPa, half the principal stress range \
             between cases {} and {}, at r/R {:.2}",
            f.sigma_ice_max_mpa, f.backward_case, f.forward_case, f.r_over_r
        );
    }
    match &fem.fatigue_check {
        Some(c) => {
            let _ = writeln!(
                out,
                "  sigma_eq at 1e8 cycles {:.1} MPa, sigma_fat {:.1} MPa, SF {:.2}: {}",
                c.sigma_eq_mpa,
                c.sigma_fat_mpa,
                c.safety_factor,
                if c.passes { "passes" } else { "FAILS" }
            );
        }
        None => {
            let _ = writeln!(
                out,
                "  the full check needs --sigma-exp, --sn-slope, --fatigue-reduction and --fatigue-sf"
            );
        }
    }
    out
}

/// The edge and tip thickness check: each edge at its thinnest station.
fn edge_table(edges: &EdgeCheck) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\nedge thickness (I3.6.5), thinnest station of each edge:\n{:<14} {:>6} {:>7} {:>4} {:>13} {:>10} {:>8}",
        "edge", "r/R", "x mm", "S", "required mm", "blade mm", "ratio"
    );
    for edge in [Edge::Leading, Edge::Trailing, Edge::Tip] {
        let Some(st) = edges.governing_of(edge) else {
            continue;
        };
        let _ = writeln!(
            s,
            "{:<14} {:>6.3} {:>7.1} {:>4} {:>13.1} {:>10.1} {:>8.2}  {}",
            edge.name(),
            st.r_over_r,
            st.requirement.x_m * 1e3,
            st.requirement.s,
            st.requirement.t_min_m * 1e3,
            st.actual_m * 1e3,
            st.ratio,
            if st.passes() { "passes" } else { "FAILS" }
        );
    }
    let _ = writeln!(
        s,
        "(the tip's S = 5 is not confirmed against the rule text)"
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        args: Args,
    }

    fn parse(extra: &[&str]) -> Args {
        let base = [
            "uri3",
            "--class",
            "PC5",
            "--diameter",
            "4.0",
            "--hub-ratio",
            "0.3",
            "--ear",
            "0.6",
            "--blades",
            "4",
            "--rps",
            "2.5",
        ];
        Cli::parse_from(base.iter().chain(extra)).args
    }

    #[test]
    fn propeller_geometry_fills_the_inputs_and_gives_patch_pressures() {
        let args = Cli::parse_from([
            "uri3",
            "--class",
            "PC5",
            "--rps",
            "2.63",
            "--propeller",
            "b-series:4:0.60:0.90:3.19",
        ])
        .args;
        let r = report(&args).unwrap();
        let p = &r.assessment.propeller;
        assert_eq!((p.diameter_m, p.blades), (3.19, 4));
        // The geometry closes the tip so that the expanded area ratio is the nominal one.
        assert!((p.ear - 0.6).abs() < 0.01, "EAR {}", p.ear);
        assert!(p.pitch_ratio_07.is_some() && r.assessment.loads.qmax_knm.is_some());
        assert!(r.assessment.root.is_some());
        let pressures = r.pressures.as_deref().unwrap();
        assert_eq!(pressures.len(), 5);
        let area = |id: u8| pressures.iter().find(|c| c.id == id).unwrap().patch_area_m2;
        // Case 1 loads 20 % of the chord over the same radii as a whole-chord strip 0.6R-tip;
        // case 2 the whole chord from 0.9R, which is less than half the 0.6R-tip strip.
        let blade_area = 0.6 * std::f64::consts::PI * 1.595_f64.powi(2) / 4.0;
        assert!(area(1) < 0.2 * blade_area && area(2) < area(1) / 0.2 * 0.5);
        for (c, pr) in r.assessment.loads.load_cases.iter().zip(pressures) {
            assert!((pr.pressure_mpa * pr.patch_area_m2 * 1e3 - c.force_kn).abs() < 1e-9);
        }
        assert!(table(&r.assessment, r.pressures.as_deref()).contains("p MPa"));
    }

    #[test]
    fn json_has_the_documented_fields() {
        let args = parse(&["--pitch-ratio-07", "0.9", "--thickness-ratio-07", "0.02"]);
        let r = report(&args).unwrap();
        let value = serde_json::to_value(Output::new(&r, 0.5)).unwrap();
        for key in [
            "fb_kn",
            "ff_kn",
            "tb_kn",
            "tf_kn",
            "qmax_knm",
            "sigma_ref_mpa",
            "wall_time_s",
        ] {
            assert!(value[key].as_f64().is_some(), "{key}");
        }
        let cases = value["load_cases"].as_array().unwrap();
        assert_eq!(cases.len(), 5);
        for key in [
            "force_kn",
            "side",
            "r_over_r",
            "chord_fraction",
            "from_edge",
        ] {
            assert!(!cases[0][key].is_null(), "{key}");
        }
        assert!((value["sigma_ref_mpa"].as_f64().unwrap() - 364.04).abs() < 0.005);
    }

    #[test]
    fn ducted_cp_and_bad_input() {
        let a = report(&parse(&["--ducted", "--cp"])).unwrap().assessment;
        assert_eq!(a.loads.load_cases.len(), 3);
        assert_eq!(a.loads.design_rps, 2.5);
        let e = report(&parse(&["--material", "gold"]))
            .err()
            .expect("unknown material");
        assert!(e.to_string().contains("unknown material"));
        let table = table(&a, None);
        assert!(table.contains("Fb  backward blade force") && table.contains("20 % from TE"));
    }
}
