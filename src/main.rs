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
enum Command {}

fn main() {
    let cli = Cli::parse();
    let result: brash::cli::CliResult = match cli.command {};
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
