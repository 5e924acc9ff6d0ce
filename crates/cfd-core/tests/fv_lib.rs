//! Verification of the finite-volume flow solver (one test binary).

mod fv;
