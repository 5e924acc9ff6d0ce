//! Interpolation of the fluid to the particles on a staggered (MAC) grid: velocity, pressure
//! gradient and material derivative, trilinear on each component's own lattice.

use crate::grid::CartesianGrid;
use serde::{Deserialize, Serialize};

/// Nodes of one staggered component: `dims` points at `origin + i spacing`, stored with
/// `strides` (x fastest by default), wrapped on periodic axes and clamped otherwise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Lattice {
    /// Position of node (0, 0, 0) (m).
    pub origin: [f64; 3],
    /// Node spacing (m).
    pub spacing: [f64; 3],
    /// Nodes per axis.
    pub dims: [usize; 3],
    /// Storage stride per axis.
    pub strides: [usize; 3],
    /// Periodic axes: node `dims[k]` is node 0.
    pub periodic: [bool; 3],
}

impl Lattice {
    /// Lattice with x-fastest strides.
    pub fn new(origin: [f64; 3], spacing: [f64; 3], dims: [usize; 3], periodic: [bool; 3]) -> Self {
        Self {
            origin,
            spacing,
            dims,
            strides: [1, dims[0], dims[0] * dims[1]],
            periodic,
        }
    }

    /// Cell-centred lattice of a grid (pressure, scalars).
    pub fn cell_centres(grid: &CartesianGrid) -> Self {
        let origin = std::array::from_fn(|k| grid.origin[k] + 0.5 * grid.spacing[k]);
        Self::new(origin, grid.spacing, grid.dims, grid.periodic)
    }

    /// Face lattice normal to `axis` (velocity component `axis` of a MAC grid): `n + 1` faces
    /// along `axis` on a bounded axis, `n` on a periodic one.
    pub fn faces(grid: &CartesianGrid, axis: usize) -> Self {
        let origin = std::array::from_fn(|k| {
            grid.origin[k]
                + if k == axis {
                    0.0
                } else {
                    0.5 * grid.spacing[k]
                }
        });
        let dims =
            std::array::from_fn(|k| grid.dims[k] + usize::from(k == axis && !grid.periodic[k]));
        Self::new(origin, grid.spacing, dims, grid.periodic)
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// Whether the lattice has no nodes.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Lower node and weight of the upper node along axis `k`.
    #[inline]
    fn bracket(&self, x: f64, k: usize) -> (usize, usize, f64) {
        let n = self.dims[k];
        let s = (x - self.origin[k]) / self.spacing[k];
        let i = s.floor();
        let t = s - i;
        let i = i as isize;
        if self.periodic[k] {
            let n = n as isize;
            (i.rem_euclid(n) as usize, (i + 1).rem_euclid(n) as usize, t)
        } else if n == 1 || i < 0 {
            (0, 0, 0.0)
        } else if i as usize >= n - 1 {
            (n - 1, n - 1, 0.0)
        } else {
            (i as usize, i as usize + 1, t)
        }
    }

    /// Trilinear value and gradient of `field` at `x`.
    #[inline]
    pub fn sample_with_gradient(&self, field: &[f64], x: [f64; 3]) -> (f64, [f64; 3]) {
        let b: [(usize, usize, f64); 3] = std::array::from_fn(|k| self.bracket(x[k], k));
        let mut value = 0.0;
        let mut grad = [0.0; 3];
        for corner in 0..8 {
            let up = |k: usize| (corner >> k) & 1 == 1;
            let node: usize = (0..3)
                .map(|k| self.strides[k] * if up(k) { b[k].1 } else { b[k].0 })
                .sum();
            let f = field[node];
            let w1: [f64; 3] = std::array::from_fn(|k| if up(k) { b[k].2 } else { 1.0 - b[k].2 });
            // d w1 / dx: +-1/h, zero where the bracket is clamped (lower == upper).
            let dw: [f64; 3] = std::array::from_fn(|k| {
                if b[k].0 == b[k].1 && !self.periodic[k] {
                    0.0
                } else if up(k) {
                    1.0 / self.spacing[k]
                } else {
                    -1.0 / self.spacing[k]
                }
            });
            value += f * w1[0] * w1[1] * w1[2];
            grad[0] += f * dw[0] * w1[1] * w1[2];
            grad[1] += f * w1[0] * dw[1] * w1[2];
            grad[2] += f * w1[0] * w1[1] * dw[2];
        }
        (value, grad)
    }

    /// Trilinear value of `field` at `x`.
    #[inline]
    pub fn sample(&self, field: &[f64], x: [f64; 3]) -> f64 {
        self.sample_with_gradient(field, x).0
    }
}

/// A borrowed MAC velocity field (`u`, `v`, `w` on their face lattices).
#[derive(Debug, Clone, Copy)]
pub struct StaggeredVelocity<'a> {
    /// Lattices of the three components.
    pub lattices: [Lattice; 3],
    /// Component values.
    pub components: [&'a [f64]; 3],
}

impl StaggeredVelocity<'_> {
    /// Velocity and its gradient `G[i][j] = d u_i / d x_j` at `x`.
    pub fn sample_with_gradient(&self, x: [f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
        let mut u = [0.0; 3];
        let mut g = [[0.0; 3]; 3];
        for c in 0..3 {
            let (val, grad) = self.lattices[c].sample_with_gradient(self.components[c], x);
            u[c] = val;
            g[c] = grad;
        }
        (u, g)
    }

    /// Velocity at `x`.
    pub fn sample(&self, x: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|c| self.lattices[c].sample(self.components[c], x))
    }
}

/// Material derivative `Du/Dt = (u^n - u^(n-1)) / dt + (grad u) u` at `x` from two velocity
/// fields `dt` apart, and the current velocity there.
pub fn material_derivative(
    now: &StaggeredVelocity<'_>,
    before: &StaggeredVelocity<'_>,
    dt: f64,
    x: [f64; 3],
) -> ([f64; 3], [f64; 3]) {
    let (u, g) = now.sample_with_gradient(x);
    let old = before.sample(x);
    let dudt = std::array::from_fn(|i| {
        (u[i] - old[i]) / dt + g[i][0] * u[0] + g[i][1] * u[1] + g[i][2] * u[2]
    });
    (u, dudt)
}

/// Pressure gradient at `x`: the gradient of the trilinear interpolant of the cell-centred
/// pressure. Along each axis that is the face difference `(p_i - p_(i-1)) / h` of the two
/// bracketing cells (the MAC grid's own pressure gradient), interpolated bilinearly across.
pub fn pressure_gradient(grid: &CartesianGrid, pressure: &[f64], x: [f64; 3]) -> [f64; 3] {
    Lattice::cell_centres(grid)
        .sample_with_gradient(pressure, x)
        .1
}
