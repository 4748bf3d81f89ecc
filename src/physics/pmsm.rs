//! Permanent-magnet synchronous machine (PMSM) in rotor (dq) coordinates, its losses, the inverter,
//! and the cascade controller of the wheel-loader EHA: current PI loops with decoupling, a speed
//! PI loop and a position loop with velocity feedforward and high-pass load-pressure feedback.
//!
//! The rotor speed is an input: the shaft is integrated elsewhere with the torque given here.
//! Amplitude-invariant Park transform (dq quantities are phase peak values), hence the 3/2 in the
//! torque and the power. With w_el = p w_mech:
//!   L_d di_d/dt = u_d - R_s i_d + w_el L_q i_q
//!   L_q di_q/dt = u_q - R_s i_q - w_el (L_d i_d + psi)
//!   T = 3/2 p (psi i_q + (L_d - L_q) i_d i_q)
//! (Krause, Wasynczuk, Sudhoff, Pekarek, "Analysis of Electric Machinery and Drive Systems",
//! 3rd ed., Wiley-IEEE 2013, permanent-magnet ac machines.)
//!
//! The loss laws, the inverter efficiency and the loop gains are those of "Feasibility of
//! Electro-Hydrostatic Actuators in Wheel Loader Application" (issue 5). Its machine's electrical
//! data are not given: `Pmsm::WHEEL_LOADER` takes those its gain rules imply.

use crate::meta::math::Portable;
use std::f64::consts::PI;

/// The machine's electrical parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pmsm {
    /// Stator phase resistance R_s, Ohm.
    pub r_s: f64,
    /// d-axis inductance, H.
    pub l_d: f64,
    /// q-axis inductance, H (= l_d for surface magnets: no reluctance torque).
    pub l_q: f64,
    /// Pole pairs p (an integer, kept as f64 for the formulas).
    pub pole_pairs: f64,
    /// Magnet flux linkage psi (peak, per phase), Wb.
    pub psi: f64,
}

/// The source's switching frequency, Hz.
pub const WHEEL_LOADER_SWITCHING_FREQUENCY: f64 = 2000.0;

/// The current-loop bandwidth the source's gain rule (eq. 3.15) sets: a tenth of the switching
/// frequency, alpha_c = 2 pi f_sw / 10 = 1256.6 rad/s.
pub const WHEEL_LOADER_CURRENT_BANDWIDTH: f64 = 2.0 * PI * WHEEL_LOADER_SWITCHING_FREQUENCY / 10.0;

/// The speed-loop bandwidth of its eq. 3.17 as the issue reads it, alpha_s = alpha_c / 5 =
/// 251.3 rad/s: with K_ps = alpha_s J_tot / K_t it gives the K_t the issue quotes (0.386 N m/A)
/// and K_is = alpha_s K_ps / 5 = 114.6 A/rad, Table 2's 115.
pub const WHEEL_LOADER_SPEED_BANDWIDTH: f64 = WHEEL_LOADER_CURRENT_BANDWIDTH / 5.0;

impl Pmsm {
    /// The wheel-loader lift's machine. The source names it (an MS2N10-F0BHA, 22.4 kW) but gives
    /// none of its electrical data, and no datasheet of it is at hand, so all three values are
    /// those the source's own gain rules imply from its gains (K_pc 3.15 V/A, K_ic 106 V/(A s),
    /// K_ps 2.28 A s/rad) and J_tot = J_PM = 0.0035 kg m^2:
    /// - L_s = K_pc / alpha_c = 2.507 mH and R_s = K_ic / alpha_c = 84.4 mOhm (eq. 3.15: the PI
    ///   zero cancels the winding's pole R_s / L_s, the loop closes at alpha_c = 1256.6 rad/s);
    /// - K_t = alpha_s J_PM / K_ps = 0.3858 N m/A (eq. 3.17), so psi = K_t / (3/2 p).
    ///
    /// ASSUMED: 3 pole pairs (they enter the iron loss and the back-EMF only; K_t fixes the
    /// torque), surface magnets (L_d = L_q). With the 300 A limit of `SpeedLoop::WHEEL_LOADER` the
    /// machine gives 115.7 N m, 143 bar at the 50.7 cm^3/rev pump.
    pub const WHEEL_LOADER: Pmsm = Pmsm {
        r_s: 106.0 / WHEEL_LOADER_CURRENT_BANDWIDTH,
        l_d: 3.15 / WHEEL_LOADER_CURRENT_BANDWIDTH,
        l_q: 3.15 / WHEEL_LOADER_CURRENT_BANDWIDTH,
        pole_pairs: 3.0,
        psi: WHEEL_LOADER_SPEED_BANDWIDTH * 0.0035 / 2.28 / (1.5 * 3.0),
    };

