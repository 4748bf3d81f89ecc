//! Friction laws of sliding and rotating parts. Sign functions are smoothed with tanh so that the
//! right-hand side stays Lipschitz for the stiff integrator.

use crate::meta::math::Portable;
/// Viscous friction: F = b v.
pub fn viscous(b: f64, v: f64) -> f64 {
    b * v
}

/// Smoothed sign: tanh(v / v_c), with v_c the velocity below which the sign fades.
pub fn smooth_sign(v: f64, v_c: f64) -> f64 {
    (v / v_c).tanh_()
}

/// Coulomb friction F_c sign(v), smoothed over v_c.
pub fn coulomb(f_c: f64, v: f64, v_c: f64) -> f64 {
    f_c * smooth_sign(v, v_c)
}

/// The Stribeck excess over Coulomb friction: F_s exp(-(v/v_s)^2) sign(v), smoothed over v_c.
pub fn stribeck(f_s: f64, v: f64, v_s: f64, v_c: f64) -> f64 {
    f_s * (-(v / v_s).powi(2)).exp_() * smooth_sign(v, v_c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coulomb_saturates_and_is_odd() {
        // tanh(10) = 1 - 4e-9: far above v_c the force is F_c.
        assert!((coulomb(300.0, 1e-2, 1e-3) - 300.0).abs() < 1e-5);
        assert_eq!(coulomb(300.0, -2e-3, 1e-3), -coulomb(300.0, 2e-3, 1e-3));
        assert_eq!(coulomb(300.0, 0.0, 1e-3), 0.0);
    }

    #[test]
    fn stribeck_decays_with_speed() {
        // At v = v_s the excess is F_s e^-1 (times tanh(5) ~ 0.99991).
        let f = stribeck(200.0, 5e-3, 5e-3, 1e-3);
        assert!((f - 200.0 * (-1.0f64).exp_() * 5.0f64.tanh_()).abs() < 1e-12);
        assert!(stribeck(200.0, 0.05, 5e-3, 1e-3) < 1e-30);
    }

    #[test]
    fn viscous_is_linear() {
        assert_eq!(viscous(3000.0, 0.1), 300.0);
    }
}
