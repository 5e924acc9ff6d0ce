//! Pressure Poisson equation: conjugate gradients preconditioned by one geometric
//! multigrid V-cycle (MGPCG).
//!
//! The operator is the finite-volume form of `-div(eps grad phi)` integrated over a cell:
//! `(L phi)_c = sum_f c_f (phi_c - phi_nb)` with `c_f = eps_f A_f / h`. Boundary faces are
//! Neumann (`c_f = 0`), Dirichlet `phi = 0` on the face (ghost `-phi_c`) or periodic.
//! Coarse levels merge 2 cells per axis where the count is even (cell-centred,
//! semi-coarsening when an axis cannot halve), re-discretise with summed face
//! coefficients, restrict by summation and prolong piecewise constantly. The V-cycle
//! (red-black Gauss-Seidel, reversed colour order after the coarse correction) is a
//! symmetric operator, so it is a valid CG preconditioner (Tatebe 1993, "The multigrid
//! preconditioned conjugate gradient method"). Cost per iteration is O(N).

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::error::{FlowError, positive};
use super::grid::Grid;
use super::layout::{
    Layout, Range3, SharedMut, cell_range, for_rows, map_all, max_rows, parallel, sum_rows,
};

/// Boundary type of the pressure equation on one face of the box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum PoissonBoundary {
    /// Zero normal gradient (walls, inlets).
    Neumann,
    /// Zero value on the face (pressure outlets).
    Dirichlet,
    /// Periodic with the opposite face.
    Periodic,
}

/// Tolerances and limits of the pressure solve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoissonConfig {
    /// Absolute tolerance on the max-norm residual per unit volume; for the projection this
    /// is the largest continuity residual `|d eps/dt + div(eps u)|` left in any cell, 1/s.
    pub tolerance: f64,
    /// Relative tolerance: stop also when the residual falls below this fraction of the
    /// initial right-hand side's max norm.
    pub relative_tolerance: f64,
    /// Iteration cap; exceeding it is an error.
    pub max_iterations: usize,
    /// Gauss-Seidel sweeps before and after each coarse correction.
    pub smoothing_sweeps: usize,
}

impl Default for PoissonConfig {
    fn default() -> Self {
        Self {
            tolerance: 1e-8,
            relative_tolerance: 1e-6,
            max_iterations: 200,
            smoothing_sweeps: 2,
        }
    }
}

impl PoissonConfig {
    pub(crate) fn validate(&self) -> Result<(), FlowError> {
        positive("poisson.tolerance", self.tolerance)?;
        super::error::non_negative("poisson.relative_tolerance", self.relative_tolerance)?;
        if self.max_iterations == 0 || self.smoothing_sweeps == 0 {
            return Err(FlowError::InvalidParameter {
                name: "poisson.max_iterations / smoothing_sweeps",
                value: 0.0,
                requirement: "must be >= 1",
            });
        }
        Ok(())
    }
}

/// Outcome of one pressure solve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PoissonStats {
    /// CG iterations (one V-cycle each).
    pub iterations: usize,
    /// Final max-norm residual per unit volume.
    pub residual: f64,
}

/// One multigrid level.
struct Level {
    l: Layout,
    /// `c[a][cell]`: coefficient of the low face of `cell` normal to `a`.
    c: [Vec<f64>; 3],
    diag: Vec<f64>,
    x: Vec<f64>,
    b: Vec<f64>,
    r: Vec<f64>,
    /// Coarsening ratio from the finer level, per axis.
    ratio: [usize; 3],
    kinds: [[PoissonBoundary; 2]; 3],
    active: [bool; 3],
}

impl Level {
    fn new(
        n: [usize; 3],
        ratio: [usize; 3],
        kinds: [[PoissonBoundary; 2]; 3],
        active: [bool; 3],
    ) -> Self {
        let l = Layout::new(n, 1, 0);
        Self {
            c: std::array::from_fn(|_| l.zeros()),
            diag: l.zeros(),
            x: l.zeros(),
            b: l.zeros(),
            r: l.zeros(),
            l,
            ratio,
            kinds,
            active,
        }
    }

