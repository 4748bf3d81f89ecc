//! Load-holding valves of the wheel-loader EHA ("Feasibility of Electro-Hydrostatic Actuators in
//! Wheel Loader Application", issue 5): pilot-operated check valves and normally-closed on/off
//! load-holding valves. Both open with a first-order lag (0.1 s in the source), so the opening is
//! a state, and both pass the orifice flow of `orifice::Orifice` through their open area: C_q
//! rises with the flow number to C_q,max at the critical flow number (Ellman-Piche).

use super::orifice::{hydraulic_diameter, Orifice};

/// First-order lag dy/dt = (target - y) / tau.
pub fn lag_rate(y: f64, target: f64, tau: f64) -> f64 {
    (target - y) / tau
}

/// Flow through `opening` (0..1, clamped) of `max_area` at dp = p_in - p_out, q > 0 from in to
/// out. The hydraulic diameter is that of a round bore of the open area, so the laminar range
/// widens as the valve closes and the flow vanishes smoothly with the opening.
fn valve_flow(
    max_area: f64,
    cd_max: f64,
    lambda_cr: f64,
    opening: f64,
    dp: f64,
    density: f64,
    nu: f64,
) -> f64 {
    let area = opening.clamp(0.0, 1.0) * max_area;
    if area <= 0.0 {
        return 0.0;
    }
    Orifice::from_flow_number(cd_max, area, density, nu, hydraulic_diameter(area), lambda_cr).flow(dp)
}

/// A pilot-to-open check valve: free flow from `in` (p1) to `out` (p2), and the pilot pressure
/// p_x lifts the poppet against a reverse pressure. The poppet's force balance in pressure terms,
/// the wheel-loader source's eq. 3.9:
///   p_c = k_p (p_x - p1) + (p1 - p2),   k_p = A_X / A_A,
/// the pilot piston's back side at the inlet pressure p1 (the spring chamber vented to the
/// inlet), so only the pilot's excess over the inlet pushes: all three pressures absolute. The
/// valve is closed for p_c <= p_crack and opens linearly to full opening at p_crack + the
/// regulation range; the opening lags that steady value with the time constant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PilotCheckValve {
    /// Pa.
    pub cracking_pressure: f64,
    /// k_p = A_X / A_A.
    pub pilot_ratio: f64,
    /// Rise of p_c above cracking to full opening, Pa.
    pub regulation_range: f64,
    /// C_q,max: the discharge coefficient at and above the critical flow number.
    pub cd_max: f64,
    /// lambda_cr.
    pub critical_flow_number: f64,
    /// Fully open area, m^2.
    pub max_area: f64,
    /// s.
    pub time_constant: f64,
}

impl PilotCheckValve {
    /// Cracking 0.5 bar, pilot ratio 3, C_q,max 0.7, lambda_cr 1000, 0.1 s lag (source).
    /// ASSUMED: full opening 5 bar above cracking, and 1e-4 m^2 open (a 11.3 mm bore): the full
    /// pump flow of 50.7 cm^3/rev at 2500 rpm, 2.1e-3 m^3/s, passes with 3.9 bar.
    pub const WHEEL_LOADER: PilotCheckValve = PilotCheckValve {
        cracking_pressure: 0.5e5,
        pilot_ratio: 3.0,
        regulation_range: 5e5,
        cd_max: 0.7,
        critical_flow_number: 1000.0,
        max_area: 1e-4,
        time_constant: 0.1,
    };

    /// p_c = k_p (p_pilot - p_in) + (p_in - p_out), Pa (eq. 3.9).
    pub fn control_pressure(&self, p_in: f64, p_out: f64, p_pilot: f64) -> f64 {
        self.pilot_ratio * (p_pilot - p_in) + (p_in - p_out)
    }

    /// The opening the poppet settles at, 0..1.
    pub fn steady_opening(&self, p_in: f64, p_out: f64, p_pilot: f64) -> f64 {
        let excess = self.control_pressure(p_in, p_out, p_pilot) - self.cracking_pressure;
        (excess / self.regulation_range).clamp(0.0, 1.0)
    }

    /// d(opening)/dt, 1/s.
    pub fn opening_rate(&self, opening: f64, p_in: f64, p_out: f64, p_pilot: f64) -> f64 {
        lag_rate(opening, self.steady_opening(p_in, p_out, p_pilot), self.time_constant)
    }

    /// Flow from `in` to `out` (negative when the pilot holds it open against a reverse pressure),
    /// m^3/s, for oil of `density` (kg/m^3) and kinematic viscosity `nu` (m^2/s).
    pub fn flow(&self, opening: f64, p_in: f64, p_out: f64, density: f64, nu: f64) -> f64 {
        valve_flow(self.max_area, self.cd_max, self.critical_flow_number, opening, p_in - p_out, density, nu)
    }
}

