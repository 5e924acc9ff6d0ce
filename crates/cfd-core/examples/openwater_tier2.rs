//! One tier-2 open-water point: the actuator line calibrated on tier 1 in the FV solver,
//! with the slipstream against actuator-disk theory and the thrust spectrum.
//!
//! Run: `cargo run --release -p cfd-core --example openwater_tier2 -- [--cpd 14] [--j 0.5]
//! [--blades 4] [--sector] [--downstream 3] [--revs 6] [--trim-force]` (B`Z`-55 P/D 1.0, D 0.25 m, n 10 rps;
//! `--sector` puts a 30 % Gaussian wake sector into the inflow; `--downstream` is the box
//! length behind the rotor in D, `--revs` the revolutions in all, `--trim-force` trims each
//! strip to tier 1's force, not its circulation (`TrimTarget::Force`); 14 cells per D take about
//! 2 minutes on two cores).

use cfd_core::potential::{BladeDescription, Conditions, vlm};
use cfd_core::rotor::momentum::actuator_disk;
use cfd_core::rotor::openwater::{self, Inflow, OpenWaterSettings};
use cfd_core::rotor::{Spectrum, TrimTarget};
use propeller_geom::Propeller;

type Res<T> = Result<T, Box<dyn std::error::Error>>;

fn arg<T: std::str::FromStr>(args: &[String], name: &str, default: T) -> Res<T>
where
    T::Err: std::error::Error + 'static,
{
    match args.iter().position(|a| a == name) {
        Some(k) => Ok(args
            .get(k + 1)
            .ok_or(format!("{name} needs a value"))?
            .parse()?),
        None => Ok(default),
    }
}

fn main() -> Res<()> {
    let args: Vec<String> = std::env::args().collect();
    let cpd: usize = arg(&args, "--cpd", 14)?;
    let j: f64 = arg(&args, "--j", 0.5)?;
    let z: u32 = arg(&args, "--blades", 4)?;
    let prop = Propeller::wageningen_b(z, 0.55, 1.0, 0.25)?;
    let blade = BladeDescription::from_propeller(&prop)?;
    let cond = Conditions::new(j, 10.0)?;
    let t1 = vlm::solve(&blade, &cond, &vlm::VlmSettings::default())?;
    let inflow = if args.iter().any(|a| a == "--sector") {
        Inflow::WakeSector {
            deficit: 0.3,
            width: 0.3,
            angle: 0.0,
        }
    } else {
        Inflow::Uniform
    };
    let s = OpenWaterSettings {
        cells_per_diameter: cpd,
        inflow,
        downstream: arg(&args, "--downstream", 3.0)?,
        revolutions: arg(&args, "--revs", 6)?,
        trim_target: if args.iter().any(|a| a == "--trim-force") {
            TrimTarget::Force
        } else {
            TrimTarget::Circulation
        },
        ..OpenWaterSettings::default()
    };
    let r = openwater::run(&blade, &cond, &t1, &s)?;
    println!(
        "cells {:?}, dt {:.3e} s ({} per revolution), max Courant {:.2}, wall {:.1} s",
        r.cells, r.dt, r.steps_per_revolution, r.max_courant, r.wall_time_s
    );
    println!(
        "KT {:.4} (tier 1 {:.4}, {:+.2} %), 10KQ {:.4} (tier 1 {:.4}, {:+.2} %), trim residual {:.1} %",
        r.kt,
        r.tier1[0],
        100.0 * (r.kt / r.tier1[0] - 1.0),
        10.0 * r.kq,
        10.0 * r.tier1[1],
        100.0 * (r.kq / r.tier1[1] - 1.0),
        100.0 * r.trim_error
    );
    let v = j * cond.rps * blade.diameter;
    let disk = actuator_disk(r.thrust, cond.density, 0.5 * blade.diameter, v)?;
    println!(
        "slipstream at {:.2} D: u_w {:.3} m/s against V sqrt(1 + C_T) = {:.3} ({:+.1} %); u_d {:.3} against {:.3}; C_T {:.3}; box momentum balance T_cv / T = {:.4}",
        r.plane_positions[1] / blade.diameter,
        r.tube.wake_velocity,
        disk.wake_velocity,
        100.0 * (r.tube.wake_velocity / disk.wake_velocity - 1.0),
        r.tube.disk_velocity,
        disk.disk_velocity,
        disk.thrust_loading,
        r.momentum_thrust / r.thrust
    );
    let sm = &r.smeared_theory;
    println!(
        "smeared-disk theory (the strips' thrust as rings of the line's width, {:.1} % of it inside R): u_w {:.3} ({:+.1} % from FV), u_d {:.3} ({:+.1} % from FV)",
        100.0 * sm.thrust_inside,
        sm.wake_velocity,
        100.0 * (r.tube.wake_velocity / sm.wake_velocity - 1.0),
        sm.disk_velocity,
        100.0 * (r.tube.disk_velocity / sm.disk_velocity - 1.0)
    );
    let from = s.trim_revolutions * r.steps_per_revolution;
    let thrust: Vec<f64> = r.history[from..].iter().map(|h| h.thrust).collect();
    let sp = Spectrum::of(&thrust, r.dt)?;
    if let Some((f, a)) = sp.dominant(0.5 * cond.rps) {
        println!(
            "thrust spectrum after the trim: peak at {:.2} n, amplitude {:.2e} of the mean (Z n = {z} n, bin {:.2} n)",
            f / cond.rps,
            a / r.thrust,
            sp.frequency[1] / cond.rps
        );
    }
    Ok(())
}
