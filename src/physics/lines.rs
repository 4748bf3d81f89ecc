//! Hydraulic lines: the pressure drop along a hose (Hagen-Poiseuille when laminar, Blasius when
//! turbulent, blended smoothly between Re = 2000 and 2600) and the capacitance of its volume,
//! with the compliance of the wall if it has one. The blend has compact support, so that the
//! flow for a given drop has a closed form outside the transition band.

use crate::meta::math::Portable;
use std::f64::consts::PI;

/// The laminar-turbulent blend: purely laminar below, purely turbulent above (Re).
pub const RE_LAMINAR: f64 = 2000.0;
pub const RE_TURBULENT: f64 = 2600.0;

/// The turbulent weight at Reynolds number `re`: 0 below RE_LAMINAR, 1 above RE_TURBULENT, a
/// smoothstep (C1) between; and its derivative in Re.
pub fn turbulent_weight(re: f64) -> (f64, f64) {
    let width = RE_TURBULENT - RE_LAMINAR;
    let s = ((re - RE_LAMINAR) / width).clamp(0.0, 1.0);
    (s * s * (3.0 - 2.0 * s), 6.0 * s * (1.0 - s) / width)
}

/// A straight hose or pipe of circular bore.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hose {
    pub length: f64,
    /// Inner diameter, m.
    pub diameter: f64,
    /// Bulk modulus of the wall's volumetric expansion, Pa (`None`: rigid pipe). Hose datasheets
    /// give it as a volume expansion per pressure; see `thin_wall_bulk_modulus` for a tube.
    pub wall_bulk_modulus: Option<f64>,
}

impl Hose {
    pub fn area(&self) -> f64 {
        PI / 4.0 * self.diameter * self.diameter
    }

    pub fn volume(&self) -> f64 {
        self.area() * self.length
    }

    /// Re = |v| d / nu = 4 |q| / (pi d nu).
    pub fn reynolds(&self, q: f64, nu: f64) -> f64 {
        4.0 * q.abs() / (PI * self.diameter * nu)
    }

    /// Hagen-Poiseuille: dp = 128 mu L q / (pi d^4), mu = rho nu.
    pub fn dp_laminar(&self, q: f64, rho: f64, nu: f64) -> f64 {
        128.0 * rho * nu * self.length * q / (PI * self.diameter.powi(4))
    }

    /// Blasius, f = 0.3164 Re^-0.25 in dp = f (L/d) rho v |v| / 2, written without Re so that it
    /// stays finite at q = 0: dp = (0.3164 / 2) rho L nu^0.25 d^-1.25 v |v|^0.75.
    pub fn dp_turbulent(&self, q: f64, rho: f64, nu: f64) -> f64 {
        let v = q / self.area();
        0.5 * 0.3164
            * rho
            * self.length
            * nu.powf_(0.25)
            * self.diameter.powf_(-1.25)
            * v
            * v.abs().powf_(0.75)
    }

    /// The two laws blended by the turbulent weight (`turbulent_weight`). Odd in q and monotone:
    /// above Re = 1189 Blasius exceeds Hagen-Poiseuille, and the weight only grows.
    pub fn pressure_drop(&self, q: f64, rho: f64, nu: f64) -> f64 {
        let (w, _) = turbulent_weight(self.reynolds(q, nu));
        if w == 0.0 {
            return self.dp_laminar(q, rho, nu);
        }
        (1.0 - w) * self.dp_laminar(q, rho, nu) + w * self.dp_turbulent(q, rho, nu)
    }

    /// The flow that makes the pressure drop `dp` (the inverse of `pressure_drop`): closed forms
    /// where the flow is laminar or turbulent, Newton's method with a bracket in the band between.
    pub fn flow(&self, dp: f64, rho: f64, nu: f64) -> f64 {
        if dp == 0.0 {
            return 0.0;
        }
        let target = dp.abs();
        let per_re = PI * self.diameter * nu / 4.0;
        let q_lam = target / self.dp_laminar(1.0, rho, nu);
        let q_lo = RE_LAMINAR * per_re;
        if q_lam <= q_lo {
            return q_lam * dp.signum();
        }
        // dp_turbulent(q) = c q^1.75.
        let q_turb = (target / self.dp_turbulent(1.0, rho, nu)).powf_(1.0 / 1.75);
        let q_hi = RE_TURBULENT * per_re;
        if q_turb >= q_hi {
            return q_turb * dp.signum();
        }
        // In the band: the drop grows with q, from its value at q_lo to that at q_hi.
        let (mut lo, mut hi) = (q_lo, q_hi);
        let mut q = 0.5 * (lo + hi);
        for _ in 0..50 {
            let (w, dw) = turbulent_weight(q / per_re);
            let (dl, dt) = (self.dp_laminar(q, rho, nu), self.dp_turbulent(q, rho, nu));
            let f = (1.0 - w) * dl + w * dt - target;
            if f.abs() <= 1e-13 * target || hi - lo <= 1e-15 * hi {
                break;
            }
            if f > 0.0 {
                hi = q;
            } else {
                lo = q;
            }
            let slope = (1.0 - w) * dl / q + w * 1.75 * dt / q + dw / per_re * (dt - dl);
            let next = q - f / slope;
            q = if next > lo && next < hi { next } else { 0.5 * (lo + hi) };
        }
        q * dp.signum()
    }

