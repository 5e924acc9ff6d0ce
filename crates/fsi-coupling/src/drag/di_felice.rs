//! Di Felice (1994) voidage correction, wrapped around any single-particle law.

use super::{DragLaw, SlipState};

/// `F_d = ½ C_D(Re_s) rho (pi d²/4) eps² |u - v| (u - v) eps^(-chi)`, i.e.
/// `beta = 3 pi mu d f(Re_s) eps^(1 - chi)` with `f = C_D Re / 24` of the wrapped law and
/// `Re_s` the Reynolds number of the superficial slip `eps |u - v|`,
/// with `chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_s)² / 2)` (Di Felice 1994, Int. J. Multiphase
/// Flow 20, 153). Di Felice used the Dallavalle `C_D`; here the wrapped law supplies it.
/// At `eps = 1` the wrapped law is returned unchanged.
#[derive(Debug)]
pub struct DiFelice {
    base: Box<dyn DragLaw>,
}

impl DiFelice {
    /// Wraps `base`.
    pub fn new(base: Box<dyn DragLaw>) -> Self {
        Self { base }
    }

    /// The exponent `chi(Re_s)`; the Reynolds number is floored at 1e-12 for the logarithm.
    pub fn chi(re_superficial: f64) -> f64 {
        let l = 1.5 - re_superficial.max(1e-12).log10();
        3.7 - 0.65 * (-0.5 * l * l).exp()
    }
}

impl DragLaw for DiFelice {
    fn name(&self) -> &'static str {
        self.base.name()
    }

    fn stokes_factor(&self, re: f64) -> f64 {
        self.base.stokes_factor(re)
    }

    fn exchange_coefficient(&self, s: &SlipState) -> f64 {
        let eps = s.fluid_fraction;
        let re_s = eps * s.reynolds();
        s.stokes_beta() * self.base.stokes_factor(re_s) * eps.powf(1.0 - Self::chi(re_s))
    }
}
