//! The transcendental functions of the physics and the solver, from the `libm` crate (a port of
//! musl's): the same bits on every platform. The platform's own (glibc's on Linux, the C runtime's
//! on Windows) differ in the last bits, and a stiff integrator's step control turns such
//! differences into results that differ well above its tolerance (hst: 1e-3 of a range between
//! the win64 DLL and the linux64 library), where an FMU must behave the same everywhere.
//! `sqrt`, `abs`, `powi` and the arithmetic are exact or deterministic already and stay std's.

/// `x.exp_()` and so on: libm's function under std's name with a trailing underscore.
pub trait Portable: Sized {
    fn exp_(self) -> f64;
    fn exp2_(self) -> f64;
    fn ln_(self) -> f64;
    fn log2_(self) -> f64;
    fn log10_(self) -> f64;
    fn powf_(self, e: f64) -> f64;
    fn tanh_(self) -> f64;
    fn sin_(self) -> f64;
    fn cos_(self) -> f64;
    fn acos_(self) -> f64;
    fn atan2_(self, x: f64) -> f64;
    fn hypot_(self, y: f64) -> f64;
}

impl Portable for f64 {
    #[inline]
    fn exp_(self) -> f64 {
        libm::exp(self)
    }
    #[inline]
    fn exp2_(self) -> f64 {
        libm::exp2(self)
    }
    #[inline]
    fn ln_(self) -> f64 {
        libm::log(self)
    }
    #[inline]
    fn log2_(self) -> f64 {
        libm::log2(self)
    }
    #[inline]
    fn log10_(self) -> f64 {
        libm::log10(self)
    }
    #[inline]
    fn powf_(self, e: f64) -> f64 {
        libm::pow(self, e)
    }
    #[inline]
    fn tanh_(self) -> f64 {
        libm::tanh(self)
    }
    #[inline]
    fn sin_(self) -> f64 {
        libm::sin(self)
    }
    #[inline]
    fn cos_(self) -> f64 {
        libm::cos(self)
    }
    #[inline]
    fn acos_(self) -> f64 {
        libm::acos(self)
    }
    #[inline]
    fn atan2_(self, x: f64) -> f64 {
        libm::atan2(self, x)
    }
    #[inline]
    fn hypot_(self, y: f64) -> f64 {
        libm::hypot(self, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agrees_with_std_to_an_ulp_or_two() {
        for x in [-3.7, -0.2, 1e-9, 0.5, 1.0, 2.5, 40.0] {
            let close =
                |a: f64, b: f64| (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(b.abs()).max(1e-300);
            assert!(close(x.exp_(), x.exp()), "exp {x}");
            assert!(close(x.tanh_(), x.tanh()), "tanh {x}");
            assert!(close(x.sin_(), x.sin()) && close(x.cos_(), x.cos()), "sin/cos {x}");
            if x > 0.0 {
                assert!(close(x.ln_(), x.ln()) && close(x.log10_(), x.log10()), "ln {x}");
                assert!(close(x.powf_(1.0 / 1.75), x.powf(1.0 / 1.75)), "powf {x}");
            }
        }
    }
}