    /// w_el = p w_mech, rad/s.
    pub fn electrical_speed(&self, w_mech: f64) -> f64 {
        self.pole_pairs * w_mech
    }

    /// [di_d/dt, di_q/dt] from the voltage equations, A/s.
    pub fn current_rates(&self, u_d: f64, u_q: f64, i_d: f64, i_q: f64, w_mech: f64) -> [f64; 2] {
        let w_el = self.electrical_speed(w_mech);
        [
            (u_d - self.r_s * i_d + w_el * self.l_q * i_q) / self.l_d,
            (u_q - self.r_s * i_q - w_el * (self.l_d * i_d + self.psi)) / self.l_q,
        ]
    }

    /// The voltages that hold the currents constant at speed `w_mech`: [u_d, u_q], V.
    pub fn steady_voltages(&self, i_d: f64, i_q: f64, w_mech: f64) -> [f64; 2] {
        let w_el = self.electrical_speed(w_mech);
        [self.r_s * i_d - w_el * self.l_q * i_q, self.r_s * i_q + w_el * (self.l_d * i_d + self.psi)]
    }

    /// Air-gap torque 3/2 p (psi i_q + (L_d - L_q) i_d i_q), N m.
    pub fn torque(&self, i_d: f64, i_q: f64) -> f64 {
        1.5 * self.pole_pairs * (self.psi * i_q + (self.l_d - self.l_q) * i_d * i_q)
    }

    /// K_t = 3/2 p psi, N m/A: the torque per q current at i_d = 0.
    pub fn torque_constant(&self) -> f64 {
        1.5 * self.pole_pairs * self.psi
    }

    /// The q current for a torque at i_d = 0 (an external torque command becomes a current set
    /// point through this).
    pub fn q_current_for_torque(&self, torque: f64) -> f64 {
        torque / self.torque_constant()
    }

    /// Copper loss 3/2 R_s (i_d^2 + i_q^2), W.
    pub fn copper_loss(&self, i_d: f64, i_q: f64) -> f64 {
        1.5 * self.r_s * (i_d * i_d + i_q * i_q)
    }

    /// Energy in the stator inductances, 3/4 (L_d i_d^2 + L_q i_q^2), J: the dq model's only store,
    /// so electrical power = copper loss + its rate + T w_mech.
    pub fn magnetic_energy(&self, i_d: f64, i_q: f64) -> f64 {
        0.75 * (self.l_d * i_d * i_d + self.l_q * i_q * i_q)
    }
}

/// Electrical power into the machine's terminals, 3/2 (u_d i_d + u_q i_q), W (> 0 motoring).
pub fn electrical_power(u_d: f64, u_q: f64, i_d: f64, i_q: f64) -> f64 {
    1.5 * (u_d * i_d + u_q * i_q)
}

/// Iron loss as the source writes it: P_Fe = K_Fe m eps |P w|^1.5 / (1000 pi^1.5).
///
/// Our reading: P is the number of pole pairs and w the mechanical speed (rad/s), so P w is the
/// electrical angular frequency; since 1000 pi^1.5 = (2 pi 50 Hz)^1.5, the law is
/// P_Fe = K_Fe m eps (f_el / 50 Hz)^1.5, and K_Fe = 4 W/kg is the specific loss of the laminations
/// at 50 Hz (the datasheet frequency; 4 W/kg is e.g. M400-50A at 1.5 T). m is the machine's mass
/// and eps the fraction of it that is magnetised iron, so only the product m eps, the lamination
/// mass, matters. The exponent 1.5 lumps hysteresis (~f) and eddy currents (~f^2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IronLoss {
    /// Specific iron loss at 50 Hz, W/kg.
    pub k_fe: f64,
    /// Machine mass m, kg.
    pub mass: f64,
    /// Iron fraction eps of the mass, 0..1.
    pub eps: f64,
}

