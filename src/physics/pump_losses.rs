//! Loss laws of a 4-quadrant fixed-displacement pump/motor. Leakage flows from the high to the low
//! port, so each law is odd in dp; friction torque is taken from the shaft (the sign of w, smoothed
//! with tanh for the stiff integrator), except the Karnopp model, which is meant for event or
//! fixed-step integration.

use super::friction::{smooth_sign, stribeck};
/// Measured loss maps over (dp, w); see `loss_table`.
pub use super::loss_table::LossTable;

/// Laminar leakage K dp.
pub fn leak_laminar(k: f64, dp: f64) -> f64 {
    k * dp
}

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
        (self.alpha0 + self.beta1 * dp + self.beta2 * dp.sqrt() + self.beta3 * temperature_k.ln()).max(0.0)
    }

    /// The 4-quadrant leakage, from the high to the low port: the magnitude times tanh(dp/dp_smooth),
    /// which removes the step an intercept would otherwise make at dp = 0.
    pub fn flow(&self, dp: f64, temperature_k: f64, dp_smooth: f64) -> f64 {
        self.magnitude(dp, temperature_k) * smooth_sign(dp, dp_smooth)
    }
}

/// Viscous friction torque B w.
pub fn torque_viscous(b: f64, w: f64) -> f64 {
    b * w
}

/// Coulomb friction torque T_c tanh(w / w_c).
pub fn torque_coulomb(t_c: f64, w: f64, w_c: f64) -> f64 {
    t_c * smooth_sign(w, w_c)
}

/// Stribeck curve: (T_c + (T_s - T_c) exp(-(w/w_s)^2)) tanh(w/w_c); T_s is the breakaway torque.
pub fn torque_stribeck(t_c: f64, t_s: f64, w: f64, w_s: f64, w_c: f64) -> f64 {
    torque_coulomb(t_c, w, w_c) + stribeck(t_s - t_c, w, w_s, w_c)
}

/// Friction proportional to the load on the bearings and the port plate: k_p |dp| tanh(w / w_c),
/// k_p in N m/Pa (= m^3; k_p = c_p D for a fraction c_p of the ideal torque).
pub fn torque_pressure(k_p: f64, dp: f64, w: f64, w_c: f64) -> f64 {
    k_p * dp.abs() * smooth_sign(w, w_c)
}

/// Hydrodynamic (churning) torque K_h w |w|.
pub fn torque_hydrodynamic(k_h: f64, w: f64) -> f64 {
    k_h * w * w.abs()
}

/// Karnopp stick-slip friction with a Stribeck curve. `t_drive` is the net torque of everything
/// else on the shaft (J dw/dt = t_drive - T_f). Inside the dead band |w| < `w_dead` the shaft
/// sticks: friction cancels the drive up to the breakaway torque, T_f = clamp(t_drive, -T_s, T_s),
/// so it accelerates only once |t_drive| exceeds T_s. Outside it slips: T_f is the (unsmoothed)
/// Stribeck curve plus viscous friction b w. Discontinuous by design (no tanh).
pub fn torque_karnopp(t_drive: f64, w: f64, w_dead: f64, t_c: f64, t_s: f64, w_s: f64, b: f64) -> f64 {
    if w.abs() < w_dead {
        t_drive.clamp(-t_s, t_s)
    } else {
        (t_c + (t_s - t_c) * (-(w / w_s).powi(2)).exp()) * w.signum() + b * w
    }
}

/// The laminar leakage coefficient K and the pressure-proportional friction coefficient k_p that
/// reproduce the datasheet's volumetric and hydromechanical efficiencies exactly at the rated point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DatasheetLosses {
    /// m^3/(s Pa).
    pub k_leak: f64,
    /// N m/Pa.
    pub k_p: f64,
}

/// Which way the datasheet's efficiencies are defined.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// eta_v = (D w - K dp) / (D w), eta_hm = D dp / (D dp + k_p dp).
    Pump,
    /// eta_v = D w / (D w + K dp), eta_hm = (D dp - k_p dp) / (D dp).
    Motor,
}

