//! Sparse Cholesky factorisation (faer 0.24 supernodal LLᵀ) of symmetric positive definite
//! matrices on a fixed pattern: the symbolic analysis (fill-reducing ordering, elimination
//! tree, supernodes) is done once and shared by every numeric factorisation on that pattern.

use std::sync::Arc;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::linalg::solvers::LltError;
use faer::sparse::linalg::cholesky::{
    LltRef, SymbolicCholesky, SymmetricOrdering, factorize_symbolic_cholesky,
};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::traits::ComplexField;
use faer::{Conj, Mat, MatMut, Par, Side};

use crate::assembly::{Dirichlet, DofMap, Pattern, node_adjacency};
use crate::error::{FemError, Result};
use crate::mesh::TetMesh;
use crate::ordering::{OrderingMethod, nested_dissection};

/// Free-dof numbering and the sparsity pattern of K for the constraints and the
/// fill-reducing ordering `method`: for nested dissection the free dofs are renumbered in
/// the dissection order (so the factorisation needs no permuted copy of K), for AMD they
/// stay node-major and the symbolic analysis permutes.
pub(crate) fn number_dofs(
    mesh: &TetMesh,
    constraints: &[Dirichlet],
    method: OrderingMethod,
) -> Result<(DofMap, Pattern)> {
    let mut dofs = DofMap::new(mesh, constraints)?;
    let adjacency = node_adjacency(mesh);
    if method == OrderingMethod::NestedDissection {
        let active = dofs.active_nodes();
        let order = nested_dissection(mesh.points(), &adjacency, &active);
        dofs.renumber(&order);
    }
    let pattern = Pattern::from_adjacency(&adjacency, &dofs)?;
    Ok((dofs, pattern))
}

/// The symbolic analysis of a pattern, shared (reference-counted) by its factorisations.
#[derive(Clone, Debug)]
pub(crate) struct Symbolic(Arc<SymbolicCholesky<u32>>);

impl Symbolic {
    /// Elimination tree and supernodes of `pattern` (lower triangle). With
    /// [`OrderingMethod::NestedDissection`] the pattern is already in elimination order (see
    /// [`number_dofs`]); with [`OrderingMethod::Amd`] faer orders it.
    pub fn new(pattern: &Pattern, method: OrderingMethod) -> Result<Self> {
        let err = |e: faer::sparse::FaerError| {
            FemError::Factorisation(format!("symbolic analysis: {e:?}"))
        };
        let s = match method {
            OrderingMethod::Amd => {
                let a = SymbolicSparseColMatRef::new_checked(
                    pattern.n,
                    pattern.n,
                    &pattern.col_ptr,
                    None,
                    &pattern.row_idx,
                );
                factorize_symbolic_cholesky(
                    a,
                    Side::Lower,
                    SymmetricOrdering::Amd,
                    Default::default(),
                )
                .map_err(err)?
            }
            OrderingMethod::NestedDissection => {
                // faer's symbolic analysis reads the upper triangle when it does not
                // permute: pass the transpose (CSC of the upper triangle) of the lower
                // pattern. The numeric factorisation then reads K's lower triangle as is.
                let (col_ptr, row_idx) = pattern.transpose();
                let a = SymbolicSparseColMatRef::new_checked(
                    pattern.n, pattern.n, &col_ptr, None, &row_idx,
                );
                factorize_symbolic_cholesky(
                    a,
                    Side::Upper,
                    SymmetricOrdering::Identity,
                    Default::default(),
                )
                .map_err(err)?
            }
        };
        Ok(Self(Arc::new(s)))
    }

    /// Number of stored values of the factor L.
    pub fn factor_len(&self) -> usize {
        self.0.len_val()
    }
}

/// Stored values of a Cholesky factor, in double or single precision.
#[derive(Debug)]
enum FactorValues {
    Double(Vec<f64>),
    Single(Vec<f32>),
}

/// A numeric Cholesky factor A = L Lᵀ, in double precision (a direct solver) or in single
/// precision (half the memory and about half the time; then an approximate inverse, used as
/// the preconditioner of conjugate gradients on A in double precision, see
/// [`crate::statics::FactorPrecision`]).
#[derive(Debug)]
pub(crate) struct Cholesky {
    symbolic: Symbolic,
    values: FactorValues,
}

fn par() -> Par {
    Par::rayon(0)
}

