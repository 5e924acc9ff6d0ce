//! Newmark-β time integration of M d̈ + C ḋ + K d = F(t) (seed eq. 18) with Rayleigh
//! damping C = α M + β K (Bathe, *Finite Element Procedures* §9.2.4), starting from rest.
//!
//! The load is a spatial pattern (any [`Load`] set) times a piecewise-linear amplitude
//! a(t). The effective stiffness K + a0 M + a1 C is factored once.

use serde::{Deserialize, Serialize};

use crate::assembly::Dirichlet;
use crate::error::{FemError, Result, non_negative, positive};
use crate::loads::{Load, load_vector};
use crate::material::Material;
use crate::mesh::TetMesh;
use crate::modal::MassStiffness;

/// Newmark and damping parameters.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct NewmarkOptions {
    /// Time step \[s\].
    pub dt: f64,
    /// Number of steps.
    pub steps: usize,
    /// Newmark β (1/4: average acceleration).
    pub beta: f64,
    /// Newmark γ (1/2: no numerical damping).
    pub gamma: f64,
    /// Rayleigh mass coefficient α \[1/s\].
    pub rayleigh_alpha: f64,
    /// Rayleigh stiffness coefficient β \[s\].
    pub rayleigh_beta: f64,
}

impl NewmarkOptions {
    /// Average-acceleration (trapezoidal) rule without damping.
    pub fn trapezoidal(dt: f64, steps: usize) -> Self {
        Self {
            dt,
            steps,
            beta: 0.25,
            gamma: 0.5,
            rayleigh_alpha: 0.0,
            rayleigh_beta: 0.0,
        }
    }

    /// Checks that the scheme is unconditionally stable: γ >= 1/2 and β >= (γ + 1/2)²/4.
    /// Conditionally stable choices (such as β = 0, central differences) are refused,
    /// because the mesh's highest frequency, which would bound the step, is not computed.
    pub fn validate(&self) -> Result<()> {
        positive("dt", self.dt)?;
        non_negative("rayleigh_alpha", self.rayleigh_alpha)?;
        non_negative("rayleigh_beta", self.rayleigh_beta)?;
        if !(self.gamma.is_finite() && self.gamma >= 0.5) {
            return Err(FemError::Unstable(format!(
                "Newmark gamma = {} must be >= 0.5",
                self.gamma
            )));
        }
        let limit = 0.25 * (self.gamma + 0.5).powi(2);
        if !(self.beta.is_finite() && self.beta >= limit) {
            return Err(FemError::Unstable(format!(
                "Newmark beta = {} is below the unconditional-stability limit (gamma + 1/2)^2/4 = {limit}",
                self.beta
            )));
        }
        if self.steps == 0 {
            return Err(FemError::InvalidParameter {
                field: "steps",
                value: 0.0,
                limit: ">= 1",
            });
        }
        Ok(())
    }
}

/// Time history of a transient run.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TransientHistory {
    /// Times t_0 = 0 … t_steps \[s\].
    pub times: Vec<f64>,
    /// Displacement of each monitored node at each time: `monitored\[k\]\[step\]`.
    pub monitored: Vec<Vec<[f64; 3]>>,
    /// Largest nodal displacement magnitude at each time \[m\].
    pub max_displacement: Vec<f64>,
    /// Displacement field at the last step.
    pub final_displacement: Vec<[f64; 3]>,
}

/// Piecewise-linear amplitude through `(t, a)` points (held constant outside).
fn amplitude(table: &[(f64, f64)], t: f64) -> f64 {
    match table.iter().position(|&(ti, _)| ti > t) {
        None => table.last().map_or(0.0, |p| p.1),
        Some(0) => table[0].1,
        Some(k) => {
            let ((t0, a0), (t1, a1)) = (table[k - 1], table[k]);
            a0 + (a1 - a0) * (t - t0) / (t1 - t0)
        }
    }
}

