//! Linear static analysis: assemble and factor the stiffness once, solve any number of
//! load cases, recover stresses, reactions and strain energy.

use std::sync::OnceLock;
use std::time::Instant;

use faer::{Mat, Side};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::assembly::{
    Assembled, Dirichlet, DofMap, NOT_FREE, Pattern, Tabulated, assemble, element_stiffness, rules,
};
use crate::element::{TET_NODE_COORDS, physical_gradients, tet_shape_gradients};
use crate::error::{FemError, Result};
use crate::loads::{Load, load_vector};
use crate::material::{Material, principal_stresses, strain_from_gradient, von_mises};
use crate::mesh::TetMesh;
use crate::ordering::OrderingMethod;
use crate::solver::{Cholesky, Symbolic, number_dofs};

/// Normwise backward error η above which a solve is refused (see
/// [`StaticAnalysis::backward_error`]): 1e-10 ≈ 4.5e5 ε of f64.
///
/// A backward-stable solve has η of the order of the unit roundoff u = ε/2 = 1.1e-16
/// (Cholesky: Higham 2002, Thm 10.4; measured η ≤ 2.5 u = 2.7e-16 for the f64 direct and
/// the mixed-precision solves, 0.6k–60k DOF, L/h from 10 to 200). Evaluating r = K u − f
/// in floating point itself adds up to γ_m = m u / (1 − m u) to η (Higham 2002, §3.5), m
/// the stored entries of a row of K: below 1e-13 for m ≤ 1000. The limit leaves three
/// decades above that. A displacement wrong by a relative δ that is not smooth gives η of
/// the order (K_jj / ‖K‖∞) δ (measured 3.6e-8 and 3.1e-7 for δ = 1e-6 in one component and
/// in all), the solution for the stiffness 2 K gives η ≈ ‖f‖ / (2 ‖K‖ ‖u‖) (measured
/// 2.1e-6). An error along the softest modes of K is by definition a small backward error:
/// its forward error is bounded by κ(K) η (Higham 2002, Thm 7.2).
pub const BACKWARD_ERROR_LIMIT: f64 = 1e-10;

/// Largest admissible ‖K‖∞ ‖u‖∞ / ‖f‖∞ of a solution: 1e-3 / ε ≈ 4.5e12.
///
/// The ratio is a lower bound of the condition number κ∞(K) = ‖K‖∞ ‖K⁻¹‖∞ (from
/// ‖f‖ = ‖K u‖ ≤ ‖K‖ ‖u‖ and ‖u‖ ≤ ‖K⁻¹‖ ‖f‖), and a backward-stable solve guarantees a
/// relative forward error of only about κ η (Higham 2002, Thm 7.2). A mechanism that the
/// rigid-mode check cannot see (two parts joined at a single edge or node) leaves K
/// singular up to rounding; the Cholesky factorisation may then meet a pivot of rounding
/// size instead of a negative one, and the solve returns a displacement of rounding-error
/// size over a rounding-error stiffness, with a small backward error. Measured: ratio
/// 2.0e16 and 2.6e16 for two TET4 cubes joined at an edge or at a node (κ ε ≥ 4),
/// against 1.2e9 for the 2 m × 0.01 m × 0.01 m TET10 cantilever (200 × 1 × 1 cells; 3.9e9
/// with 400 × 2 × 2) and ≤ 2.4e8 in every other test of the crate. The limit lies about
/// halfway between, in decades, and refuses a solution whose guaranteed accuracy is less
/// than three digits.
pub const CONDITION_LIMIT: f64 = 1e-3 / f64::EPSILON;

/// Wall times and sizes of the set-up of an analysis.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize)]
pub struct SetupStats {
    /// Total degrees of freedom (3 per node).
    pub dofs: usize,
    /// Free (solved-for) degrees of freedom.
    pub free_dofs: usize,
    /// Stored entries of the lower triangle of K.
    pub matrix_nnz: usize,
    /// Stored values of the Cholesky factor.
    pub factor_nnz: usize,
    /// Bytes of the factor values.
    pub factor_bytes: usize,
    /// Fill-reducing ordering used for the factorisation.
    pub ordering: OrderingMethod,
    /// Precision of the factor held: [`FactorPrecision::Double`] or
    /// [`FactorPrecision::Mixed`] (never `Auto` or `DoubleUpTo`; `Double` after a fallback).
    pub precision: FactorPrecision,
    /// Dof numbering, nested-dissection ordering (if used) and pattern construction \[s\].
    pub pattern_s: f64,
    /// Numeric assembly of K \[s\].
    pub assembly_s: f64,
    /// Symbolic analysis (with the AMD ordering, if used) \[s\].
    pub symbolic_s: f64,
    /// Numeric factorisation \[s\].
    pub factor_s: f64,
}