impl IronLoss {
    /// K_Fe = 4 W/kg (source); ASSUMED m = 25 kg and eps = 0.5 (12.5 kg of laminations): 50 W
    /// at 1000 rpm (50 Hz with 3 pole pairs) and 260 W at 3000 rpm.
    pub const WHEEL_LOADER: IronLoss = IronLoss { k_fe: 4.0, mass: 25.0, eps: 0.5 };

    /// P_Fe at mechanical speed `w_mech` of a machine with `pole_pairs`, W.
    pub fn power(&self, pole_pairs: f64, w_mech: f64) -> f64 {
        self.k_fe * self.mass * self.eps * (pole_pairs * w_mech).abs().powf_(1.5) / (1000.0 * PI.powf_(1.5))
    }

    /// The drag torque that takes P_Fe from the shaft, P_Fe / w (0 at rest), N m, so that the
    /// shaft delivers T w - P_Fe. It grows as sqrt|w|: continuous, with an infinite slope at 0.
    pub fn drag_torque(&self, pole_pairs: f64, w_mech: f64) -> f64 {
        if w_mech == 0.0 {
            0.0
        } else {
            self.power(pole_pairs, w_mech) / w_mech
        }
    }
}

/// The inverter between the DC link and the machine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inverter {
    /// Constant efficiency in (0, 1].
    pub efficiency: f64,
    /// DC-link voltage, V.
    pub dc_link_voltage: f64,
}

impl Inverter {
    /// eta = 0.97 (source); ASSUMED 650 V DC link (an off-highway 400 V AC class bus): 375 V of
    /// phase amplitude. With `Pmsm::WHEEL_LOADER`'s large L_s (its w_el L_s i_q dominates |u_dq|)
    /// that carries the 300 A up to 1563 rpm and 104 A (the 50 kN lift) up to 4320 rpm; the lift
    /// at 0.1 m/s needs 1189 rpm.
    pub const WHEEL_LOADER: Inverter = Inverter { efficiency: 0.97, dc_link_voltage: 650.0 };

    /// DC power for the electrical power `p_el` at the machine: the loss always comes from the
    /// side that delivers power, P_el / eta motoring (P_el > 0), P_el eta regenerating.
    pub fn dc_power(&self, p_el: f64) -> f64 {
        if p_el > 0.0 {
            p_el / self.efficiency
        } else {
            p_el * self.efficiency
        }
    }

    /// Inverter loss P_dc - P_el >= 0, W.
    pub fn loss(&self, p_el: f64) -> f64 {
        self.dc_power(p_el) - p_el
    }

    /// The largest phase-voltage amplitude (= |u_dq|), U_dc / sqrt(3): the linear range of
    /// space-vector modulation.
    pub fn max_voltage(&self) -> f64 {
        self.dc_link_voltage / 3f64.sqrt()
    }
}

/// Current PI loops on d and q with decoupling feed-forward and a voltage-vector limit. States
/// z = [integral of e_d, integral of e_q], A s, with e = i_ref - i.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurrentLoop {
    /// K_pc, V/A.
    pub k_p: f64,
    /// K_ic, V/(A s).
    pub k_i: f64,
    /// Limit of |u_dq|, V.
    pub u_max: f64,
}

impl CurrentLoop {
    /// K_pc = 3.15 V/A, K_ic = 106 V/(A s) (source); the voltage limit of `Inverter::WHEEL_LOADER`.
    pub const WHEEL_LOADER: CurrentLoop = CurrentLoop {
        k_p: 3.15,
        k_i: 106.0,
        u_max: Inverter::WHEEL_LOADER.dc_link_voltage / 1.732_050_807_568_877_2, // sqrt(3)
    };

