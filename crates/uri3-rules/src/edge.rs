//! Blade edge and tip thickness (UR I3 2007, I3.6.5): the requirement at one edge, and the
//! check of a whole blade whose thickness the caller measures.

use serde::{Deserialize, Serialize};

use crate::class::IceClass;
use crate::edition::Edition;
use crate::error::{Result, positive, within};

/// The blade edge a thickness requirement applies to (UR I3 2007, I3.6.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Edge {
    /// Leading edge (S = 3.5).
    Leading,
    /// Trailing edge (S = 2.5).
    Trailing,
    /// Tip above 0.975R (x from the 0.975R chord; S = 5, not confirmed against the rule text).
    Tip,
}

impl Edge {
    /// "leading edge", "trailing edge" or "tip".
    pub fn name(self) -> &'static str {
        match self {
            Edge::Leading => "leading edge",
            Edge::Trailing => "trailing edge",
            Edge::Tip => "tip",
        }
    }
}

/// The minimum thickness at a blade edge (UR I3 2007, I3.6.5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EdgeThickness {
    /// The edge.
    pub edge: Edge,
    /// Distance x from the edge at which the thickness is required \[m\].
    pub x_m: f64,
    /// Safety factor S.
    pub s: f64,
    /// Required thickness at x \[m\].
    pub t_min_m: f64,
}

impl EdgeThickness {
    /// The requirement t_edge >= x S Sice sqrt(3 p_ice / sigma_ref) with x = 2.5 % of the
    /// chord but at most 45 mm and p_ice = 16 MPa (UR I3 2007, I3.6.5).
    ///
    /// `chord_m` is the local chord for the leading and trailing edges and the chord at
    /// 0.975R for the tip.
    pub fn required(
        edition: Edition,
        class: IceClass,
        edge: Edge,
        chord_m: f64,
        sigma_ref_mpa: f64,
    ) -> Result<Self> {
        positive("chord_m", chord_m)?;
        positive("sigma_ref_mpa", sigma_ref_mpa)?;
        let t = edition.tables();
        let e = &t.edge;
        let s = match edge {
            Edge::Leading => e.s_leading,
            Edge::Trailing => e.s_trailing,
            Edge::Tip => e.s_tip,
        };
        let x_m = (e.x_chord_fraction * chord_m).min(e.x_max_m);
        let t_min_m = x_m * s * t.class(class).sice * (3.0 * e.p_ice_mpa / sigma_ref_mpa).sqrt();
        Ok(Self {
            edge,
            x_m,
            s,
            t_min_m,
        })
    }

    /// Whether `actual_m`, the blade thickness measured at x from the edge, satisfies it.
    pub fn is_met_by(&self, actual_m: f64) -> bool {
        actual_m >= self.t_min_m
    }
}

/// The blade's thickness where the check reads it \[m\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EdgeStation {
    /// Radius of the station, r/R: the section measured for an edge, or where the tip area
    /// is thickest for the tip.
    pub r_over_r: f64,
    /// What the rule requires there.
    pub requirement: EdgeThickness,
    /// The thickness the blade has at x from the edge; for the tip, its largest thickness
    /// above 0.975R \[m\].
    pub actual_m: f64,
    /// actual / required: 1 or more meets the rule.
    pub ratio: f64,
}

impl EdgeStation {
    /// Whether the blade meets the requirement here.
    pub fn passes(&self) -> bool {
        self.requirement.is_met_by(self.actual_m)
    }
}

/// The tip thickness as measured on the blade: its largest thickness above 0.975R.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TipThickness {
    /// Where the tip area is thickest, r/R (0.975 to 1).
    pub r_over_r: f64,
    /// That thickness \[m\].
    pub thickness_m: f64,
}

/// The edge and tip thickness check of one blade (UR I3 2007, I3.6.5).
///
/// The rule asks for the leading edge always and for the trailing edge of open propellers
/// whose rotation reverses; the tip refers to the largest thickness above 0.975R. Between
/// the tip's thickest point and 0.975R the rule interpolates the edge thickness, which this
/// check does not read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeCheck {
    /// Leading-edge stations, root to 0.975R.
    pub leading: Vec<EdgeStation>,
    /// Trailing-edge stations (empty when the trailing edge is not required).
    pub trailing: Vec<EdgeStation>,
    /// The tip.
    pub tip: EdgeStation,
}

