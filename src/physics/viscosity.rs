//! Oil viscosity and density against temperature. Viscosity follows ASTM D341 (Walther):
//! log10(log10(nu + 0.7)) = A - B log10(T), nu in cSt (mm^2/s), T in K, fitted through two points
//! of the oil's datasheet; density follows a constant volumetric thermal expansion.

use crate::meta::math::Portable;
/// The Walther constants of one oil. Inputs and outputs are SI (m^2/s); the cSt of the standard
/// stay inside.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Walther {
    pub a: f64,
    pub b: f64,
}

fn walther_w(nu: f64) -> f64 {
    (nu * 1e6 + 0.7).log10_().log10_()
}

impl Walther {
    /// Fits A and B through (t1, nu1) and (t2, nu2): temperatures in K, viscosities in m^2/s.
    /// The double logarithm needs nu > 0.3 cSt; the two temperatures must differ.
    pub fn from_two_points(t1: f64, nu1: f64, t2: f64, nu2: f64) -> Result<Self, String> {
        for (name, t) in [("t1", t1), ("t2", t2)] {
            if !(t.is_finite() && t > 0.0) {
                return Err(format!("{name} = {t} K is not a positive absolute temperature"));
            }
        }
        for (name, nu) in [("nu1", nu1), ("nu2", nu2)] {
            if !(nu.is_finite() && nu > 0.3e-6) {
                return Err(format!("{name} = {nu} m^2/s is not above 0.3 cSt (3e-7 m^2/s)"));
            }
        }
        if t1 == t2 {
            return Err(format!("t1 = t2 = {t1} K: two distinct temperatures are needed"));
        }
        let b = (walther_w(nu1) - walther_w(nu2)) / (t2.log10_() - t1.log10_());
        Ok(Self { a: walther_w(nu1) + b * t1.log10_(), b })
    }

    /// ISO VG 46 mineral oil: 46 cSt at 40 degC and 6.8 cSt at 100 degC (viscosity index ~100).
    pub fn iso_vg46() -> Self {
        Self::from_two_points(313.15, 46e-6, 373.15, 6.8e-6).expect("valid datasheet points")
    }

    /// Kinematic viscosity at `t` K, m^2/s: (10^(10^(A - B log10 T)) - 0.7) cSt.
    pub fn kinematic(&self, t: f64) -> f64 {
        (10f64.powf_(10f64.powf_(self.a - self.b * t.log10_())) - 0.7) * 1e-6
    }

    /// Dynamic viscosity mu = rho nu at `t` K, Pa s, for the oil's density there.
    pub fn dynamic(&self, t: f64, density: f64) -> f64 {
        density * self.kinematic(t)
    }
}

/// Density with a constant volumetric expansion coefficient: a mass of oil fills
/// V_ref (1 + alpha (T - T_ref)), so rho = rho_ref / (1 + alpha (T - T_ref)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OilDensity {
    /// kg/m^3 at `t_ref`.
    pub rho_ref: f64,
    /// K.
    pub t_ref: f64,
    /// Volumetric thermal expansion, 1/K (about 7e-4 for mineral oil).
    pub alpha: f64,
}

impl OilDensity {
    pub fn at(&self, t: f64) -> f64 {
        self.rho_ref / (1.0 + self.alpha * (t - self.t_ref))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn passes_through_both_datasheet_points() {
        let w = Walther::iso_vg46();
        assert!((w.kinematic(313.15) / 46e-6 - 1.0).abs() < 1e-9);
        assert!((w.kinematic(373.15) / 6.8e-6 - 1.0).abs() < 1e-9);
    }

    #[test]
    fn decreases_with_temperature() {
        let w = Walther::iso_vg46();
        let nu: Vec<f64> = (0..=150).map(|i| w.kinematic(253.15 + i as f64)).collect();
        assert!(nu.windows(2).all(|p| p[1] < p[0]));
    }

    #[test]
    fn value_in_between_by_hand() {
        // W1 = log10(log10(46.7)) = 0.222539, W2 = log10(log10(7.5)) = -0.057962;
        // B = (W1 - W2) / (log10 373.15 - log10 313.15) = 0.280500 / 0.076131 = 3.684441;
        // A = W1 + B log10 313.15 = 0.222539 + 3.684441 * 2.495752 = 9.417993.
        // At 60 degC: A - B log10 333.15 = 9.417993 - 3.684441 * 2.522640 = 0.123474,
        // 10^0.123474 = 1.328843, 10^1.328843 - 0.7 = 20.6227 cSt.
        let w = Walther::iso_vg46();
        assert!((w.b - 3.684441).abs() < 1e-6 && (w.a - 9.417993).abs() < 1e-6);
        assert!((w.kinematic(333.15) / 20.6227e-6 - 1.0).abs() < 1e-5);
    }

    #[test]
    fn dynamic_viscosity_and_density() {
        let w = Walther::iso_vg46();
        // 870 kg/m^3 * 46e-6 m^2/s = 0.04002 Pa s at 40 degC.
        assert!((w.dynamic(313.15, 870.0) - 0.04002).abs() < 1e-10);
        let rho = OilDensity { rho_ref: 870.0, t_ref: 288.15, alpha: 7e-4 };
        assert_eq!(rho.at(288.15), 870.0);
        // 50 K warmer: 870 / 1.035 = 840.58 kg/m^3; the mass in the expanded volume is unchanged.
        assert!((rho.at(338.15) - 840.579_710).abs() < 1e-6);
        assert!((rho.at(338.15) * (1.0 + 7e-4 * 50.0) - 870.0).abs() < 1e-9);
    }

    #[test]
    fn fit_rejects_bad_points() {
        assert!(Walther::from_two_points(313.15, 46e-6, 313.15, 6.8e-6).unwrap_err().contains("t1 = t2"));
        assert!(Walther::from_two_points(-40.0, 46e-6, 373.15, 6.8e-6).unwrap_err().contains("t1 = -40"));
        assert!(Walther::from_two_points(313.15, 46e-6, 373.15, 1e-7).unwrap_err().contains("nu2"));
    }
}
