//! Meshes of the blade: a watertight surface triangulation (one blade, or the whole
//! propeller with its hub) and a mapped solid tetrahedral mesh of one blade, both built
//! from the same structured (r/R, chord fraction, thickness) grid.

mod export;
mod patch;
mod solid;
mod surface;

pub use patch::{ChordFrom, Patch};
pub use solid::{
    BladeWindow, BoundaryFace, JACOBIAN_CHECK_POINTS, JACOBIAN_RATIO_POINTS, MIN_JACOBIAN_RATIO,
    SolidMesh, SolidMeshOptions, TET10_EDGES, TetOrder,
};
pub use surface::{SurfaceMesh, SurfaceMeshOptions};

use crate::error::GeomError;
use crate::propeller::Propeller;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Where the meshed blade ends when the outline closes to a zero chord at r/R = 1: the
/// blade is cut there and closed by a flat tip face. The volume lost beyond it is below
/// 1e-4 of the blade's for the B-series.
pub const TIP_CUT_R_OVER_R: f64 = 0.995;

/// What part of the boundary a triangle or boundary face belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BoundaryTag {
    /// Pressure side (downstream).
    Face,
    /// Suction side (upstream).
    Back,
    /// The blunt leading edge strip between face and back.
    LeadingEdge,
    /// The blunt trailing edge strip between face and back.
    TrailingEdge,
    /// The root section on the hub cylinder (clamped in the FEM).
    Root,
    /// The tip face.
    Tip,
    /// The hub (cylinder and its two end discs).
    Hub,
    /// Where a window mesh ([`Propeller::blade_window_mesh`]) cuts the blade: interior
    /// material, driven by a coarser model's displacement in submodelling.
    Cut,
}

impl BoundaryTag {
    /// A small integer for file formats: Face 0, Back 1, LeadingEdge 2, TrailingEdge 3,
    /// Root 4, Tip 5, Hub 6, Cut 7.
    pub fn code(self) -> i32 {
        self as i32
    }
}

/// Radial end of the meshed blade, r/R.
pub(crate) fn mesh_tip(p: &Propeller) -> f64 {
    if p.description().radial.chord_over_d.last() == Some(&0.0) {
        TIP_CUT_R_OVER_R
    } else {
        1.0
    }
}

/// Span stations from the hub to the meshed tip, clustered towards the tip where the
/// chord closes: r/R = hub + (tip - hub) sin(pi i / (2 n)).
pub(crate) fn span_stations(p: &Propeller, n: usize) -> Vec<f64> {
    let (hub, tip) = (p.hub_ratio(), mesh_tip(p));
    (0..=n)
        .map(|i| {
            if i == n {
                tip
            } else {
                hub + (tip - hub) * (0.5 * PI * i as f64 / n as f64).sin()
            }
        })
        .collect()
}

/// Chord fractions with cosine spacing, clustered at both edges.
pub(crate) fn chord_stations(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|j| {
            if j == n {
                1.0
            } else {
                0.5 * (1.0 - (PI * j as f64 / n as f64).cos())
            }
        })
        .collect()
}

pub(crate) fn check_count(name: &str, n: usize, min: usize, max: usize) -> Result<(), GeomError> {
    if (min..=max).contains(&n) {
        Ok(())
    } else {
        Err(GeomError::field(
            name,
            format!("must lie in [{min}, {max}], got {n}"),
        ))
    }
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