/// A mesh, a material and Dirichlet conditions with the stiffness assembled and factored:
/// each [`StaticAnalysis::solve`] is then a pair of triangular solves plus recovery.
pub struct StaticAnalysis<'m> {
    pub(crate) mesh: &'m TetMesh,
    pub(crate) material: Material,
    pub(crate) dofs: DofMap,
    pub(crate) pattern: Pattern,
    pub(crate) stiffness: Assembled,
    pub(crate) symbolic: Symbolic,
    factor: Cholesky,
    /// ‖K‖∞ of the free-dof stiffness.
    k_norm_inf: f64,
    /// Double-precision factor, made on demand if the mixed-precision solve falls back.
    double: OnceLock<Cholesky>,
    options: SolverOptions,
    stats: SetupStats,
}

/// Factors K in `precision`; a failed single-precision factorisation (a pivot lost to
/// rounding) falls back to double precision.
fn factor_stiffness(
    symbolic: &Symbolic,
    pattern: &Pattern,
    values: &[f64],
    dofs: &DofMap,
    precision: FactorPrecision,
) -> Result<Cholesky> {
    let mixed = match precision {
        FactorPrecision::Double => false,
        FactorPrecision::Mixed => true,
        FactorPrecision::Auto => symbolic.factor_len() >= AUTO_MIXED_MIN_VALUES,
        FactorPrecision::DoubleUpTo(max_values) => symbolic.factor_len() > max_values,
    };
    if mixed {
        Cholesky::new_single(symbolic, pattern, values, dofs)
            .or_else(|_| Cholesky::new(symbolic, pattern, values, dofs))
    } else {
        Cholesky::new(symbolic, pattern, values, dofs)
    }
}

fn factor_precision(factor: &Cholesky) -> FactorPrecision {
    if factor.is_double() {
        FactorPrecision::Double
    } else {
        FactorPrecision::Mixed
    }
}

/// Precision of the stiffness factorisation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FactorPrecision {
    /// [`FactorPrecision::Mixed`] when the factor has at least [`AUTO_MIXED_MIN_VALUES`]
    /// values, else [`FactorPrecision::Double`]. Measured on the Gmsh C3D10 beam
    /// (nested dissection, one load case): at 20k DOF (6.3 M factor values) mixed precision
    /// saves 25 MiB and no time; at 107k DOF (69 M values) it takes 0.83 × the wall time
    /// and 0.60 × the peak memory of double precision, at 198k DOF (164 M values) 0.83 × and
    /// 0.59 ×. Each mixed solve costs 5–20 preconditioned iterations instead of one pair of
    /// triangular solves, so below the threshold, where memory is no concern, double
    /// precision is the faster choice for several load cases.
    #[default]
    Auto,
    /// Double-precision Cholesky factor: each solve is a direct solve.
    Double,
    /// Single-precision Cholesky factor (half the memory and about half the factorisation
    /// time) used as the preconditioner of conjugate gradients on K in double precision,
    /// iterated to the relative residual [`MIXED_TOLERANCE`]: mixed-precision refinement
    /// of a direct solver (Carson & Higham, SIAM J. Sci. Comput. 40 (2018) A817). With the
    /// factor's relative error δ ≈ κ(K)·2⁻²⁴, each iteration gains about −log₁₀ δ digits.
    /// If the single-precision factorisation fails or CG does not converge within
    /// [`MIXED_MAX_ITERATIONS`], the analysis falls back to the double-precision factor.
    Mixed,
    /// [`FactorPrecision::Double`] while the factor has at most this many values,
    /// [`FactorPrecision::Mixed`] above: for an analysis that solves several load cases,
    /// where the CG iterations of the mixed solves soon cost more than the single-precision
    /// factorisation saves. Measured on a propeller blade (TET10, clamped root, thin edges)
    /// with five load cases: at 52 M values the f32 factor took 1.37 s and each mixed solve
    /// 1.06 s (6.7 s in all), against 1.92 s and 0.12 s (2.5 s) in double precision; at
    /// 314 M values 10.1 s and 6.8 s per solve (44 s) against 21.1 s and 0.61 s (24 s).
    DoubleUpTo(usize),
}

/// Factor size (stored values) from which [`FactorPrecision::Auto`] chooses mixed
/// precision: 50 M values, 381 MiB in double precision.
pub const AUTO_MIXED_MIN_VALUES: usize = 50_000_000;

/// Relative residual ‖K u − f‖₂ / ‖f‖₂ to which [`FactorPrecision::Mixed`] iterates,
/// unless it reaches [`MIXED_BACKWARD_ERROR`] first.
pub const MIXED_TOLERANCE: f64 = 1e-12;

/// Normwise backward error ‖K u − f‖∞ / (‖K‖∞ ‖u‖∞ + ‖f‖∞) at which
/// [`FactorPrecision::Mixed`] stops iterating even if [`MIXED_TOLERANCE`] is not reached:
/// ε = 2.2e-16, the level of the f64 direct solve (measured ≤ 2.5 u, u = ε/2).
///
/// In floating point the true residual of any computed u cannot fall much below
/// u ‖K‖ ‖u‖, so the relative residual a solve can reach grows with ‖K‖ ‖u‖ / ‖f‖: for
/// the 2 m × 0.01 m × 0.01 m TET10 cantilever the f64 direct solve leaves ‖r‖₂ / ‖f‖₂ =
/// 1.2e-6 (400×2×2 cells: 2.5e-6), so the relative-residual test alone never stops and the
/// solve would fall back to a second, double-precision factorisation.
pub const MIXED_BACKWARD_ERROR: f64 = f64::EPSILON;

