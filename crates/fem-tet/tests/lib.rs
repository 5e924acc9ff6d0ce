//! Verification of fem-tet against analytic solutions, NAFEMS LE10 and CalculiX.

mod common;
mod beam;
mod centrifugal;
mod dynamics;
mod failure;
mod io;
mod le10;
mod patch;
mod properties;
