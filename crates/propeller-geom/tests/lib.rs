//! Verification tests of propeller-geom, gathered into one binary so linking stays fast.

mod bad_input;
mod bseries;
mod sections;
