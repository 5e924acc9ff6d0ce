//! Particle injection on a regular lattice of release points.

use crate::error::{DemError, Result, finite, finite3, non_negative, positive};
use crate::math::v3;
use serde::{Deserialize, Serialize};

/// Releases spheres from a regular `count_u x count_v` lattice spanning the parallelogram
/// `origin + s edge_u + t edge_v` (s, t in [0, 1]; points at the cell centres), e.g. the seed's
/// 4 x 30 lattice over 0.9-1.0 R times the chord, one diameter upstream.
///
/// Waves of `count_u * count_v` spheres leave at times `start + k * interval` for
/// `start <= t < end`, with `interval = count_u * count_v / rate`. A release point still covered
/// by an earlier sphere is skipped for that wave.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Injector {
    /// Corner of the lattice region \[m\].
    pub origin: [f64; 3],
    /// First edge of the region \[m\].
    pub edge_u: [f64; 3],
    /// Second edge of the region \[m\].
    pub edge_v: [f64; 3],
    /// Lattice points along `edge_u`.
    pub count_u: usize,
    /// Lattice points along `edge_v`.
    pub count_v: usize,
    /// Radius of the released spheres \[m\].
    pub radius: f64,
    /// Material index of the released spheres.
    pub material: usize,
    /// Initial velocity [m/s].
    pub velocity: [f64; 3],
    /// Release rate [particles/s].
    pub rate: f64,
    /// Start of the release window \[s\].
    pub start: f64,
    /// End of the release window \[s\].
    pub end: f64,
}

impl Injector {
    pub(crate) fn validate(&self) -> Result<()> {
        finite3("injector.origin", self.origin)?;
        finite3("injector.edge_u", self.edge_u)?;
        finite3("injector.edge_v", self.edge_v)?;
        finite3("injector.velocity", self.velocity)?;
        if self.count_u == 0 || self.count_v == 0 {
            return Err(DemError::InvalidInput {
                field: "injector.count_u x count_v",
                value: (self.count_u * self.count_v) as f64,
                limit: ">= 1",
            });
        }
        positive("injector.radius", self.radius)?;
        positive("injector.rate", self.rate)?;
        non_negative("injector.start", self.start)?;
        if finite("injector.end", self.end)? <= self.start {
            return Err(DemError::InvalidInput {
                field: "injector.end",
                value: self.end,
                limit: "> injector.start",
            });
        }
        Ok(())
    }

    /// Time between two waves \[s\].
    pub fn interval(&self) -> f64 {
        (self.count_u * self.count_v) as f64 / self.rate
    }

    /// Release time of wave `k`, if it lies in the window.
    pub(crate) fn wave_time(&self, k: u64) -> Option<f64> {
        let t = self.start + k as f64 * self.interval();
        (t < self.end).then_some(t)
    }

    /// The lattice points, `u` fastest.
    pub fn points(&self) -> Vec<[f64; 3]> {
        let (o, eu, ev) = (v3(self.origin), v3(self.edge_u), v3(self.edge_v));
        let mut pts = Vec::with_capacity(self.count_u * self.count_v);
        for b in 0..self.count_v {
            for a in 0..self.count_u {
                let s = (a as f64 + 0.5) / self.count_u as f64;
                let t = (b as f64 + 0.5) / self.count_v as f64;
                pts.push((o + eu * s + ev * t).to_array());
            }
        }
        pts
    }
}
