//! Verification tests of propeller-geom, gathered into one binary so linking stays fast.

mod bad_input;
mod bseries;
mod common;
mod data_files;
mod patches;
mod properties;
mod sections;
mod solid;
mod surface;