/// A normally-closed on/off load-holding valve: it seals the cylinder chamber while closed and
/// opens fully, with a first-order lag, when energised.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoadHoldingValve {
    /// Fully open area, m^2.
    pub max_area: f64,
    pub cd_max: f64,
    pub critical_flow_number: f64,
    /// s.
    pub time_constant: f64,
    /// The position error above which the valve opens whatever the command, m.
    pub error_threshold: f64,
}

impl LoadHoldingValve {
    /// 0.1 s lag and the 1 mm opening rule (source). ASSUMED: 2e-4 m^2 open (a 16 mm bore, 1 bar
    /// at the full 2.1e-3 m^3/s) and the check valves' C_q,max 0.7 and lambda_cr 1000.
    pub const WHEEL_LOADER: LoadHoldingValve = LoadHoldingValve {
        max_area: 2e-4,
        cd_max: 0.7,
        critical_flow_number: 1000.0,
        time_constant: 0.1,
        error_threshold: 1e-3,
    };

    /// The source's opening rule: open when commanded, or when the position error exceeds the
    /// threshold (1 mm) in either direction, so that the controller is never blocked while it
    /// needs to move the rod.
    pub fn rule(&self, command: bool, position_error: f64) -> bool {
        command || position_error.abs() > self.error_threshold
    }

    /// d(opening)/dt toward 1 when open, 0 when closed, 1/s.
    pub fn opening_rate(&self, opening: f64, open: bool) -> f64 {
        lag_rate(opening, if open { 1.0 } else { 0.0 }, self.time_constant)
    }

