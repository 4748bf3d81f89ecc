//! Fixed- and variable-displacement pumps and motors, 4-quadrant: one law for all of them. Flow
//! goes from a to b at positive speed; the unit takes the torque D (p_b - p_a) plus its friction
//! terms from the shaft, so as a motor (p_a > p_b) that torque is negative: it drives.

use super::*;
use std::f64::consts::PI;

const PORTS: &[PortDecl] = &[
    port("a", Domain::Hydraulic, "suction side (the inlet of a motor turning forwards: its high side)"),
    port("b", Domain::Hydraulic, "delivery side"),
    port("shaft", Domain::Rotational, "the shaft"),
];

const PARAMS: &[ParamDecl] =
    &[required("D", "m3/rev", Bound::Positive, "geometric displacement per revolution")];

const OUTPUTS: &[SignalDecl] = &[
    signal("q", "m3/s", "net flow from a to b (geometric flow minus leakage)"),
    signal("q_leak", "m3/s", "total leakage from b back to a"),
    signal("torque", "N.m", "torque the unit takes from its shaft (negative when it drives the shaft)"),
    signal("speed", "rad/s", "shaft speed"),
    signal("P_hyd", "W", "hydraulic power q (p_b - p_a) delivered"),
    signal("P_shaft", "W", "mechanical power torque * speed taken from the shaft"),
    signal("P_leak", "W", "power lost to leakage, q_leak (p_b - p_a)"),
    signal("P_friction", "W", "power lost to the friction torques, their sum times the speed"),
    signal("dp", "Pa", "pressure rise p_b - p_a across the unit (its load)"),
];

/// Where effects act on a pump or motor: its leakage, its pressure-dependent friction and the
/// friction of its rotating group.
const SITES: &[Site] = &[Site::UnitLeak, Site::UnitFriction, Site::Rotary];

fn eval(c: &Ctx, o: &mut Out) {
    let fraction = if c.u.is_empty() { 1.0 } else { c.u[0].clamp(-1.0, 1.0) };
    let d = fraction * c.p[0] / (2.0 * PI);
    let (p_a, p_b, w) = (c.ports[0].p, c.ports[1].p, c.ports[2].w);
    let dp = p_b - p_a;
    let at = Point { dp, w, p_a, p_b, d: d.abs(), mu: c.fluid.viscosity, temperature: c.fluid.temperature };
    let s = sum_terms(c, o, &at);
    let leak = s[Site::UnitLeak as usize];
    let friction = s[Site::UnitFriction as usize] + s[Site::Rotary as usize];
    let q = d * w - leak;
    let torque = d * dp + friction;
    through(o, q);
    o.ports[2].effort = -torque;
    o.y.copy_from_slice(&[q, leak, torque, w, q * dp, torque * w, leak * dp, friction * w, dp]);
}

pub static PUMP: ComponentType = ComponentType {
    name: "pump",
    description:
        "fixed-displacement pump (gear, vane or piston), 4-quadrant, with optional leakage and friction terms",
    ports: PORTS,
    params: PARAMS,
    outputs: OUTPUTS,
    sites: SITES,
    eval,
    ..ComponentType::DEFAULT
};

pub static MOTOR: ComponentType = ComponentType {
    name: "motor",
    description: "fixed-displacement hydraulic motor (the pump law read the other way: inlet a, outlet b), with optional leakage and friction terms",
    ..PUMP
};

pub static VARIABLE_PUMP: ComponentType = ComponentType {
    name: "variable_pump",
    description: "variable-displacement pump: D = fraction * D_max, fraction in [-1, 1] (over centre reverses the flow)",
    inputs: &[signal("fraction", "1", "displacement fraction of D_max, clamped to [-1, 1]")],
    ..PUMP
};