    /// Hydraulic capacitance C = V / beta_eff, 1/beta_eff = 1/beta_oil + 1/beta_wall (m^3/Pa).
    pub fn capacitance(&self, beta_oil: f64) -> f64 {
        let wall = self.wall_bulk_modulus.map_or(0.0, |b| 1.0 / b);
        self.volume() * (1.0 / beta_oil + wall)
    }

    /// dp/dt of the hose volume for a net inflow: q / C.
    pub fn pressure_rate(&self, net_inflow: f64, beta_oil: f64) -> f64 {
        net_inflow / self.capacitance(beta_oil)
    }
}

/// Volumetric stiffness of a thin-walled elastic tube: the hoop strain p d / (2 s E) widens the
/// bore, dV/V = p d / (s E), so beta_wall = E s / d.
pub fn thin_wall_bulk_modulus(youngs_modulus: f64, wall_thickness: f64, diameter: f64) -> f64 {
    youngs_modulus * wall_thickness / diameter
}

#[cfg(test)]
mod tests {
    use super::*;

    const HOSE: Hose = Hose { length: 2.0, diameter: 0.01, wall_bulk_modulus: None };
    const RHO: f64 = 870.0;
    const NU: f64 = 46e-6;

    /// The flow at Reynolds number `re`: q = re pi d nu / 4.
    fn q_at(re: f64) -> f64 {
        re * PI * 0.01 * NU / 4.0
    }

    #[test]
    fn laminar_limit_is_hagen_poiseuille() {
        let q = q_at(1000.0);
        assert!((HOSE.reynolds(q, NU) - 1000.0).abs() < 1e-9);
        // 128 * 0.04002 Pa s * 2 m * q / (pi 1e-8 m^4).
        let hp = 128.0 * RHO * NU * 2.0 * q / (PI * 1e-8);
        assert!((HOSE.pressure_drop(q, RHO, NU) / hp - 1.0).abs() < 1e-9);
    }

    #[test]
    fn turbulent_limit_is_blasius() {
        let q = q_at(2e4);
        let v = q / HOSE.area();
        // f (L/d) rho v^2 / 2 with f = 0.3164 / 2e4^0.25.
        let blasius = 0.3164 * 2e4f64.powf_(-0.25) * (2.0 / 0.01) * RHO * v * v / 2.0;
        assert!((HOSE.pressure_drop(q, RHO, NU) / blasius - 1.0).abs() < 1e-9);
        // The Re-free form equals the textbook one.
        assert!((HOSE.dp_turbulent(q, RHO, NU) / blasius - 1.0).abs() < 1e-12);
    }

    #[test]
    fn flow_inverts_the_drop_in_every_regime() {
        for re in [10.0, 1500.0, 1999.0, 2000.0, 2001.0, 2300.0, 2599.0, 2600.0, 2601.0, 1e4, 1e5] {
            for sign in [1.0, -1.0] {
                let q = sign * q_at(re);
                let dp = HOSE.pressure_drop(q, RHO, NU);
                let back = HOSE.flow(dp, RHO, NU);
                assert!((back / q - 1.0).abs() < 1e-10, "Re {re}: q {q} -> dp {dp} -> {back}");
            }
        }
        assert_eq!(HOSE.flow(0.0, RHO, NU), 0.0);
    }

    #[test]
    fn pressure_drop_is_odd_continuous_and_monotone() {
        assert_eq!(HOSE.pressure_drop(-q_at(3000.0), RHO, NU), -HOSE.pressure_drop(q_at(3000.0), RHO, NU));
        assert_eq!(HOSE.pressure_drop(0.0, RHO, NU), 0.0);
        let dp: Vec<f64> = (0..=5000).map(|i| HOSE.pressure_drop(q_at(i as f64), RHO, NU)).collect();
        assert!(dp.windows(2).all(|w| w[1] > w[0]));
        // No step across the blend: neighbouring Re steps of 1 change dp by < 1 %.
        assert!(dp.windows(2).skip(1000).all(|w| w[1] / w[0] - 1.0 < 0.01));
        // Laminar below the band, turbulent above it.
        let q = q_at(1999.0);
        assert_eq!(HOSE.pressure_drop(q, RHO, NU), HOSE.dp_laminar(q, RHO, NU));
        let q = q_at(2601.0);
        assert_eq!(HOSE.pressure_drop(q, RHO, NU), HOSE.dp_turbulent(q, RHO, NU));
    }

    #[test]
    fn capacitance_adds_the_wall_compliance() {
        let v = PI / 4.0 * 1e-4 * 2.0;
        assert!((HOSE.capacitance(1.5e9) - v / 1.5e9).abs() < 1e-24);
        // Steel tube E = 210 GPa, 1 mm wall, 10 mm bore: beta_wall = 21 GPa.
        let b_wall = thin_wall_bulk_modulus(210e9, 1e-3, 0.01);
        assert!((b_wall - 21e9).abs() < 1e-3);
        // A rubber hose with beta_wall = beta_oil halves the effective modulus.
        let soft = Hose { wall_bulk_modulus: Some(1.5e9), ..HOSE };
        assert!((soft.capacitance(1.5e9) - 2.0 * v / 1.5e9).abs() < 1e-24);
        assert!((soft.pressure_rate(1e-6, 1.5e9) - 1e-6 * 1.5e9 / (2.0 * v)).abs() < 1e-3);
    }
}
