//! Sharp-edged orifice with a smooth laminar-turbulent transition. The turbulent law
//! q = C_d A sqrt(2 |dp| / rho) has an infinite slope at dp = 0, which stalls a stiff integrator;
//! below a transition pressure a laminar polynomial replaces it.
//!
//! Source: A. Ellman, R. Piche, "A two regime orifice flow formula for numerical simulation",
//! ASME J. Dyn. Syst. Meas. Control 121(4):721-724, 1999. With k = C_d A sqrt(2/rho):
//!   |dp| >= p_tr: q = k sign(dp) sqrt(|dp|)
//!   |dp| <  p_tr: q = k dp (3 - |dp|/p_tr) / (2 sqrt(p_tr))
//! The polynomial meets the turbulent law and its slope at p_tr, and is linear (laminar) near 0.
//! In terms of the flow number lambda = (D_h / nu) sqrt(2 |dp| / rho) it is a discharge
//! coefficient C_d (3 x - x^3) / 2, x = lambda / lambda_tr, rising to C_d at lambda_tr; hence
//! p_tr = rho / 2 (lambda_tr nu / D_h)^2.

/// A fixed orifice; dp = p_in - p_out, q > 0 from in to out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orifice {
    /// Turbulent discharge coefficient C_d.
    pub cd: f64,
    /// m^2.
    pub area: f64,
    /// kg/m^3.
    pub density: f64,
    /// Transition pressure p_tr > 0, Pa.
    pub transition_pressure: f64,
}

impl Orifice {
    /// An orifice whose transition is set by the critical flow number `lambda_tr` of its
    /// hydraulic diameter `d_h` (m) with oil of kinematic viscosity `nu` (m^2/s).
    pub fn from_flow_number(cd: f64, area: f64, density: f64, nu: f64, d_h: f64, lambda_tr: f64) -> Self {
        Self { cd, area, density, transition_pressure: transition_pressure(density, nu, d_h, lambda_tr) }
    }

    /// k = C_d A sqrt(2 / rho), the turbulent flow per sqrt(Pa).
    pub fn turbulent_gain(&self) -> f64 {
        self.cd * self.area * (2.0 / self.density).sqrt()
    }

    /// Volume flow at pressure difference `dp`.
    pub fn flow(&self, dp: f64) -> f64 {
        let k = self.turbulent_gain();
        let p_tr = self.transition_pressure;
        if dp.abs() >= p_tr {
            k * dp.signum() * dp.abs().sqrt()
        } else {
            k * dp * (3.0 - dp.abs() / p_tr) / (2.0 * p_tr.sqrt())
        }
    }
}

/// p_tr = rho / 2 (lambda_tr nu / d_h)^2: the pressure difference at which the flow number
/// (d_h / nu) sqrt(2 dp / rho) reaches `lambda_tr`.
pub fn transition_pressure(density: f64, nu: f64, d_h: f64, lambda_tr: f64) -> f64 {
    let v = lambda_tr * nu / d_h;
    0.5 * density * v * v
}

/// Hydraulic diameter of a circular bore of area `area`: sqrt(4 A / pi).
pub fn hydraulic_diameter(area: f64) -> f64 {
    (4.0 * area / std::f64::consts::PI).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    const O: Orifice = Orifice { cd: 0.7, area: 1e-6, density: 870.0, transition_pressure: 1e4 };

    fn turbulent(dp: f64) -> f64 {
        0.7 * 1e-6 * (2.0 * dp / 870.0).sqrt()
    }

    #[test]
    fn turbulent_limit_for_large_dp() {
        for dp in [1e5, 1e6, 3e7] {
            let q = O.flow(dp);
            assert!((q / turbulent(dp) - 1.0).abs() < 0.01, "{dp}: {q}");
        }
        // Exactly the turbulent law from p_tr on.
        assert!((O.flow(1e4) - turbulent(1e4)).abs() < 1e-18);
    }

    #[test]
    fn laminar_limit_is_linear() {
        // Slope at 0: 3 k / (2 sqrt(p_tr)) = 1.5 k / 100.
        let slope = 1.5 * O.turbulent_gain() / 100.0;
        let dp = 1e-4 * 1e4;
        assert!((O.flow(dp) / dp / slope - 1.0).abs() < 1e-4);
        assert!((O.flow(2.0 * dp) / O.flow(dp) - 2.0).abs() < 1e-4);
    }

    #[test]
    fn odd_symmetry() {
        for dp in [1.0, 5e3, 1e4, 2e5] {
            assert_eq!(O.flow(-dp), -O.flow(dp));
        }
        assert_eq!(O.flow(0.0), 0.0);
    }

    #[test]
    fn value_and_slope_are_continuous_at_the_transition() {
        let (p, e) = (1e4, 1e-6);
        assert!((O.flow(p * (1.0 - 1e-12)) - O.flow(p)).abs() < 1e-15);
        // One-sided slopes on both sides both tend to k / (2 sqrt(p_tr)).
        let below = (O.flow(p) - O.flow(p - e * p)) / (e * p);
        let above = (O.flow(p + e * p) - O.flow(p)) / (e * p);
        let slope = O.turbulent_gain() / (2.0 * p.sqrt());
        assert!((below / slope - 1.0).abs() < 1e-5 && (above / slope - 1.0).abs() < 1e-5);
    }

    #[test]
    fn monotone_increasing() {
        let q: Vec<f64> = (0..=4000).map(|i| O.flow(-3e4 + 15.0 * i as f64)).collect();
        assert!(q.windows(2).all(|w| w[1] > w[0]));
    }

    #[test]
    fn transition_from_the_flow_number() {
        // 870/2 * (100 * 46e-6 / 1e-3)^2 = 435 * 4.6^2 = 9204.6 Pa.
        assert!((transition_pressure(870.0, 46e-6, 1e-3, 100.0) - 9204.6).abs() < 1e-9);
        // ... and at p_tr the flow number is lambda_tr: (d_h/nu) sqrt(2 p_tr/rho) = 100.
        let o = Orifice::from_flow_number(0.7, 1e-6, 870.0, 46e-6, hydraulic_diameter(1e-6), 100.0);
        let lambda = hydraulic_diameter(1e-6) / 46e-6 * (2.0 * o.transition_pressure / 870.0).sqrt();
        assert!((lambda - 100.0).abs() < 1e-9);
        // At lambda = lambda_tr / 2 (dp = p_tr / 4) the effective C_d is C_d (3 x - x^3) / 2 with
        // x = 1/2: (1.5 - 0.125) / 2 = 0.6875 C_d.
        let dp = o.transition_pressure / 4.0;
        let cd_eff = o.flow(dp) / (o.area * (2.0 * dp / 870.0).sqrt());
        assert!((cd_eff - 0.6875 * 0.7).abs() < 1e-12);
    }
}
