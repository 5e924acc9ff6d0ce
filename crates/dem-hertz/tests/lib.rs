//! Verification of dem-hertz: Hertz theory, Chung & Ooi (2011) tests 1-8, restitution,
//! conservation, a rotating blade, failure modes and thread-count independence.

mod chung_ooi;
mod common;
mod conservation;
mod failure;
mod injection_output;
mod moving_wall;
mod restitution;
mod threads;