    /// The PI outputs plus the feed-forward that cancels the speed-induced terms: -w_el L_q i_q on
    /// d, +w_el (L_d i_d + psi) on q. Each axis then sees only R_s + L s, and with
    /// K_ic / K_pc = R_s / L the PI zero cancels that pole: i / i_ref = 1 / (1 + s L / K_pc)
    /// (Harnefors, Nee, IEEE Trans. Ind. Appl. 34(1):133-141, 1998).
    /// The voltages before the limit.
    pub fn unlimited(&self, m: &Pmsm, z: [f64; 2], i_ref: [f64; 2], i: [f64; 2], w_mech: f64) -> [f64; 2] {
        let w_el = m.electrical_speed(w_mech);
        [
            self.k_p * (i_ref[0] - i[0]) + self.k_i * z[0] - w_el * m.l_q * i[1],
            self.k_p * (i_ref[1] - i[1]) + self.k_i * z[1] + w_el * (m.l_d * i[0] + m.psi),
        ]
    }

    /// [u_d, u_q]: the unlimited voltages scaled down to |u| <= u_max (the direction is kept).
    pub fn output(&self, m: &Pmsm, z: [f64; 2], i_ref: [f64; 2], i: [f64; 2], w_mech: f64) -> [f64; 2] {
        let u = self.unlimited(m, z, i_ref, i, w_mech);
        let norm = u[0].hypot_(u[1]);
        if norm > self.u_max {
            [u[0] * self.u_max / norm, u[1] * self.u_max / norm]
        } else {
            u
        }
    }

    /// dz/dt = e, except that while the voltage saturates an integrator holds if its error would
    /// push its own component further out (conditional integration against windup).
    pub fn rates(&self, m: &Pmsm, z: [f64; 2], i_ref: [f64; 2], i: [f64; 2], w_mech: f64) -> [f64; 2] {
        let u = self.unlimited(m, z, i_ref, i, w_mech);
        let saturated = u[0].hypot_(u[1]) > self.u_max;
        let e = [i_ref[0] - i[0], i_ref[1] - i[1]];
        [0, 1].map(|k| if saturated && e[k] * u[k] > 0.0 { 0.0 } else { e[k] })
    }
}

/// Speed PI loop giving the q current set point (the d set point is 0: no field weakening).
/// State z = integral of the speed error, rad.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedLoop {
    /// K_ps, A s/rad.
    pub k_p: f64,
    /// K_is, A/rad.
    pub k_i: f64,
    /// Current limit (phase amplitude), A.
    pub i_max: f64,
}

impl SpeedLoop {
    /// K_ps = 2.28 A s/rad, K_is = 115 A/rad (source, lift); ASSUMED current limit 300 A.
    pub const WHEEL_LOADER: SpeedLoop = SpeedLoop { k_p: 2.28, k_i: 115.0, i_max: 300.0 };

    /// The q current set point before the limit, A.
    pub fn unlimited(&self, z: f64, w_ref: f64, w: f64) -> f64 {
        self.k_p * (w_ref - w) + self.k_i * z
    }

    /// The q current set point, limited to +-i_max, A.
    pub fn output(&self, z: f64, w_ref: f64, w: f64) -> f64 {
        self.unlimited(z, w_ref, w).clamp(-self.i_max, self.i_max)
    }

    /// dz/dt = w_ref - w, held while the current saturates and the error pushes further out.
    pub fn rates(&self, z: f64, w_ref: f64, w: f64) -> f64 {
        let (i, e) = (self.unlimited(z, w_ref, w), w_ref - w);
        if i.abs() > self.i_max && e * i > 0.0 {
            0.0
        } else {
            e
        }
    }

    /// The d current set point.
    pub fn d_current_ref(&self) -> f64 {
        0.0
    }
}

/// Outer position loop: rod velocity command v = K_ff v_ref + K_p (x_ref - x) - K_pf HP(p_load),
/// HP(s) = s / (s + w_pf). The high-pass feedback acts like a leakage on pressure transients,
/// which damps the oil-spring resonance, and vanishes at steady state, so it costs no stiffness.
/// State: the low-passed pressure p_f, dp_f/dt = w_pf (p_load - p_f), and HP = p_load - p_f.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionLoop {
    /// K_p, 1/s.
    pub k_p: f64,
    /// Velocity feedforward gain K_ff.
    pub k_ff: f64,
    /// High-pass corner w_pf, rad/s.
    pub w_pf: f64,
    /// K_pf, m/(s Pa).
    pub k_pf: f64,
}

