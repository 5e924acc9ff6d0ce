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
    /// IACS UR I3 polar-class propeller ice loads, load cases and blade checks.
    Uri3(brash::cli::uri3::Args),
}

fn main() {
    let cli = Cli::parse();
    let result: brash::cli::CliResult = match cli.command {
        Command::Uri3(a) => brash::cli::uri3::run(a),
    };
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
