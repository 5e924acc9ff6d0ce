//! Solver settings and the per-step report.

use serde::{Deserialize, Serialize};

use super::error::{FlowError, non_negative, positive};
use super::poisson::PoissonConfig;

/// Flux limiter of the bounded (TVD) convection scheme, `psi(r)` with `r` the ratio of
/// consecutive upwind gradients (Sweby 1984).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Limiter {
    /// `max(0, min(1, r))`: most diffusive, strictly bounded.
    Minmod,
    /// `(r + |r|) / (1 + |r|)` (van Leer 1974).
    VanLeer,
    /// QUICK (Leonard 1979) limited to the TVD region: `max(0, min(2r, (3 + r)/4, 2))`.
    Quick,
}

impl Limiter {
    /// `psi(r)`.
    #[inline(always)]
    pub fn psi(self, r: f64) -> f64 {
        match self {
            Limiter::Minmod => r.clamp(0.0, 1.0),
            Limiter::VanLeer => (r + r.abs()) / (1.0 + r.abs()),
            Limiter::Quick => (2.0 * r).min(0.25 * (3.0 + r)).clamp(0.0, 2.0),
        }
    }
}

/// Interpolation of the convected velocity to control-volume faces.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ConvectionScheme {
    /// Second-order central (energy conserving for divergence-free mass fluxes).
    Central,
    /// Second-order upwind-biased with a flux limiter: bounded, first order at extrema.
    Tvd(Limiter),
}

/// Explicit Runge-Kutta scheme; the velocity is projected after every stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TimeScheme {
    /// Heun / SSP-RK2 (two stages, second order). Its stability region misses the
    /// imaginary axis: use it with a TVD scheme or with enough viscosity.
    Rk2,
    /// Shu-Osher SSP-RK3 (three stages, third order in the velocity).
    Rk3,
}

impl TimeScheme {
    /// Shu-Osher weights: stage `s` is `a_s q^n + (1 - a_s)(q_{s-1} + dt L(q_{s-1}))`.
    pub(crate) fn weights(self) -> &'static [f64] {
        match self {
            TimeScheme::Rk2 => &[0.0, 0.5],
            TimeScheme::Rk3 => &[0.0, 0.75, 1.0 / 3.0],
        }
    }

    /// Time of each stage's result as a fraction of dt.
    pub(crate) fn stage_times(self) -> &'static [f64] {
        match self {
            TimeScheme::Rk2 => &[1.0, 1.0],
            TimeScheme::Rk3 => &[1.0, 0.5, 1.0],
        }
    }

    /// Largest stable Courant number `dt sum_a |u_a| / h_a`.
    pub fn courant_limit(self) -> f64 {
        match self {
            TimeScheme::Rk2 => 1.0,
            TimeScheme::Rk3 => 3f64.sqrt(),
        }
    }

    /// Largest stable viscous number `dt nu sum_a 1 / h_a^2` (real-axis limit / 4).
    pub fn viscous_limit(self) -> f64 {
        match self {
            TimeScheme::Rk2 => 0.5,
            TimeScheme::Rk3 => 0.6,
        }
    }
}

/// Sub-grid turbulence model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Turbulence {
    /// No model: the grid resolves the flow (or the flow is laminar).
    Laminar,
    /// Smagorinsky (1963) LES: `nu_t = (C_s Delta)^2 |S|`, `|S| = sqrt(2 S_ij S_ij)`,
    /// `Delta = (dx dy dz)^(1/3)`, without wall damping.
    Smagorinsky {
        /// Smagorinsky constant, typically 0.1 to 0.2.
        cs: f64,
    },
}

/// Adaptive time-step limits.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TimeStepControl {
    /// Target Courant number `dt sum_a |u_a| / h_a`.
    pub cfl: f64,
    /// Target viscous number `dt nu_max sum_a 1 / h_a^2`.
    pub viscous_number: f64,
    /// Largest step, s.
    pub dt_max: f64,
}