impl PositionLoop {
    /// K_p = 2 1/s, K_ff = 1, w_pf = 6.6 rad/s, K_pf = 1.5e-4 m/(s bar) = 1.5e-9 m/(s Pa) (source).
    pub const WHEEL_LOADER: PositionLoop =
        PositionLoop { k_p: 2.0, k_ff: 1.0, w_pf: 6.6, k_pf: 1.5e-4 / 1e5 };

    /// The filter state that makes the high-pass start at rest: p_f = p_load.
    pub fn initial_state(&self, p_load: f64) -> f64 {
        p_load
    }

    /// Rod velocity command, m/s. `p_load` is the pressure that pushes the rod out, e.g.
    /// p_a - p_b A_b / A_a.
    pub fn output(&self, p_f: f64, x_ref: f64, v_ref: f64, x: f64, p_load: f64) -> f64 {
        self.k_ff * v_ref + self.k_p * (x_ref - x) - self.k_pf * (p_load - p_f)
    }

    /// dp_f/dt = w_pf (p_load - p_f), Pa/s.
    pub fn rates(&self, p_f: f64, p_load: f64) -> f64 {
        self.w_pf * (p_load - p_f)
    }
}

/// The motor speed that delivers rod velocity `v` (m/s) into a chamber of area `area` (m^2) with a
/// pump of `displacement_per_rev` (m^3/rev): w = 2 pi A v / D, rad/s (geometric, no leakage).
pub fn motor_speed_for_rod_velocity(v: f64, displacement_per_rev: f64, area: f64) -> f64 {
    2.0 * PI * area * v / displacement_per_rev
}

#[cfg(test)]
mod tests {
    use super::*;

    const M: Pmsm = Pmsm::WHEEL_LOADER;
    const CL: CurrentLoop = CurrentLoop::WHEEL_LOADER;
    const SL: SpeedLoop = SpeedLoop::WHEEL_LOADER;

