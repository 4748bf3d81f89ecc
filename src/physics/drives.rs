//! Mechanical drives of the pump shaft: a gearbox whose efficiency follows the power flow, an ideal
//! speed source and a torque source with inertia and a torque-speed envelope.

use super::friction::smooth_sign;

/// A gearbox of ratio i = w_in / w_out. The efficiency always takes power from the side that
/// delivers it, so the box heats up in both directions: motoring (the input drives the load,
/// T_in w_in > 0) gives T_out = eta i T_in; back-driven (the load drives the input) gives
/// T_out = i T_in / eta, i.e. the load must push harder than the ideal ratio says.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gearbox {
    /// i = w_in / w_out; > 1 reduces speed and multiplies torque.
    pub ratio: f64,
    /// Constant efficiency in (0, 1].
    pub efficiency: f64,
}

impl Gearbox {
    pub fn output_speed(&self, w_in: f64) -> f64 {
        w_in / self.ratio
    }

    pub fn input_speed(&self, w_out: f64) -> f64 {
        w_out * self.ratio
    }

    /// Output torque for an input torque `t_in` at input speed `w_in`. At standstill no power
    /// flows; the motoring branch is taken (the choice is a step in T_out at w = 0).
    pub fn output_torque(&self, t_in: f64, w_in: f64) -> f64 {
        if t_in * w_in >= 0.0 {
            self.efficiency * self.ratio * t_in
        } else {
            self.ratio * t_in / self.efficiency
        }
    }

    /// Input torque that delivers `t_out` to the load at output speed `w_out` (the inverse of
    /// `output_torque`): T_out/(i eta) when the output delivers power, eta T_out / i otherwise.
    pub fn input_torque(&self, t_out: f64, w_out: f64) -> f64 {
        if t_out * w_out >= 0.0 {
            t_out / (self.ratio * self.efficiency)
        } else {
            self.efficiency * t_out / self.ratio
        }
    }

    /// `output_torque` without the step at w = 0, for the stiff integrator: the torque factor is
    /// eta^s with s = sign(T_in) tanh(w_in / w_c), i.e. eta motoring, 1/eta back-driven and
    /// lossless at standstill, where no power flows anyway.
    pub fn output_torque_smooth(&self, t_in: f64, w_in: f64, w_c: f64) -> f64 {
        self.ratio * t_in * self.efficiency.powf(t_in.signum() * smooth_sign(w_in, w_c))
    }
}

/// An ideal speed source: the shaft follows the imposed speed whatever the load, and the torque it
/// delivers is what the load and its own rotor inertia take.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedSource {
    /// Rotor inertia accelerated with the imposed speed, kg m^2 (0 for a purely kinematic source).
    pub inertia: f64,
}

impl SpeedSource {
    /// Torque to impose dw/dt against `load_torque`.
    pub fn torque(&self, load_torque: f64, dw_dt: f64) -> f64 {
        load_torque + self.inertia * dw_dt
    }
}

/// A torque-controlled motor with rotor inertia: the command is limited to the motor's envelope,
/// constant torque up to the base speed and constant power above it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorqueSource {
    /// kg m^2, motor and what turns rigidly with it.
    pub inertia: f64,
    /// Peak torque, N m.
    pub max_torque: f64,
    /// Peak power, W (`f64::INFINITY` for no power limit).
    pub max_power: f64,
}

impl TorqueSource {
    /// The magnitude of torque the motor can give at speed `w`: min(T_max, P_max / |w|).
    pub fn available_torque(&self, w: f64) -> f64 {
        self.max_torque.min(self.max_power / w.abs())
    }

    /// The command clamped to the envelope.
    pub fn torque(&self, command: f64, w: f64) -> f64 {
        let t_max = self.available_torque(w);
        command.clamp(-t_max, t_max)
    }

    /// dw/dt = (T(command, w) - T_load) / J.
    pub fn acceleration(&self, command: f64, w: f64, load_torque: f64) -> f64 {
        (self.torque(command, w) - load_torque) / self.inertia
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GB: Gearbox = Gearbox { ratio: 4.0, efficiency: 0.9 };

    #[test]
    fn gearbox_speeds_follow_the_ratio() {
        assert_eq!(GB.output_speed(100.0), 25.0);
        assert_eq!(GB.input_speed(25.0), 100.0);
    }

    #[test]
    fn efficiency_follows_the_power_flow() {
        // Motoring: 0.9 * 4 * 10 N m = 36 N m; back-driven: 4 * 10 / 0.9 = 44.44 N m.
        assert!((GB.output_torque(10.0, 100.0) - 36.0).abs() < 1e-12);
        assert!((GB.output_torque(-10.0, 100.0) + 40.0 / 0.9).abs() < 1e-12);
        // Either way the output power never exceeds the input power: P_out = 0.9 P_in motoring,
        // P_in = 0.9 P_out back-driven.
        let (t, w) = (10.0, 100.0);
        assert!((GB.output_torque(t, w) * GB.output_speed(w) - 0.9 * t * w).abs() < 1e-9);
        let t_out = GB.output_torque(-t, w);
        assert!((-t * w - 0.9 * t_out * GB.output_speed(w)).abs() < 1e-9);
    }

    #[test]
    fn input_torque_inverts_output_torque() {
        for (t, w) in [(10.0, 100.0), (-10.0, 100.0), (10.0, -50.0), (-3.0, -7.0)] {
            let t_out = GB.output_torque(t, w);
            assert!((GB.input_torque(t_out, GB.output_speed(w)) - t).abs() < 1e-12, "{t} {w}");
        }
    }

    #[test]
    fn smooth_gearbox_matches_far_from_standstill_and_is_ideal_at_rest() {
        // tanh(100) = 1 to machine precision.
        assert!((GB.output_torque_smooth(10.0, 100.0, 1.0) - 36.0).abs() < 1e-12);
        assert!((GB.output_torque_smooth(-10.0, 100.0, 1.0) + 40.0 / 0.9).abs() < 1e-12);
        assert_eq!(GB.output_torque_smooth(10.0, 0.0, 1.0), 40.0);
    }

    #[test]
    fn speed_source_supplies_load_and_inertia() {
        // 5 N m + 2e-3 kg m^2 * 500 rad/s^2 = 6 N m.
        assert_eq!(SpeedSource { inertia: 2e-3 }.torque(5.0, 500.0), 6.0);
    }

    #[test]
    fn torque_source_respects_its_envelope() {
        let m = TorqueSource { inertia: 2e-3, max_torque: 20.0, max_power: 2000.0 };
        assert_eq!(m.available_torque(0.0), 20.0);
        assert_eq!(m.available_torque(-200.0), 10.0); // 2000 W / 200 rad/s
        assert_eq!(m.torque(50.0, 50.0), 20.0);
        assert_eq!(m.torque(-50.0, 400.0), -5.0);
        // (10 - 4) / 2e-3 = 3000 rad/s^2.
        assert!((m.acceleration(10.0, 10.0, 4.0) - 3000.0).abs() < 1e-9);
    }
}
