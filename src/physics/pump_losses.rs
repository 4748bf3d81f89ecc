//! Leakage laws of a 4-quadrant fixed-displacement pump/motor that need more than one line in the
//! effect library (`effects.rs`, where every law is registered). Leakage flows from the high to the
//! low port, so each law is odd in dp.

use super::friction::smooth_sign;
use crate::meta::math::Portable;

/// Turbulent leakage K_t dp / sqrt(|dp| + dp_smooth): K_t sign(dp) sqrt(|dp|) far from zero, with
/// a finite slope K_t / sqrt(dp_smooth) at dp = 0.
pub fn leak_turbulent(k_t: f64, dp: f64, dp_smooth: f64) -> f64 {
    k_t * dp / (dp.abs() + dp_smooth).sqrt()
}

/// Speed-dependent leakage C |w| dp (gaps that open with the speed of the rotating group).
pub fn leak_speed(c: f64, w: f64, dp: f64) -> f64 {
    c * w.abs() * dp
}

/// A unit that pumps in two quadrants only (the vane-pump EHA's): where the pressure would drive
/// it as a motor (w dp < 0, dp = p_delivery - p_suction) the vanes, held out by nothing but the
/// rotation and the delivery pressure, lift off the ring and the unit is an open bypass,
/// k_m dp from the high port to the low one. The bypass opens over the motoring speed w_c with a
/// smooth step (zero and flat at standstill and in the pumping quadrants, full from w_c on), so
/// the unit still seals a load it holds at rest.
pub fn leak_motoring(k_m: f64, dp: f64, w: f64, w_c: f64) -> f64 {
    let m = (-w * dp.signum() / w_c).clamp(0.0, 1.0);
    k_m * dp * m * m * (3.0 - 2.0 * m)
}

/// The leakage regression of the thesis on direct driven hydraulics:
/// q = alpha0 + beta1 dp + beta2 sqrt(dp) + beta3 ln(T), clipped at 0.
/// T is the absolute temperature in kelvin, so that ln(T) exists at every physical temperature;
/// coefficients fitted against degC do not carry over (beta3 ln(T_C) is not beta3 ln(T_K)) and
/// must be refitted. Everything SI: q in m^3/s, dp in Pa (coefficients fitted in l/min and bar
/// must be converted term by term).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LeakageRegression {
    /// m^3/s.
    pub alpha0: f64,
    /// m^3/(s Pa).
    pub beta1: f64,
    /// m^3/(s Pa^0.5).
    pub beta2: f64,
    /// m^3/s per unit of ln(T / 1 K).
    pub beta3: f64,
}

impl LeakageRegression {
    /// The regression at |dp|, clipped at 0 (a fit must not make the pump gain flow).
    pub fn magnitude(&self, dp: f64, temperature_k: f64) -> f64 {
        let dp = dp.abs();
        (self.alpha0 + self.beta1 * dp + self.beta2 * dp.sqrt() + self.beta3 * temperature_k.ln_()).max(0.0)
    }

    /// The 4-quadrant leakage, from the high to the low port: the magnitude times tanh(dp/dp_smooth),
    /// which removes the step an intercept would otherwise make at dp = 0.
    pub fn flow(&self, dp: f64, temperature_k: f64, dp_smooth: f64) -> f64 {
        self.magnitude(dp, temperature_k) * smooth_sign(dp, dp_smooth)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn leakage_laws_are_odd_in_dp() {
        // 1.5e-9 * 1e6 / sqrt(1e6 + 1e4)
        let q = leak_turbulent(1.5e-9, 1e6, 1e4);
        assert!((q - 1.5e-9 * 1e6 / 1.01e6f64.sqrt()).abs() < 1e-18);
        assert_eq!(leak_turbulent(1.5e-9, -1e6, 1e4), -q);
    }

    #[test]
    fn regression_adds_its_four_terms_and_clips_at_zero() {
        let r = LeakageRegression { alpha0: -2e-5, beta1: 1e-12, beta2: 1e-9, beta3: 3e-6 };
        // At 4 MPa and 323.15 K: -2e-5 + 4e-6 + 1e-9 * 2000 + 3e-6 ln(323.15).
        let expected = -2e-5 + 4e-6 + 2e-6 + 3e-6 * 323.15f64.ln_();
        assert!((r.magnitude(4e6, 323.15) - expected).abs() < 1e-18);
        assert!((r.flow(-4e6, 323.15, 1e3) + expected).abs() < 1e-18); // tanh(4000) = 1
                                                                       // Cold oil at small dp: the sum is negative and clipped.
        let cold = LeakageRegression { beta3: 1e-6, ..r };
        assert_eq!(cold.magnitude(1e4, 273.15), 0.0);
        assert_eq!(r.flow(0.0, 323.15, 1e3), 0.0);
    }

    #[test]
    fn motoring_bypass_opens_only_in_the_motoring_quadrants() {
        let (k, w_c) = (1e-10, 2.0);
        // Pumping (w and dp of one sign), at rest, or without pressure: sealed.
        for (dp, w) in [(1e6, 50.0), (-1e6, -50.0), (1e6, 0.0), (-1e6, 0.0), (0.0, -50.0)] {
            assert_eq!(leak_motoring(k, dp, w, w_c), 0.0, "dp {dp}, w {w}");
        }
        // Motoring beyond w_c: the full bypass k dp, from the high port to the low one.
        assert_eq!(leak_motoring(k, 1e6, -3.0, w_c), 1e-4);
        assert_eq!(leak_motoring(k, -1e6, 3.0, w_c), -1e-4);
        // Half-way (w = -w_c / 2): the smooth step's 1/2; odd in (dp, w) together.
        assert!((leak_motoring(k, 1e6, -1.0, w_c) - 0.5e-4).abs() < 1e-18);
        assert_eq!(leak_motoring(k, -1e6, 1.0, w_c), -leak_motoring(k, 1e6, -1.0, w_c));
    }
}
