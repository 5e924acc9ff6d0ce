//! The FEM blade: propeller-geom's mapped solid mesh handed to fem-tet, with its wetted
//! faces kept in one group whose order matches [`BladeFem::wetted`], so a pressure field
//! sampled at each face's (r/R, chord fraction, side) becomes a `Load::FacePressures`.
//!
//! The seed's FEM model (section 3.2): the blade clamped where it meets the hub, pressure
//! applied to face and back in radial strips (Table 9) or, here also, as the full field.

use crate::error::BrashError;
use crate::ice::ContactSample;
use fem_tet::{
    Dirichlet, ElementOrder, FactorPrecision, Load, Material, SolverOptions, StaticAnalysis,
    TetMesh,
};
use propeller_geom::{BladeWindow, BoundaryTag, Propeller, SolidMesh, SolidMeshOptions, TetOrder};
use serde::Serialize;

/// Name of the clamped root face group.
pub const ROOT: &str = "root";
/// Name of the group of a window's cut faces ([`BladeFem::window`]).
pub const CUT: &str = "cut";
/// Name of the group of every wetted face (face, back, edges, tip), in [`BladeFem::wetted`]
/// order.
pub const WETTED: &str = "wetted";

/// Largest stiffness factor, in stored values, that [`BladeFem::analysis`] keeps in double
/// precision (1.5 GiB); larger ones are factored in single precision and refined
/// ([`FactorPrecision::Mixed`]). Every blade analysis solves several cases (the UR I3
/// rule's five, the ice candidates, the strips and studies), and on the blade each mixed
/// solve costs more CG iterations than on fem-tet's default threshold of 50 M values was
/// measured for: the quick mesh check's 54×15×3 blade (52 M values) takes 2.5 s for five
/// cases in double precision against 6.7 s mixed (see [`FactorPrecision::DoubleUpTo`]).
pub const DOUBLE_FACTOR_MAX_VALUES: usize = 200_000_000;

/// A wetted boundary face of the blade.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct WettedFace {
    /// Which surface it belongs to.
    pub tag: BoundaryTag,
    /// r/R of its centroid.
    pub r_over_r: f64,
    /// Chord fraction from the leading edge of its centroid.
    pub chord_fraction: f64,
    /// (r/R, chord fraction from the LE) of its three corners.
    pub corner_params: [[f64; 2]; 3],
    /// Area, m².
    pub area: f64,
    /// Centroid in blade-0 coordinates, m.
    pub centroid: [f64; 3],
    /// Unit outward normal.
    pub normal: [f64; 3],
}

/// One blade ready for fem-tet.
#[derive(Debug, Clone)]
pub struct BladeFem {
    /// The mesh with groups [`ROOT`] and [`WETTED`].
    pub mesh: TetMesh,
    /// The wetted faces, in the order of the [`WETTED`] group.
    pub wetted: Vec<WettedFace>,
    /// Propeller radius R, m (the centrifugal axis passes through the origin along x).
    pub radius: f64,
    /// Every node's grid coordinates (r/R, chord fraction, thickness fraction),
    /// [`SolidMesh::node_params`].
    pub node_params: Vec<[f64; 3]>,
}

impl BladeFem {
    /// Meshes blade 0 of `prop` with `grid` = span × chord × thickness cells.
    pub fn new(
        prop: &Propeller,
        grid: [usize; 3],
        order: ElementOrder,
    ) -> Result<Self, BrashError> {
        let options = SolidMeshOptions {
            span: grid[0],
            chord: grid[1],
            thickness: grid[2],
            order: match order {
                ElementOrder::Linear => TetOrder::Linear,
                ElementOrder::Quadratic => TetOrder::Quadratic,
            },
        };
        Self::from_solid(&prop.blade_solid_mesh(&options)?, order, prop.radius())
    }

    /// The part of blade 0 in `window` ([`Propeller::blade_window_mesh`]), for a submodel:
    /// its cut faces form the group [`CUT`] and are not wetted.
    pub fn window(prop: &Propeller, window: &BladeWindow) -> Result<Self, BrashError> {
        let order = match window.order {
            TetOrder::Linear => ElementOrder::Linear,
            TetOrder::Quadratic => ElementOrder::Quadratic,
        };
        Self::from_solid(&prop.blade_window_mesh(window)?, order, prop.radius())
    }