impl Default for TimeStepControl {
    fn default() -> Self {
        Self {
            cfl: 1.0,
            viscous_number: 0.4,
            dt_max: f64::INFINITY,
        }
    }
}

/// Physical and numerical settings of a flow solution.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlowConfig {
    /// Fluid density rho_f, kg/m^3.
    pub density: f64,
    /// Kinematic viscosity nu, m^2/s.
    pub viscosity: f64,
    /// Gravitational acceleration g, m/s^2.
    pub gravity: [f64; 3],
    /// Convection scheme.
    pub convection: ConvectionScheme,
    /// Time scheme.
    pub time_scheme: TimeScheme,
    /// Turbulence model.
    pub turbulence: Turbulence,
    /// Pressure solve.
    pub poisson: PoissonConfig,
    /// Adaptive time-step limits.
    pub time_step: TimeStepControl,
    /// Smallest admissible fluid fraction eps_f.
    pub min_fluid_fraction: f64,
}

impl Default for FlowConfig {
    /// Water-like defaults: rho 1000, nu 1e-6, no gravity, central RK3, laminar.
    fn default() -> Self {
        Self {
            density: 1000.0,
            viscosity: 1e-6,
            gravity: [0.0; 3],
            convection: ConvectionScheme::Central,
            time_scheme: TimeScheme::Rk3,
            turbulence: Turbulence::Laminar,
            poisson: PoissonConfig::default(),
            time_step: TimeStepControl::default(),
            min_fluid_fraction: 0.2,
        }
    }
}

impl FlowConfig {
    /// Checks every field, naming the first bad one.
    pub fn validate(&self) -> Result<(), FlowError> {
        positive("density", self.density)?;
        non_negative("viscosity", self.viscosity)?;
        for g in self.gravity {
            if !g.is_finite() {
                return Err(FlowError::InvalidParameter {
                    name: "gravity",
                    value: g,
                    requirement: "must be finite",
                });
            }
        }
        if let Turbulence::Smagorinsky { cs } = self.turbulence {
            positive("turbulence.cs", cs)?;
        }
        self.poisson.validate()?;
        let ts = &self.time_step;
        positive("time_step.cfl", ts.cfl)?;
        positive("time_step.viscous_number", ts.viscous_number)?;
        if !(ts.dt_max > 0.0) {
            return Err(FlowError::InvalidParameter {
                name: "time_step.dt_max",
                value: ts.dt_max,
                requirement: "must be > 0 (infinity allowed)",
            });
        }
        let limit = self.time_scheme.courant_limit();
        if ts.cfl > limit {
            return Err(FlowError::InvalidParameter {
                name: "time_step.cfl",
                value: ts.cfl,
                requirement: "must not exceed the Courant limit of the time scheme",
            });
        }
        if ts.viscous_number > self.time_scheme.viscous_limit() {
            return Err(FlowError::InvalidParameter {
                name: "time_step.viscous_number",
                value: ts.viscous_number,
                requirement: "must not exceed the viscous limit of the time scheme",
            });
        }
        let m = self.min_fluid_fraction;
        if !(m > 0.0 && m <= 1.0) {
            return Err(FlowError::InvalidParameter {
                name: "min_fluid_fraction",
                value: m,
                requirement: "must lie in (0, 1]",
            });
        }
        Ok(())
    }
}

/// What one time step did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepReport {
    /// Time after the step, s.
    pub time: f64,
    /// Step size, s.
    pub dt: f64,
    /// Courant number `dt max sum_a |u_a| / h_a` at the start of the step.
    pub courant: f64,
    /// Viscous number `dt nu_max sum_a 1 / h_a^2`.
    pub viscous_number: f64,
    /// Pressure iterations summed over the stages.
    pub poisson_iterations: usize,
    /// Largest continuity residual `|d eps/dt + div(eps u)|` left in a cell, 1/s.
    pub max_divergence: f64,
    /// Largest change of a face mass flux per unit time, `max |q^{n+1} - q^n| / dt`, m/s^2
    /// (zero at a steady state).
    pub max_change_rate: f64,
}
