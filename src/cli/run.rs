//! `brash run [SCENARIO] [--fidelity quick|standard|fine] [--realisations N] [--frames N]
//! [--out DIR] [--json]`: the whole
//! superposition workflow on a scenario file, or on the embedded seed case.

use super::CliResult;
use crate::scenario::{Fidelity, Scenario};
use serde_json::json;
use std::path::PathBuf;

/// Arguments of `brash run`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario TOML file; without it, the embedded seed case (data/scenarios/seed-default.toml).
    pub scenario: Option<PathBuf>,
    /// Override the scenario's fidelity.
    #[arg(long, value_enum)]
    pub fidelity: Option<Fidelity>,
    /// Override the scenario's `ice.realisations`: run each ice point N times, the releases
    /// spread over one blade passage (1 to 8).
    #[arg(long, value_name = "N")]
    pub realisations: Option<usize>,
    /// Override the scenario's `output.frames`: write N evenly spaced ParaView frames of
    /// each ice-flow run, collected in `frames_<J>.pvd` (0 to 1000).
    #[arg(long, value_name = "N")]
    pub frames: Option<usize>,
    /// Run folder (default: `runs/<scenario name>`).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the results as JSON on standard output (the plan and progress go to stderr).
    #[arg(long)]
    pub json: bool,
    /// Print the plan and stop.
    #[arg(long)]
    pub plan_only: bool,
}

/// Runs the workflow.
pub fn run(args: Args) -> CliResult {
    let mut scenario = match &args.scenario {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::seed_default(),
    };
    if let Some(n) = args.realisations {
        set_realisations(&mut scenario, n)?;
    }
    if let Some(n) = args.frames {
        set_frames(&mut scenario, n)?;
    }
    let level = args.fidelity.unwrap_or(scenario.fidelity.level);
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("runs").join(&scenario.name));
    let prop = scenario.propeller()?;
    let plan = crate::plan::Plan::new(&scenario, &prop, level, &crate::plan::UnitCosts::default());
    eprint!("{}", plan.to_text());
    if args.plan_only {
        if args.json {
            super::print_json(&plan)?;
        }
        // A step the plan cannot size would fail in the run: say so in the exit status.
        if let Some(step) = plan.steps.iter().find(|s| s.estimated_s.is_none()) {
            return Err(format!(
                "the plan cannot size the step \"{}\": {}",
                step.step, step.why
            )
            .into());
        }
        return Ok(());
    }
    let results = crate::workflow::run(&scenario, level, &out, !args.json)?;
    eprintln!("report: {}", out.join("report.md").display());
    if args.json {
        let ow = &results.open_water;
        super::print_json(&json!({
            "scenario": results.scenario,
            "open_water": { "j": ow.j, "kt": ow.kt, "kq": ow.kq, "eta": ow.eta },
            "ice_flow": results.ice_flow,
            "ice_flow_table": results.ice_flow_table(),
            "realisations": results.realisations,
            "strength": results.strength,
            "uri3": results.uri3,
            "plan": results.plan,
            "missing": results.missing,
            "verdict": results.verdict,
            "wall_time_s": results.wall_time_s,
        }))?;
    } else {
        for c in results.strength.iter().chain(&results.uri3) {
            let place = c.peak_at.map_or(String::new(), |p| format!("   at {p}"));
            println!(
                "{:<44} {:>10.3} MPa   SF {:>7.2}{place}",
                c.case, c.max_von_mises_mpa, c.safety_factor
            );
        }
        for m in &results.missing {
            println!("missing: {m}");
        }
        println!("\nverdict:");
        for row in &results.verdict {
            let word = match row.passes {
                Some(true) => "passes",
                Some(false) => "FAILS",
                None => "-",
            };
            println!("  {:<56} {word:<7} {}", row.check, row.result);
        }
    }
    Ok(())
}

/// Applies `--frames`: N in its range, and ice to show.
fn set_frames(scenario: &mut Scenario, n: usize) -> CliResult {
    use crate::scenario::MAX_FRAMES;
    if n > MAX_FRAMES {
        return Err(format!("--frames {n}: must be in 0..={MAX_FRAMES}").into());
    }
    if n > 0 && scenario.active_ice().is_none() {
        return Err("--frames: the scenario has no ice-flow run to show".into());
    }
    scenario.output.frames = n;
    Ok(())
}

/// Applies `--realisations`: the scenario must have ice, and N its range.
fn set_realisations(scenario: &mut Scenario, n: usize) -> CliResult {
    use crate::scenario::MAX_REALISATIONS;
    if !(1..=MAX_REALISATIONS).contains(&n) {
        return Err(format!("--realisations {n}: must be in 1..={MAX_REALISATIONS}").into());
    }
    match scenario.ice.as_mut().filter(|ice| ice.enabled) {
        Some(ice) => ice.realisations = n,
        None => return Err("--realisations: the scenario has no ice to run".into()),
    }
    Ok(())
}