    /// The fem-tet mesh of `solid` with the groups [`ROOT`], [`WETTED`] and, on a window,
    /// [`CUT`] (each only if it has faces).
    fn from_solid(solid: &SolidMesh, order: ElementOrder, radius: f64) -> Result<Self, BrashError> {
        let cells: Vec<usize> = solid.tets.iter().flatten().copied().collect();
        let mut mesh = TetMesh::new(solid.points.clone(), order, cells)?;
        let mut root = Vec::new();
        let mut cut = Vec::new();
        let mut wetted_nodes = Vec::new();
        let mut wetted = Vec::new();
        for (f, face) in solid.boundary.iter().enumerate() {
            match face.tag {
                BoundaryTag::Root => root.extend_from_slice(&face.nodes),
                BoundaryTag::Cut => cut.extend_from_slice(&face.nodes),
                BoundaryTag::Hub => {}
                tag => {
                    wetted_nodes.extend_from_slice(&face.nodes);
                    wetted.push(WettedFace {
                        tag,
                        r_over_r: face.params[0],
                        chord_fraction: face.params[1],
                        corner_params: face.corner_params,
                        area: solid.face_area(f),
                        centroid: solid.face_centroid(f),
                        normal: solid.face_normal(f),
                    });
                }
            }
        }
        for (name, faces) in [(ROOT, root), (CUT, cut), (WETTED, wetted_nodes)] {
            if !faces.is_empty() {
                mesh.add_face_group(name, &faces)?;
            }
        }
        Ok(Self {
            mesh,
            wetted,
            radius,
            node_params: solid.node_params.clone(),
        })
    }

