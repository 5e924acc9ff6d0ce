//! Natural frequencies: the consistent mass matrix and the lowest eigenpairs of
//! K φ = ω² M φ by shift-invert subspace iteration (Bathe, *Finite Element Procedures*
//! §11.6) on the sparse Cholesky factor of K − σ M.

use faer::{Mat, MatMut, Side};
use serde::{Deserialize, Serialize};

use crate::assembly::{
    Dirichlet, DofMap, Pattern, Tabulated, assemble, element_mass, element_stiffness, rules,
};
use crate::error::{FemError, Result, positive};
use crate::material::Material;
use crate::mesh::TetMesh;
use crate::ordering::OrderingMethod;
use crate::solver::{Cholesky, Symbolic, number_dofs};
use crate::statics::check_rigid_modes;

/// Options of the eigen iteration.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct ModalOptions {
    /// Number of modes wanted.
    pub modes: usize,
    /// Shift σ \[rad²/s²\]: the factor is of K − σ M, so σ must lie below the lowest
    /// eigenvalue (σ < 0 allows unconstrained, free-free structures).
    pub shift: f64,
    /// Convergence tolerance on the relative change of the wanted eigenvalues.
    pub tolerance: f64,
    /// Iteration limit.
    pub max_iterations: usize,
}

impl Default for ModalOptions {
    fn default() -> Self {
        Self {
            modes: 6,
            shift: 0.0,
            tolerance: 1e-10,
            max_iterations: 100,
        }
    }
}

/// Natural modes, lowest first.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Modes {
    /// Natural frequencies \[Hz\].
    pub frequencies_hz: Vec<f64>,
    /// Eigenvalues ω² \[rad²/s²\].
    pub eigenvalues: Vec<f64>,
    /// Mass-normalised mode shapes, per node.
    pub shapes: Vec<Vec<[f64; 3]>>,
    /// Subspace iterations used.
    pub iterations: usize,
}

/// Stiffness and consistent mass on the free dofs, sharing one pattern.
pub(crate) struct MassStiffness {
    pub dofs: DofMap,
    pub pattern: Pattern,
    pub k: Vec<f64>,
    pub m: Vec<f64>,
    pub symbolic: Symbolic,
}

impl MassStiffness {
    pub fn new(
        mesh: &TetMesh,
        material: &Material,
        constraints: &[Dirichlet],
        check_rigid: bool,
    ) -> Result<Self> {
        positive("density", material.density())?;
        if check_rigid {
            check_rigid_modes(mesh, &DofMap::new(mesh, constraints)?)?;
        }
        let ordering = OrderingMethod::default();
        let (dofs, pattern) = number_dofs(mesh, constraints, ordering)?;
        let npc = mesh.order().nodes_per_cell();
        let (k_rule, m_rule) = rules(mesh.order());
        let (kt, mt) = (Tabulated::new(&k_rule, npc), Tabulated::new(&m_rule, npc));
        let k = assemble(mesh, &dofs, &pattern, |x, ke| {
            element_stiffness(x, &kt, material, ke)
        })
        .values;
        let m = assemble(mesh, &dofs, &pattern, |x, me| {
            element_mass(x, &mt, material.density(), me)
        })
        .values;
        let symbolic = Symbolic::new(&pattern, ordering)?;
        Ok(Self {
            dofs,
            pattern,
            k,
            m,
            symbolic,
        })
    }

    /// Factor of a K + b M.
    pub fn factor_combination(&self, a: f64, b: f64) -> Result<Cholesky> {
        let values: Vec<f64> = self
            .k
            .iter()
            .zip(&self.m)
            .map(|(k, m)| a * k + b * m)
            .collect();
        Cholesky::new(&self.symbolic, &self.pattern, &values, &self.dofs)
    }

    /// Full (3 per node) vector from a free-dof vector.
    pub fn expand(&self, free: &[f64]) -> Vec<[f64; 3]> {
        let mut u = vec![[0.0; 3]; self.dofs.prescribed.len() / 3];
        for (k, &g) in self.dofs.free_to_global.iter().enumerate() {
            u[g / 3][g % 3] = free[k];
        }
        u
    }
}

