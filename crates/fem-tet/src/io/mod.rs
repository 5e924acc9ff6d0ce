//! File formats: Gmsh MSH 4.1 import, VTU export, CalculiX `.inp` export.

mod inp;
mod msh;
mod vtu;

pub use inp::{InpModel, write_inp};
pub use msh::{parse_msh, read_msh};
pub use vtu::{write_vtu, write_vtu_cases};