/// Conjugate-gradient iterations after which [`FactorPrecision::Mixed`] gives up on the
/// single-precision factor and falls back to the double-precision one.
pub const MIXED_MAX_ITERATIONS: usize = 60;

/// How the stiffness is ordered and factored.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct SolverOptions {
    /// Fill-reducing ordering.
    pub ordering: OrderingMethod,
    /// Factor precision.
    pub precision: FactorPrecision,
}

impl<'m> StaticAnalysis<'m> {
    /// Assembles and factors K with the default [`SolverOptions`] (nested dissection,
    /// precision chosen by factor size). Errors: constraints that leave a rigid-body mode free in any
    /// connected part ([`FemError::Unconstrained`]), a non-positive pivot, unknown group
    /// names.
    pub fn new(mesh: &'m TetMesh, material: Material, constraints: &[Dirichlet]) -> Result<Self> {
        Self::with_options(mesh, material, constraints, SolverOptions::default())
    }

    /// As [`StaticAnalysis::new`], with the ordering and precision of `options`.
    pub fn with_options(
        mesh: &'m TetMesh,
        material: Material,
        constraints: &[Dirichlet],
        options: SolverOptions,
    ) -> Result<Self> {
        let t0 = Instant::now();
        check_rigid_modes(mesh, &DofMap::new(mesh, constraints)?)?;
        let (dofs, pattern) = number_dofs(mesh, constraints, options.ordering)?;
        let t1 = Instant::now();
        let tab = Tabulated::new(&rules(mesh.order()).0, mesh.order().nodes_per_cell());
        let stiffness = assemble(mesh, &dofs, &pattern, |x, ke| {
            element_stiffness(x, &tab, &material, ke)
        });
        let t2 = Instant::now();
        let symbolic = Symbolic::new(&pattern, options.ordering)?;
        let t3 = Instant::now();
        let factor = factor_stiffness(
            &symbolic,
            &pattern,
            &stiffness.values,
            &dofs,
            options.precision,
        )?;
        let t4 = Instant::now();
        let k_norm_inf = pattern.sym_norm_inf(&stiffness.values);
        let stats = SetupStats {
            ordering: options.ordering,
            precision: factor_precision(&factor),
            dofs: 3 * mesh.num_nodes(),
            free_dofs: dofs.num_free(),
            matrix_nnz: pattern.nnz(),
            factor_nnz: symbolic.factor_len(),
            factor_bytes: factor.factor_bytes(),
            pattern_s: (t1 - t0).as_secs_f64(),
            assembly_s: (t2 - t1).as_secs_f64(),
            symbolic_s: (t3 - t2).as_secs_f64(),
            factor_s: (t4 - t3).as_secs_f64(),
        };
        Ok(Self {
            mesh,
            material,
            dofs,
            pattern,
            stiffness,
            symbolic,
            factor,
            k_norm_inf,
            double: OnceLock::new(),
            options,
            stats,
        })
    }

    /// Re-assembles and re-factors K for another material on the same mesh and
    /// constraints, reusing the sparsity pattern and the symbolic analysis.
    pub fn update_material(&mut self, material: Material) -> Result<()> {
        let t0 = Instant::now();
        let tab = Tabulated::new(
            &rules(self.mesh.order()).0,
            self.mesh.order().nodes_per_cell(),
        );
        self.stiffness = assemble(self.mesh, &self.dofs, &self.pattern, |x, ke| {
            element_stiffness(x, &tab, &material, ke)
        });
        let t1 = Instant::now();
        self.double = OnceLock::new();
        self.factor = factor_stiffness(
            &self.symbolic,
            &self.pattern,
            &self.stiffness.values,
            &self.dofs,
            self.options.precision,
        )?;
        self.material = material;
        self.k_norm_inf = self.pattern.sym_norm_inf(&self.stiffness.values);
        self.stats.precision = factor_precision(&self.factor);
        self.stats.factor_bytes = self.factor.factor_bytes();
        self.stats.assembly_s = (t1 - t0).as_secs_f64();
        self.stats.factor_s = t1.elapsed().as_secs_f64();
        self.stats.symbolic_s = 0.0;
        Ok(())
    }

