//! Adapter: the `cfd-core` finite-volume solver of eqs. 1–2 as the coupling's [`FlowBackend`].

use crate::backend::{FlowBackend, FlowFields};
use crate::error::{CouplingError, Result};
use crate::grid::{CartesianGrid, check_len};
use cfd_core::fv::{BoundaryCondition, FlowSolver};

/// A `cfd_core::fv::FlowSolver` driven by the coupling: `eps_f` through
/// `set_fluid_fraction`, the particle reaction through the momentum-source field (`-F` of
/// eq. 2, N/m³ on the fluid), velocity and pressure read back from the MAC faces and cells.
pub struct CfdFlow {
    solver: FlowSolver,
    grid: CartesianGrid,
}

impl CfdFlow {
    /// Wraps `solver`; its gravity should match the particles' (hydrostatic buoyancy).
    pub fn new(solver: FlowSolver) -> Result<Self> {
        let g = solver.grid();
        let periodic = std::array::from_fn(|a| {
            matches!(solver.boundaries().faces[a][0], BoundaryCondition::Periodic)
        });
        let grid = CartesianGrid::new(g.origin(), g.spacing(), g.cells(), periodic)?;
        Ok(Self { solver, grid })
    }

    /// The flow solver.
    pub fn solver(&self) -> &FlowSolver {
        &self.solver
    }

    /// The flow solver, mutable (initial fields, probes).
    pub fn solver_mut(&mut self) -> &mut FlowSolver {
        &mut self.solver
    }

    /// Face indices of the lattice normal to `axis`.
    fn faces(&self, axis: usize) -> impl Iterator<Item = [usize; 3]> + use<> {
        let n = self.grid.dims;
        let dims: [usize; 3] =
            std::array::from_fn(|k| n[k] + usize::from(k == axis && !self.grid.periodic[k]));
        (0..dims[2])
            .flat_map(move |k| (0..dims[1]).flat_map(move |j| (0..dims[0]).map(move |i| [i, j, k])))
    }
}

fn flow_err(e: impl std::fmt::Display) -> CouplingError {
    CouplingError::Flow(e.to_string())
}

impl FlowBackend for CfdFlow {
    fn grid(&self) -> CartesianGrid {
        self.grid
    }
    fn density(&self) -> f64 {
        self.solver.config().density
    }
    fn viscosity(&self) -> f64 {
        // cfd-core stores the kinematic viscosity.
        self.solver.config().density * self.solver.config().viscosity
    }
    fn export_fields(&self, out: &mut FlowFields) {
        for a in 0..3 {
            for (slot, f) in out.velocity[a].iter_mut().zip(self.faces(a)) {
                *slot = self.solver.face_velocity(a, f);
            }
        }
        for (idx, p) in out.pressure.iter_mut().enumerate() {
            *p = self.solver.pressure(self.grid.cell(idx));
        }
    }
    fn set_fluid_fraction(&mut self, eps: &[f64]) -> Result<()> {
        self.solver.set_fluid_fraction(eps).map_err(flow_err)
    }
    fn set_momentum_source(&mut self, source: &[[f64; 3]]) -> Result<()> {
        check_len("momentum source", source.len(), self.grid.cell_count())?;
        self.solver.clear_sources();
        for (idx, s) in source.iter().enumerate() {
            if s.iter().any(|&x| x != 0.0) {
                self.solver
                    .add_source(self.grid.cell(idx), *s)
                    .map_err(flow_err)?;
            }
        }
        Ok(())
    }
    fn step(&mut self, dt: f64) -> Result<()> {
        self.solver.step(dt).map(|_| ()).map_err(flow_err)
    }
    fn stable_dt(&mut self) -> f64 {
        self.solver.stable_dt()
    }
    /// `rho sum eps u V` over the faces; boundary faces of a bounded axis count half.
    fn momentum(&self) -> [f64; 3] {
        let v = self.grid.cell_volume() * self.density();
        std::array::from_fn(|a| {
            let n = self.grid.dims[a];
            self.faces(a)
                .map(|f| {
                    let w = if !self.grid.periodic[a] && (f[a] == 0 || f[a] == n) {
                        0.5
                    } else {
                        1.0
                    };
                    w * self.solver.face_fluid_fraction(a, f) * self.solver.face_velocity(a, f)
                })
                .sum::<f64>()
                * v
        })
    }
}
