//! The lid-driven cavity benchmark of Ghia, Ghia & Shin (1982): set-up, run to steady
//! state, and centreline comparison. Shared by the tests, the `cavity` example and the
//! accuracy-versus-cost chart.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use super::bc::{Boundaries, BoundaryCondition};
use super::config::{ConvectionScheme, FlowConfig, TimeScheme, TimeStepControl};
use super::error::FlowError;
use super::grid::Grid;
use super::poisson::PoissonConfig;
use super::solver::FlowSolver;

const GHIA_CSV: &str = include_str!("../../../../data/reference/ghia1982_cavity_centrelines.csv");

/// Ghia et al. centreline data at one Reynolds number.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GhiaProfile {
    /// Reynolds number.
    pub re: u32,
    /// The 17 y points of Table I.
    pub y: Vec<f64>,
    /// u at `y` on x = 0.5.
    pub u: Vec<f64>,
    /// The 17 x points of Table II.
    pub x: Vec<f64>,
    /// v at `x` on y = 0.5.
    pub v: Vec<f64>,
}

/// Ghia et al. (1982) Tables I-II at `re` = 100 or 1000
/// (`data/reference/ghia1982_cavity_centrelines.csv`).
pub fn ghia(re: u32) -> Result<GhiaProfile, FlowError> {
    let column = match re {
        100 => 2,
        1000 => 3,
        _ => {
            return Err(FlowError::InvalidParameter {
                name: "re",
                value: re as f64,
                requirement: "Ghia data are stored for Re = 100 and 1000",
            });
        }
    };
    let mut p = GhiaProfile {
        re,
        y: vec![],
        u: vec![],
        x: vec![],
        v: vec![],
    };
    for line in GHIA_CSV.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let (c, val) = (f[1].parse::<f64>(), f[column].parse::<f64>());
        let (Ok(c), Ok(val)) = (c, val) else { continue };
        if f[0] == "u" {
            p.y.push(c);
            p.u.push(val);
        } else {
            p.x.push(c);
            p.v.push(val);
        }
    }
    Ok(p)
}

/// Settings of one cavity run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CavitySettings {
    /// Reynolds number `U L / nu` (lid speed 1, side 1).
    pub re: f64,
    /// Cells per side.
    pub n: usize,
    /// Convection scheme.
    pub convection: ConvectionScheme,
    /// Time scheme.
    pub time_scheme: TimeScheme,
    /// Steady when `max |dq/dt|` falls below this, m/s^2.
    pub steady_tolerance: f64,
    /// Give up at this time, s.
    pub t_max: f64,
    /// Target Courant number.
    pub cfl: f64,
    /// Target viscous number `dt nu sum_a 1 / h_a^2` (the RK3 limit is 0.6).
    pub viscous_number: f64,
    /// Pressure solve settings.
    pub poisson: PoissonConfig,
    /// Grid sequencing: start from the steady solution on `n / 2` (itself sequenced, down
    /// to 16 cells per side), interpolated and projected, instead of from rest. The steady
    /// state and the stopping test are the same; the fine grid only has to remove the
    /// coarse grid's discretisation error.
    pub sequencing: bool,
}

impl CavitySettings {
    /// Defaults at `re` on `n x n` cells: central RK3, CFL 1, steady at 1e-3 m/s^2.
    pub fn new(re: f64, n: usize) -> Self {
        Self {
            re,
            n,
            convection: ConvectionScheme::Central,
            time_scheme: TimeScheme::Rk3,
            steady_tolerance: 1e-3,
            t_max: 200.0,
            cfl: 1.0,
            viscous_number: 0.4,
            poisson: PoissonConfig {
                tolerance: 1e-7,
                relative_tolerance: 1e-4,
                ..PoissonConfig::default()
            },
            sequencing: false,
        }
    }
}

/// Outcome of a cavity run: the centrelines at the Ghia points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CavityResult {
    /// Reynolds number.
    pub re: f64,
    /// Cells per side.
    pub n: usize,
    /// Ghia y points.
    pub y: Vec<f64>,
    /// u at `y` on x = 0.5.
    pub u: Vec<f64>,
    /// Ghia x points.
    pub x: Vec<f64>,
    /// v at `x` on y = 0.5.
    pub v: Vec<f64>,
    /// Time steps taken.
    pub steps: u64,
    /// Wall-clock time of the time loop, s.
    pub wall_time_s: f64,
    /// Simulated time reached, s.
    pub time: f64,
    /// Whether the steady tolerance was met before `t_max`.
    pub steady: bool,
    /// Pressure iterations over the run.
    pub poisson_iterations: u64,
    /// Time steps taken on the coarser grids of the sequence (0 without sequencing).
    pub coarse_steps: u64,
}

