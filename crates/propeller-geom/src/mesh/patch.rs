//! Patches of the blade surface in (r/R, chord fraction, side), as the URI3 load cases and
//! the ice injector define them.

use crate::error::GeomError;
use crate::mesh::BoundaryTag;
use crate::propeller::Side;
use serde::{Deserialize, Serialize};

/// The edge a patch's chord-fraction range is measured from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ChordFrom {
    /// Chord fraction 0 at the leading edge.
    LeadingEdge,
    /// Chord fraction 0 at the trailing edge.
    TrailingEdge,
}

/// A region of the face or back: r/R in `r_over_r`, chord fraction in `chord_fraction`
/// measured from `chord_from`. A triangle or boundary face belongs to it when its
/// centroid's (r/R, chord fraction) does and it lies on `side`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Patch {
    /// [min, max] of r/R.
    pub r_over_r: [f64; 2],
    /// Edge the chord fraction is measured from.
    pub chord_from: ChordFrom,
    /// [min, max] of the chord fraction from `chord_from`.
    pub chord_fraction: [f64; 2],
    /// Face or back.
    pub side: Side,
}

impl Patch {
    /// A validated patch: 0 <= min < max <= 1 for both ranges, no NaN.
    pub fn new(
        r_over_r: [f64; 2],
        chord_from: ChordFrom,
        chord_fraction: [f64; 2],
        side: Side,
    ) -> Result<Patch, GeomError> {
        check_range("patch.r_over_r", r_over_r)?;
        check_range("patch.chord_fraction", chord_fraction)?;
        Ok(Patch {
            r_over_r,
            chord_from,
            chord_fraction,
            side,
        })
    }

    /// Whether a boundary element with this tag and centroid (r/R, chord fraction from
    /// the LE) lies in the patch.
    pub fn contains(&self, tag: BoundaryTag, r_over_r: f64, chord_fraction_le: f64) -> bool {
        let on_side = matches!(
            (tag, self.side),
            (BoundaryTag::Face, Side::Face) | (BoundaryTag::Back, Side::Back)
        );
        let u = match self.chord_from {
            ChordFrom::LeadingEdge => chord_fraction_le,
            ChordFrom::TrailingEdge => 1.0 - chord_fraction_le,
        };
        on_side
            && (self.r_over_r[0]..=self.r_over_r[1]).contains(&r_over_r)
            && (self.chord_fraction[0]..=self.chord_fraction[1]).contains(&u)
    }
}

fn check_range(name: &str, r: [f64; 2]) -> Result<(), GeomError> {
    if r.iter().all(|v| v.is_finite()) && 0.0 <= r[0] && r[0] < r[1] && r[1] <= 1.0 {
        Ok(())
    } else {
        Err(GeomError::field(
            name,
            format!("need 0 <= min < max <= 1, got [{}, {}]", r[0], r[1]),
        ))
    }
}
