//! Rotary units of a hydrostatic transmission: a hydraulic motor driving an inertia with the four
//! torque-loss terms of the hydrostatic-transmission thesis, a variable-displacement pump, and a
//! boost (charge) pump limited by its relief valve.

use super::friction::smooth_sign;
use super::valves::ReliefValve;

/// A hydraulic motor of displacement D on a rotary load, driven forward by dp = p_in - p_out.
/// Its torque losses all oppose the motion (so the same law holds when the load back-drives it):
/// T_loss = K_m |dp| s(n) + K_v mu n + K_h n |n| + T_s s(n), with s(n) = tanh(n / n_c),
/// i.e. pressure-proportional, viscous, hydrodynamic and constant friction. n is the shaft speed
/// in rad/s (coefficients fitted against rpm must be converted).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HydraulicMotor {
    /// m^3/rad.
    pub displacement: f64,
    /// Motor and load, kg m^2.
    pub inertia: f64,
    /// Pressure-proportional loss, N m/Pa.
    pub k_m: f64,
    /// Viscous loss per unit viscosity, N m/(Pa s * rad/s) = m^3.
    pub k_v: f64,
    /// Hydrodynamic loss, N m s^2/rad^2.
    pub k_h: f64,
    /// Constant friction torque, N m.
    pub t_s: f64,
    /// Laminar leakage from the inlet to the outlet, m^3/(s Pa).
    pub k_leak: f64,
    /// Speed that smooths the signs, rad/s.
    pub n_c: f64,
}

impl HydraulicMotor {
    /// The four loss terms at pressure difference `dp`, speed `n` and dynamic viscosity `mu` (Pa s).
    pub fn loss_torque(&self, dp: f64, n: f64, mu: f64) -> f64 {
        let s = smooth_sign(n, self.n_c);
        self.k_m * dp.abs() * s + self.k_v * mu * n + self.k_h * n * n.abs() + self.t_s * s
    }

    /// Torque delivered to the load: D dp - T_loss.
    pub fn torque(&self, dp: f64, n: f64, mu: f64) -> f64 {
        self.displacement * dp - self.loss_torque(dp, n, mu)
    }

    /// Flow drawn from the inlet: the geometric D n plus the leakage K dp.
    pub fn flow(&self, dp: f64, n: f64) -> f64 {
        self.displacement * n + self.k_leak * dp
    }

    /// dn/dt = (T - T_load) / J.
    pub fn acceleration(&self, dp: f64, n: f64, mu: f64, load_torque: f64) -> f64 {
        (self.torque(dp, n, mu) - load_torque) / self.inertia
    }
}

/// A variable-displacement pump: D = eps D_max with the fraction eps clamped to [0, 1] (not
/// over-centre). dp = p_out - p_in is the pressure it delivers against.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VariableDisplacementPump {
    /// m^3/rad at full stroke.
    pub max_displacement: f64,
    /// Laminar leakage, m^3/(s Pa).
    pub k_leak: f64,
}

impl VariableDisplacementPump {
    pub fn displacement(&self, fraction: f64) -> f64 {
        fraction.clamp(0.0, 1.0) * self.max_displacement
    }

    /// Delivered flow eps D_max w - K dp.
    pub fn flow(&self, fraction: f64, w: f64, dp: f64) -> f64 {
        self.displacement(fraction) * w - self.k_leak * dp
    }

    /// Ideal shaft torque eps D_max dp.
    pub fn torque(&self, fraction: f64, dp: f64) -> f64 {
        self.displacement(fraction) * dp
    }
}

/// The boost (charge) pump of a closed circuit: a fixed displacement on the main shaft feeds the
/// low side through check valves, and its relief valve returns to the tank what the circuit does
/// not take, which sets the boost pressure. It delivers in both directions of rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoostPump {
    /// m^3/rad.
    pub displacement: f64,
    /// The boost relief valve, from the charge line to the tank.
    pub relief: ReliefValve,
}

impl BoostPump {
    /// Geometric flow D |w|.
    pub fn delivered(&self, w: f64) -> f64 {
        self.displacement * w.abs()
    }

    /// Flow into the low side at shaft speed `w` when the low side is at `p_low`: the delivery
    /// minus the relief flow, floored at 0 since the check valves let nothing back.
    pub fn flow_to_low_side(&self, w: f64, p_low: f64, p_tank: f64) -> f64 {
        (self.delivered(w) - self.relief.flow(p_low, p_tank)).max(0.0)
    }

