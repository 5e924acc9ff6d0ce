//! The `brash` command line.
use clap::{Parser, Subcommand};

/// Ice-class propeller blade strength in crushed-ice flow.
#[derive(Parser)]
#[command(name = "brash", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Linear static FEM solve (TET4/TET10) of a Gmsh mesh: stresses, displacements, probes.
    Fem(brash::cli::fem::Args),
    /// Propeller geometry: area ratios, thickness, blade mass; STL/VTK surface export.
    Geom(brash::cli::geom::Args),
    /// Open-water KT, KQ and efficiency over J (tier 0 blade-element momentum, tier 1 lifting
    /// surface, tier 2 actuator line in the flow solver), each J on its own.
    Openwater(brash::cli::openwater::Args),
    /// The superposition workflow end to end on a scenario (default: the seed's case).
    Run(brash::cli::run::Args),
    /// IACS UR I3 polar-class propeller ice loads, load cases and blade checks.
    Uri3(Box<brash::cli::uri3::Args>),
}

fn main() {
    let cli = Cli::parse();
    let result: brash::cli::CliResult = match cli.command {
        Command::Fem(a) => brash::cli::fem::run(a),
        Command::Geom(a) => brash::cli::geom::run(a),
        Command::Openwater(a) => brash::cli::openwater::run(a),
        Command::Run(a) => brash::cli::run::run(a),
        Command::Uri3(a) => brash::cli::uri3::run(*a),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
