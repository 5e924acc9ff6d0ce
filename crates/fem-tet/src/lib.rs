//! Linear elasticity on tetrahedral meshes for the strength of propeller blades.
//!
//! `fem-tet` models a linear elastic, isotropic solid (Hooke's law, small strain) meshed
//! with 4-node (TET4) or 10-node (TET10) isoparametric tetrahedra:
//!
//! * statics K u = f with the stiffness assembled once in parallel and factored by faer's
//!   sparse supernodal Cholesky, whose symbolic analysis is reused ([`StaticAnalysis`]),
//!   after a geometric nested-dissection (or AMD) fill-reducing ordering ([`ordering`]); large
//!   factors are held in single precision and refined by preconditioned conjugate gradients
//!   to double-precision accuracy ([`FactorPrecision`]); every solution is checked by its
//!   normwise backward error ‖K u − f‖ / (‖K‖ ‖u‖ + ‖f‖) (Rigal–Gaches; Higham 2002,
//!   Thm 7.1) and a lower bound of κ(K) that refuses mechanisms
//!   ([`StaticAnalysis::backward_error`], [`statics::BACKWARD_ERROR_LIMIT`],
//!   [`statics::CONDITION_LIMIT`]);
//! * loads: surface pressure and traction (consistent TRI3/TRI6 nodal loads), gravity,
//!   centrifugal ρ ω² r⊥ about an axis, nodal forces ([`Load`]); Dirichlet conditions on
//!   face groups or node sets ([`Dirichlet`]);
//! * results: displacement, element and recovered nodal stresses, von Mises and principal
//!   stresses, reactions with an equilibrium check, strain energy, probes
//!   ([`StaticSolution`], [`probe()`]);
//! * dynamics of M d̈ + C ḋ + K d = F (seed eq. 18): the consistent mass matrix, the lowest
//!   natural frequencies by shift-invert subspace iteration ([`modal`]) and Newmark-β
//!   transients with Rayleigh damping C = α M + β K ([`transient`]);
//! * submodelling: a finer local mesh driven by a global solution's displacement on its
//!   cut faces ([`submodel`]);
//! * files: Gmsh MSH 4.1 import with physical groups as tags, VTU export, CalculiX `.inp`
//!   export ([`io`]).
//!
//! Sources: Zienkiewicz & Taylor, *The Finite Element Method* vol. 1 (isoparametric
//! tetrahedra, consistent loads and mass); Keast (1986) and Dunavant (1985) quadrature;
//! Bathe, *Finite Element Procedures* §9.2.4 (Newmark) and §11.6 (subspace iteration); the
//! seed paper's eq. 18 for the structural equation of motion. Verification cases (beam
//! theory, NAFEMS LE10, rotating disc and bar) are listed in the crate's tests.
//!
//! ```
//! use fem_tet::{Dirichlet, ElementOrder, Load, Material, StaticAnalysis, generate};
//!
//! // A 1 m steel bar, 0.1 m square, clamped at x = 0 and pulled by 1 MPa at x = 1.
//! let mesh = generate::box_mesh([1.0, 0.1, 0.1], [8, 2, 2], ElementOrder::Quadratic)?;
//! let steel = Material::new(210e9, 0.3, 7850.0)?;
//! let analysis = StaticAnalysis::new(&mesh, steel, &[Dirichlet::fixed("x0")])?;
//! let tension = Load::Traction { group: "x1".into(), traction: [1e6, 0.0, 0.0] };
//! let solution = analysis.solve(&[tension])?;
//! assert!(solution.equilibrium_error < 1e-9);
//! let (u_max, _) = solution.max_displacement();
//! assert!((u_max - 1e6 / 210e9).abs() < 0.05 * 1e6 / 210e9);
//! # Ok::<(), fem_tet::FemError>(())
//! ```
#![warn(missing_docs)]
// Index loops over small fixed-size element arrays read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

pub mod assembly;
pub mod element;
pub mod error;
pub mod generate;
pub mod io;
pub mod loads;
pub mod material;
pub mod mesh;
pub mod modal;
pub mod ordering;
pub mod probe;
pub mod quadrature;
mod solver;
pub mod statics;
pub mod submodel;
pub mod transient;

pub use assembly::{Dirichlet, Target};
pub use element::ElementOrder;
pub use error::{FemError, Result};
pub use loads::Load;
pub use material::Material;
pub use mesh::TetMesh;
pub use ordering::OrderingMethod;
pub use probe::{Probe, probe};
pub use statics::{FactorPrecision, SetupStats, SolverOptions, StaticAnalysis, StaticSolution};