impl CavityResult {
    /// Largest |u - u_Ghia| and |v - v_Ghia| over the 34 points.
    pub fn max_error(&self, reference: &GhiaProfile) -> f64 {
        let eu = self.u.iter().zip(&reference.u).map(|(a, b)| (a - b).abs());
        let ev = self.v.iter().zip(&reference.v).map(|(a, b)| (a - b).abs());
        eu.chain(ev).fold(0.0, f64::max)
    }

    /// Largest |u - u_Ghia| over the 17 points of the vertical centreline (Table I alone:
    /// the measure the icoFoam comparison reports).
    pub fn max_u_error(&self, reference: &GhiaProfile) -> f64 {
        self.u
            .iter()
            .zip(&reference.u)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }
}

/// The cavity as a flow problem: `n x n x 1` cells, z periodic, lid `u = 1` at `y = 1`.
pub fn cavity_solver(s: &CavitySettings) -> Result<FlowSolver, FlowError> {
    let grid = Grid::new([s.n, s.n, 1], [0.0; 3], [1.0, 1.0, 1.0 / s.n as f64])?;
    let lid = BoundaryCondition::MovingWall {
        velocity: [1.0, 0.0, 0.0],
    };
    let bcs = Boundaries::all(BoundaryCondition::NoSlip)
        .with_axis(1, BoundaryCondition::NoSlip, lid)
        .with_axis(2, BoundaryCondition::Periodic, BoundaryCondition::Periodic);
    let cfg = FlowConfig {
        density: 1.0,
        viscosity: 1.0 / super::error::positive("re", s.re)?,
        convection: s.convection,
        time_scheme: s.time_scheme,
        poisson: s.poisson,
        time_step: TimeStepControl {
            cfl: s.cfl,
            viscous_number: s.viscous_number,
            ..TimeStepControl::default()
        },
        ..FlowConfig::default()
    };
    FlowSolver::new(grid, bcs, cfg)
}

/// Runs the cavity from rest (or, with `sequencing`, from the coarser grid's steady state)
/// until steady (or `t_max`) and samples the centrelines. `wall_time_s` includes the
/// coarser grids.
pub fn run_cavity(s: &CavitySettings) -> Result<CavityResult, FlowError> {
    let start = Instant::now();
    let run = run_to_steady(s)?;
    let wall_time_s = start.elapsed().as_secs_f64();
    let flow = &run.flow;
    let points = ghia(100)?;
    let u = points
        .y
        .iter()
        .map(|&y| flow.velocity_at([0.5, y, 0.0]).map(|v| v[0]))
        .collect::<Result<Vec<_>, _>>()?;
    let v = points
        .x
        .iter()
        .map(|&x| flow.velocity_at([x, 0.5, 0.0]).map(|v| v[1]))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(CavityResult {
        re: s.re,
        n: s.n,
        y: points.y,
        u,
        x: points.x,
        v,
        steps: flow.steps(),
        wall_time_s,
        time: flow.time(),
        steady: run.steady,
        poisson_iterations: run.iterations,
        coarse_steps: run.coarse_steps,
    })
}

struct SteadyRun {
    flow: FlowSolver,
    steady: bool,
    iterations: u64,
    coarse_steps: u64,
}

/// Smallest grid of a sequence.
const SEQUENCE_MIN_N: usize = 16;

fn run_to_steady(s: &CavitySettings) -> Result<SteadyRun, FlowError> {
    let mut flow = cavity_solver(s)?;
    let mut iterations = 0u64;
    let mut coarse_steps = 0u64;
    // From rest the first instants are the impulsive start, not a steady state: require
    // t > 1 (one lid transit). From a coarse steady state any t > 0 counts.
    let mut t_min = 1.0;
    if s.sequencing && s.n.is_multiple_of(2) && s.n / 2 >= SEQUENCE_MIN_N {
        let coarse = run_to_steady(&CavitySettings { n: s.n / 2, ..*s })?;
        coarse_steps = coarse.coarse_steps + coarse.flow.steps();
        iterations += coarse.iterations;
        let c = &coarse.flow;
        flow.set_velocity_with(|x| c.velocity_at(x).unwrap_or([0.0; 3]))?;
        iterations += flow.project()?.iterations as u64;
        t_min = 0.0;
    }
    let mut steady = false;
    while flow.time() < s.t_max {
        let r = flow.step_adaptive()?;
        iterations += r.poisson_iterations as u64;
        if r.max_change_rate < s.steady_tolerance && flow.time() > t_min {
            steady = true;
            break;
        }
    }
    Ok(SteadyRun {
        flow,
        steady,
        iterations,
        coarse_steps,
    })
}
