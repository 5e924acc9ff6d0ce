//! Subcommands of the `brash` command-line interface.
//!
//! Each subcommand is a module with an `Args` struct (clap) and a `run` function, so the
//! binary in `src/main.rs` only dispatches.

pub mod fem;
pub mod geom;
pub mod openwater;
pub mod run;
pub mod uri3;

/// The result every subcommand returns: a printable error on failure.
pub type CliResult = Result<(), Box<dyn std::error::Error>>;

/// Prints `value` as pretty JSON on standard output.
pub fn print_json<T: serde::Serialize>(value: &T) -> CliResult {
    println!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}