    /// Replaces the prescribed displacements by those of `constraints`, keeping the factor:
    /// the free-dof stiffness K_ff does not depend on the prescribed values, only the
    /// right-hand side's −K_fp u_p does, and that is re-assembled. For a submodel driven
    /// at its cuts by several global solutions, one factorisation serves them all.
    ///
    /// Errors: constraints that hold other dofs than the analysis' (the count of dofs that
    /// differ, [`FemError::InvalidParameter`]), unknown groups, non-finite values.
    pub fn set_prescribed(&mut self, constraints: &[Dirichlet]) -> Result<()> {
        let new = DofMap::new(self.mesh, constraints)?;
        let differing = new
            .constrained
            .iter()
            .zip(&self.dofs.constrained)
            .filter(|(a, b)| a != b)
            .count();
        if differing > 0 {
            return Err(FemError::InvalidParameter {
                field: "constraints (dofs differing from the analysis')",
                value: differing as f64,
                limit: "0: the same constrained dofs as the analysis was built with",
            });
        }
        self.dofs.prescribed = new.prescribed;
        let tab = Tabulated::new(
            &rules(self.mesh.order()).0,
            self.mesh.order().nodes_per_cell(),
        );
        let material = self.material;
        self.stiffness.prescribed_rhs = assemble(self.mesh, &self.dofs, &self.pattern, |x, ke| {
            element_stiffness(x, &tab, &material, ke)
        })
        .prescribed_rhs;
        Ok(())
    }

    /// Sizes and timings of the set-up.
    pub fn stats(&self) -> SetupStats {
        self.stats
    }

    /// The mesh.
    pub fn mesh(&self) -> &TetMesh {
        self.mesh
    }

    /// Solves the load case `loads` (plus the prescribed displacements). The solution is
    /// refused with [`FemError::SolveFailed`] if its normwise backward error exceeds
    /// [`BACKWARD_ERROR_LIMIT`] (see [`StaticAnalysis::backward_error`]) or if
    /// ‖K‖∞ ‖u‖∞ / ‖f‖∞ exceeds [`CONDITION_LIMIT`] (a near-singular stiffness), or if a
    /// recovered stress overflows (loads near the end of the f64 range).
    pub fn solve(&self, loads: &[Load]) -> Result<StaticSolution> {
        let (f_ext, rhs) = self.load_vectors(loads)?;
        let u_free = self.solve_free(&rhs)?.0;
        self.check_solution(&u_free, &rhs)?;
        let mut u = self.dofs.prescribed.clone();
        for (k, &g) in self.dofs.free_to_global.iter().enumerate() {
            u[g] = u_free[k];
        }
        recover(self.mesh, &self.material, &self.dofs, &u, &f_ext)
    }

    /// The global load vector of `loads` and the right-hand side on the free dofs (loads
    /// minus the forces of the prescribed displacements).
    fn load_vectors(&self, loads: &[Load]) -> Result<(Vec<f64>, Vec<f64>)> {
        let f_ext = load_vector(self.mesh, &self.material, loads)?;
        let mut rhs: Vec<f64> = self.dofs.free_to_global.iter().map(|&g| f_ext[g]).collect();
        for (r, p) in rhs.iter_mut().zip(&self.stiffness.prescribed_rhs) {
            *r += p;
        }
        Ok((f_ext, rhs))
    }

    /// Normwise backward error of the displacement field `displacement` (one entry per mesh
    /// node, as [`StaticSolution::displacement`]) for the load case `loads`: on the free
    /// dofs, with r = K u − f,
    ///
    /// η(u) = ‖r‖∞ / (‖K‖∞ ‖u‖∞ + ‖f‖∞),
    ///
    /// the smallest θ for which (K + ΔK) u = f + Δf with ‖ΔK‖∞ ≤ θ ‖K‖∞ and
    /// ‖Δf‖∞ ≤ θ ‖f‖∞ (Rigal & Gaches, J. ACM 14 (1967) 543; Higham, *Accuracy and
    /// Stability of Numerical Algorithms*, 2nd ed., 2002, Thm 7.1 with E = K, f = b).
    /// Unlike the relative residual ‖r‖ / ‖f‖, whose rounding floor 1.1e-16 ‖K‖ ‖u‖ / ‖f‖
    /// grows with the conditioning and so with the slenderness of the part (1.2e-6 for a
    /// 2 m × 0.01 m × 0.01 m cantilever), η is invariant to the scaling of K, u and f and
    /// is of the order of the unit roundoff 1.1e-16 for every backward-stable solve.
    /// The components of `displacement` on constrained dofs are not read (the analysis'
    /// prescribed values enter f). Errors: a length other than the mesh's node count
    /// ([`FemError::InvalidParameter`]), non-finite values ([`FemError::SolveFailed`]),
    /// invalid loads.
    pub fn backward_error(&self, displacement: &[[f64; 3]], loads: &[Load]) -> Result<f64> {
        let (u, rhs) = self.free_vectors(displacement, loads)?;
        Ok(self.free_backward_error(&u, &rhs)?.eta)
    }

    /// The free components of `displacement` and the free right-hand side of `loads`.
    fn free_vectors(
        &self,
        displacement: &[[f64; 3]],
        loads: &[Load],
    ) -> Result<(Vec<f64>, Vec<f64>)> {
        if displacement.len() != self.mesh.num_nodes() {
            return Err(FemError::InvalidParameter {
                field: "displacement length",
                value: displacement.len() as f64,
                limit: "equal to the mesh's node count",
            });
        }
        let (_, rhs) = self.load_vectors(loads)?;
        let u: Vec<f64> = self
            .dofs
            .free_to_global
            .iter()
            .map(|&g| displacement[g / 3][g % 3])
            .collect();
        Ok((u, rhs))
    }