    fn update_diag(&mut self) {
        let l = self.l;
        let c = &self.c;
        for_rows(&l, &mut self.diag, &cell_range(&l), |start, row| {
            for i in 0..l.n[0] {
                let p = start + i + 1;
                row[i + 1] = (0..3).map(|a| c[a][p] + c[a][p + l.s[a]]).sum();
            }
        });
    }

    /// Fills the ghost layer of `x` from the boundary kinds.
    fn fill_ghosts(&self, x: &mut [f64]) {
        fill_scalar_ghosts(&self.l, &self.kinds, &self.active, x);
    }

    /// One red-black Gauss-Seidel half sweep on the cells of `colour`.
    fn smooth_colour(&mut self, colour: isize) {
        let mut x = std::mem::take(&mut self.x);
        self.fill_ghosts(&mut x);
        let ptr = SharedMut(x.as_mut_ptr());
        let l = self.l;
        let (c, diag, b) = (&self.c, &self.diag, &self.b);
        let sweep_row = |r: usize| {
            let (j, k) = l.row_jk(r);
            if j < 0 || k < 0 || j >= l.n[1] as isize || k >= l.n[2] as isize {
                return;
            }
            let xp = ptr.get();
            let base = l.at(0, j, k);
            let mut i = (colour + j + k).rem_euclid(2) as usize;
            while i < l.n[0] {
                let p = base + i;
                // SAFETY: `p` has colour `colour`; its six neighbours have the other colour or
                // are ghosts, which no thread writes during this pass.
                unsafe {
                    let sum = c[0][p] * *xp.add(p - 1)
                        + c[0][p + 1] * *xp.add(p + 1)
                        + c[1][p] * *xp.add(p - l.s[1])
                        + c[1][p + l.s[1]] * *xp.add(p + l.s[1])
                        + c[2][p] * *xp.add(p - l.s[2])
                        + c[2][p + l.s[2]] * *xp.add(p + l.s[2]);
                    let d = diag[p];
                    if d > 0.0 {
                        *xp.add(p) = (b[p] + sum) / d;
                    }
                }
                i += 2;
            }
        };
        if parallel(&l) {
            (0..l.rows())
                .into_par_iter()
                .with_min_len(4)
                .for_each(sweep_row);
        } else {
            (0..l.rows()).for_each(sweep_row);
        }
        self.x = x;
    }

    /// `r = b - L x` (fills the ghosts of `x` first).
    fn residual(&mut self) {
        self.fill_ghosts_x();
        let l = self.l;
        let (c, diag, x, b) = (&self.c, &self.diag, &self.x, &self.b);
        for_rows(&l, &mut self.r, &cell_range(&l), |start, row| {
            for i in 0..l.n[0] {
                let p = start + i + 1;
                row[i + 1] = b[p] - apply_at(&l, c, diag, x, p);
            }
        });
    }

    fn fill_ghosts_x(&mut self) {
        let mut x = std::mem::take(&mut self.x);
        self.fill_ghosts(&mut x);
        self.x = x;
    }
}

impl SharedMut {
    #[inline(always)]
    fn get(&self) -> *mut f64 {
        self.0
    }
}

/// `(L x)_p` at flat index `p`.
#[inline(always)]
fn apply_at(l: &Layout, c: &[Vec<f64>; 3], diag: &[f64], x: &[f64], p: usize) -> f64 {
    let mut off = 0.0;
    for a in 0..3 {
        let s = l.s[a];
        off += c[a][p] * x[p - s] + c[a][p + s] * x[p + s];
    }
    diag[p] * x[p] - off
}