    /// Every node's grid coordinates [`BladeFem::node_params`] as a point of a positively
    /// oriented reference box: the chord fraction negated where the map from the grid to
    /// the blade reverses orientation (left-handed blades, some frames). Alike for every
    /// mesh of one propeller, so a window's points and the whole blade's match.
    pub fn reference_points(&self) -> Vec<[f64; 3]> {
        let mut x = [[0.0; 3]; 10];
        let npc = self.mesh.order().nodes_per_cell();
        let params: Vec<[f64; 3]> = self.mesh.cell(0)[..4]
            .iter()
            .map(|&n| self.node_params[n])
            .collect();
        let _ = (&mut x, npc);
        let d = |a: usize| [0, 1, 2].map(|k| params[a][k] - params[0][k]);
        let (a, b, c) = (d(1), d(2), d(3));
        let det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0]);
        let sign = if det < 0.0 { -1.0 } else { 1.0 };
        self.node_params
            .iter()
            .map(|p| [p[0], sign * p[1], p[2]])
            .collect()
    }

    /// The mesh placed at its [`BladeFem::reference_points`], where a window and the whole
    /// blade share one parameter box.
    pub fn parameter_mesh(&self) -> Result<TetMesh, BrashError> {
        Ok(TetMesh::new(
            self.reference_points(),
            self.mesh.order(),
            self.mesh.cells().to_vec(),
        )?)
    }

    /// The mean grid coordinates (r/R, chord fraction, thickness fraction) of element `e`'s
    /// corners.
    pub fn element_params(&self, e: usize) -> [f64; 3] {
        let corners = &self.mesh.cell(e)[..4];
        [0, 1, 2].map(|k| corners.iter().map(|&n| self.node_params[n][k]).sum::<f64>() / 4.0)
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.mesh.num_cells()
    }

    /// The wetted area weighted by each face's `share` (1 whole, 0 none), m².
    pub fn weighted_area(&self, share: impl Fn(&WettedFace) -> f64) -> f64 {
        self.wetted.iter().map(|f| share(f) * f.area).sum()
    }

    /// The clamped-root static analysis (factorised once, reused for every load set).
    pub fn analysis(&self, material: Material) -> Result<StaticAnalysis<'_>, BrashError> {
        let options = SolverOptions {
            precision: FactorPrecision::DoubleUpTo(DOUBLE_FACTOR_MAX_VALUES),
            ..SolverOptions::default()
        };
        Ok(StaticAnalysis::with_options(
            &self.mesh,
            material,
            &[Dirichlet::fixed(ROOT)],
            options,
        )?)
    }

    /// A pressure per wetted face (Pa, positive into the blade) as a load.
    pub fn face_pressures(&self, pressures: Vec<f64>) -> Load {
        Load::FacePressures {
            group: WETTED.into(),
            pressures,
        }
    }

    /// The contact pressure on each wetted FEM face, force-conserving, with every contact
    /// force spread over a footprint of radius `footprint_radius` (m) on the FEM surface.
    ///
    /// Each sample's normal force goes to the wetted faces of its own surface (any surface if
    /// the FEM mesh has none of that tag) whose centroids lie within the footprint, weighted
    /// by face area times the Hertz profile sqrt(1 - rho^2 / a^2) (Johnson, *Contact
    /// Mechanics*, 1985, eq. 4.20), and normalised so the face forces sum to the sample's.
    /// A footprint smaller than the faces falls back to the nearest face. The DEM and FEM
    /// meshes differ, so a per-face copy of the triangle pressure would scale the load by the
    /// area ratio; the force does not.
    ///
    /// Why a footprint: a DEM contact is a point force, and the peak stress under a point
    /// force on a solid grows without bound as the FEM mesh is refined (Boussinesq), so a
    /// per-face load has no mesh-converged stress. The elastic Hertz patch of a 5 mm ice
    /// sphere at 0.3 N is 0.06 mm across, far below any blade mesh; a crushing ice piece's
    /// contact grows with penetration toward its own cross-section (Daley 1999, the
    /// pressure-area model behind UR I3's load patches), so the default footprint is the
    /// particle's radius: the patch the DEM resolves, and the largest the piece can load.
    pub fn contact_pressures(&self, samples: &[ContactSample], footprint_radius: f64) -> Vec<f64> {
        let mut force = vec![0.0; self.wetted.len()];
        let mut weights = Vec::new();
        for s in samples {
            let has_tag = self.wetted.iter().any(|f| f.tag == s.tag);
            let on_surface = |f: &WettedFace| !has_tag || f.tag == s.tag;
            let distance = |f: &WettedFace| {
                let d = [0, 1, 2].map(|k| f.centroid[k] - s.position[k]);
                (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt()
            };
            weights.clear();
            weights.extend(self.wetted.iter().enumerate().filter_map(|(k, f)| {
                let rho = distance(f) / footprint_radius;
                (on_surface(f) && rho < 1.0).then(|| (k, f.area * (1.0 - rho * rho).sqrt()))
            }));
            let total: f64 = weights.iter().map(|w| w.1).sum();
            if total > 0.0 {
                for &(k, w) in &weights {
                    force[k] += s.force * w / total;
                }
            } else if let Some((k, _)) = self
                .wetted
                .iter()
                .enumerate()
                .filter(|(_, f)| on_surface(f))
                .min_by(|a, b| distance(a.1).total_cmp(&distance(b.1)))
            {
                force[k] += s.force;
            }
        }
        force
            .iter()
            .zip(&self.wetted)
            .map(|(f, w)| if w.area > 0.0 { f / w.area } else { 0.0 })
            .collect()
    }

    /// The seed's strip method (section 3.2, Table 9): the blade from hub to tip cut into
    /// `strips` equal radial strips; on each strip and side the pressure is replaced by its
    /// area-weighted mean, applied uniformly.
    pub fn strip_average(&self, pressures: &[f64], strips: usize) -> Vec<f64> {
        let hub = self.wetted.iter().map(|f| f.r_over_r).fold(1.0, f64::min);
        let strip_of = |f: &WettedFace| {
            let s = ((f.r_over_r - hub) / (1.0 - hub) * strips as f64).floor();
            (s.max(0.0) as usize).min(strips - 1)
        };
        let side_of = |f: &WettedFace| usize::from(f.tag == BoundaryTag::Back);
        let mut sum = vec![[0.0f64; 2]; strips];
        let mut area = vec![[0.0f64; 2]; strips];
        for (f, &p) in self.wetted.iter().zip(pressures) {
            sum[strip_of(f)][side_of(f)] += p * f.area;
            area[strip_of(f)][side_of(f)] += f.area;
        }
        self.wetted
            .iter()
            .map(|f| {
                let (s, k) = (strip_of(f), side_of(f));
                if area[s][k] > 0.0 {
                    sum[s][k] / area[s][k]
                } else {
                    0.0
                }
            })
            .collect()
    }

    /// The peak von Mises stress of a solution, MPa: the largest element-centroid value.
    ///
    /// Centroid stresses are the element's own field, not an extrapolation, so a sliver
    /// element at the thin edges cannot dominate the peak through its extrapolated nodal
    /// values; the nodal field (in the VTU output) is the averaged extrapolation.
    pub fn peak_von_mises_mpa(solution: &fem_tet::StaticSolution) -> f64 {
        peak_element(solution).map_or(0.0, |(_, s)| s / 1e6)
    }

    /// Where the element of [`BladeFem::peak_von_mises_mpa`] lies: the r/R of its centroid
    /// and the chord fraction and surface of the wetted face nearest to it. `None` for a
    /// solution without elements.
    pub fn peak_location(&self, solution: &fem_tet::StaticSolution) -> Option<PeakLocation> {
        let (e, _) = peak_element(solution)?;
        self.location_of(e)
    }

    /// Where element `e` lies: the r/R of its centroid and the chord fraction and surface of
    /// the wetted face nearest to it.
    pub fn location_of(&self, e: usize) -> Option<PeakLocation> {
        let c = self.mesh.cell_centroid(e);
        let distance = |f: &WettedFace| (0..3).map(|k| (f.centroid[k] - c[k]).powi(2)).sum();
        let nearest = self
            .wetted
            .iter()
            .min_by(|a, b| f64::total_cmp(&distance(a), &distance(b)))?;
        Some(PeakLocation {
            r_over_r: c[1].hypot(c[2]) / self.radius,
            chord_fraction: nearest.chord_fraction,
            surface: nearest.tag,
        })
    }

    /// The centrifugal load of the blade turning at `rps` about the shaft (x axis).
    pub fn centrifugal(rps: f64) -> Load {
        Load::Centrifugal {
            omega: 2.0 * std::f64::consts::PI * rps,
            axis_point: [0.0; 3],
            axis_direction: [1.0, 0.0, 0.0],
        }
    }
}

