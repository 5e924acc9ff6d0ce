//! Lid-driven cavity to steady state, compared with Ghia et al. (1982).
//!
//! `cargo run --release -p cfd-core --example cavity -- --re 100 --n 64 [--json]`

use cfd_core::fv::cavity::{CavitySettings, ghia, run_cavity};
use cfd_core::{ConvectionScheme, Limiter, TimeScheme};
use clap::Parser;

/// Command-line arguments.
#[derive(Parser)]
struct Args {
    /// Reynolds number (Ghia data exist for 100 and 1000).
    #[arg(long, default_value_t = 100.0)]
    re: f64,
    /// Cells per side.
    #[arg(long, default_value_t = 64)]
    n: usize,
    /// Convection scheme: central, minmod, vanleer or quick.
    #[arg(long, default_value = "central")]
    scheme: String,
    /// Time scheme: rk2 or rk3.
    #[arg(long, default_value = "rk3")]
    time: String,
    /// Steady-state tolerance on max |dq/dt|.
    #[arg(long, default_value_t = 1e-3)]
    steady_tol: f64,
    /// Courant number.
    #[arg(long, default_value_t = 1.0)]
    cfl: f64,
    /// Viscous number `dt nu sum 1/h^2` (RK3 limit 0.6, RK2 0.5).
    #[arg(long, default_value_t = 0.4)]
    viscous: f64,
    /// Grid sequencing: start from the steady state on n/2 (recursively, down to 16).
    #[arg(long)]
    sequencing: bool,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args = Args::parse();
    let mut s = CavitySettings::new(args.re, args.n);
    s.convection = match args.scheme.as_str() {
        "central" => ConvectionScheme::Central,
        "minmod" => ConvectionScheme::Tvd(Limiter::Minmod),
        "vanleer" => ConvectionScheme::Tvd(Limiter::VanLeer),
        "quick" => ConvectionScheme::Tvd(Limiter::Quick),
        other => {
            return Err(
                format!("unknown scheme `{other}` (central, minmod, vanleer, quick)").into(),
            );
        }
    };
    s.time_scheme = match args.time.as_str() {
        "rk2" => TimeScheme::Rk2,
        "rk3" => TimeScheme::Rk3,
        other => return Err(format!("unknown time scheme `{other}` (rk2, rk3)").into()),
    };
    s.steady_tolerance = args.steady_tol;
    s.cfl = args.cfl;
    s.viscous_number = args.viscous;
    s.sequencing = args.sequencing;
    let r = run_cavity(&s)?;
    let reference = ghia(args.re.round() as u32).ok();
    let err = reference.as_ref().map(|g| r.max_error(g));
    let err_u = reference.as_ref().map(|g| r.max_u_error(g));
    if args.json {
        let value = serde_json::json!({
            "re": r.re, "n": r.n, "y": r.y, "u": r.u, "x": r.x, "v": r.v,
            "steps": r.steps, "wall_time_s": r.wall_time_s, "time": r.time,
            "steady": r.steady, "poisson_iterations": r.poisson_iterations,
            "coarse_steps": r.coarse_steps,
            "max_error_vs_ghia": err, "max_u_error_vs_ghia": err_u,
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        println!(
            "Re {} on {}^2: {} steps to t = {:.2} s ({}), {:.3} s wall, {} Poisson iterations",
            r.re,
            r.n,
            r.steps,
            r.time,
            if r.steady { "steady" } else { "NOT steady" },
            r.wall_time_s,
            r.poisson_iterations
        );
        if let (Some(e), Some(eu)) = (err, err_u) {
            println!("max |error| vs Ghia et al. (1982) over the 34 centreline points: {e:.4}");
            println!("max |error| of u over the 17 vertical-centreline points: {eu:.4}");
        }
    }
    Ok(())
}
