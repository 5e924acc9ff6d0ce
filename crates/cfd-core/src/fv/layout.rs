//! Padded storage shared by every field, and the row-parallel loops over it.
//!
//! All arrays of one solver use one layout, so a stencil offset (`s[a]`, the stride of
//! axis `a`) means the same neighbour in every field. Rows along x are the unit of
//! parallel work; reductions go through per-row partials summed in a fixed order, so the
//! results do not depend on the number of threads.

use rayon::prelude::*;

/// Index arithmetic of a padded 3D array: `g` ghost layers each side, `n + extra` entries
/// of interior per axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Layout {
    /// Interior cells per axis.
    pub n: [usize; 3],
    /// Ghost layers per side.
    pub g: usize,
    /// Padded size per axis.
    pub dims: [usize; 3],
    /// Strides per axis.
    pub s: [usize; 3],
}

impl Layout {
    /// Padded layout of `n` cells with `g` ghosts and `extra` additional slots per axis.
    pub fn new(n: [usize; 3], g: usize, extra: usize) -> Self {
        let dims = std::array::from_fn(|a| n[a] + 2 * g + extra);
        Self {
            n,
            g,
            dims,
            s: [1, dims[0], dims[0] * dims[1]],
        }
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// Number of x-rows.
    pub fn rows(&self) -> usize {
        self.dims[1] * self.dims[2]
    }

    /// Flat index of logical `(i, j, k)` (ghosts are negative or `>= n`).
    #[inline(always)]
    pub fn at(&self, i: isize, j: isize, k: isize) -> usize {
        let g = self.g as isize;
        (i + g) as usize + (j + g) as usize * self.s[1] + (k + g) as usize * self.s[2]
    }

    /// Flat index of an interior cell.
    #[inline(always)]
    pub fn cell(&self, c: [usize; 3]) -> usize {
        self.at(c[0] as isize, c[1] as isize, c[2] as isize)
    }

    /// Logical `(j, k)` of padded row `r`.
    #[inline(always)]
    pub fn row_jk(&self, r: usize) -> (isize, isize) {
        let g = self.g as isize;
        (
            (r % self.dims[1]) as isize - g,
            (r / self.dims[1]) as isize - g,
        )
    }

    /// A zeroed array of this layout.
    pub fn zeros(&self) -> Vec<f64> {
        vec![0.0; self.len()]
    }
}

/// Logical index ranges `[lo, hi)` per axis.
pub(crate) type Range3 = [(isize, isize); 3];

/// The interior cell range of a layout.
pub(crate) fn cell_range(l: &Layout) -> Range3 {
    std::array::from_fn(|a| (0, l.n[a] as isize))
}

/// Interior cells from which loops run on the rayon pool. Below it a loop is a few
/// microseconds of work, less than handing it to the pool and waking the workers (on a
/// 64^2 cavity the hand-offs cost more than the arithmetic). Results are the same either
/// way: each entry is computed by the same expression, and sums go through per-row
/// partials added in a fixed order.
pub(crate) const PARALLEL_MIN_CELLS: usize = 1 << 15;

/// Whether loops over `l` use the thread pool.
#[inline]
pub(crate) fn parallel(l: &Layout) -> bool {
    l.n.iter().product::<usize>() >= PARALLEL_MIN_CELLS
}

/// Flat row numbers of the rows of `l` whose `(j, k)` lies in `range`, in storage order.
fn rows_in(l: &Layout, range: &Range3) -> impl Iterator<Item = usize> {
    let g = l.g as isize;
    let d1 = l.dims[1];
    let (j0, j1) = (range[1].0.max(-g), range[1].1.min(l.dims[1] as isize - g));
    let (k0, k1) = (range[2].0.max(-g), range[2].1.min(l.dims[2] as isize - g));
    (k0..k1.max(k0))
        .flat_map(move |k| (j0..j1.max(j0)).map(move |j| (j + g) as usize + (k + g) as usize * d1))
}

/// Runs `f(row_start, row)` on every padded row of `out` whose `(j, k)` lies in `range`.
/// `row_start` is the flat index of logical `i = -g` in that row.
pub(crate) fn for_rows<F>(l: &Layout, out: &mut [f64], range: &Range3, f: F)
where
    F: Fn(usize, &mut [f64]) + Sync,
{
    let sx = l.dims[0];
    if !parallel(l) {
        for r in rows_in(l, range) {
            f(r * sx, &mut out[r * sx..(r + 1) * sx]);
        }
        return;
    }
    out.par_chunks_mut(sx)
        .with_min_len(4)
        .enumerate()
        .for_each(|(r, row)| {
            let (j, k) = l.row_jk(r);
            if j >= range[1].0 && j < range[1].1 && k >= range[2].0 && k < range[2].1 {
                f(r * sx, row);
            }
        });
}

/// `out[p] = f(p)` for every entry of an array of layout `l` (ghosts included).
pub(crate) fn map_all<F>(l: &Layout, out: &mut [f64], f: F)
where
    F: Fn(usize) -> f64 + Sync,
{
    if !parallel(l) {
        for (p, v) in out.iter_mut().enumerate() {
            *v = f(p);
        }
    } else {
        out.par_iter_mut()
            .with_min_len(1024)
            .enumerate()
            .for_each(|(p, v)| *v = f(p));
    }
}

/// Maximum of `f(row_start)` over rows in `range` (0 if none); exact, so order-free.
pub(crate) fn max_rows<F>(l: &Layout, range: &Range3, f: F) -> f64
where
    F: Fn(usize) -> f64 + Sync,
{
    if !parallel(l) {
        return rows_in(l, range)
            .map(|r| f(r * l.dims[0]))
            .fold(0.0, f64::max);
    }
    (0..l.rows())
        .into_par_iter()
        .with_min_len(4)
        .map(|r| {
            let (j, k) = l.row_jk(r);
            if j >= range[1].0 && j < range[1].1 && k >= range[2].0 && k < range[2].1 {
                f(r * l.dims[0])
            } else {
                0.0
            }
        })
        .reduce(|| 0.0, f64::max)
}

/// Sum of `f(row_start)` over rows in `range`, in a fixed order (deterministic).
/// `partials` is scratch of length `l.rows()`.
pub(crate) fn sum_rows<F>(l: &Layout, range: &Range3, partials: &mut [f64], f: F) -> f64
where
    F: Fn(usize) -> f64 + Sync,
{
    if !parallel(l) {
        partials.iter_mut().for_each(|p| *p = 0.0);
        for r in rows_in(l, range) {
            partials[r] = f(r * l.dims[0]);
        }
    } else {
        partials
            .par_iter_mut()
            .with_min_len(4)
            .enumerate()
            .for_each(|(r, p)| {
                let (j, k) = l.row_jk(r);
                *p = if j >= range[1].0 && j < range[1].1 && k >= range[2].0 && k < range[2].1 {
                    f(r * l.dims[0])
                } else {
                    0.0
                };
            });
    }
    partials.iter().sum()
}

/// A raw pointer that may be shared between threads for writes to disjoint entries.
#[derive(Clone, Copy)]
pub(crate) struct SharedMut(pub *mut f64);
// SAFETY: users only write entries that no other thread reads or writes in the same pass
// (red-black colouring, see `poisson::smooth_colour`).
unsafe impl Send for SharedMut {}
unsafe impl Sync for SharedMut {}