/// The element of the largest centroid von Mises stress and that stress, Pa.
fn peak_element(solution: &fem_tet::StaticSolution) -> Option<(usize, f64)> {
    peak_element_where(solution, |_| true)
}

/// [`peak_element`] among the elements `keep` accepts.
pub(crate) fn peak_element_where(
    solution: &fem_tet::StaticSolution,
    keep: impl Fn(usize) -> bool,
) -> Option<(usize, f64)> {
    solution
        .element_stress
        .iter()
        .enumerate()
        .filter(|(e, _)| keep(*e))
        .map(|(e, s)| (e, fem_tet::material::von_mises(s)))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// Where on the blade a peak stress lies ([`BladeFem::peak_location`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PeakLocation {
    /// r/R of the peak element's centroid.
    pub r_over_r: f64,
    /// Chord fraction from the leading edge of the wetted face nearest to it.
    pub chord_fraction: f64,
    /// That face's surface: face, back, an edge or the tip.
    pub surface: BoundaryTag,
}

impl std::fmt::Display for PeakLocation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let surface = match self.surface {
            BoundaryTag::Face => "face",
            BoundaryTag::Back => "back",
            BoundaryTag::LeadingEdge => "leading edge",
            BoundaryTag::TrailingEdge => "trailing edge",
            BoundaryTag::Tip => "tip",
            BoundaryTag::Root => "root",
            BoundaryTag::Hub => "hub",
            BoundaryTag::Cut => "window cut",
        };
        write!(
            f,
            "r/R {:.2}, {:.0} % chord, {surface}",
            self.r_over_r,
            100.0 * self.chord_fraction
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn blade() -> BladeFem {
        let prop = Propeller::wageningen_b(4, 0.6, 0.8, 0.22).unwrap();
        BladeFem::new(&prop, [6, 6, 1], ElementOrder::Quadratic).unwrap()
    }

    #[test]
    fn strip_average_preserves_the_force_of_each_strip() {
        let b = blade();
        let p: Vec<f64> = b
            .wetted
            .iter()
            .map(|f| 1e3 * f.r_over_r * (1.0 + f.chord_fraction))
            .collect();
        let q = b.strip_average(&p, 3);
        let force = |v: &[f64]| b.wetted.iter().zip(v).map(|(f, p)| f.area * p).sum::<f64>();
        approx::assert_relative_eq!(force(&p), force(&q), max_relative = 1e-12);
    }

    #[test]
    fn uniform_pressure_is_in_equilibrium_with_the_root() {
        let b = blade();
        let nab = Material::new(117.6e9, 0.34, 7600.0).unwrap();
        let analysis = b.analysis(nab).unwrap();
        let p = b.face_pressures(
            b.wetted
                .iter()
                .map(|f| if f.tag == BoundaryTag::Face { 1e4 } else { 0.0 })
                .collect(),
        );
        let sol = analysis.solve(&[p]).unwrap();
        assert!(sol.equilibrium_error < 1e-8, "{}", sol.equilibrium_error);
        assert!(sol.max_von_mises().0 > 0.0);
        // A cantilever under a uniform pressure peaks at its clamped root.
        let at = b.peak_location(&sol).unwrap();
        assert!(at.r_over_r < 0.4, "{at}");
        assert!((0.0..=1.0).contains(&at.chord_fraction), "{at}");
        assert!(at.to_string().starts_with("r/R 0."), "{at}");
    }
}
