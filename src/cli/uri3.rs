//! `brash uri3`: the IACS UR I3 (2007 Corr.1) ice loads, load cases and blade checks of one
//! propeller, from plain numbers, as a table or JSON.

use serde::Serialize;
use uri3_rules::{
    Arrangement, Assessment, Edition, IceClass, IceLoads, Material, PitchType, PropellerData,
    PropellerLocation, RootSection, assess,
};

use super::CliResult;

/// Arguments of `brash uri3` (rule units: m, rps, MPa).
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Polar class, PC1 to PC7.
    #[arg(long)]
    pub class: String,
    /// Propeller diameter D [m].
    #[arg(long)]
    pub diameter: f64,
    /// Hub diameter ratio d/D.
    #[arg(long)]
    pub hub_ratio: f64,
    /// Expanded blade area ratio EAR.
    #[arg(long)]
    pub ear: f64,
    /// Number of blades Z.
    #[arg(long)]
    pub blades: u32,
    /// Nominal rotational speed at MCR in free running [rps].
    #[arg(long)]
    pub rps: f64,
    /// Bollard rotational speed [rps]; replaces the rule's CP/FP definition of n.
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
    #[arg(long, requires = "thickness_ratio_07")]
    pub pitch_ratio_07: Option<f64>,
    /// Maximum thickness ratio at 0.7R, t0.7/D.
    #[arg(long, requires = "pitch_ratio_07")]
    pub thickness_ratio_07: Option<f64>,
    /// Chord at 0.7R [m]; gives the default spindle torque 0.25 F c0.7.
    #[arg(long)]
    pub chord_07: Option<f64>,
    /// Root section r/R (outside the fillet, < 0.5); with --root-chord and --root-thickness
    /// gives the simplified root stress and the blade failure load Fex.
    #[arg(long, requires_all = ["root_chord", "root_thickness"])]
    pub root_r_over_r: Option<f64>,
    /// Root section chord [m].
    #[arg(long, requires = "root_r_over_r")]
    pub root_chord: Option<f64>,
    /// Root section maximum thickness [m].
    #[arg(long, requires = "root_r_over_r")]
    pub root_thickness: Option<f64>,
    /// Blade material key (nab, mn-bronze, ni-mn-bronze, ni-al-bronze, mn-al-bronze,
    /// ss-12cr1ni, ss-13cr4ni, ss-16cr5ni, ss-19cr11ni, cast-steel).
    #[arg(long, default_value = "nab")]
    pub material: String,
    /// Mean fatigue strength sigma_Exp of the material at 1e8 cycles [MPa] for the fatigue
    /// exemption (the rule's default per material is not confirmed, so it is an input).
    #[arg(long)]
    pub sigma_exp: Option<f64>,
    /// Propeller location for N_ice: centre, wing or pulling (k1 = 1, 2, 3).
    #[arg(long, default_value = "centre")]
    pub location: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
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
    propeller: &'a PropellerData,
}

/// Runs `brash uri3`.
pub fn run(args: Args) -> CliResult {
    let assessment = assessment(&args)?;
    if args.json {
        let a = &assessment;
        super::print_json(&Output {
            loads: &a.loads,
            sigma_ref_mpa: a.sigma_ref_mpa,
            required_sf: a.required_sf,
            material: &a.material,
            root: a.root.as_ref(),
            n_ice: a.n_ice,
            fatigue_exemption: &a.fatigue_exemption,
            propeller: &a.propeller,
        })
    } else {
        print!("{}", table(&assessment));
        Ok(())
    }
}

fn assessment(args: &Args) -> Result<Assessment, Box<dyn std::error::Error>> {
    let class: IceClass = args.class.parse()?;
    let mut p = PropellerData::new(
        class,
        args.diameter,
        args.hub_ratio,
        args.ear,
        args.blades,
        args.rps,
    )?;
    if args.ducted {
        p = p.with_arrangement(Arrangement::Ducted);
    }
    if args.cp {
        p = p.with_pitch_type(PitchType::Controllable);
    }
    p.bollard_rps = args.bollard_rps;
    p.pitch_ratio_07 = args.pitch_ratio_07;
    p.thickness_ratio_07 = args.thickness_ratio_07;
    p.chord_07_m = args.chord_07;
    let material = Material::from_library(&args.material)?;
    let root = match (args.root_r_over_r, args.root_chord, args.root_thickness) {
        (Some(r), Some(c), Some(t)) => Some(RootSection::new(r, c, t)?),
        _ => None,
    };
    let location = match args.location.to_ascii_lowercase().as_str() {
        "centre" | "center" => PropellerLocation::CentreBowFirst,
        "wing" => PropellerLocation::WingBowFirst,
        "pulling" | "stern-first" => PropellerLocation::PullingOrSternFirst,
        other => {
            return Err(format!("--location {other:?}: expected centre, wing or pulling").into());
        }
    };
    Ok(assess(
        &p,
        &material,
        Edition::Ur2007Corr1,
        root,
        location,
        args.sigma_exp,
    )?)
}

fn table(a: &Assessment) -> String {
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
        p.diameter_m,
        p.hub_ratio,
        p.ear,
        p.blades
    );
    let _ = writeln!(
        s,
        "design n {:.3} rps (nominal {} rps)\n",
        l.design_rps, p.nominal_rps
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
            format!("r/R {}, C1 1.6", r.section.r_over_r),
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
        "\n{:<5} {:>10} {:<5} {:<12} {:<22}",
        "case", "force kN", "side", "r/R", "chord"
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
        let _ = writeln!(
            s,
            "{:<5} {:>10.2} {:<5} {:<12} {}",
            c.id, c.force_kn, side, radial, chord
        );
    }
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
    fn json_has_the_documented_fields() {
        let args = parse(&["--pitch-ratio-07", "0.9", "--thickness-ratio-07", "0.02"]);
        let a = assessment(&args).unwrap();
        let value = serde_json::to_value(Output {
            loads: &a.loads,
            sigma_ref_mpa: a.sigma_ref_mpa,
            required_sf: a.required_sf,
            material: &a.material,
            root: a.root.as_ref(),
            n_ice: a.n_ice,
            fatigue_exemption: &a.fatigue_exemption,
            propeller: &a.propeller,
        })
        .unwrap();
        for key in [
            "fb_kn",
            "ff_kn",
            "tb_kn",
            "tf_kn",
            "qmax_knm",
            "sigma_ref_mpa",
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
        let a = assessment(&parse(&["--ducted", "--cp"])).unwrap();
        assert_eq!(a.loads.load_cases.len(), 3);
        assert_eq!(a.loads.design_rps, 2.5);
        let e = assessment(&parse(&["--material", "gold"])).unwrap_err();
        assert!(e.to_string().contains("unknown material"));
        let table = table(&a);
        assert!(table.contains("Fb  backward blade force") && table.contains("20 % from TE"));
    }
}