/// Solves the two efficiency definitions of `mode` at the rated point for K and k_p.
/// `displacement` in m^3/rad, `dp_rated` in Pa, `w_rated` in rad/s, efficiencies in (0, 1].
/// Away from the rated point eta_v then varies as K dp / (D w) does, while eta_hm stays constant.
pub fn from_datasheet(
    mode: Mode,
    displacement: f64,
    dp_rated: f64,
    w_rated: f64,
    eta_v: f64,
    eta_hm: f64,
) -> DatasheetLosses {
    let q_geo = displacement * w_rated;
    match mode {
        Mode::Pump => DatasheetLosses {
            k_leak: (1.0 - eta_v) * q_geo / dp_rated,
            k_p: displacement * (1.0 / eta_hm - 1.0),
        },
        Mode::Motor => DatasheetLosses {
            k_leak: (1.0 / eta_v - 1.0) * q_geo / dp_rated,
            k_p: displacement * (1.0 - eta_hm),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn leakage_laws_are_odd_in_dp() {
        assert_eq!(leak_laminar(1e-12, -1e6), -1e-6);
        // 1.5e-9 * 1e6 / sqrt(1e6 + 1e4)
        let q = leak_turbulent(1.5e-9, 1e6, 1e4);
        assert!((q - 1.5e-9 * 1e6 / 1.01e6f64.sqrt()).abs() < 1e-18);
        assert_eq!(leak_turbulent(1.5e-9, -1e6, 1e4), -q);
        // 1e-14 * 100 rad/s * 2e6 Pa, whatever the direction of rotation.
        assert!((leak_speed(1e-14, -100.0, 2e6) - 2e-6).abs() < 1e-20);
    }

    #[test]
    fn regression_adds_its_four_terms_and_clips_at_zero() {
        let r = LeakageRegression { alpha0: -2e-5, beta1: 1e-12, beta2: 1e-9, beta3: 3e-6 };
        // At 4 MPa and 323.15 K: -2e-5 + 4e-6 + 1e-9 * 2000 + 3e-6 ln(323.15).
        let expected = -2e-5 + 4e-6 + 2e-6 + 3e-6 * 323.15f64.ln();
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

    #[test]
    fn friction_torques() {
        assert_eq!(torque_viscous(1e-3, 100.0), 0.1);
        assert!((torque_coulomb(0.3, 10.0, 1.0) - 0.3 * 10f64.tanh()).abs() < 1e-15);
        // Stribeck: the breakaway T_s near rest, T_c far above w_s.
        assert!((torque_stribeck(0.3, 0.5, 1e-3, 1.0, 1e-6) - 0.5).abs() < 1e-6);
        assert!((torque_stribeck(0.3, 0.5, 50.0, 1.0, 1e-6) - 0.3).abs() < 1e-12);
        // 1e-8 N m/Pa * 5 MPa = 0.05 N m, against the motion.
        assert!((torque_pressure(1e-8, -5e6, -100.0, 1.0) + 0.05).abs() < 1e-15);
        assert!((torque_hydrodynamic(1e-6, -200.0) + 0.04).abs() < 1e-15);
    }

    #[test]
    fn karnopp_sticks_below_breakaway_and_slips_outside_the_dead_band() {
        let k = |t, w| torque_karnopp(t, w, 1e-3, 0.3, 0.5, 1.0, 1e-3);
        // Stuck: friction balances any drive up to T_s, so J dw/dt = t - T_f = 0.
        assert_eq!(k(0.4, 0.0), 0.4);
        assert_eq!(k(-0.2, 5e-4), -0.2);
        // Breakaway: friction saturates at T_s and the shaft accelerates with 0.7 - 0.5.
        assert_eq!(k(0.7, 0.0), 0.5);
        // Slipping at w = 1 rad/s = w_s: 0.3 + 0.2 e^-1 + 1e-3, whatever the drive.
        let slip = 0.3 + 0.2 * (-1.0f64).exp() + 1e-3;
        assert!((k(0.0, 1.0) - slip).abs() < 1e-15);
        assert!((k(5.0, -1.0) + slip).abs() < 1e-15);
    }

    #[test]
    fn datasheet_efficiencies_are_reproduced_at_the_rated_point() {
        let d = 10e-6 / (2.0 * PI); // 10 cm^3/rev
        let (dp, w) = (20e6, 1500.0 * PI / 30.0);
        let (eta_v, eta_hm) = (0.95, 0.92);

        let p = from_datasheet(Mode::Pump, d, dp, w, eta_v, eta_hm);
        let q_out = d * w - leak_laminar(p.k_leak, dp);
        let torque_in = d * dp + torque_pressure(p.k_p, dp, w, 1e-3);
        assert!((q_out / (d * w) - eta_v).abs() < 1e-12);
        assert!((d * dp / torque_in - eta_hm).abs() < 1e-12);

        let m = from_datasheet(Mode::Motor, d, dp, w, eta_v, eta_hm);
        let q_in = d * w + leak_laminar(m.k_leak, dp);
        let torque_out = d * dp - torque_pressure(m.k_p, dp, w, 1e-3);
        assert!((d * w / q_in - eta_v).abs() < 1e-12);
        assert!((torque_out / (d * dp) - eta_hm).abs() < 1e-12);
    }
}
