//! `brash openwater`: open-water KT, KQ and efficiency of a propeller over J.

use std::time::Instant;

use cfd_core::bem;
use cfd_core::bseries::OpenWaterPoint;
use cfd_core::potential::{BladeDescription, Conditions, vlm};
use propeller_geom::PropellerSpec;
use serde::Serialize;

/// Arguments of `brash openwater`.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Propeller: an offset file (TOML/JSON) or `b-series:Z:EAR:PD:D`, e.g.
    /// `b-series:4:0.55:1.0:0.25`.
    pub propeller: String,
    /// Advance coefficients, comma separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "0.1,0.2,0.3,0.4,0.5,0.6,0.7"
    )]
    pub j: Vec<f64>,
    /// Fidelity tier: 0 blade-element momentum, 1 vortex-lattice lifting surface.
    #[arg(long, default_value_t = 1)]
    pub tier: u8,
    /// Shaft speed n, rev/s.
    #[arg(long, default_value_t = 10.0)]
    pub rps: f64,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// The open-water curve as printed by `--json`.
#[derive(Serialize, Debug)]
pub struct OpenWaterCurve {
    /// Tier used.
    pub tier: u8,
    /// Advance coefficients.
    pub j: Vec<f64>,
    /// Thrust coefficients.
    pub kt: Vec<f64>,
    /// Torque coefficients.
    pub kq: Vec<f64>,
    /// Open-water efficiencies.
    pub eta: Vec<f64>,
    /// Wall time of the solutions, s.
    pub wall_time_s: f64,
}

/// Runs `brash openwater`.
pub fn run(args: Args) -> super::CliResult {
    let spec: PropellerSpec = args.propeller.parse()?;
    let blade = BladeDescription::from_propeller(&spec.build()?)?;
    let start = Instant::now();
    let points = args
        .j
        .iter()
        .map(|&j| solve_point(&blade, Conditions::new(j, args.rps)?, args.tier))
        .collect::<Result<Vec<OpenWaterPoint>, Box<dyn std::error::Error>>>()?;
    let curve = OpenWaterCurve {
        tier: args.tier,
        j: points.iter().map(|p| p.j).collect(),
        kt: points.iter().map(|p| p.kt).collect(),
        kq: points.iter().map(|p| p.kq).collect(),
        eta: points.iter().map(|p| p.eta).collect(),
        wall_time_s: start.elapsed().as_secs_f64(),
    };
    if args.json {
        return super::print_json(&curve);
    }
    println!("{:>6} {:>8} {:>8} {:>7}", "J", "KT", "10KQ", "eta");
    for p in &points {
        println!(
            "{:>6.3} {:>8.4} {:>8.4} {:>7.4}",
            p.j,
            p.kt,
            10.0 * p.kq,
            p.eta
        );
    }
    println!("tier {} in {:.3} s", args.tier, curve.wall_time_s);
    Ok(())
}

fn solve_point(
    blade: &BladeDescription,
    cond: Conditions,
    tier: u8,
) -> Result<OpenWaterPoint, Box<dyn std::error::Error>> {
    match tier {
        0 => Ok(bem::solve(blade, &cond, &bem::BemSettings::default())?.point),
        1 => Ok(vlm::solve(blade, &cond, &vlm::VlmSettings::default())?.point),
        other => Err(format!(
            "--tier {other}: open-water tiers are 0 (blade-element momentum) and 1 (lifting \
             surface); the tier-2 actuator line runs inside the flow solver only"
        )
        .into()),
    }
}
