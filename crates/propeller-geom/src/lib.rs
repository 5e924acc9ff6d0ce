//! # propeller-geom
//!
//! Marine propeller blade geometry for Brash: a validated description (blade number,
//! diameter, hub, radial distributions of chord, pitch, skew, rake, thickness and camber,
//! a section family), the Wageningen B-series, geometry services (surface points,
//! sections, area ratios, section and mass properties) and meshes.
//!
//! ## Frame and conventions
//!
//! One frame for every Brash crate. SI units. x is the shaft axis pointing downstream; blade
//! 0's reference line lies along +z; a right-handed propeller turns with omega = -2 pi n e_x.
//! The face is the pressure (downstream) side, the back the suction (upstream) side. Chord
//! fraction runs from 0 at the leading edge to 1 at the trailing edge.
//!
//! A section at radius r lies on the cylinder of that radius. With pitch angle
//! phi = atan(P / (2 pi r)), chordwise coordinate s along the pitch helix (from the
//! reference line, positive towards the leading edge) and offset y from the pitch line
//! (positive towards the back), a point is
//!
//! x = rake - s sin(phi) - y cos(phi),  theta = (s cos(phi) - y sin(phi)) / r,
//! (y, z) = (r sin(theta), r cos(theta)),
//!
//! with the mid-chord at s = -theta_skew r / cos(phi) (skew positive towards the trailing
//! edge, which adds the skew-induced rake r theta_skew tan(phi); Carlton, *Marine
//! Propellers and Propulsion*, ch. 3). Left-handed propellers are the mirror image in y.
//!
//! ## Meshes
//!
//! Both meshes come from one structured grid: span stations clustered to the tip
//! (r/R = hub + (tip - hub) sin(pi i / 2n)), cosine chord spacing, uniform through the
//! thickness. A tip that closes to zero chord is cut at r/R = 0.995
//! ([`mesh::TIP_CUT_R_OVER_R`]) and closed by a flat tip face.
//!
//! - [`Propeller::blade_surface_mesh`], [`Propeller::propeller_surface_mesh`]: closed,
//!   outward-wound triangulations ([`SurfaceMesh`], plain arrays, parry3d `TriMesh`, STL,
//!   VTK), each triangle tagged ([`BoundaryTag`]) with its (r/R, chord fraction).
//! - [`Propeller::blade_solid_mesh`]: TET4 or straight-sided TET10 ([`SolidMesh`]), node
//!   order [`TET10_EDGES`], tagged boundary faces (face, back, root, tip, leading and
//!   trailing edge); [`Propeller::blade_solid_mesh_with_ratio`] curves the TET10 sides
//!   onto the true geometry where the elements allow it. Edges stay
//!   [`MIN_EDGE_THICKNESS_RATIO`] or more of the local maximum thickness thick (default
//!   [`DEFAULT_EDGE_THICKNESS_RATIO`]), so edge elements do not degenerate; every Jacobian
//!   at [`mesh::JACOBIAN_CHECK_POINTS`] is positive.
//! - [`Propeller::blade_window_mesh`]: the same map on the explicit stations of a
//!   [`BladeWindow`], part of the blade for local refinement, its cuts tagged
//!   [`BoundaryTag::Cut`]; every node's grid coordinates are [`SolidMesh::node_params`].
//! - [`Patch`] selects triangles or boundary faces by (r/R, chord fraction from LE or TE,
//!   side), as the URI3 load cases define their areas, and gives each face's clipped
//!   share of it ([`Patch::area_fraction`], [`SolidMesh::patch_shares`]).
//!
//! ## Sources
//!
//! - Wageningen B-series outline, thickness, pitch and rake: Oosterveld and van Oossanen
//!   (1975); Kuiper (1992), *The Wageningen Propeller Series*; section ordinates V1/V2
//!   (Kuiper 1992) as collected in `data/reference/wageningen-b-sections.md`.
//! - NACA 66 (DTRC modified) thickness: Brockett (1966), DTMB report 1780; NACA a = 0.8
//!   meanline: Abbott and von Doenhoff (1959), *Theory of Wing Sections*, eq. 4.26.
//! - Interpolation along the radius: Akima (1970).
//!
//! ## Example
//!
//! ```
//! use propeller_geom::{Propeller, Side};
//!
//! // The seed paper's surrogate: B4-60, P/D 0.80, D = 0.22 m.
//! let prop = Propeller::wageningen_b(4, 0.60, 0.80, 0.22)?;
//! assert!((prop.expanded_area_ratio() / 0.60 - 1.0).abs() < 0.01);
//!
//! // A point on the face at 0.7 R, mid-chord, lies on the 0.7 R cylinder.
//! let p = prop.surface_point(0.7, 0.5, Side::Face);
//! let r = (p[1] * p[1] + p[2] * p[2]).sqrt();
//! assert!((r - 0.7 * prop.radius()).abs() < 1e-12);
//!
//! // Nickel-aluminium bronze blade mass.
//! let mass = prop.blade_mass(7600.0)?;
//! assert!(mass > 0.0);
//! # Ok::<(), propeller_geom::GeomError>(())
//! ```
#![warn(missing_docs)]

mod bseries;
mod description;
mod error;
mod io;
pub mod mesh;
mod propeller;
pub mod section;
mod spec;
mod spline;

pub use bseries::{
    BSERIES_HUB_RATIO, BSERIES_RAKE_DEG, wageningen_b_description, wageningen_chord_scale,
};
pub use description::{
    DEFAULT_EDGE_THICKNESS_RATIO, MAX_BLADES, MAX_DIAMETER_M, MIN_EDGE_THICKNESS_RATIO,
    PropellerDescription, RadialDistribution, Rotation,
};
pub use error::GeomError;
pub use mesh::{
    BladeWindow, BoundaryFace, BoundaryTag, ChordFrom, MIN_JACOBIAN_RATIO, Patch, SolidMesh,
    SolidMeshOptions, SurfaceMesh, SurfaceMeshOptions, TET10_EDGES, TetOrder,
};
pub use propeller::{MassProperties, Propeller, SectionGeometry, SectionProperties, Side};
pub use section::SectionFamily;
pub use spec::PropellerSpec;
pub use spline::Akima;