    /// The boost pressure with the low side closed: the relief takes the whole delivery there,
    /// p_tank + setting + D |w| / gain.
    pub fn dead_head_pressure(&self, w: f64, p_tank: f64) -> f64 {
        p_tank + self.relief.setting + self.delivered(w) / self.relief.gain
    }

    /// Ideal shaft torque D (p_boost - p_tank), against the rotation (sign smoothed over w_c).
    pub fn torque(&self, w: f64, p_boost: f64, p_tank: f64, w_c: f64) -> f64 {
        self.displacement * (p_boost - p_tank) * smooth_sign(w, w_c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MOTOR: HydraulicMotor = HydraulicMotor {
        displacement: 2e-6,
        inertia: 0.05,
        k_m: 1e-8,
        k_v: 0.02,
        k_h: 1e-6,
        t_s: 0.5,
        k_leak: 1e-12,
        n_c: 0.1,
    };

    #[test]
    fn motor_losses_add_the_four_terms() {
        // dp = 10 MPa, n = 100 rad/s, mu = 0.04 Pa s, tanh(1000) = 1:
        // 1e-8 * 1e7 + 0.02 * 0.04 * 100 + 1e-6 * 1e4 + 0.5 = 0.1 + 0.08 + 0.01 + 0.5 = 0.69 N m.
        assert!((MOTOR.loss_torque(1e7, 100.0, 0.04) - 0.69).abs() < 1e-12);
        // Ideal 2e-6 * 1e7 = 20 N m.
        assert!((MOTOR.torque(1e7, 100.0, 0.04) - 19.31).abs() < 1e-12);
        // Back-driven (n < 0 against dp > 0): the losses change sign with the motion.
        assert!((MOTOR.torque(1e7, -100.0, 0.04) - 20.69).abs() < 1e-12);
        assert_eq!(MOTOR.loss_torque(1e7, 0.0, 0.04), 0.0);
    }

    #[test]
    fn motor_flow_and_acceleration() {
        // 2e-6 * 100 + 1e-12 * 1e7 = 2.1e-4 m^3/s.
        assert!((MOTOR.flow(1e7, 100.0) - 2.1e-4).abs() < 1e-18);
        // (19.31 - 9.31) / 0.05 = 200 rad/s^2.
        assert!((MOTOR.acceleration(1e7, 100.0, 0.04, 9.31) - 200.0).abs() < 1e-9);
    }

    #[test]
    fn variable_pump_clamps_its_fraction() {
        let p = VariableDisplacementPump { max_displacement: 4e-6, k_leak: 1e-12 };
        // 0.5 * 4e-6 * 150 - 1e-12 * 1e7 = 3e-4 - 1e-5.
        assert!((p.flow(0.5, 150.0, 1e7) - 2.9e-4).abs() < 1e-18);
        assert_eq!(p.flow(1.7, 150.0, 1e7), p.flow(1.0, 150.0, 1e7));
        assert!((p.flow(-0.3, 150.0, 1e7) + 1e-5).abs() < 1e-20); // zero stroke: only the leakage
        assert!((p.torque(0.25, 1e7) - 10.0).abs() < 1e-12);
    }

    #[test]
    fn boost_pressure_is_limited_by_its_relief() {
        let b = BoostPump { displacement: 1e-6, relief: ReliefValve { setting: 15e5, gain: 1e-10 } };
        let (w, p_t) = (150.0, 1e5);
        // Below the setting the low side takes the whole 1.5e-4 m^3/s.
        assert!((b.flow_to_low_side(-w, 10e5, p_t) - 1.5e-4).abs() < 1e-18);
        // 1e5 Pa above the setting the relief takes 1e-10 * 1e5 = 1e-5 m^3/s.
        assert!((b.flow_to_low_side(w, 17e5, p_t) - 1.4e-4).abs() < 1e-18);
        // Dead head: 1e5 + 15e5 + 1.5e-4 / 1e-10 = 31e5 Pa; nothing flows there nor above.
        let p_max = b.dead_head_pressure(w, p_t);
        assert!((p_max - 31e5).abs() < 1e-6);
        assert!(b.flow_to_low_side(w, p_max, p_t).abs() < 1e-18);
        assert_eq!(b.flow_to_low_side(w, 40e5, p_t), 0.0);
        assert!((b.torque(w, 17e5, p_t, 1e-3) - 1.6).abs() < 1e-12);
    }
}