/// The lowest `options.modes` natural modes of the constrained structure. Errors: density
/// not > 0, a shift at or above the lowest eigenvalue (the shifted matrix is then not
/// positive definite), no convergence within the iteration limit.
pub fn natural_frequencies(
    mesh: &TetMesh,
    material: &Material,
    constraints: &[Dirichlet],
    options: ModalOptions,
) -> Result<Modes> {
    if options.modes == 0 {
        return Err(FemError::InvalidParameter {
            field: "modes",
            value: 0.0,
            limit: ">= 1",
        });
    }
    positive("tolerance", options.tolerance)?;
    crate::error::finite("shift", options.shift)?;
    let ms = MassStiffness::new(mesh, material, constraints, options.shift >= 0.0)?;
    let n = ms.dofs.num_free();
    let wanted = options.modes.min(n);
    let p = (2 * wanted).min(wanted + 8).min(n);
    let factor = ms.factor_combination(1.0, -options.shift)?;
    let mut x = start_vectors(&ms, p);
    let mut previous = vec![f64::INFINITY; wanted];
    let mut y = Mat::<f64>::zeros(n, p);
    for iteration in 1..=options.max_iterations {
        // Y = M X, X̄ = (K − σM)⁻¹ Y.
        mul_columns(&ms.pattern, &ms.m, &x, &mut y);
        let mut xb = y.clone();
        factor.solve_in_place(xb.as_mut());
        let kr = xb.transpose() * &y;
        let mut mxb = Mat::<f64>::zeros(n, p);
        mul_columns(&ms.pattern, &ms.m, &xb, &mut mxb);
        let mr = xb.transpose() * &mxb;
        let (mu, q) = generalized_eigen(&kr, &mr)?;
        x = &xb * &q;
        let lambda: Vec<f64> = mu.iter().map(|m| m + options.shift).collect();
        let change = (0..wanted)
            .map(|i| ((lambda[i] - previous[i]) / lambda[i]).abs())
            .fold(0.0, f64::max);
        previous.copy_from_slice(&lambda[..wanted]);
        if change < options.tolerance {
            return Ok(finish(&ms, &x, &lambda[..wanted], iteration));
        }
        if iteration == options.max_iterations {
            return Err(FemError::NotConverged {
                iterations: iteration,
                residual: change,
                tolerance: options.tolerance,
            });
        }
    }
    unreachable!("the loop returns on its last iteration")
}

fn finish(ms: &MassStiffness, x: &Mat<f64>, lambda: &[f64], iterations: usize) -> Modes {
    let shapes = (0..lambda.len())
        .map(|j| {
            let col: Vec<f64> = (0..x.nrows()).map(|i| x[(i, j)]).collect();
            ms.expand(&col)
        })
        .collect();
    Modes {
        frequencies_hz: lambda
            .iter()
            .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect(),
        eigenvalues: lambda.to_vec(),
        shapes,
        iterations,
    }
}

/// Deterministic start block: diag(M) and pseudo-random columns (fixed seed).
fn start_vectors(ms: &MassStiffness, p: usize) -> Mat<f64> {
    let n = ms.dofs.num_free();
    let mut diag = vec![0.0; n];
    for j in 0..n {
        diag[j] = ms.m[ms.pattern.col_ptr[j] as usize];
    }
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    Mat::from_fn(n, p, |i, j| {
        if j == 0 {
            diag[i]
        } else {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    })
}

/// Y = A X column by column for a symmetric matrix stored as a lower triangle.
fn mul_columns(pattern: &Pattern, values: &[f64], x: &Mat<f64>, y: &mut Mat<f64>) {
    let n = x.nrows();
    let mut xi = vec![0.0; n];
    let mut yi = vec![0.0; n];
    for j in 0..x.ncols() {
        for i in 0..n {
            xi[i] = x[(i, j)];
        }
        pattern.sym_mul(values, &xi, &mut yi);
        for i in 0..n {
            y[(i, j)] = yi[i];
        }
    }
}

/// Solves K q = μ M q for small dense symmetric K, M (M positive definite): eigenvalues
/// ascending and M-orthonormal eigenvectors, via M = L Lᵀ and L⁻¹ K L⁻ᵀ.
fn generalized_eigen(k: &Mat<f64>, m: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    let p = k.nrows();
    let llt = m.llt(Side::Lower).map_err(|_| {
        FemError::SolveFailed(
            "subspace mass matrix lost positive definiteness (dependent vectors)".into(),
        )
    })?;
    let l = llt.L().to_owned();
    // C = L⁻¹ K L⁻ᵀ, built by two triangular solves.
    let mut c = k.clone();
    solve_lower(&l, c.as_mut());
    let mut ct = c.transpose().to_owned();
    solve_lower(&l, ct.as_mut());
    let sym = Mat::from_fn(p, p, |i, j| 0.5 * (ct[(i, j)] + ct[(j, i)]));
    let eig = sym
        .self_adjoint_eigen(Side::Lower)
        .map_err(|e| FemError::SolveFailed(format!("{e:?}")))?;
    let mu: Vec<f64> = (0..p).map(|i| eig.S()[i]).collect();
    // Q = L⁻ᵀ V.
    let mut q = eig.U().to_owned();
    for j in 0..p {
        for i in (0..p).rev() {
            let mut s = q[(i, j)];
            for r in i + 1..p {
                s -= l[(r, i)] * q[(r, j)];
            }
            q[(i, j)] = s / l[(i, i)];
        }
    }
    Ok((mu, q))
}

fn solve_lower(l: &Mat<f64>, mut b: MatMut<'_, f64>) {
    let p = l.nrows();
    for j in 0..b.ncols() {
        for i in 0..p {
            let mut s = b[(i, j)];
            for r in 0..i {
                s -= l[(i, r)] * b[(r, j)];
            }
            b[(i, j)] = s / l[(i, i)];
        }
    }
}