/// Fills the ghost layers of a cell-centred scalar: periodic wrap, `-x` (Dirichlet on the
/// face) or `x` (Neumann). Inactive axes are left alone.
/// Ghost entries along an inactive axis must stay finite (they are multiplied by 0).
///
/// An active periodic axis of one cell (a 2D problem one cell thick) makes every plane
/// along it a copy of the interior plane; it is filled last, by whole-plane copies, and the
/// other axes only fill their ghosts on the interior plane, so such an axis costs a few
/// `memcpy`s instead of a loop over the padded volume.
pub(crate) fn fill_scalar_ghosts(
    l: &Layout,
    kinds: &[[PoissonBoundary; 2]; 3],
    active: &[bool; 3],
    x: &mut [f64],
) {
    let g = l.g as isize;
    let slab: [bool; 3] = std::array::from_fn(|a| {
        active[a] && l.n[a] == 1 && kinds[a][0] == PoissonBoundary::Periodic
    });
    // Extent of the loops along each axis: the interior for inactive and slab axes, the
    // padded band otherwise (so edges and corners are filled too).
    let extent: [(isize, isize); 3] = std::array::from_fn(|a| {
        if !active[a] || slab[a] {
            (0, l.n[a] as isize)
        } else {
            (-g, l.n[a] as isize + g)
        }
    });
    for a in 0..3 {
        if !active[a] || slab[a] {
            continue;
        }
        let (b, c) = ((a + 1) % 3, (a + 2) % 3);
        let n = l.n[a] as isize;
        let sa = l.s[a] as isize;
        for kk in extent[c].0..extent[c].1 {
            for jj in extent[b].0..extent[b].1 {
                let mut q = [0isize; 3];
                q[b] = jj;
                q[c] = kk;
                let base = l.at(q[0], q[1], q[2]) as isize;
                let at = |ia: isize| (base + ia * sa) as usize;
                for m in 1..=g {
                    let (lo_g, hi_g) = (at(-m), at(n - 1 + m));
                    let (lo_in, hi_in) = (at(m - 1), at(n - m));
                    x[lo_g] = match kinds[a][0] {
                        PoissonBoundary::Periodic => x[at(n - m)],
                        PoissonBoundary::Dirichlet => -x[lo_in],
                        PoissonBoundary::Neumann => x[lo_in],
                    };
                    x[hi_g] = match kinds[a][1] {
                        PoissonBoundary::Periodic => x[at(m - 1)],
                        PoissonBoundary::Dirichlet => -x[hi_in],
                        PoissonBoundary::Neumann => x[hi_in],
                    };
                }
            }
        }
    }
    for a in 0..3 {
        if slab[a] {
            copy_slab(l, a, 1..=1, x);
        }
    }
}

/// Copies the interior plane (index 0) along axis `a` of a one-cell axis to the planes
/// `-m` and `m` for `m` in `planes`, over the whole padded extent of the other two axes.
pub(crate) fn copy_slab(
    l: &Layout,
    a: usize,
    planes: std::ops::RangeInclusive<usize>,
    x: &mut [f64],
) {
    let g = l.g;
    if a == 2 {
        let plane = l.s[2];
        let src = g * plane;
        for m in planes {
            if m <= g {
                x.copy_within(src..src + plane, (g - m) * plane);
            }
            if g + m < l.dims[2] {
                x.copy_within(src..src + plane, (g + m) * plane);
            }
        }
        return;
    }
    let (b, c) = ((a + 1) % 3, (a + 2) % 3);
    let sa = l.s[a];
    for kc in 0..l.dims[c] {
        for jb in 0..l.dims[b] {
            let mut q = [0usize; 3];
            q[a] = g;
            q[b] = jb;
            q[c] = kc;
            let src = q[0] + q[1] * l.s[1] + q[2] * l.s[2];
            for m in planes.clone() {
                if m <= g {
                    x[src - m * sa] = x[src];
                }
                if g + m < l.dims[a] {
                    x[src + m * sa] = x[src];
                }
            }
        }
    }
}