    /// One classical Runge-Kutta step of dy/dt = f(y).
    fn rk4<const N: usize>(y: [f64; N], dt: f64, f: impl Fn([f64; N]) -> [f64; N]) -> [f64; N] {
        let add = |a: [f64; N], b: [f64; N], h: f64| std::array::from_fn(|i| a[i] + h * b[i]);
        let k1 = f(y);
        let k2 = f(add(y, k1, dt / 2.0));
        let k3 = f(add(y, k2, dt / 2.0));
        let k4 = f(add(y, k3, dt));
        std::array::from_fn(|i| y[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]))
    }

    #[test]
    fn machine_is_what_the_gain_rules_imply() {
        // alpha_c = 2 pi 2000 / 10 = 1256.64 rad/s; L_s = 3.15 / 1256.64 = 2.5067 mH,
        // R_s = 106 / 1256.64 = 84.352 mOhm (the issue: about 2.51 mH and 84 mOhm). The PI zero
        // K_ic / K_pc = 33.65 1/s then cancels the winding's pole R_s / L_s.
        assert!((WHEEL_LOADER_CURRENT_BANDWIDTH - 1256.637).abs() < 1e-3);
        assert!((M.l_d - 2.5067e-3).abs() < 1e-7 && M.l_q == M.l_d);
        assert!((M.r_s - 0.084_352).abs() < 1e-6);
        assert!((M.r_s / M.l_d - CL.k_i / CL.k_p).abs() < 1e-12);
        assert!((CL.k_p / M.l_d - WHEEL_LOADER_CURRENT_BANDWIDTH).abs() < 1e-9);
        assert!((CL.u_max - Inverter::WHEEL_LOADER.max_voltage()).abs() < 1e-12);
        // K_t = alpha_s J_PM / K_ps = 251.327 * 0.0035 / 2.28 = 0.38581 N m/A (the issue: about
        // 0.386); the speed loop then crosses over at K_ps K_t / J_PM = alpha_s, a fifth of the
        // current loop's bandwidth, and K_is = alpha_s K_ps / 5 = 114.6 A/rad is Table 2's 115.
        assert!((M.torque_constant() - 0.385_81).abs() < 1e-5);
        assert!((SL.k_p * M.torque_constant() / 0.0035 - WHEEL_LOADER_SPEED_BANDWIDTH).abs() < 1e-9);
        assert!((WHEEL_LOADER_SPEED_BANDWIDTH * SL.k_p / 5.0 / SL.k_i - 1.0).abs() < 0.005);
        // 300 A give 115.74 N m, 143.4 bar at the 50.7 cm^3/rev pump.
        assert!((M.torque(0.0, SL.i_max) - 115.743).abs() < 1e-3);
        assert!((2.0 * PI * M.torque(0.0, SL.i_max) / 50.7e-6 / 1e5 - 143.44).abs() < 0.01);
    }

    #[test]
    fn steady_state_torque_and_power_balance() {
        let (i_d, i_q, w) = (-20.0, 150.0, 200.0);
        let [u_d, u_q] = M.steady_voltages(i_d, i_q, w);
        let [a, b] = M.current_rates(u_d, u_q, i_d, i_q, w);
        assert!(a.abs() < 1e-9 && b.abs() < 1e-9);
        // Surface magnets: T = K_t i_q whatever i_d: 0.385810 * 150 = 57.871 N m.
        let t = 1.5 * 3.0 * M.psi * 150.0;
        assert!((M.torque(i_d, i_q) - t).abs() < 1e-12 && (t - 57.871).abs() < 1e-3);
        assert!((M.q_current_for_torque(t) - 150.0).abs() < 1e-12);
        // At steady state the terminals deliver exactly the copper loss and the shaft power.
        let p_el = electrical_power(u_d, u_q, i_d, i_q);
        assert!((p_el - M.copper_loss(i_d, i_q) - M.torque(i_d, i_q) * w).abs() < 1e-9);
        // Interior magnets: the reluctance term 3/2 p (L_d - L_q) i_d i_q adds; with L_q > L_d
        // negative i_d helps: 1.5 * 3 * (-1e-3) * (-20) * 150 = 13.5 N m more.
        let ipm = Pmsm { l_q: M.l_d + 1e-3, ..M };
        assert!((ipm.torque(i_d, i_q) - (t + 13.5)).abs() < 1e-9);
    }

    #[test]
    fn transient_power_balance_includes_the_magnetic_energy() {
        // Off steady state: P_el = P_cu + dW/dt + T w, for any voltages, also with L_d != L_q.
        let m = Pmsm { l_q: 1.6e-3, ..M };
        let (u_d, u_q, i_d, i_q, w) = (-40.0, 120.0, -15.0, 80.0, 150.0);
        let [a, b] = m.current_rates(u_d, u_q, i_d, i_q, w);
        let dw = 1.5 * (m.l_d * i_d * a + m.l_q * i_q * b);
        let h = 1e-7;
        let dw_num = (m.magnetic_energy(i_d + h * a, i_q + h * b)
            - m.magnetic_energy(i_d - h * a, i_q - h * b))
            / (2.0 * h);
        assert!((dw - dw_num).abs() < 1e-6 * dw.abs());
        let p_el = electrical_power(u_d, u_q, i_d, i_q);
        assert!((p_el - m.copper_loss(i_d, i_q) - dw - m.torque(i_d, i_q) * w).abs() < 1e-9);
    }

    /// The machine with the current loops, states [i_d, i_q, z_d, z_q], at a fixed speed.
    fn current_loop_rhs(y: [f64; 4], i_ref: [f64; 2], w: f64) -> [f64; 4] {
        let (i, z) = ([y[0], y[1]], [y[2], y[3]]);
        let [u_d, u_q] = CL.output(&M, z, i_ref, i, w);
        let [a, b] = M.current_rates(u_d, u_q, i[0], i[1], w);
        let [c, d] = CL.rates(&M, z, i_ref, i, w);
        [a, b, c, d]
    }

    #[test]
    fn current_step_is_the_first_order_response_of_pole_cancellation() {
        // i_q(t) = I (1 - exp(-t K_pc / L_s)), tau = 1 / alpha_c = 0.7958 ms, also at speed:
        // the decoupling removes the speed-induced terms, and i_d stays at 0.
        let tau = M.l_q / CL.k_p;
        for w in [0.0, 200.0] {
            let (mut y, dt, step) = ([0.0; 4], tau / 1000.0, 10.0);
            let mut worst: f64 = 0.0;
            for n in 1..=5000 {
                y = rk4(y, dt, |y| current_loop_rhs(y, [0.0, step], w));
                let exact = step * (1.0 - (-(n as f64) * dt / tau).exp_());
                worst = worst.max((y[1] - exact).abs()).max(y[0].abs());
            }
            assert!(worst < 1e-9, "w = {w}: {worst}");
            // After 5 tau: within 1 - exp(-5) = 99.33 % of the step.
            assert!((y[1] - step * (1.0 - (-5.0f64).exp_())).abs() < 1e-9);
        }
    }

    #[test]
    fn voltage_limit_holds_and_integrators_do_not_wind_up() {
        // 300 A demanded at 3000 rpm: the voltage vector saturates at U_dc / sqrt(3) = 375.3 V.
        let (w, i_ref, i, z) = (314.16, [0.0, 300.0], [0.0, 0.0], [0.0, 0.0]);
        let u = CL.output(&M, z, i_ref, i, w);
        assert!((u[0].hypot_(u[1]) - CL.u_max).abs() < 1e-9);
        assert_eq!(CL.rates(&M, z, i_ref, i, w)[1], 0.0);
        // At 1600 rad/s the back-EMF alone (0.085735 Wb * 4800 rad/s = 411.5 V) saturates u_q; an
        // error that lowers u_q is still integrated.
        assert!(M.psi * M.electrical_speed(1600.0) > CL.u_max);
        assert_eq!(CL.rates(&M, z, [0.0, -5.0], i, 1600.0), [0.0, -5.0]);
        assert_eq!(CL.rates(&M, z, [0.0, 10.0], [0.0, 0.0], 0.0), [0.0, 10.0]);
    }

    #[test]
    fn speed_loop_has_no_steady_state_error_under_load() {
        // The whole cascade: speed PI -> current PIs -> machine -> shaft of J_PM = 0.0035 kg m^2
        // with 50 N m of load. States [w, z_w, i_d, i_q, z_d, z_q].
        let (j, t_load, w_ref) = (0.0035, 50.0, 150.0);
        let rhs = |y: [f64; 6]| {
            let [w, z_w, i_d, i_q, z_d, z_q] = y;
            let i_ref = [SL.d_current_ref(), SL.output(z_w, w_ref, w)];
            let [u_d, u_q] = CL.output(&M, [z_d, z_q], i_ref, [i_d, i_q], w);
            let [a, b] = M.current_rates(u_d, u_q, i_d, i_q, w);
            let [c, d] = CL.rates(&M, [z_d, z_q], i_ref, [i_d, i_q], w);
            [(M.torque(i_d, i_q) - t_load) / j, SL.rates(z_w, w_ref, w), a, b, c, d]
        };
        let mut y = [0.0; 6];
        for _ in 0..100_000 {
            y = rk4(y, 1e-5, rhs); // 1 s
        }
        // The speed error vanishes and the integrator carries the load: i_q = 50 / K_t A.
        assert!((y[0] - w_ref).abs() < 1e-6, "w = {}", y[0]);
        assert!((y[3] - t_load / M.torque_constant()).abs() < 1e-6, "i_q = {}", y[3]);
        assert!((y[1] * SL.k_i - y[3]).abs() < 1e-4);
    }

    #[test]
    fn speed_loop_limits_the_current() {
        assert_eq!(SL.output(0.0, 1000.0, 0.0), 300.0);
        assert_eq!(SL.rates(0.0, 1000.0, 0.0), 0.0);
        assert_eq!(SL.rates(0.0, -1000.0, 0.0), 0.0);
        // Saturated by its integrator (1150 - 228 A) with the error pulling back: it unwinds.
        assert_eq!(SL.rates(10.0, 0.0, 100.0), -100.0);
        assert!((SL.output(0.5, 10.0, 0.0) - (22.8 + 57.5)).abs() < 1e-12);
    }

    #[test]
    fn copper_and_iron_losses_at_a_point() {
        // 3/2 * 0.0843521 Ohm * (10^2 + 100^2) A^2 = 1277.93 W.
        let p_cu = M.copper_loss(10.0, 100.0);
        assert!((p_cu - 1.5 * 106.0 / WHEEL_LOADER_CURRENT_BANDWIDTH * 10_100.0).abs() < 1e-9);
        assert!((p_cu - 1277.93).abs() < 0.01);
        // At f_el = 50 Hz (p w = 100 pi rad/s) the loss is K_Fe m eps = 4 * 25 * 0.5 = 50 W; at
        // 200 Hz it is 4^1.5 = 8 times that; it is even in w.
        let fe = IronLoss::WHEEL_LOADER;
        let w50 = 100.0 * PI / 3.0;
        assert!((fe.power(3.0, w50) - 50.0).abs() < 1e-12);
        assert!((fe.power(3.0, 4.0 * w50) - 400.0).abs() < 1e-9);
        assert_eq!(fe.power(3.0, -w50), fe.power(3.0, w50));
        // 3000 rpm with 3 pole pairs: 150 Hz, 50 W * 3^1.5 = 259.8 W.
        assert!((fe.power(3.0, 100.0 * PI) - 50.0 * 27f64.sqrt()).abs() < 1e-9);
        // The drag torque takes exactly P_Fe from the shaft, in both directions.
        for w in [w50, -w50] {
            assert!((fe.drag_torque(3.0, w) * w - fe.power(3.0, w)).abs() < 1e-12);
        }
        assert_eq!(fe.drag_torque(3.0, 0.0), 0.0);
    }

    #[test]
    fn inverter_efficiency_follows_the_power_flow() {
        let inv = Inverter::WHEEL_LOADER;
        // Motoring: 10 kW at the machine take 10 / 0.97 = 10.309 kW from the DC link.
        let p_dc = inv.dc_power(10e3);
        assert!((p_dc - 10e3 / 0.97).abs() < 1e-9);
        assert!((p_dc - (10e3 + inv.loss(10e3))).abs() < 1e-9);
        assert!((inv.loss(10e3) - 309.28).abs() < 0.01);
        // Regenerating: 10 kW from the machine return 9.7 kW to the link; the loss is 300 W.
        let p_dc = inv.dc_power(-10e3);
        assert!((p_dc + 9.7e3).abs() < 1e-9);
        assert!((inv.loss(-10e3) - 300.0).abs() < 1e-9);
        // Delivered = received + loss, in both directions: |P_el| = |P_dc| + loss regenerating.
        assert!((10e3 - (-p_dc) - inv.loss(-10e3)).abs() < 1e-9);
        assert_eq!(inv.dc_power(0.0), 0.0);
        assert!((inv.max_voltage() - 375.28).abs() < 0.01);
    }

    #[test]
    fn position_loop_feedforward_and_high_pass() {
        let pl = PositionLoop::WHEEL_LOADER;
        assert!((pl.k_pf - 1.5e-9).abs() < 1e-24);
        // At rest in pressure and on track: the command is the feedforward velocity.
        let p0 = 100e5;
        let pf = pl.initial_state(p0);
        assert_eq!(pl.output(pf, 0.3, 0.05, 0.3, p0), 0.05);
        // 10 mm behind: + 2 1/s * 0.01 m = 0.02 m/s.
        assert!((pl.output(pf, 0.31, 0.05, 0.3, p0) - 0.07).abs() < 1e-15);
        // A 20 bar pressure step: -1.5e-9 * 2e6 = -3 mm/s at once, decaying as exp(-6.6 t).
        let p1 = p0 + 20e5;
        assert!((pl.output(pf, 0.3, 0.0, 0.3, p1) + 3e-3).abs() < 1e-15);
        let (mut y, dt) = ([pf], 1e-4);
        for _ in 0..1515 {
            y = rk4(y, dt, |y| [pl.rates(y[0], p1)]);
        }
        let t = 1515.0 * dt; // ~ 1 / w_pf
        assert!((pl.output(y[0], 0.3, 0.0, 0.3, p1) + 3e-3 * (-6.6 * t).exp_()).abs() < 1e-12);
    }

    #[test]
    fn rod_velocity_to_motor_speed() {
        // 0.1 m/s into A_a = 100.5 cm^2 with 50.7 cm^3/rev: 1.005e-3 m^3/s, 19.82 rev/s,
        // 124.5 rad/s (1189 rpm).
        let w = motor_speed_for_rod_velocity(0.1, 50.7e-6, 100.5e-4);
        assert!((w - 2.0 * PI * 1.005e-3 / 50.7e-6).abs() < 1e-9);
        assert!((w * 60.0 / (2.0 * PI) - 1189.3).abs() < 0.1);
    }
}
