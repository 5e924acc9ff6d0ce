//! Verification of fem-tet against analytic solutions, NAFEMS LE10 and CalculiX.
#![allow(clippy::needless_range_loop)]

mod backward_error;
mod beam;
mod centrifugal;
mod common;
mod dynamics;
mod failure;
mod io;
mod le10;
mod patch;
mod properties;
mod robustness;
mod solver;
mod submodel;
