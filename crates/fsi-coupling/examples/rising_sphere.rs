//! One sphere released from rest in still water; prints its terminal velocity and initial
//! acceleration.
//!
//! `cargo run --release -p fsi-coupling --example rising_sphere -- --diameter 0.005 --density 920 --json`

use clap::Parser;
use fsi_coupling::drag::DragModel;
use fsi_coupling::forces::Fluid;
use fsi_coupling::single::{SingleSphereConfig, run_single_sphere};
use std::time::Instant;

/// Rising (or settling) sphere in a still fluid.
#[derive(Parser, Debug)]
struct Args {
    /// Sphere diameter (m).
    #[arg(long)]
    diameter: f64,
    /// Sphere density (kg/m³).
    #[arg(long)]
    density: f64,
    /// Fluid density (kg/m³).
    #[arg(long, default_value_t = 1000.0)]
    fluid_density: f64,
    /// Dynamic viscosity (Pa s).
    #[arg(long, default_value_t = 1.0e-3)]
    viscosity: f64,
    /// Drag law: hl (general Haider-Levenspiel, default), hl-sphere, schiller-naumann.
    #[arg(long, default_value = "hl")]
    drag: String,
    /// Virtual-mass coefficient.
    #[arg(long, default_value_t = 0.5)]
    added_mass: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let fluid = Fluid::new(args.fluid_density, args.viscosity)?;
    let mut cfg = SingleSphereConfig::new(args.diameter, args.density, fluid)?;
    cfg.forces.drag.model = DragModel::from_name(&args.drag)?;
    cfg.forces.added_mass_coefficient = args.added_mass;
    let start = Instant::now();
    let run = run_single_sphere(&cfg)?;
    let wall_time_s = start.elapsed().as_secs_f64();
    let direction = if args.density < args.fluid_density {
        "rising"
    } else {
        "settling"
    };
    if args.json {
        let out = serde_json::json!({
            "terminal_velocity_m_s": run.terminal_velocity,
            "initial_acceleration_m_s2": run.initial_acceleration,
            "wall_time_s": wall_time_s,
            "direction": direction,
            "drag": args.drag,
            "steady": run.steady,
            "steps": run.steps,
            "simulated_time_s": run.time,
            "dt_s": cfg.dt,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        println!(
            "{direction} sphere d = {} m, rho_p = {}: terminal velocity {:.5} m/s, initial acceleration {:.5} m/s^2 ({} steps, steady: {}, {:.3} ms)",
            args.diameter,
            args.density,
            run.terminal_velocity,
            run.initial_acceleration,
            run.steps,
            run.steady,
            wall_time_s * 1e3
        );
    }
    Ok(())
}
