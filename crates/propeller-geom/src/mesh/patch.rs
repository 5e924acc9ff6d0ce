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
        let on_side = self.on_side(tag);
        let u = match self.chord_from {
            ChordFrom::LeadingEdge => chord_fraction_le,
            ChordFrom::TrailingEdge => 1.0 - chord_fraction_le,
        };
        on_side
            && (self.r_over_r[0]..=self.r_over_r[1]).contains(&r_over_r)
            && (self.chord_fraction[0]..=self.chord_fraction[1]).contains(&u)
    }

    /// The share of a triangle on side `tag` that lies in the patch, from its corners'
    /// (r/R, chord fraction from the LE): the area of the triangle clipped to the patch's
    /// rectangle in that parameter plane (Sutherland & Hodgman 1974, Comm. ACM 17, 32-42)
    /// over the triangle's own. A patch whose edge crosses a face then loads the face's
    /// share of it, so the loaded area and its outline do not jump with the mesh. A
    /// triangle of zero parametric area counts whole if its centroid is inside.
    pub fn area_fraction(&self, tag: BoundaryTag, corners: [[f64; 2]; 3]) -> f64 {
        if !self.on_side(tag) {
            return 0.0;
        }
        let whole = polygon_area(&corners);
        if whole == 0.0 {
            let centroid = [0, 1].map(|k| corners.iter().map(|c| c[k]).sum::<f64>() / 3.0);
            return f64::from(u8::from(self.contains(tag, centroid[0], centroid[1])));
        }
        let from_edge = |c: [f64; 2]| match self.chord_from {
            ChordFrom::LeadingEdge => c,
            ChordFrom::TrailingEdge => [c[0], 1.0 - c[1]],
        };
        let mut polygon: Vec<[f64; 2]> = corners.iter().map(|&c| from_edge(c)).collect();
        let bounds = [
            (0, self.r_over_r[0], true),
            (0, self.r_over_r[1], false),
            (1, self.chord_fraction[0], true),
            (1, self.chord_fraction[1], false),
        ];
        for (axis, value, keep_above) in bounds {
            polygon = clip(&polygon, axis, value, keep_above);
            if polygon.is_empty() {
                return 0.0;
            }
        }
        (polygon_area(&polygon) / whole).clamp(0.0, 1.0)
    }

    fn on_side(&self, tag: BoundaryTag) -> bool {
        matches!(
            (tag, self.side),
            (BoundaryTag::Face, Side::Face) | (BoundaryTag::Back, Side::Back)
        )
    }
}

/// The part of a polygon on one side of the line `p[axis] = value` (one Sutherland-Hodgman
/// pass).
fn clip(polygon: &[[f64; 2]], axis: usize, value: f64, keep_above: bool) -> Vec<[f64; 2]> {
    let inside = |p: &[f64; 2]| {
        if keep_above {
            p[axis] >= value
        } else {
            p[axis] <= value
        }
    };
    let mut out = Vec::with_capacity(polygon.len() + 2);
    for (i, a) in polygon.iter().enumerate() {
        let b = &polygon[(i + 1) % polygon.len()];
        if inside(a) {
            out.push(*a);
        }
        if inside(a) != inside(b) {
            let t = (value - a[axis]) / (b[axis] - a[axis]);
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

/// Unsigned area of a polygon (shoelace formula).
fn polygon_area(polygon: &[[f64; 2]]) -> f64 {
    let twice: f64 = (0..polygon.len())
        .map(|i| {
            let (a, b) = (polygon[i], polygon[(i + 1) % polygon.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum();
    0.5 * twice.abs()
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
