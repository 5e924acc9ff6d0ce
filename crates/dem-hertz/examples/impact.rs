//! One sphere hits a rigid wall or a second sphere; prints the contact time, peak force and
//! overlap, restitution, rebound angle and spin (Chung & Ooi 2011 set-up).
//!
//! `cargo run --release -p dem-hertz --example impact -- --radius 0.0025 --young 3.8e11
//!  --poisson 0.23 --density 4000 --speed 3.9 --angle 40 --restitution 0.98 --friction 0.092 --json`

use clap::{Parser, ValueEnum};
use dem_hertz::impact::{ImpactCase, Target, run_impact};
use dem_hertz::{ContactParams, DampingModel, Material};

#[derive(Clone, Copy, ValueEnum)]
enum TargetKind {
    Wall,
    Sphere,
}

#[derive(Clone, Copy, ValueEnum)]
enum Damping {
    Tensile,
    Clipped,
    Thornton,
}

/// Single-impact experiment.
#[derive(Parser)]
struct Args {
    /// Radius of the impacting sphere [m].
    #[arg(long)]
    radius: f64,
    /// Young's modulus [Pa].
    #[arg(long)]
    young: f64,
    /// Poisson's ratio.
    #[arg(long)]
    poisson: f64,
    /// Density [kg/m^3].
    #[arg(long)]
    density: f64,
    /// Rigid wall or second sphere.
    #[arg(long, value_enum, default_value = "wall")]
    target: TargetKind,
    /// Radius of the target sphere [m] (default: --radius).
    #[arg(long)]
    radius2: Option<f64>,
    /// Density of the target sphere (default: --density).
    #[arg(long)]
    density2: Option<f64>,
    /// Young's modulus of the target sphere (default: --young).
    #[arg(long)]
    young2: Option<f64>,
    /// Poisson's ratio of the target sphere (default: --poisson).
    #[arg(long)]
    poisson2: Option<f64>,
    /// Velocity of the target sphere along +z [m/s].
    #[arg(long, default_value_t = 0.0)]
    speed2: f64,
    /// Spin of the target sphere about +y [rad/s].
    #[arg(long, default_value_t = 0.0)]
    spin2: f64,
    /// Impact speed [m/s].
    #[arg(long)]
    speed: f64,
    /// Impact angle from the normal [deg].
    #[arg(long, default_value_t = 0.0)]
    angle: f64,
    /// Spin about +y [rad/s].
    #[arg(long, default_value_t = 0.0)]
    spin: f64,
    /// Coefficient of restitution.
    #[arg(long)]
    restitution: f64,
    /// Friction coefficient.
    #[arg(long)]
    friction: f64,
    /// Rolling friction coefficient.
    #[arg(long, default_value_t = 0.0)]
    rolling: f64,
    /// End-of-contact damping treatment.
    #[arg(long, value_enum, default_value = "tensile")]
    damping: Damping,
    /// Time steps per Hertz contact time.
    #[arg(long, default_value_t = 1000.0)]
    steps_per_contact: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a = Args::parse();
    let material = Material::new(a.density, a.young, a.poisson)?;
    let target = match a.target {
        TargetKind::Wall => Target::Wall,
        TargetKind::Sphere => Target::Sphere {
            radius: a.radius2.unwrap_or(a.radius),
            material: Material::new(
                a.density2.unwrap_or(a.density),
                a.young2.unwrap_or(a.young),
                a.poisson2.unwrap_or(a.poisson),
            )?,
            velocity: [0.0, 0.0, a.speed2],
            angular_velocity: [0.0, a.spin2, 0.0],
        },
    };
    let case = ImpactCase {
        radius: a.radius,
        material,
        target,
        speed: a.speed,
        angle_deg: a.angle,
        spin: a.spin,
        contact: ContactParams::new(a.friction, a.restitution, a.restitution, a.rolling)?,
        damping: match a.damping {
            Damping::Tensile => DampingModel::TensileAllowed,
            Damping::Clipped => DampingModel::Clipped,
            Damping::Thornton => DampingModel::ThorntonClipped,
        },
        steps_per_contact: a.steps_per_contact,
    };
    let out = run_impact(&case)?;
    let hertz = case.hertz();
    if a.json {
        let value = serde_json::json!({
            "case": case,
            "contact_time_s": out.contact_time_s,
            "max_force_n": out.max_force_n,
            "max_overlap_m": out.max_overlap_m,
            "restitution_normal": out.restitution_normal,
            "tangential_restitution": out.tangential_restitution,
            "rebound_angle_deg": out.rebound_angle_deg,
            "angular_velocity_rad_s": out.angular_velocity_rad_s,
            "outcome": out,
            "hertz": hertz,
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        println!(
            "contact time   {:.6e} s   (Hertz {:.6e})",
            out.contact_time_s, hertz.contact_time
        );
        println!(
            "max force      {:.6e} N   (Hertz {:.6e})",
            out.max_force_n, hertz.max_force
        );
        println!(
            "max overlap    {:.6e} m   (Hertz {:.6e})",
            out.max_overlap_m, hertz.max_overlap
        );
        println!("restitution    {:.6}", out.restitution_normal);
        println!("tangential e_t {:.6}", out.tangential_restitution);
        println!("rebound angle  {:.4} deg", out.rebound_angle_deg);
        println!("spin after     {:.6} rad/s", out.angular_velocity_rad_s);
    }
    Ok(())
}