/// Integrates from rest under F(t) = a(t) F_pattern. Dirichlet conditions must be fixed
/// (zero). Errors: conditionally stable parameters, non-increasing amplitude times,
/// density not > 0, or a blow-up (non-finite state).
pub fn newmark(
    mesh: &TetMesh,
    material: &Material,
    constraints: &[Dirichlet],
    pattern_loads: &[Load],
    amplitude_table: &[(f64, f64)],
    monitor: &[usize],
    options: NewmarkOptions,
) -> Result<TransientHistory> {
    options.validate()?;
    if amplitude_table.is_empty()
        || amplitude_table
            .windows(2)
            .any(|w| w[1].0.partial_cmp(&w[0].0) != Some(std::cmp::Ordering::Greater))
    {
        return Err(FemError::InvalidParameter {
            field: "amplitude_table",
            value: amplitude_table.len() as f64,
            limit: "non-empty with strictly increasing times",
        });
    }
    if let Some(&bad) = monitor.iter().find(|&&n| n >= mesh.num_nodes()) {
        return Err(FemError::InvalidParameter {
            field: "monitor",
            value: bad as f64,
            limit: "< number of nodes",
        });
    }
    let ms = MassStiffness::new(mesh, material, constraints, true)?;
    if ms.dofs.prescribed.iter().any(|&v| v != 0.0) {
        return Err(FemError::InvalidParameter {
            field: "constraints",
            value: f64::NAN,
            limit: "fixed (zero) Dirichlet conditions only in transient runs",
        });
    }
    let f_full = load_vector(mesh, material, pattern_loads)?;
    let f: Vec<f64> = ms.dofs.free_to_global.iter().map(|&g| f_full[g]).collect();
    Integrator::new(&ms, options)?.run(&ms, &f, amplitude_table, monitor, options)
}

struct Integrator {
    c: [f64; 8],
    effective: crate::solver::Cholesky,
    mass: crate::solver::Cholesky,
}

impl Integrator {
    fn new(ms: &MassStiffness, o: NewmarkOptions) -> Result<Self> {
        let dt = o.dt;
        let a0 = 1.0 / (o.beta * dt * dt);
        let a1 = o.gamma / (o.beta * dt);
        let c = [
            a0,
            a1,
            1.0 / (o.beta * dt),
            1.0 / (2.0 * o.beta) - 1.0,
            o.gamma / o.beta - 1.0,
            dt / 2.0 * (o.gamma / o.beta - 2.0),
            dt * (1.0 - o.gamma),
            o.gamma * dt,
        ];
        let effective =
            ms.factor_combination(1.0 + a1 * o.rayleigh_beta, a0 + a1 * o.rayleigh_alpha)?;
        let mass = ms.factor_combination(0.0, 1.0)?;
        Ok(Self { c, effective, mass })
    }

    fn run(
        &self,
        ms: &MassStiffness,
        f: &[f64],
        table: &[(f64, f64)],
        monitor: &[usize],
        o: NewmarkOptions,
    ) -> Result<TransientHistory> {
        let n = f.len();
        let [a0, a1, a2, a3, a4, a5, a6, a7] = self.c;
        let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
        // Initial acceleration from M a = F(0) (the body starts at rest, undeformed).
        let mut acc: Vec<f64> = f.iter().map(|fi| amplitude(table, 0.0) * fi).collect();
        self.mass.solve_vec(&mut acc);
        let mut history = TransientHistory {
            times: vec![0.0],
            monitored: vec![vec![[0.0; 3]]; monitor.len()],
            max_displacement: vec![0.0],
            final_displacement: Vec::new(),
        };
        let (mut tmp, mut mt, mut kt) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        for step in 1..=o.steps {
            let t = step as f64 * o.dt;
            // R̂ = F(t) + M (a0 u + a2 v + a3 a) + C (a1 u + a4 v + a5 a), C = αM + βK.
            for i in 0..n {
                tmp[i] = a0 * u[i]
                    + a2 * v[i]
                    + a3 * acc[i]
                    + o.rayleigh_alpha * (a1 * u[i] + a4 * v[i] + a5 * acc[i]);
            }
            ms.pattern.sym_mul(&ms.m, &tmp, &mut mt);
            for i in 0..n {
                tmp[i] = o.rayleigh_beta * (a1 * u[i] + a4 * v[i] + a5 * acc[i]);
            }
            ms.pattern.sym_mul(&ms.k, &tmp, &mut kt);
            let load = amplitude(table, t);
            let mut rhs: Vec<f64> = (0..n).map(|i| load * f[i] + mt[i] + kt[i]).collect();
            self.effective.solve_vec(&mut rhs);
            for i in 0..n {
                let a_new = a0 * (rhs[i] - u[i]) - a2 * v[i] - a3 * acc[i];
                v[i] += a6 * acc[i] + a7 * a_new;
                acc[i] = a_new;
                u[i] = rhs[i];
            }
            if u.iter().any(|x| !x.is_finite()) {
                return Err(FemError::Unstable(format!(
                    "non-finite displacement at step {step} (t = {t:.3e} s)"
                )));
            }
            let full = ms.expand(&u);
            history.times.push(t);
            for (k, &node) in monitor.iter().enumerate() {
                history.monitored[k].push(full[node]);
            }
            history.max_displacement.push(
                full.iter()
                    .map(|d| (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt())
                    .fold(0.0, f64::max),
            );
            if step == o.steps {
                history.final_displacement = full;
            }
        }
        Ok(history)
    }
}