/// Geometric multigrid hierarchy plus the CG vectors of the finest level.
pub(crate) struct Multigrid {
    levels: Vec<Level>,
    volume: f64,
    spacing: [f64; 3],
    singular: bool,
    sweeps: usize,
    /// CG vectors on the finest layout.
    pub phi: Vec<f64>,
    /// Right-hand side (cell-integrated) on the finest layout.
    pub rhs: Vec<f64>,
    res: Vec<f64>,
    dir: Vec<f64>,
    q: Vec<f64>,
    partials: Vec<f64>,
}

impl Multigrid {
    /// Hierarchy for `grid` with boundary `kinds` (inactive axes: one periodic cell).
    pub fn new(grid: &Grid, kinds: [[PoissonBoundary; 2]; 3], active: [bool; 3]) -> Self {
        let mut levels = vec![Level::new(grid.cells(), [1; 3], kinds, active)];
        loop {
            let n = levels.last().map(|lv| lv.l.n).unwrap_or([1; 3]);
            let ratio: [usize; 3] = std::array::from_fn(|a| {
                if active[a] && n[a] % 2 == 0 && n[a] >= 4 {
                    2
                } else {
                    1
                }
            });
            if ratio == [1; 3] {
                break;
            }
            levels.push(Level::new(
                std::array::from_fn(|a| n[a] / ratio[a]),
                ratio,
                kinds,
                active,
            ));
        }
        let l0 = levels[0].l;
        let singular = !kinds
            .iter()
            .zip(active)
            .any(|(k, act)| act && k.contains(&PoissonBoundary::Dirichlet));
        let mut mg = Self {
            levels,
            volume: grid.cell_volume(),
            spacing: grid.spacing(),
            singular,
            sweeps: 2,
            phi: l0.zeros(),
            rhs: l0.zeros(),
            res: l0.zeros(),
            dir: l0.zeros(),
            q: l0.zeros(),
            partials: vec![0.0; l0.rows()],
        };
        mg.set_coefficients(|_, _| 1.0);
        mg
    }

    /// Finest-level layout.
    pub fn layout(&self) -> Layout {
        self.levels[0].l
    }

    /// Number of levels.
    pub fn num_levels(&self) -> usize {
        self.levels.len()
    }

    /// Sets the face weights `eps(axis, [i, j, k])` (low face of cell `(i, j, k)`, with
    /// `i` up to `n`) of the finest level and re-derives every coarser level.
    pub fn set_coefficients<F>(&mut self, eps: F)
    where
        F: Fn(usize, [usize; 3]) -> f64 + Sync,
    {
        let h = self.spacing;
        let area: [f64; 3] = std::array::from_fn(|a| self.volume / h[a]);
        let lv = &mut self.levels[0];
        let l = lv.l;
        for a in 0..3 {
            let (kinds, active) = (lv.kinds[a], lv.active[a]);
            let range: Range3 = std::array::from_fn(|b| (0, l.n[b] as isize + (a == b) as isize));
            for_rows(&l, &mut lv.c[a], &range, |start, row| {
                let (j, k) = l.row_jk(start / l.dims[0]);
                for i in 0..=l.n[0] - (a != 0) as usize {
                    let f = [i, j as usize, k as usize];
                    let on_boundary = f[a] == 0 || f[a] == l.n[a];
                    let kind = if f[a] == 0 { kinds[0] } else { kinds[1] };
                    let weight = if !active || (on_boundary && kind == PoissonBoundary::Neumann) {
                        0.0
                    } else {
                        let mut fw = f;
                        if kind == PoissonBoundary::Periodic && f[a] == l.n[a] {
                            fw[a] = 0;
                        }
                        eps(a, fw) * area[a] / h[a]
                    };
                    row[i + 1] = weight;
                }
            });
        }
        lv.update_diag();
        for m in 1..self.levels.len() {
            let (fine, coarse) = self.levels.split_at_mut(m);
            coarsen_coefficients(&fine[m - 1], &mut coarse[0]);
        }
    }

