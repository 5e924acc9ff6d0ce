//! # uri3-rules
//!
//! The IACS Unified Requirement I3, "Machinery Requirements for Polar Class Ships", edition
//! Aug 2006 / Rev.1 Jan 2007 / Corr.1 Oct 2007 (the text the seed paper cites as "IACS 2011"),
//! for propeller blades: design ice loads, the blade load cases, blade strength, edge and tip
//! thickness, number of ice loads and the fatigue exemption. Plain numbers in, plain numbers
//! out, in the rule's own units: lengths in m, rotational speed in rps, forces in kN, torques
//! in kNm, stresses in MPa (every name carries its unit, e.g. `fb_kn`).
//!
//! What it implements, by clause of UR I3 (2007):
//! - I3.4.2 Table 1: polar classes PC1 to PC7 with Hice, Sice, Sqice ([`IceClass`],
//!   [`ClassParams`]); I3.4.3: Nclass.
//! - I3.4.4.1 (open) and I3.4.4.2 (ducted): backward and forward blade forces Fb, Ff and the
//!   ice torque Qmax, each with both diameter branches and its Dlimit; the design n (CP nominal,
//!   FP 85 % of nominal, or a bollard n given by the caller) ([`IceLoads`]).
//! - I3.4.4.3 Tables 3 and 4: load cases 1 to 5 (1, 3, 5 for ducted propellers) as data, and
//!   their uniform pressure for a patch area the caller measures ([`LoadCaseSpec`],
//!   [`LoadCase`]).
//! - I3.4.4.4: ice thrust Tb, Tf. I3.4.4.5: blade failure load Fex. I3.4.4.6: spindle torque
//!   Qsmax with its 0.25 F c0.7 minimum ([`IceLoads::spindle_torque`]).
//! - I3.6.3: sigma_ref = min(0.7 su, 0.6 s0.2 + 0.4 su) ([`Material`]), the required safety
//!   factor 1.5 ([`StressCheck`]) and the simplified root-section stress ([`RootSection`]).
//! - I3.6.5: edge and tip thickness, at one edge ([`EdgeThickness`]) and along a blade the
//!   caller measures ([`EdgeCheck`]).
//! - I3.4.3 and I3.6.4: N_ice, the Weibull load spectrum, the fatigue exemption and the
//!   structure of the full fatigue check ([`WeibullSpectrum`], [`FatigueExemption`],
//!   [`FatigueCheck`]).
//!
//! All coefficients live in one table per edition ([`Edition::tables`], [`UR_I3_2007`]), so
//! that Rev.2 (2023) can be added beside it. The 2007 coefficients follow the clauses listed
//! above; they have not been compared line by line with a printed copy of the rule. The tests
//! check that each two-branch formula is continuous at its Dlimit, which ties the constants
//! of each pair together, and reproduce the seed's sigma_ref (I3.6.3, below). Taken as inputs,
//! with defaults where given, because their values are not confirmed against the rule text:
//! the propeller location factor k1 of N_ice (I3.4.3), and the material's mean fatigue
//! strength sigma_Exp, the S-N slope, the reduction factors and the required factor of the
//! full fatigue check (I3.6.4). The tip-thickness factor S = 5 (I3.6.5, tip above 0.975R) is
//! likewise not confirmed against the rule text, and no other published source for it is
//! cited here; the required tip thickness scales with it, so treat tip-thickness results as
//! provisional.
//!
//! The seed paper (Wang et al., "A superposition method to evaluate the strength of propellers
//! in crushed ice flow", section 3.1 and Table 3) uses sigma_ref = 364 MPa for its NAB:
//!
//! ```
//! use uri3_rules::{Edition, IceClass, IceLoads, Material, PropellerData};
//!
//! let nab = Material::from_library("nab")?;
//! let sigma_ref = nab.sigma_ref_mpa(Edition::Ur2007Corr1);
//! assert!((sigma_ref - 364.04).abs() < 0.01);
//!
//! // The seed's propeller at full scale: D 3.19 m, EAR 0.6, Z 4, P/D 0.9; PC5.
//! let prop = PropellerData::new(IceClass::PC5, 3.19, 0.2, 0.6, 4, 2.63)?
//!     .with_section_07(0.9, 0.0156);
//! let loads = IceLoads::compute(&prop, Edition::Ur2007Corr1)?;
//! assert_eq!(loads.load_case(1)?.force_kn, loads.fb_kn);
//! assert_eq!(loads.load_cases.len(), 5);
//! println!("Fb {:.0} kN, Ff {:.0} kN, Qmax {:.0} kNm", loads.fb_kn, loads.ff_kn,
//!     loads.qmax_knm.unwrap_or(f64::NAN));
//! # Ok::<(), uri3_rules::Uri3Error>(())
//! ```
#![warn(missing_docs)]

mod assessment;
mod class;
mod edge;
mod edition;
mod error;
mod fatigue;
mod load_case;
mod loads;
mod material;
mod propeller;
mod strength;

pub use assessment::{Assessment, RootCheck, assess};
pub use class::IceClass;
pub use edge::{Edge, EdgeCheck, EdgeStation, EdgeThickness, TipThickness};
pub use edition::{
    ArrangementTables, BackwardForceCoeffs, ClassParams, EdgeThicknessCoeffs, Edition,
    ForwardForceCoeffs, RuleTables, StrengthCoeffs, TorqueCoeffs, UR_I3_2007,
};
pub use error::{Result, Uri3Error};
pub use fatigue::{
    FATIGUE_REFERENCE_CYCLES, FatigueCheck, FatigueExemption, FatigueInputs, PropellerLocation,
    WeibullSpectrum, n_ice,
};
pub use load_case::{ForceBasis, FromEdge, LoadCase, LoadCaseSpec, Side};
pub use loads::{Branch, BranchValue, IceLoads, SpindleTorque, TorqueInputs};
pub use material::{LIBRARY, Material, MaterialEntry};
pub use propeller::{Arrangement, MAX_DIAMETER_M, PitchType, PropellerData};
pub use strength::{RootSection, StressCheck};
