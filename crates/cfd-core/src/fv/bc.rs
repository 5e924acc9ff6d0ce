//! Boundary conditions, one per face of the box.

use std::fmt;
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::error::FlowError;
use super::poisson::PoissonBoundary;

/// Names of the six faces, `[axis][side]`.
pub const FACE_NAMES: [[&str; 2]; 3] = [["x-", "x+"], ["y-", "y+"], ["z-", "z+"]];

/// A velocity profile `u(x, t)` for an inlet, evaluated at face centres.
#[derive(Clone)]
pub struct InletProfile(pub Arc<dyn Fn([f64; 3], f64) -> [f64; 3] + Send + Sync>);

impl InletProfile {
    /// Wraps a closure `(position, time) -> velocity`.
    pub fn new(f: impl Fn([f64; 3], f64) -> [f64; 3] + Send + Sync + 'static) -> Self {
        Self(Arc::new(f))
    }
}

impl fmt::Debug for InletProfile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("InletProfile(<fn>)")
    }
}

/// The outflow treatment of an outlet face (`p_rgh = 0` on the face in every case: a
/// hydrostatic pressure under gravity).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum OutletKind {
    /// Zero normal gradient of every velocity component.
    ZeroGradient,
    /// Zero normal gradient where the flow leaves; where it would enter, the predicted
    /// normal face velocity is clipped to zero (the outflow half of OpenFOAM's
    /// `inletOutlet`). A zero-gradient outlet copies an inward interior velocity to the
    /// face, which feeds a backflow jet along the box walls that can grow without bound.
    NoBackflow,
    /// An opening that water may leave and enter (entrainment): zero normal gradient of the
    /// normal velocity; the tangential velocity has zero gradient where the flow leaves and
    /// is zero on the face where it enters (OpenFOAM's `pressureInletOutletVelocity`). With
    /// a zero-gradient tangential velocity on an inflow face nothing damps a tangential
    /// disturbance carried in: on the bollard box's open top it grew to 70 m/s at 28 cells
    /// per D.
    Opening,
    /// Convective (Orlanski-type) `du/dt + U_c du/dn = 0` with the given outward speed.
    Convective {
        /// Convection speed `U_c`, m/s (> 0).
        speed: f64,
    },
}

/// Boundary condition on one face.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub enum BoundaryCondition {
    /// Zero velocity.
    NoSlip,
    /// Zero normal velocity and zero tangential stress.
    FreeSlip,
    /// A wall sliding in its own plane (the lid of a cavity); the normal component of
    /// `velocity` must be zero.
    MovingWall {
        /// Wall velocity, m/s.
        velocity: [f64; 3],
    },
    /// Uniform velocity inlet.
    Inlet {
        /// Inflow velocity, m/s.
        velocity: [f64; 3],
    },
    /// Velocity inlet given by a function of position and time (not serialisable).
    #[serde(skip)]
    InletProfile(InletProfile),
    /// Pressure outlet, `p = 0` on the face.
    Outlet(OutletKind),
    /// Periodic with the opposite face (both faces of the axis must say so).
    Periodic,
}

/// Boundary conditions of the six faces, `faces[axis][0]` at the low and `[1]` at the high
/// end.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Boundaries {
    /// Per axis, low and high face.
    pub faces: [[BoundaryCondition; 2]; 3],
}

impl Boundaries {
    /// The same condition on all six faces.
    pub fn all(bc: BoundaryCondition) -> Self {
        Self {
            faces: std::array::from_fn(|_| [bc.clone(), bc.clone()]),
        }
    }

    /// Sets both faces normal to `axis`.
    pub fn with_axis(
        mut self,
        axis: usize,
        low: BoundaryCondition,
        high: BoundaryCondition,
    ) -> Self {
        self.faces[axis] = [low, high];
        self
    }

    /// Checks pairing of periodic faces, wall velocities and outlet speeds.
    pub fn validate(&self) -> Result<(), FlowError> {
        for a in 0..3 {
            let periodic = self.faces[a]
                .each_ref()
                .map(|f| matches!(f, BoundaryCondition::Periodic));
            if periodic[0] != periodic[1] {
                return Err(FlowError::InvalidBoundary {
                    face: FACE_NAMES[a][if periodic[0] { 1 } else { 0 }],
                    reason: "the opposite face is periodic, so this one must be too".into(),
                });
            }
            for side in 0..2 {
                let face = FACE_NAMES[a][side];
                match &self.faces[a][side] {
                    BoundaryCondition::MovingWall { velocity } => {
                        if velocity.iter().any(|v| !v.is_finite()) || velocity[a] != 0.0 {
                            return Err(FlowError::InvalidBoundary {
                                face,
                                reason: format!(
                                    "moving wall velocity {velocity:?} must be finite with zero normal component"
                                ),
                            });
                        }
                    }
                    BoundaryCondition::Inlet { velocity } => {
                        if velocity.iter().any(|v| !v.is_finite()) {
                            return Err(FlowError::InvalidBoundary {
                                face,
                                reason: format!("inlet velocity {velocity:?} is not finite"),
                            });
                        }
                    }
                    BoundaryCondition::Outlet(OutletKind::Convective { speed })
                        if !(speed.is_finite() && *speed > 0.0) =>
                    {
                        return Err(FlowError::InvalidBoundary {
                            face,
                            reason: format!(
                                "convective outlet speed {speed} must be finite and > 0"
                            ),
                        });
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }

    /// The pressure-equation boundary kinds.
    pub fn poisson_kinds(&self) -> [[PoissonBoundary; 2]; 3] {
        self.faces.each_ref().map(|axis| {
            axis.each_ref().map(|f| match f {
                BoundaryCondition::Outlet(_) => PoissonBoundary::Dirichlet,
                BoundaryCondition::Periodic => PoissonBoundary::Periodic,
                _ => PoissonBoundary::Neumann,
            })
        })
    }
}

impl BoundaryCondition {
    /// Velocity of the boundary at `x`, `t` for walls and inlets (`None` for outlets and
    /// periodic faces). Free-slip gives zero (only its normal component is used).
    pub(crate) fn wall_velocity(&self, x: [f64; 3], t: f64) -> Option<[f64; 3]> {
        match self {
            BoundaryCondition::NoSlip | BoundaryCondition::FreeSlip => Some([0.0; 3]),
            BoundaryCondition::MovingWall { velocity } | BoundaryCondition::Inlet { velocity } => {
                Some(*velocity)
            }
            BoundaryCondition::InletProfile(p) => Some((p.0)(x, t)),
            BoundaryCondition::Outlet(_) | BoundaryCondition::Periodic => None,
        }
    }

    /// Whether tangential velocity mirrors to a zero-stress ghost (free slip, outlets).
    pub(crate) fn zero_tangential_gradient(&self) -> bool {
        matches!(
            self,
            BoundaryCondition::FreeSlip | BoundaryCondition::Outlet(_)
        )
    }
}