    /// Solves `L phi = rhs` from the current `phi` by MGPCG until the max-norm residual per
    /// unit volume is below `max(tol, rel_tol * |rhs|_max / V)`.
    pub fn solve(&mut self, cfg: &PoissonConfig) -> Result<PoissonStats, FlowError> {
        self.sweeps = cfg.smoothing_sweeps;
        let l = self.layout();
        let range = cell_range(&l);
        if self.singular {
            remove_mean(&l, &mut self.rhs, &mut self.partials);
        }
        let inv_v = 1.0 / self.volume;
        let rhs_max = max_abs(&l, &self.rhs) * inv_v;
        let target = cfg.tolerance.max(cfg.relative_tolerance * rhs_max);
        self.residual_of_phi();
        let mut res_max = max_abs(&l, &self.res) * inv_v;
        if res_max <= target {
            return Ok(PoissonStats {
                iterations: 0,
                residual: res_max,
            });
        }
        self.precondition();
        let mut rz = dot(&l, &range, &mut self.partials, &self.res, &self.levels[0].x);
        copy_interior(&l, &self.levels[0].x, &mut self.dir);
        for it in 1..=cfg.max_iterations {
            let lv = &self.levels[0];
            fill_scalar_ghosts(&l, &lv.kinds, &lv.active, &mut self.dir);
            {
                let (c, diag, d) = (&lv.c, &lv.diag, &self.dir);
                for_rows(&l, &mut self.q, &range, |start, row| {
                    for i in 0..l.n[0] {
                        row[i + 1] = apply_at(&l, c, diag, d, start + i + 1);
                    }
                });
            }
            let pq = dot(&l, &range, &mut self.partials, &self.dir, &self.q);
            if !(pq > 0.0) {
                break;
            }
            let alpha = rz / pq;
            axpy(&l, alpha, &self.dir, &mut self.phi);
            axpy(&l, -alpha, &self.q, &mut self.res);
            res_max = max_abs(&l, &self.res) * inv_v;
            if !res_max.is_finite() {
                break;
            }
            if res_max <= target {
                if self.singular {
                    remove_mean(&l, &mut self.phi, &mut self.partials);
                }
                return Ok(PoissonStats {
                    iterations: it,
                    residual: res_max,
                });
            }
            self.precondition();
            let rz_new = dot(&l, &range, &mut self.partials, &self.res, &self.levels[0].x);
            let beta = rz_new / rz;
            rz = rz_new;
            let z = &self.levels[0].x;
            for_rows(&l, &mut self.dir, &range, |start, row| {
                for i in 1..=l.n[0] {
                    row[i] = z[start + i] + beta * row[i];
                }
            });
        }
        Err(FlowError::PoissonNotConverged {
            iterations: cfg.max_iterations,
            residual: res_max,
            tolerance: target,
        })
    }

    /// `res = rhs - L phi`.
    fn residual_of_phi(&mut self) {
        let l = self.layout();
        let lv = &self.levels[0];
        fill_scalar_ghosts(&l, &lv.kinds, &lv.active, &mut self.phi);
        let (c, diag, phi, rhs) = (&lv.c, &lv.diag, &self.phi, &self.rhs);
        for_rows(&l, &mut self.res, &cell_range(&l), |start, row| {
            for i in 0..l.n[0] {
                let p = start + i + 1;
                row[i + 1] = rhs[p] - apply_at(&l, c, diag, phi, p);
            }
        });
    }

    /// `levels[0].x = M^-1 res` by one V-cycle.
    fn precondition(&mut self) {
        std::mem::swap(&mut self.levels[0].b, &mut self.res);
        vcycle(&mut self.levels, self.sweeps);
        std::mem::swap(&mut self.levels[0].b, &mut self.res);
        if self.singular {
            let l = self.layout();
            remove_mean(&l, &mut self.levels[0].x, &mut self.partials);
        }
    }
}