/// Numeric supernodal LLᵀ of the matrix with lower-triangle values `values` in the scalar
/// type `T`. A non-positive pivot is reported with the node and component of its dof.
fn factorize<T: ComplexField>(
    symbolic: &Symbolic,
    pattern: &Pattern,
    values: &[T],
    dofs: &DofMap,
) -> Result<Vec<T>> {
    let sym = &symbolic.0;
    let a = SparseColMatRef::new(
        SymbolicSparseColMatRef::new_checked(
            pattern.n,
            pattern.n,
            &pattern.col_ptr,
            None,
            &pattern.row_idx,
        ),
        values,
    );
    let mut l = Vec::new();
    l.try_reserve_exact(sym.len_val()).map_err(|_| {
        FemError::Factorisation(format!("cannot allocate {} factor values", sym.len_val()))
    })?;
    l.resize(sym.len_val(), T::zero_impl());
    let req = sym.factorize_numeric_llt_scratch::<T>(par(), Default::default());
    let mut mem = MemBuffer::try_new(req)
        .map_err(|_| FemError::Factorisation("cannot allocate factorisation workspace".into()))?;
    let result = sym.factorize_numeric_llt::<T>(
        &mut l,
        a,
        Side::Lower,
        LltRegularization::default(),
        par(),
        MemStack::new(&mut mem),
        Default::default(),
    );
    match result {
        Ok(_) => Ok(l),
        Err(LltError::NonPositivePivot { index }) => {
            let dof = sym.perm().map_or(index, |p| p.arrays().0[index] as usize);
            let g = dofs.free_to_global[dof];
            Err(FemError::NotPositiveDefinite {
                node: g / 3,
                component: g % 3,
            })
        }
    }
}

impl Cholesky {
    /// Factorises the matrix with lower-triangle `values` on `pattern` in double
    /// precision. A non-positive pivot is reported with the node and component of the
    /// offending dof.
    pub fn new(
        symbolic: &Symbolic,
        pattern: &Pattern,
        values: &[f64],
        dofs: &DofMap,
    ) -> Result<Self> {
        Ok(Self {
            symbolic: symbolic.clone(),
            values: FactorValues::Double(factorize(symbolic, pattern, values, dofs)?),
        })
    }

    /// Factorises the matrix rounded to single precision.
    pub fn new_single(
        symbolic: &Symbolic,
        pattern: &Pattern,
        values: &[f64],
        dofs: &DofMap,
    ) -> Result<Self> {
        let single: Vec<f32> = values.iter().map(|&v| v as f32).collect();
        if single.iter().any(|v| !v.is_finite()) {
            return Err(FemError::Factorisation(
                "matrix entries overflow single precision".into(),
            ));
        }
        let l = factorize(symbolic, pattern, &single, dofs)?;
        Ok(Self {
            symbolic: symbolic.clone(),
            values: FactorValues::Single(l),
        })
    }

    /// Whether the factor is the exact (double-precision) factor of its matrix.
    pub fn is_double(&self) -> bool {
        matches!(self.values, FactorValues::Double(_))
    }

    /// Solves A X = B in place for the columns of `rhs` (double-precision factor).
    pub fn solve_in_place(&self, rhs: MatMut<'_, f64>) {
        let sym = &self.symbolic.0;
        match &self.values {
            FactorValues::Double(l) => {
                let req = sym.solve_in_place_scratch::<f64>(rhs.ncols(), par());
                let mut mem = MemBuffer::new(req);
                LltRef::new(sym, l).solve_in_place_with_conj(
                    Conj::No,
                    rhs,
                    par(),
                    MemStack::new(&mut mem),
                );
            }
            FactorValues::Single(l) => {
                let mut rhs = rhs;
                let mut x =
                    Mat::<f32>::from_fn(rhs.nrows(), rhs.ncols(), |i, j| rhs[(i, j)] as f32);
                let req = sym.solve_in_place_scratch::<f32>(x.ncols(), par());
                let mut mem = MemBuffer::new(req);
                LltRef::new(sym, l).solve_in_place_with_conj(
                    Conj::No,
                    x.as_mut(),
                    par(),
                    MemStack::new(&mut mem),
                );
                for j in 0..rhs.ncols() {
                    for i in 0..rhs.nrows() {
                        rhs[(i, j)] = x[(i, j)] as f64;
                    }
                }
            }
        }
    }

    /// Solves A x = b in place (approximately, for a single-precision factor).
    pub fn solve_vec(&self, b: &mut [f64]) {
        let n = b.len();
        self.solve_in_place(MatMut::from_column_major_slice_mut(b, n, 1));
    }

    /// Bytes held by the factor values.
    pub fn factor_bytes(&self) -> usize {
        match &self.values {
            FactorValues::Double(l) => l.len() * std::mem::size_of::<f64>(),
            FactorValues::Single(l) => l.len() * std::mem::size_of::<f32>(),
        }
    }
}