impl EdgeCheck {
    /// Checks a blade at the radii `stations` (r/R, each in (0, 0.975]).
    ///
    /// `chord_m(r/R)` gives the section chord, `thickness_m(r/R, edge, x)` the thickness the
    /// blade has at the distance x \[m\] from that edge along the chord line (asked for
    /// [`Edge::Leading`] and, when `trailing` is set, [`Edge::Trailing`]). `tip` is the blade's
    /// largest thickness above 0.975R; its requirement takes x from the 0.975R chord.
    ///
    /// ```
    /// use uri3_rules::{Edge, EdgeCheck, Edition, IceClass, TipThickness};
    ///
    /// // A blade of 1 m chord everywhere, 40 mm thick at 25 mm from either edge.
    /// let check = EdgeCheck::measure(
    ///     Edition::Ur2007Corr1, IceClass::PC5, 364.04, &[0.3, 0.6, 0.9], true,
    ///     |_| 1.0, |_, _, _| 0.040,
    ///     TipThickness { r_over_r: 0.99, thickness_m: 0.030 },
    /// )?;
    /// // Leading edge: 25 mm x 3.5 x Sice 1.1 x sqrt(48 / 364.04) = 34.9 mm required.
    /// assert!(check.leading.iter().all(|s| s.passes()));
    /// // The tip (S = 5) needs 49.9 mm and has 30: the blade fails there.
    /// assert_eq!(check.governing().requirement.edge, Edge::Tip);
    /// assert!((check.tip.requirement.t_min_m - 0.0499).abs() < 1e-4);
    /// assert!(!check.passes());
    /// # Ok::<(), uri3_rules::Uri3Error>(())
    /// ```
    #[allow(clippy::too_many_arguments)]
    pub fn measure(
        edition: Edition,
        class: IceClass,
        sigma_ref_mpa: f64,
        stations: &[f64],
        trailing: bool,
        chord_m: impl Fn(f64) -> f64,
        thickness_m: impl Fn(f64, Edge, f64) -> f64,
        tip: TipThickness,
    ) -> Result<Self> {
        let tip_r = edition.tables().edge.tip_r_over_r;
        let station = |r_over_r: f64, edge: Edge| -> Result<EdgeStation> {
            within(
                "station r_over_r",
                r_over_r,
                0.0,
                tip_r,
                false,
                "in (0, 0.975]",
            )?;
            positive("station r_over_r", r_over_r)?;
            let requirement =
                EdgeThickness::required(edition, class, edge, chord_m(r_over_r), sigma_ref_mpa)?;
            let actual_m = thickness_m(r_over_r, edge, requirement.x_m);
            measured(r_over_r, requirement, actual_m)
        };
        let edge =
            |edge: Edge| -> Result<Vec<_>> { stations.iter().map(|&r| station(r, edge)).collect() };
        within(
            "tip r_over_r",
            tip.r_over_r,
            tip_r,
            1.0,
            false,
            "in 0.975..=1",
        )?;
        let tip_requirement =
            EdgeThickness::required(edition, class, Edge::Tip, chord_m(tip_r), sigma_ref_mpa)?;
        Ok(Self {
            leading: edge(Edge::Leading)?,
            trailing: if trailing {
                edge(Edge::Trailing)?
            } else {
                Vec::new()
            },
            tip: measured(tip.r_over_r, tip_requirement, tip.thickness_m)?,
        })
    }

    /// Every station, leading edge, trailing edge and tip.
    pub fn stations(&self) -> impl Iterator<Item = &EdgeStation> {
        self.leading
            .iter()
            .chain(&self.trailing)
            .chain(std::iter::once(&self.tip))
    }

    /// The station with the lowest actual-to-required ratio.
    pub fn governing(&self) -> &EdgeStation {
        self.stations()
            .min_by(|a, b| a.ratio.total_cmp(&b.ratio))
            .unwrap_or(&self.tip)
    }

    /// The station of `edge` with the lowest ratio, if that edge was checked.
    pub fn governing_of(&self, edge: Edge) -> Option<&EdgeStation> {
        self.stations()
            .filter(|s| s.requirement.edge == edge)
            .min_by(|a, b| a.ratio.total_cmp(&b.ratio))
    }

    /// Whether the blade meets the requirement at every station.
    pub fn passes(&self) -> bool {
        self.stations().all(EdgeStation::passes)
    }
}

/// A station from its requirement and the thickness measured there.
fn measured(r_over_r: f64, requirement: EdgeThickness, actual_m: f64) -> Result<EdgeStation> {
    within("thickness_m", actual_m, 0.0, f64::INFINITY, false, ">= 0")?;
    Ok(EdgeStation {
        r_over_r,
        requirement,
        actual_m,
        ratio: actual_m / requirement.t_min_m,
    })
}