fn vcycle(levels: &mut [Level], sweeps: usize) {
    let (fine, rest) = levels.split_first_mut().expect("at least one level");
    let lf = fine.l;
    map_all(&lf, &mut fine.x, |_| 0.0);
    if rest.is_empty() {
        let n = fine.l.n.iter().copied().max().unwrap_or(1);
        for _ in 0..(2 * n).clamp(4, 64) {
            fine.smooth_colour(0);
            fine.smooth_colour(1);
            fine.smooth_colour(1);
            fine.smooth_colour(0);
        }
        return;
    }
    for _ in 0..sweeps {
        fine.smooth_colour(0);
        fine.smooth_colour(1);
    }
    fine.residual();
    let coarse = &mut rest[0];
    restrict(fine, coarse);
    vcycle(rest, sweeps);
    prolong(&rest[0], fine);
    for _ in 0..sweeps {
        fine.smooth_colour(1);
        fine.smooth_colour(0);
    }
}

/// Coarse right-hand side: sum of the children's residuals.
fn restrict(fine: &Level, coarse: &mut Level) {
    let (lf, lc, ratio) = (fine.l, coarse.l, coarse.ratio);
    let r = &fine.r;
    for_rows(&lc, &mut coarse.b, &cell_range(&lc), |start, row| {
        let (jc, kc) = lc.row_jk(start / lc.dims[0]);
        for ic in 0..lc.n[0] {
            let mut sum = 0.0;
            for dk in 0..ratio[2] as isize {
                for dj in 0..ratio[1] as isize {
                    let base = lf.at(
                        ic as isize * ratio[0] as isize,
                        jc * ratio[1] as isize + dj,
                        kc * ratio[2] as isize + dk,
                    );
                    for di in 0..ratio[0] {
                        sum += r[base + di];
                    }
                }
            }
            row[ic + 1] = sum;
        }
    });
}

/// Fine correction: add the parent's value (piecewise constant).
fn prolong(coarse: &Level, fine: &mut Level) {
    let (lf, lc, ratio) = (fine.l, coarse.l, coarse.ratio);
    let xc = &coarse.x;
    for_rows(&lf, &mut fine.x, &cell_range(&lf), |start, row| {
        let (j, k) = lf.row_jk(start / lf.dims[0]);
        let base = lc.at(0, j / ratio[1] as isize, k / ratio[2] as isize);
        for i in 0..lf.n[0] {
            row[i + 1] += xc[base + i / ratio[0]];
        }
    });
}

/// Coarse face coefficient = sum of the covered fine face coefficients / ratio along the
/// normal (the coarse cell is `ratio` times longer there).
fn coarsen_coefficients(fine: &Level, coarse: &mut Level) {
    let (lf, lc, ratio) = (fine.l, coarse.l, coarse.ratio);
    for a in 0..3 {
        let cf = &fine.c[a];
        let range: Range3 = std::array::from_fn(|b| (0, lc.n[b] as isize + (a == b) as isize));
        for_rows(&lc, &mut coarse.c[a], &range, |start, row| {
            let (jc, kc) = lc.row_jk(start / lc.dims[0]);
            let imax = lc.n[0] + (a == 0) as usize;
            for ic in 0..imax {
                let cc = [ic as isize, jc, kc];
                let mut sum = 0.0;
                let span: [usize; 3] = std::array::from_fn(|b| if b == a { 1 } else { ratio[b] });
                for dk in 0..span[2] as isize {
                    for dj in 0..span[1] as isize {
                        for di in 0..span[0] as isize {
                            let f = [
                                cc[0] * ratio[0] as isize + di,
                                cc[1] * ratio[1] as isize + dj,
                                cc[2] * ratio[2] as isize + dk,
                            ];
                            sum += cf[lf.at(f[0], f[1], f[2])];
                        }
                    }
                }
                row[ic + 1] = sum / ratio[a] as f64;
            }
        });
    }
    coarse.update_diag();
}