    /// Flow at dp = p_in - p_out, m^3/s (0 when closed: the seat seals).
    pub fn flow(&self, opening: f64, dp: f64, density: f64, nu: f64) -> f64 {
        valve_flow(self.max_area, self.cd_max, self.critical_flow_number, opening, dp, density, nu)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::meta::math::Portable;

    const CV: PilotCheckValve = PilotCheckValve::WHEEL_LOADER;
    const LHV: LoadHoldingValve = LoadHoldingValve::WHEEL_LOADER;
    const RHO: f64 = 870.0;
    const NU: f64 = 46e-6;

    /// Integrates d(opening)/dt = f(opening) from 0 for `t` s with RK4.
    fn integrate(t: f64, f: impl Fn(f64) -> f64) -> f64 {
        let (n, mut y) = (10_000, 0.0);
        let h = t / n as f64;
        for _ in 0..n {
            let k1 = f(y);
            let k2 = f(y + h / 2.0 * k1);
            let k3 = f(y + h / 2.0 * k2);
            let k4 = f(y + h * k3);
            y += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        y
    }

    #[test]
    fn check_valve_is_closed_below_cracking() {
        // No pilot excess (p_x = p1): p_c = p1 - p2. 0.4 bar and exactly 0.5 bar forward: closed;
        // no flow through a closed valve.
        assert_eq!(CV.steady_opening(1.4e5, 1e5, 1.4e5), 0.0);
        assert_eq!(CV.steady_opening(1.5e5, 1e5, 1.5e5), 0.0);
        assert_eq!(CV.flow(0.0, 50e5, 1e5, RHO, NU), 0.0);
        // 0.6 bar: 0.1 bar into the 5 bar range, 2 % open; fully open from 5.5 bar.
        assert!((CV.steady_opening(1.6e5, 1e5, 1.6e5) - 0.02).abs() < 1e-12);
        assert_eq!(CV.steady_opening(7e5, 1e5, 7e5), 1.0);
        // A reverse pressure keeps it shut without a pilot.
        assert_eq!(CV.steady_opening(5e5, 100e5, 5e5), 0.0);
    }

    #[test]
    fn pilot_acts_against_the_inlet_pressure() {
        // Eq. 3.9: what opens the valve is the pilot's excess over the inlet, k_p (p_x - p1), so
        // raising inlet and pilot together changes nothing but the forward difference p1 - p2.
        // 15 bar in the accumulator (p1), 60 bar on the load side (p2): p_c = 3 (p_x - 15) - 45
        // bar cracks at p_x = 15 + 45.5 / 3 = 30.17 bar; a gauge pilot (3 p_x - 45 bar) would
        // have cracked at 15.17 bar, 42 bar of p_c apart (k_p times p1's 14 bar gauge).
        assert_eq!(CV.steady_opening(15e5, 60e5, 30.1e5), 0.0);
        assert!(CV.steady_opening(15e5, 60e5, 30.2e5) > 0.0);
        assert!((CV.control_pressure(15e5, 60e5, 30e5) - (3.0 * 15e5 - 45e5)).abs() < 1e-6);
        for lift in [0.0, 10e5, 50e5] {
            let pc = CV.control_pressure(15e5 + lift, 60e5 + lift, 30e5 + lift);
            assert!((pc - CV.control_pressure(15e5, 60e5, 30e5)).abs() < 1e-6);
        }
    }

    #[test]
    fn pilot_opens_it_against_reverse_pressure() {
        // 100 bar on the load side, 5 bar at the inlet: p_c = 3 (p_x - 5 bar) - 95 bar, so it
        // cracks at p_x = 5 + 95.5 / 3 = 36.83 bar.
        assert_eq!(CV.steady_opening(5e5, 100e5, 36.8e5), 0.0);
        assert!(CV.steady_opening(5e5, 100e5, 36.9e5) > 0.0);
        // 45 bar: p_c = 25 bar, fully open; after 1 s (10 tau) the opening is 1 - exp(-10).
        let x = integrate(1.0, |x| CV.opening_rate(x, 5e5, 100e5, 45e5));
        assert!((x - (1.0 - (-10.0f64).exp_())).abs() < 1e-9);
        // The oil flows back from the load, turbulent at 95 bar:
        // -0.7 * 1e-4 m^2 * sqrt(2 * 95e5 / 870) = -1.0345e-2 m^3/s.
        let q = CV.flow(1.0, 5e5, 100e5, RHO, NU);
        assert!((q + 0.7 * 1e-4 * (2.0 * 95e5 / RHO).sqrt()).abs() < 1e-15);
        assert!((q + 1.0345e-2).abs() < 1e-6);
    }

    #[test]
    fn flow_follows_the_flow_number_transition() {
        // Fully open: d_h = sqrt(4e-4 / pi) = 11.28 mm, lambda_cr = 1000 is reached at
        // p_tr = 870/2 (1000 * 46e-6 / d_h)^2 = 7229 Pa; there C_q is C_q,max.
        let d_h = hydraulic_diameter(1e-4);
        let p_tr = 0.5 * RHO * (1000.0 * NU / d_h).powi(2);
        assert!((p_tr - 7229.2).abs() < 0.1);
        let cq = |dp: f64| CV.flow(1.0, dp, 0.0, RHO, NU) / (1e-4 * (2.0 * dp / RHO).sqrt());
        assert!((cq(p_tr) - 0.7).abs() < 1e-12);
        // Half-way in flow number (dp = p_tr / 4): 0.6875 C_q,max; laminar (q ~ dp) near 0.
        assert!((cq(p_tr / 4.0) - 0.6875 * 0.7).abs() < 1e-12);
        let q = |dp: f64| CV.flow(1.0, dp, 0.0, RHO, NU);
        assert!((q(2.0) / q(1.0) - 2.0).abs() < 1e-3);
        // Half open: half the area, and its smaller bore is laminar up to twice the pressure.
        assert!((CV.flow(0.5, 1e6, 0.0, RHO, NU) / q(1e6) - 0.5).abs() < 1e-12);
        assert!(CV.flow(0.5, p_tr, 0.0, RHO, NU) < 0.5 * q(p_tr));
    }

    #[test]
    fn lag_reaches_63_percent_at_tau() {
        // Opening: 1 - exp(-1) = 0.632 at t = 0.1 s; closing from fully open: exp(-1) left.
        let open = integrate(0.1, |x| LHV.opening_rate(x, true));
        assert!((open - (1.0 - (-1.0f64).exp_())).abs() < 1e-12);
        assert!((open - 0.632).abs() < 1e-3);
        let closing = 1.0 - integrate(0.1, |y| -LHV.opening_rate(1.0 - y, false));
        assert!((closing - (-1.0f64).exp_()).abs() < 1e-12);
        let cv = integrate(0.1, |x| CV.opening_rate(x, 10e5, 1e5, 10e5));
        assert!((cv - (1.0 - (-1.0f64).exp_())).abs() < 1e-12);
    }

    #[test]
    fn load_holding_valve_opening_rule() {
        assert!(!LHV.rule(false, 0.0));
        assert!(!LHV.rule(false, 0.9e-3));
        assert!(!LHV.rule(false, -1e-3)); // "exceeds": 1 mm itself keeps it closed
        assert!(LHV.rule(false, 1.1e-3));
        assert!(LHV.rule(false, -1.1e-3));
        assert!(LHV.rule(true, 0.0));
        // Closed, it seals; open, it passes the orifice flow: 0.7 * 2e-4 * sqrt(2e5 / 870).
        assert_eq!(LHV.flow(0.0, 200e5, RHO, NU), 0.0);
        assert!((LHV.flow(1.0, 1e5, RHO, NU) - 0.7 * 2e-4 * (2e5 / RHO).sqrt()).abs() < 1e-15);
    }
}
