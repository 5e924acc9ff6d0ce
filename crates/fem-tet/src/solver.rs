//! Sparse Cholesky factorisation (faer 0.24 supernodal LLᵀ) of symmetric positive definite
//! matrices on a fixed pattern: the symbolic analysis (AMD ordering, elimination tree,
//! supernodes) is done once and shared by every numeric factorisation on that pattern.

use std::sync::Arc;

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::linalg::solvers::LltError;
use faer::sparse::linalg::cholesky::{LltRef, SymbolicCholesky, factorize_symbolic_cholesky};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut, Par, Side};

use crate::assembly::{DofMap, Pattern};
use crate::error::{FemError, Result};

/// The symbolic analysis of a pattern, shared (reference-counted) by its factorisations.
#[derive(Clone, Debug)]
pub(crate) struct Symbolic(Arc<SymbolicCholesky<u32>>);

impl Symbolic {
    pub fn new(pattern: &Pattern) -> Result<Self> {
        let a = SymbolicSparseColMatRef::new_checked(
            pattern.n,
            pattern.n,
            &pattern.col_ptr,
            None,
            &pattern.row_idx,
        );
        let s = factorize_symbolic_cholesky(a, Side::Lower, Default::default(), Default::default())
            .map_err(|e| FemError::Factorisation(format!("symbolic analysis: {e:?}")))?;
        Ok(Self(Arc::new(s)))
    }

    /// Number of stored values of the factor L.
    pub fn factor_len(&self) -> usize {
        self.0.len_val()
    }
}

/// A numeric Cholesky factor A = L Lᵀ.
#[derive(Debug)]
pub(crate) struct Cholesky {
    symbolic: Symbolic,
    values: Vec<f64>,
}

fn par() -> Par {
    Par::rayon(0)
}

impl Cholesky {
    /// Factorises the matrix with lower-triangle `values` on `pattern`. A non-positive pivot
    /// is reported with the node and component of the offending dof.
    pub fn new(
        symbolic: &Symbolic,
        pattern: &Pattern,
        values: &[f64],
        dofs: &DofMap,
    ) -> Result<Self> {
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
        l.resize(sym.len_val(), 0.0);
        let req = sym.factorize_numeric_llt_scratch::<f64>(par(), Default::default());
        let mut mem = MemBuffer::try_new(req).map_err(|_| {
            FemError::Factorisation("cannot allocate factorisation workspace".into())
        })?;
        let result = sym.factorize_numeric_llt::<f64>(
            &mut l,
            a,
            Side::Lower,
            LltRegularization::default(),
            par(),
            MemStack::new(&mut mem),
            Default::default(),
        );
        match result {
            Ok(_) => Ok(Self {
                symbolic: symbolic.clone(),
                values: l,
            }),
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

    /// Solves A X = B in place for the columns of `rhs`.
    pub fn solve_in_place(&self, rhs: MatMut<'_, f64>) {
        let sym = &self.symbolic.0;
        let req = sym.solve_in_place_scratch::<f64>(rhs.ncols(), par());
        let mut mem = MemBuffer::new(req);
        LltRef::new(sym, &self.values).solve_in_place_with_conj(
            Conj::No,
            rhs,
            par(),
            MemStack::new(&mut mem),
        );
    }

    /// Solves A x = b in place.
    pub fn solve_vec(&self, b: &mut [f64]) {
        let n = b.len();
        self.solve_in_place(MatMut::from_column_major_slice_mut(b, n, 1));
    }

    /// Bytes held by the factor values.
    pub fn factor_bytes(&self) -> usize {
        self.values.len() * std::mem::size_of::<f64>()
    }
}
