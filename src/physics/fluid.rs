//! Hydraulic fluid: compressibility of a chamber and the bulk modulus of oil with entrained air.

use crate::meta::math::Portable;
/// Pressure rate of a closed volume: dp/dt = beta / V * (net inflow).
pub fn pressure_rate(bulk_modulus: f64, volume: f64, net_inflow: f64) -> f64 {
    bulk_modulus / volume * net_inflow
}

/// Effective bulk modulus of oil with a free-air fraction `x0` at reference pressure `p0` (the
/// Nykanen model of the thesis on direct driven hydraulics):
/// B = (r X0 + 1 - X0)^2 / ((X0/(N p)) r + (1 - X0)/beta_oil), r = (p0/p)^(1/N).
/// `p` is absolute and floored at 1e3 Pa, where the air would otherwise expand without bound.
pub fn nykanen_bulk_modulus(p: f64, x0: f64, beta_oil: f64, n: f64, p0: f64) -> f64 {
    let p = p.max(1e3);
    // exp2/log2 rather than powf: the same power, at about half the cost (every node, every rhs).
    let r = ((p0 / p).log2_() / n).exp2_();
    let num = r * x0 + 1.0 - x0;
    num * num / (x0 / (n * p) * r + (1.0 - x0) / beta_oil)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn no_air_gives_oil_modulus() {
        assert!((nykanen_bulk_modulus(1e6, 0.0, 0.8e9, 1.4, 1e5) - 0.8e9).abs() < 1e-3);
    }

    #[test]
    fn nykanen_reproduces_the_seed_thesis() {
        // Seed thesis on direct driven hydraulics, X0 = 0.045: about 3.1 MPa at 1 bar. At p = p0
        // the formula reduces to 1 / (X0/(N p0) + (1-X0)/beta_oil) ~ N p0 / X0 = 3.11 MPa.
        let b = nykanen_bulk_modulus(1e5, 0.045, 1.6e9, 1.4, 1e5);
        let air_limit = 1.4 * 1e5 / 0.045;
        assert!((b - air_limit).abs() / air_limit < 0.02, "{b} vs {air_limit}");
        // ... and at high pressure it tends to the oil's modulus.
        let b_hi = nykanen_bulk_modulus(3e7, 0.045, 1.6e9, 1.4, 1e5);
        assert!(b_hi > 0.5e9 && b_hi < 1.6e9);
    }

    #[test]
    fn pressure_floor_keeps_modulus_finite() {
        let b = nykanen_bulk_modulus(-5e5, 0.02, 0.8e9, 1.4, 1e5);
        assert!(b.is_finite() && b > 0.0);
        assert_eq!(b, nykanen_bulk_modulus(1e3, 0.02, 0.8e9, 1.4, 1e5));
    }

    #[test]
    fn pressure_rate_is_beta_over_v() {
        assert_eq!(pressure_rate(0.8e9, 2e-4, 1e-6), 4e6);
    }
}