    /// [`StaticAnalysis::backward_error`] of `displacement`, refused with
    /// [`FemError::SolveFailed`] above [`BACKWARD_ERROR_LIMIT`] or if
    /// ‖K‖∞ ‖u‖∞ / ‖f‖∞ exceeds [`CONDITION_LIMIT`]: the checks that
    /// [`StaticAnalysis::solve`] applies to its own solutions, for a displacement field
    /// from elsewhere (a file, another solver).
    pub fn verify(&self, displacement: &[[f64; 3]], loads: &[Load]) -> Result<f64> {
        let (u, rhs) = self.free_vectors(displacement, loads)?;
        self.check_solution(&u, &rhs)
    }

    /// K u = rhs on the free dofs, and the conjugate-gradient iterations it took (0 for a
    /// direct solve).
    fn solve_free(&self, rhs: &[f64]) -> Result<(Vec<f64>, usize)> {
        if self.factor.is_double() {
            let mut u = rhs.to_vec();
            self.factor.solve_vec(&mut u);
            return Ok((u, 0));
        }
        if let Some(result) = self.preconditioned_cg(rhs) {
            return Ok(result);
        }
        let double = match self.double.get() {
            Some(f) => f,
            None => {
                let f = Cholesky::new(
                    &self.symbolic,
                    &self.pattern,
                    &self.stiffness.values,
                    &self.dofs,
                )?;
                self.double.get_or_init(|| f)
            }
        };
        let mut u = rhs.to_vec();
        double.solve_vec(&mut u);
        Ok((u, 0))
    }

    /// Conjugate gradients on K (double precision) preconditioned by the single-precision
    /// factor (Golub & Van Loan, *Matrix Computations*, 4th ed., Alg. 11.5.1), from
    /// u₀ = M⁻¹ f, on the recursively updated residual. `None` if neither the relative
    /// residual reaches [`MIXED_TOLERANCE`] nor the backward error [`MIXED_BACKWARD_ERROR`]
    /// within [`MIXED_MAX_ITERATIONS`].
    fn preconditioned_cg(&self, f: &[f64]) -> Option<(Vec<f64>, usize)> {
        let n = f.len();
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let f_norm = dot(f, f).sqrt();
        let f_inf = norm_inf(f);
        if f_norm == 0.0 {
            return Some((vec![0.0; n], 0));
        }
        let mut u = f.to_vec();
        self.factor.solve_vec(&mut u);
        let mut ku = vec![0.0; n];
        self.pattern.sym_mul(&self.stiffness.values, &u, &mut ku);
        let mut r: Vec<f64> = f.iter().zip(&ku).map(|(a, b)| a - b).collect();
        let mut z = r.clone();
        self.factor.solve_vec(&mut z);
        let mut p = z.clone();
        let mut rz = dot(&r, &z);
        let mut kp = ku;
        for iteration in 0..=MIXED_MAX_ITERATIONS {
            let r_norm = dot(&r, &r).sqrt();
            if !r_norm.is_finite() {
                return None;
            }
            if r_norm <= MIXED_TOLERANCE * f_norm
                || norm_inf(&r) <= MIXED_BACKWARD_ERROR * (self.k_norm_inf * norm_inf(&u) + f_inf)
            {
                return Some((u, iteration));
            }
            if iteration == MIXED_MAX_ITERATIONS {
                break;
            }
            self.pattern.sym_mul(&self.stiffness.values, &p, &mut kp);
            let pkp = dot(&p, &kp);
            if pkp.is_nan() || pkp <= 0.0 {
                return None;
            }
            let alpha = rz / pkp;
            for i in 0..n {
                u[i] += alpha * p[i];
                r[i] -= alpha * kp[i];
            }
            z.copy_from_slice(&r);
            self.factor.solve_vec(&mut z);
            let rz_next = dot(&r, &z);
            let beta = rz_next / rz;
            rz = rz_next;
            for i in 0..n {
                p[i] = z[i] + beta * p[i];
            }
        }
        None
    }

    /// Backward error and conditioning bound of u for K u = rhs on the free dofs.
    fn free_backward_error(&self, u: &[f64], rhs: &[f64]) -> Result<SolveQuality> {
        if u.iter().any(|v| !v.is_finite()) {
            return Err(FemError::SolveFailed(
                "displacement has non-finite values".into(),
            ));
        }
        let mut ku = vec![0.0; u.len()];
        self.pattern.sym_mul(&self.stiffness.values, u, &mut ku);
        let r = ku
            .iter()
            .zip(rhs)
            .fold(0.0, |m: f64, (a, b)| m.max((a - b).abs()));
        let q = SolveQuality::new(r, self.k_norm_inf * norm_inf(u), norm_inf(rhs));
        Ok(q)
    }

