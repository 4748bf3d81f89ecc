//! The wheel-loader EHA's valves: pilot-operated check valves and the normally-closed on/off
//! load-holding valves (`crate::physics::load_holding`), each with its lagged opening.

use super::*;
use crate::physics::load_holding::{LoadHoldingValve, PilotCheckValve};

fn pocv(p: &[f64]) -> PilotCheckValve {
    PilotCheckValve { max_area: p[0], ..PilotCheckValve::WHEEL_LOADER }
}

fn pilot_check(c: &Ctx, o: &mut Out) {
    let v = pocv(c.p);
    let opening = c.s[0].clamp(0.0, 1.0);
    let q = v.flow(opening, c.ports[0].p, c.ports[1].p, c.fluid.density, c.fluid.kinematic_viscosity)
        + valves::seat_leak(c, o);
    through(o, q);
    // Eq. 3.9: the pilot acts against the inlet pressure, all absolute.
    o.ds[0] = v.opening_rate(c.s[0], c.ports[0].p, c.ports[1].p, c.ports[2].p);
    o.y.copy_from_slice(&[q, opening]);
}

pub static PILOT_CHECK_VALVE: ComponentType = ComponentType {
    name: "pilot_check_valve",
    description: "pilot-operated check valve a -> b: opens at k_p (p_pilot - p_a) + (p_a - p_b) > 0.5 bar, pilot ratio 3, C_q,max 0.7 at flow number 1000, 0.1 s lag",
    ports: &[
        port("a", Domain::Hydraulic, "inlet"),
        port("b", Domain::Hydraulic, "outlet"),
        port("pilot", Domain::Hydraulic, "pilot pressure"),
    ],
    params: &[optional("area", "m2", 1e-4, Bound::Positive, "fully open area")],
    outputs: &[signal("q", "m3/s", "flow from a to b"), signal("opening", "1", "opening, 0 .. 1")],
    states: &[(signal("opening", "1", "opening"), 1.0)],
    sites: valves::SEAT,
    eval: pilot_check,
    // The opening's clamp to [0, 1], and the ends of the steady opening's linear range (the
    // control pressure at cracking and at full opening).
    indicators: 4,
    indicator: |c, z| {
        let v = pocv(c.p);
        let excess = v.control_pressure(c.ports[0].p, c.ports[1].p, c.ports[2].p) - v.cracking_pressure;
        valves::opening_indicators(c, &mut z[..2]);
        z[2..].copy_from_slice(&[excess, v.regulation_range - excess]);
    },
    ..ComponentType::DEFAULT
};

fn lhv(c: &Ctx, o: &mut Out) {
    let v = LoadHoldingValve { max_area: c.p[0], ..LoadHoldingValve::WHEEL_LOADER };
    let opening = c.s[0].clamp(0.0, 1.0);
    let error = if c.options[0] == 1 { c.u[1] - c.ports[2].x } else { 0.0 };
    let open = v.rule(c.u[0] > 0.5, error);
    let q = v.flow(opening, c.ports[0].p - c.ports[1].p, c.fluid.density, c.fluid.kinematic_viscosity)
        + valves::seat_leak(c, o);
    through(o, q);
    o.ds[0] = v.opening_rate(c.s[0], open);
    o.y.copy_from_slice(&[q, opening, c.ports[0].p - c.ports[1].p]);
}

pub static LOAD_HOLDING_VALVE: ComponentType = ComponentType {
    name: "load_holding_valve",
    description: "normally-closed on/off load-holding valve with a 0.1 s lag; opens when commanded, or (rule = command_or_error) when the position error exceeds 1 mm",
    ports: &[
        port("a", Domain::Hydraulic, "cylinder side"),
        port("b", Domain::Hydraulic, "pump side"),
        port("rod", Domain::Translational, "position sensor (for the error rule)"),
    ],
    params: &[optional("area", "m2", 2e-4, Bound::Positive, "fully open area")],
    options: &[OptionDecl {
        name: "rule",
        choices: &["command", "command_or_error"],
        description: "what opens the valve",
        default: Some(0),
    }],
    inputs: &[
        signal("command", "1", "open command (> 0.5: open)"),
        signal("x_ref", "m", "position set point (rule = command_or_error)"),
    ],
    outputs: &[
        signal("q", "m3/s", "flow from a to b"),
        signal("opening", "1", "opening, 0 .. 1"),
        signal("dp", "Pa", "pressure difference a - b it holds"),
    ],
    states: &[(signal("opening", "1", "opening"), 1.0)],
    has_input: |options, i| i == 0 || options[0] == 1,
    sites: valves::SEAT,
    eval: lhv,
    // The opening's clamp to [0, 1]; with rule = command_or_error, the 1 mm error that opens
    // the valve (the opening's rate jumps there; 1 without that rule).
    indicators: 3,
    indicator: |c, z| {
        valves::opening_indicators(c, &mut z[..2]);
        let threshold = LoadHoldingValve::WHEEL_LOADER.error_threshold;
        z[2] = if c.options[0] == 1 { (c.u[1] - c.ports[2].x).abs() - threshold } else { 1.0 };
    },
    ..ComponentType::DEFAULT
};