fn max_abs(l: &Layout, x: &[f64]) -> f64 {
    max_rows(l, &cell_range(l), |start| {
        x[start + 1..start + 1 + l.n[0]]
            .iter()
            .fold(0.0, |m: f64, v| m.max(v.abs()))
    })
}

fn dot(l: &Layout, range: &Range3, partials: &mut [f64], x: &[f64], y: &[f64]) -> f64 {
    sum_rows(l, range, partials, |start| {
        (1..=l.n[0]).map(|i| x[start + i] * y[start + i]).sum()
    })
}

fn axpy(l: &Layout, alpha: f64, x: &[f64], y: &mut [f64]) {
    for_rows(l, y, &cell_range(l), |start, row| {
        for i in 1..=l.n[0] {
            row[i] += alpha * x[start + i];
        }
    });
}

fn copy_interior(l: &Layout, from: &[f64], to: &mut [f64]) {
    for_rows(l, to, &cell_range(l), |start, row| {
        row[1..=l.n[0]].copy_from_slice(&from[start + 1..=start + l.n[0]]);
    });
}

fn remove_mean(l: &Layout, x: &mut [f64], partials: &mut [f64]) {
    let range = cell_range(l);
    let total = sum_rows(l, &range, partials, |start| {
        x[start + 1..=start + l.n[0]].iter().sum()
    });
    let mean = total / l.n.iter().product::<usize>() as f64;
    for_rows(l, x, &range, |_, row| {
        for v in &mut row[1..=l.n[0]] {
            *v -= mean;
        }
    });
}

/// A standalone pressure-type Poisson solver, `-div(grad phi) = f` on a grid, for use and
/// measurement outside the flow solver (e.g. the O(N) cost benchmark).
pub struct PoissonSolver {
    grid: Grid,
    mg: Multigrid,
}

impl PoissonSolver {
    /// A solver on `grid` with boundary kinds per face `[axis][low, high]`.
    pub fn new(grid: &Grid, faces: [[PoissonBoundary; 2]; 3]) -> Result<Self, FlowError> {
        for (a, f) in faces.iter().enumerate() {
            if (f[0] == PoissonBoundary::Periodic) != (f[1] == PoissonBoundary::Periodic) {
                return Err(FlowError::InvalidBoundary {
                    face: ["x", "y", "z"][a],
                    reason: "periodic on one side only".into(),
                });
            }
        }
        Ok(Self {
            grid: *grid,
            mg: Multigrid::new(grid, faces, [true; 3]),
        })
    }

    /// Number of multigrid levels.
    pub fn num_levels(&self) -> usize {
        self.mg.num_levels()
    }

    /// Solves for `phi` (per cell, linear index; its content is the initial guess) given
    /// the source `f` per cell. For all-Neumann/periodic problems the mean of `f` is removed
    /// and `phi` returned with zero mean.
    pub fn solve(
        &mut self,
        f: &[f64],
        phi: &mut [f64],
        config: &PoissonConfig,
    ) -> Result<PoissonStats, FlowError> {
        config.validate()?;
        let n = self.grid.num_cells();
        for (name, len) in [("f", f.len()), ("phi", phi.len())] {
            if len != n {
                return Err(FlowError::LengthMismatch {
                    name,
                    expected: n,
                    got: len,
                });
            }
        }
        let l = self.mg.layout();
        let v = self.grid.cell_volume();
        for (idx, c) in self.grid.whole().iter().enumerate() {
            self.mg.rhs[l.cell(c)] = f[idx] * v;
            self.mg.phi[l.cell(c)] = phi[idx];
        }
        let stats = self.mg.solve(config)?;
        for (idx, c) in self.grid.whole().iter().enumerate() {
            phi[idx] = self.mg.phi[l.cell(c)];
        }
        Ok(stats)
    }
}