    /// The checks of [`StaticAnalysis::solve`]: η ≤ [`BACKWARD_ERROR_LIMIT`] and
    /// ‖K‖∞ ‖u‖∞ / ‖f‖∞ ≤ [`CONDITION_LIMIT`]; returns η.
    fn check_solution(&self, u: &[f64], rhs: &[f64]) -> Result<f64> {
        let q = self.free_backward_error(u, rhs)?;
        if q.eta.is_nan() || q.eta > BACKWARD_ERROR_LIMIT {
            return Err(FemError::SolveFailed(format!(
                "normwise backward error ‖K u − f‖∞ / (‖K‖∞ ‖u‖∞ + ‖f‖∞) = {:.3e} exceeds \
                 {BACKWARD_ERROR_LIMIT:.0e}: the displacement does not solve K u = f to rounding",
                q.eta
            )));
        }
        if q.amplification > CONDITION_LIMIT {
            return Err(FemError::SolveFailed(format!(
                "stiffness is near-singular: ‖K‖∞ ‖u‖∞ / ‖f‖∞ = {:.3e} (a lower bound of its \
                 condition number) exceeds {CONDITION_LIMIT:.2e} = 1e-3 / ε, fewer than three \
                 digits of u are certain (mechanism or missing constraint)",
                q.amplification
            )));
        }
        Ok(q.eta)
    }
}

/// ‖v‖∞.
fn norm_inf(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |m: f64, x| m.max(x.abs()))
}

/// Normwise backward error and conditioning bound of an approximate solution.
struct SolveQuality {
    /// η = ‖r‖∞ / (‖K‖∞ ‖u‖∞ + ‖f‖∞) (‖r‖∞ when u and f are both zero).
    eta: f64,
    /// ‖K‖∞ ‖u‖∞ / ‖f‖∞ (0 when f is zero).
    amplification: f64,
}

impl SolveQuality {
    /// From ‖r‖∞, ‖K‖∞ ‖u‖∞ and ‖f‖∞.
    fn new(r: f64, k_u: f64, f: f64) -> Self {
        let scale = k_u + f;
        Self {
            eta: if scale > 0.0 { r / scale } else { r },
            amplification: if f > 0.0 { k_u / f } else { 0.0 },
        }
    }
}

/// Results of a static solve. Nodal stresses are recovered by averaging, over the
/// elements sharing a node, each element's stress evaluated at that node (for TET10 this
/// is the element's linear stress field at the node, as CalculiX extrapolates it).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct StaticSolution {
    /// Displacement per node \[m\].
    pub displacement: Vec<[f64; 3]>,
    /// Recovered (averaged) stress per node \[Pa\], Voigt order xx, yy, zz, xy, yz, zx.
    pub nodal_stress: Vec<[f64; 6]>,
    /// Recovered strain per node (tensor components, same order).
    pub nodal_strain: Vec<[f64; 6]>,
    /// Stress at each element centroid \[Pa\].
    pub element_stress: Vec<[f64; 6]>,
    /// Reaction force per node \[N\] (zero where no Dirichlet condition acts).
    pub reactions: Vec<[f64; 3]>,
    /// Sum of the applied forces \[N\].
    pub applied_force: [f64; 3],
    /// Sum of the reactions \[N\].
    pub reaction_force: [f64; 3],
    /// |applied + reactions| / max(|applied|, |reactions|): 0 in exact equilibrium.
    pub equilibrium_error: f64,
    /// Strain energy ½ ∫ σ:ε dV \[J\].
    pub strain_energy: f64,
}

impl StaticSolution {
    /// Von Mises stress per node \[Pa\].
    pub fn von_mises(&self) -> Vec<f64> {
        self.nodal_stress.iter().map(von_mises).collect()
    }

    /// Principal stresses per node, descending \[Pa\].
    pub fn principal_stresses(&self) -> Vec<[f64; 3]> {
        self.nodal_stress.iter().map(principal_stresses).collect()
    }

    /// Largest nodal von Mises stress \[Pa\] and its node.
    pub fn max_von_mises(&self) -> (f64, usize) {
        argmax(self.nodal_stress.iter().map(von_mises))
    }

    /// Largest nodal maximum principal stress \[Pa\] and its node.
    pub fn max_principal(&self) -> (f64, usize) {
        argmax(self.nodal_stress.iter().map(|s| principal_stresses(s)[0]))
    }

