//! O(N) neighbour search: a uniform cell grid (counting sort of the particles into cells) and a
//! Verlet pair list with a skin.

use crate::error::{DemError, Result};
use crate::math::{Vec3, v3};
use crate::sim::Domain;
#[cfg(feature = "rayon")]
use rayon::prelude::*;

/// Displacement `d` reduced to its minimum image on the periodic axes (`period\[k\] = 0` if the
/// axis is not periodic). Positions are kept wrapped in the box, so one shift suffices.
#[inline]
pub(crate) fn min_image(mut d: Vec3, period: &[f64; 3]) -> Vec3 {
    #[inline]
    fn wrap(x: &mut f64, l: f64) {
        if l > 0.0 {
            if *x > 0.5 * l {
                *x -= l;
            } else if *x < -0.5 * l {
                *x += l;
            }
        }
    }
    wrap(&mut d.x, period[0]);
    wrap(&mut d.y, period[1]);
    wrap(&mut d.z, period[2]);
    d
}

/// A uniform grid of cubic-ish cells over the domain, with the particles sorted by cell.
pub(crate) struct CellGrid {
    origin: Vec3,
    inv_cell: [f64; 3],
    dims: [usize; 3],
    periodic: [bool; 3],
    cell_start: Vec<u32>,
    sorted: Vec<u32>,
}

impl CellGrid {
    /// Bins `positions` into cells of size at least `min_cell`. At most about `2 N + 64` cells
    /// are used, so sparse domains cost O(N) memory.
    pub fn build(domain: &Domain, positions: &[[f64; 3]], min_cell: f64) -> Result<Self> {
        let lo = v3(domain.min);
        let len = v3(domain.max) - lo;
        let mut cell = min_cell;
        let budget = (2 * positions.len() + 64) as f64;
        let count = |c: f64| (len / c).floor().max(Vec3::ONE);
        while count(cell).element_product() > budget {
            cell *= 1.26;
        }
        let n = count(cell);
        let dims = [n.x as usize, n.y as usize, n.z as usize];
        for k in 0..3 {
            if domain.periodic[k] && dims[k] < 3 {
                return Err(DemError::InvalidInput {
                    field: "domain.max - domain.min (periodic axis)",
                    value: len[k],
                    limit: "at least 3 x (2 max radius + skin)",
                });
            }
        }
        let mut grid = Self {
            origin: lo,
            inv_cell: [n.x / len.x, n.y / len.y, n.z / len.z],
            dims,
            periodic: domain.periodic,
            cell_start: vec![0; dims[0] * dims[1] * dims[2] + 1],
            sorted: vec![0; positions.len()],
        };
        grid.sort(positions);
        Ok(grid)
    }

    fn coords(&self, p: [f64; 3]) -> [usize; 3] {
        let mut c = [0; 3];
        for k in 0..3 {
            let x = ((p[k] - self.origin[k]) * self.inv_cell[k]).floor();
            c[k] = (x.max(0.0) as usize).min(self.dims[k] - 1);
        }
        c
    }

    fn index(&self, c: [usize; 3]) -> usize {
        (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0]
    }

    /// Counting sort of the particle indices by cell.
    fn sort(&mut self, positions: &[[f64; 3]]) {
        let cells: Vec<u32> = positions
            .iter()
            .map(|&p| self.index(self.coords(p)) as u32)
            .collect();
        for &c in &cells {
            self.cell_start[c as usize + 1] += 1;
        }
        for k in 1..self.cell_start.len() {
            self.cell_start[k] += self.cell_start[k - 1];
        }
        let mut fill = self.cell_start.clone();
        for (i, &c) in cells.iter().enumerate() {
            self.sorted[fill[c as usize] as usize] = i as u32;
            fill[c as usize] += 1;
        }
    }

    /// The distinct cells around the cell of `p` (27 at most), in a fixed order.
    fn neighbour_cells(&self, p: [f64; 3], out: &mut Vec<usize>) {
        out.clear();
        let c = self.coords(p);
        let axis = |k: usize, d: isize| -> Option<usize> {
            let x = c[k] as isize + d;
            let n = self.dims[k] as isize;
            if self.periodic[k] {
                Some(x.rem_euclid(n) as usize)
            } else if (0..n).contains(&x) {
                Some(x as usize)
            } else {
                None
            }
        };
        for dz in -1..=1 {
            let Some(z) = axis(2, dz) else { continue };
            for dy in -1..=1 {
                let Some(y) = axis(1, dy) else { continue };
                for dx in -1..=1 {
                    let Some(x) = axis(0, dx) else { continue };
                    out.push(self.index([x, y, z]));
                }
            }
        }
        out.sort_unstable();
        out.dedup();
    }

    fn cell(&self, c: usize) -> &[u32] {
        &self.sorted[self.cell_start[c] as usize..self.cell_start[c + 1] as usize]
    }
}

/// Half Verlet list: every pair (i, j), i < j, closer than `r_i + r_j + skin`, sorted by
/// (i, j), written into `out` (cleared first, capacity reused). Built in parallel on a pool of
/// several threads; the result does not depend on the thread count.
pub(crate) fn build_pairs(
    grid: &CellGrid,
    positions: &[[f64; 3]],
    radii: &[f64],
    skin: f64,
    period: &[f64; 3],
    out: (&mut Vec<u32>, &mut Vec<u32>),
) {
    let (pi, pj) = out;
    pi.clear();
    pj.clear();
    // The partners j > i of particle i, sorted, appended to `js`.
    let partners = |cells: &mut Vec<usize>, i: usize, js: &mut Vec<u32>| {
        let start = js.len();
        grid.neighbour_cells(positions[i], cells);
        let xi = v3(positions[i]);
        for &c in cells.iter() {
            for &j in grid.cell(c) {
                if j as usize <= i {
                    continue;
                }
                let d = min_image(v3(positions[j as usize]) - xi, period);
                let cut = radii[i] + radii[j as usize] + skin;
                if d.length_squared() < cut * cut {
                    js.push(j);
                }
            }
        }
        js[start..].sort_unstable();
    };
    #[cfg(feature = "rayon")]
    if crate::par::parallel() {
        let lists: Vec<Vec<u32>> = (0..positions.len())
            .into_par_iter()
            .with_min_len(256)
            .map_init(Vec::new, |cells, i| {
                let mut js = Vec::new();
                partners(cells, i, &mut js);
                js
            })
            .collect();
        let total = lists.iter().map(Vec::len).sum();
        pi.reserve(total);
        pj.reserve(total);
        for (i, js) in lists.iter().enumerate() {
            pi.extend(std::iter::repeat_n(i as u32, js.len()));
            pj.extend_from_slice(js);
        }
        return;
    }
    let mut cells = Vec::with_capacity(27);
    for i in 0..positions.len() {
        let before = pj.len();
        partners(&mut cells, i, pj);
        pi.extend(std::iter::repeat_n(i as u32, pj.len() - before));
    }
}