    /// Largest displacement magnitude \[m\] and its node.
    pub fn max_displacement(&self) -> (f64, usize) {
        argmax(
            self.displacement
                .iter()
                .map(|u| (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt()),
        )
    }
}

fn argmax(values: impl Iterator<Item = f64>) -> (f64, usize) {
    values
        .enumerate()
        .fold((f64::NEG_INFINITY, 0), |best, (i, v)| {
            if v > best.0 { (v, i) } else { best }
        })
}

/// Per-element post-processing output.
struct ElementResult {
    node_stress: [[f64; 6]; 10],
    node_strain: [[f64; 6]; 10],
    centroid_stress: [f64; 6],
    internal_force: [f64; 30],
    energy: f64,
}

/// Displacement gradient Σ_a u_a ⊗ g_a.
fn gradient(ue: &[[f64; 3]], g: &[[f64; 3]]) -> [[f64; 3]; 3] {
    let mut h = [[0.0; 3]; 3];
    for (ua, ga) in ue.iter().zip(g) {
        for i in 0..3 {
            for j in 0..3 {
                h[i][j] += ua[i] * ga[j];
            }
        }
    }
    h
}

fn element_result(
    mesh: &TetMesh,
    material: &Material,
    tab: &Tabulated,
    u: &[f64],
    e: usize,
) -> ElementResult {
    let npc = tab.npc;
    let mut x = [[0.0; 3]; 10];
    let mut ue = [[0.0; 3]; 10];
    mesh.cell_coords(e, &mut x[..npc]);
    for (a, &n) in mesh.cell(e).iter().enumerate() {
        ue[a] = [u[3 * n], u[3 * n + 1], u[3 * n + 2]];
    }
    let mut d = [[0.0; 3]; 10];
    let mut g = [[0.0; 3]; 10];
    let mut out = ElementResult {
        node_stress: [[0.0; 6]; 10],
        node_strain: [[0.0; 6]; 10],
        centroid_stress: [0.0; 6],
        internal_force: [0.0; 30],
        energy: 0.0,
    };
    for (q, w) in tab.weights.iter().enumerate() {
        let det = physical_gradients(&x[..npc], &tab.grad[q][..npc], &mut g[..npc]);
        let h = gradient(&ue[..npc], &g[..npc]);
        let s = material.stress_from_gradient(&h);
        let eps = strain_from_gradient(&h);
        let wd = w * det;
        out.energy += 0.5
            * wd
            * (s[0] * eps[0]
                + s[1] * eps[1]
                + s[2] * eps[2]
                + 2.0 * (s[3] * eps[3] + s[4] * eps[4] + s[5] * eps[5]));
        for a in 0..npc {
            let ga = g[a];
            out.internal_force[3 * a] += wd * (s[0] * ga[0] + s[3] * ga[1] + s[5] * ga[2]);
            out.internal_force[3 * a + 1] += wd * (s[3] * ga[0] + s[1] * ga[1] + s[4] * ga[2]);
            out.internal_force[3 * a + 2] += wd * (s[5] * ga[0] + s[4] * ga[1] + s[2] * ga[2]);
        }
    }
    let mut eval = |xi: [f64; 3]| {
        tet_shape_gradients(xi, &mut d[..npc]);
        physical_gradients(&x[..npc], &d[..npc], &mut g[..npc]);
        let h = gradient(&ue[..npc], &g[..npc]);
        (material.stress_from_gradient(&h), strain_from_gradient(&h))
    };
    for a in 0..npc {
        let (s, eps) = eval(TET_NODE_COORDS[a]);
        out.node_stress[a] = s;
        out.node_strain[a] = eps;
    }
    out.centroid_stress = eval([0.25; 3]).0;
    out
}

/// Stress recovery, internal forces, reactions and energy from a full displacement vector.
/// A stress whose von Mises measure is not finite is an error: loads near the end of the
/// f64 range give a finite displacement whose stresses, squared for von Mises, overflow.
pub(crate) fn recover(
    mesh: &TetMesh,
    material: &Material,
    dofs: &DofMap,
    u: &[f64],
    f_ext: &[f64],
) -> Result<StaticSolution> {
    let npc = mesh.order().nodes_per_cell();
    let n = mesh.num_nodes();
    let tab = Tabulated::new(&rules(mesh.order()).0, npc);
    let results: Vec<ElementResult> = (0..mesh.num_cells())
        .into_par_iter()
        .map(|e| element_result(mesh, material, &tab, u, e))
        .collect();
    let mut stress_sum = vec![[0.0; 6]; n];
    let mut strain_sum = vec![[0.0; 6]; n];
    let mut count = vec![0u32; n];
    let mut f_int = vec![0.0; 3 * n];
    let mut strain_energy = 0.0;
    for (e, r) in results.iter().enumerate() {
        strain_energy += r.energy;
        for (a, &node) in mesh.cell(e).iter().enumerate() {
            count[node] += 1;
            for k in 0..6 {
                stress_sum[node][k] += r.node_stress[a][k];
                strain_sum[node][k] += r.node_strain[a][k];
            }
            for i in 0..3 {
                f_int[3 * node + i] += r.internal_force[3 * a + i];
            }
        }
    }
    for node in 0..n {
        let c = count[node].max(1) as f64;
        for k in 0..6 {
            stress_sum[node][k] /= c;
            strain_sum[node][k] /= c;
        }
    }
    if let Some(node) = stress_sum.iter().position(|s| !von_mises(s).is_finite()) {
        return Err(FemError::SolveFailed(format!(
            "the stress at node {node} overflows (its von Mises measure is not finite): \
             the loads are too large for f64 arithmetic"
        )));
    }
    let mut reactions = vec![[0.0; 3]; n];
    let (mut applied, mut reaction) = ([0.0; 3], [0.0; 3]);
    for g in 0..3 * n {
        applied[g % 3] += f_ext[g];
        if dofs.constrained[g] {
            reactions[g / 3][g % 3] = f_int[g] - f_ext[g];
            reaction[g % 3] += f_int[g] - f_ext[g];
        }
    }
    let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    let scale = norm(applied).max(norm(reaction));
    let imbalance = norm([
        applied[0] + reaction[0],
        applied[1] + reaction[1],
        applied[2] + reaction[2],
    ]);
    Ok(StaticSolution {
        displacement: u.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(),
        nodal_stress: stress_sum,
        nodal_strain: strain_sum,
        element_stress: results.iter().map(|r| r.centroid_stress).collect(),
        reactions,
        applied_force: applied,
        reaction_force: reaction,
        equilibrium_error: if scale > 0.0 { imbalance / scale } else { 0.0 },
        strain_energy,
    })
}

/// Checks that, in every connected part of the mesh, the constrained dofs remove all six
/// rigid-body modes (rank of the 6×6 Gram matrix of the modes restricted to them).
pub(crate) fn check_rigid_modes(mesh: &TetMesh, dofs: &DofMap) -> Result<()> {
    let parts = connected_parts(mesh);
    let n_parts = parts
        .iter()
        .filter(|&&p| p != usize::MAX)
        .max()
        .map_or(0, |m| m + 1);
    let (lo, hi) = mesh.bounding_box();
    let size = (0..3)
        .map(|i| hi[i] - lo[i])
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE);
    let centre = [0, 1, 2].map(|i| 0.5 * (lo[i] + hi[i]));
    let mut gram = vec![[[0.0; 6]; 6]; n_parts];
    let mut any_node = vec![usize::MAX; n_parts];
    for (node, &part) in parts.iter().enumerate() {
        if part == usize::MAX {
            continue;
        }
        if any_node[part] == usize::MAX {
            any_node[part] = node;
        }
        let p = [0, 1, 2].map(|i| (mesh.points()[node][i] - centre[i]) / size);
        let rows = [
            [1.0, 0.0, 0.0, 0.0, p[2], -p[1]],
            [0.0, 1.0, 0.0, -p[2], 0.0, p[0]],
            [0.0, 0.0, 1.0, p[1], -p[0], 0.0],
        ];
        for (c, r) in rows.iter().enumerate() {
            if dofs.free_index[3 * node + c] != NOT_FREE || !dofs.constrained[3 * node + c] {
                continue;
            }
            for i in 0..6 {
                for j in 0..6 {
                    gram[part][i][j] += r[i] * r[j];
                }
            }
        }
    }
    const NAMES: [&str; 6] = [
        "translation x",
        "translation y",
        "translation z",
        "rotation x",
        "rotation y",
        "rotation z",
    ];
    for (part, g) in gram.iter().enumerate() {
        let m = Mat::from_fn(6, 6, |i, j| g[i][j]);
        let eig = m
            .self_adjoint_eigen(Side::Lower)
            .map_err(|e| FemError::SolveFailed(format!("{e:?}")))?;
        let s = eig.S();
        let max = (0..6).map(|i| s[i]).fold(0.0, f64::max);
        let free: Vec<usize> = (0..6).filter(|&i| s[i] <= 1e-10 * max.max(1.0)).collect();
        if !free.is_empty() {
            let u = eig.U();
            let detail: Vec<&str> = free
                .iter()
                .map(|&k| {
                    let dominant = (0..6)
                        .max_by(|&a, &b| u[(a, k)].abs().total_cmp(&u[(b, k)].abs()))
                        .unwrap_or(0);
                    NAMES[dominant]
                })
                .collect();
            return Err(FemError::Unconstrained {
                free_modes: free.len(),
                node: any_node[part],
                detail: detail.join(", "),
            });
        }
    }
    Ok(())
}

/// Connected part of every node (usize::MAX for nodes in no element), by union-find over
/// element connectivity.
fn connected_parts(mesh: &TetMesh) -> Vec<usize> {
    let n = mesh.num_nodes();
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(parent: &mut [usize], mut i: usize) -> usize {
        while parent[i] != i {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        i
    }
    for e in 0..mesh.num_cells() {
        let c = mesh.cell(e);
        let r0 = find(&mut parent, c[0]);
        for &v in &c[1..] {
            let r = find(&mut parent, v);
            if r != r0 {
                parent[r] = r0;
            }
        }
    }
    let used = mesh.used_nodes();
    let mut label = vec![usize::MAX; n];
    let mut root_label = std::collections::HashMap::new();
    for i in 0..n {
        if used[i] {
            let r = find(&mut parent, i);
            let next = root_label.len();
            label[i] = *root_label.entry(r).or_insert(next);
        }
    }
    label
}
