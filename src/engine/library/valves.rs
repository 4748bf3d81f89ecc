//! Boundaries, volumes and valves: one- and two-port hydraulic elements without states.

use super::*;
use crate::physics::orifice::{hydraulic_diameter, Orifice};
use crate::physics::valves::{CheckValve, ReliefValve};

/// A valve's seat: leaks across it (the effects at `Site::ValveLeak`), a to b, added to its flow.
pub(super) fn seat_leak(c: &Ctx, o: &mut Out) -> f64 {
    if c.active.is_empty() {
        return 0.0;
    }
    sum_terms(c, o, &across_ports(c))[Site::ValveLeak as usize]
}

pub(super) const SEAT: &[Site] = &[Site::ValveLeak];

/// Makes its node a pressure boundary; handled by the network, it computes nothing itself.
pub static TANK: ComponentType = ComponentType {
    name: "tank",
    description: "reservoir at a fixed absolute pressure: its node is a boundary, not a state",
    ports: &[port("a", Domain::Hydraulic, "the reservoir's port")],
    params: &[optional("p", "Pa", 1e5, Bound::Positive, "absolute pressure of the reservoir")],
    role: Role::Tank,
    ..ComponentType::DEFAULT
};

pub static VOLUME: ComponentType = ComponentType {
    name: "volume",
    description: "a fixed oil volume (fittings, manifold, rigid pipe) at its node",
    ports: &[port("a", Domain::Hydraulic, "the volume's port")],
    params: &[required("V", "m3", Bound::Positive, "oil volume")],
    eval: |c, o| o.ports[0].volume = c.p[0],
    ..ComponentType::DEFAULT
};

fn check_valve(c: &Ctx, o: &mut Out) {
    let q = CheckValve { cracking_pressure: c.p[0], gain: c.p[1] }.flow(c.ports[0].p, c.ports[1].p)
        + seat_leak(c, o);
    through(o, q);
    o.y[0] = q;
}

pub static CHECK_VALVE: ComponentType = ComponentType {
    name: "check_valve",
    description: "check valve from a to b, opening linearly above its cracking pressure",
    ports: &[port("a", Domain::Hydraulic, "inlet"), port("b", Domain::Hydraulic, "outlet")],
    params: &[
        required("p_crack", "Pa", Bound::NonNegative, "cracking pressure difference"),
        optional("gain", "m3/(s.Pa)", 2e-9, Bound::Positive, "flow gain above cracking"),
    ],
    outputs: &[signal("q", "m3/s", "flow from a to b")],
    sites: SEAT,
    eval: check_valve,
    // The flow's kink where the valve cracks.
    indicators: 1,
    indicator: |c, z| z[0] = c.ports[0].p - c.ports[1].p - c.p[0],
    ..ComponentType::DEFAULT
};

fn relief_valve(c: &Ctx, o: &mut Out) {
    let q = ReliefValve { setting: c.p[0], gain: c.p[1] }.flow(c.ports[0].p, c.ports[1].p) + seat_leak(c, o);
    through(o, q);
    o.y[0] = q;
}

pub static RELIEF_VALVE: ComponentType = ComponentType {
    name: "relief_valve",
    description: "pressure relief valve from a to b, opening linearly when p_a - p_b exceeds its setting",
    ports: &[port("a", Domain::Hydraulic, "protected side"), port("b", Domain::Hydraulic, "return side")],
    params: &[
        required("p_set", "Pa", Bound::Positive, "setting (pressure difference)"),
        optional("gain", "m3/(s.Pa)", 2e-9, Bound::Positive, "flow gain above the setting"),
    ],
    outputs: &[signal("q", "m3/s", "flow from a to b")],
    sites: SEAT,
    eval: relief_valve,
    // The flow's kink where the valve opens.
    indicators: 1,
    indicator: |c, z| z[0] = c.ports[0].p - c.ports[1].p - c.p[0],
    ..ComponentType::DEFAULT
};

fn orifice(c: &Ctx, o: &mut Out) {
    let f = &c.fluid;
    let or = Orifice::from_flow_number(
        c.p[1],
        c.p[0],
        f.density,
        f.kinematic_viscosity,
        hydraulic_diameter(c.p[0]),
        c.p[2],
    );
    let q = or.flow(c.ports[0].p - c.ports[1].p);
    through(o, q);
    o.y[0] = q;
}

pub static ORIFICE: ComponentType = ComponentType {
    name: "orifice",
    description: "sharp-edged orifice with the Ellman-Piche two-regime (laminar-turbulent) flow law",
    ports: &[port("a", Domain::Hydraulic, "side a"), port("b", Domain::Hydraulic, "side b")],
    params: &[
        required("area", "m2", Bound::Positive, "opening area"),
        optional("C_d", "1", 0.7, Bound::Positive, "turbulent discharge coefficient"),
        optional("lambda_cr", "1", 1000.0, Bound::Positive, "critical flow number of the transition"),
    ],
    outputs: &[signal("q", "m3/s", "flow from a to b")],
    eval: orifice,
    ..ComponentType::DEFAULT
};

fn on_off_valve(c: &Ctx, o: &mut Out) {
    let opening = c.s[0].clamp(0.0, 1.0);
    let q = c.p[0] * opening * (c.ports[0].p - c.ports[1].p) + seat_leak(c, o);
    through(o, q);
    o.ds[0] = (c.u[0].clamp(0.0, 1.0) - c.s[0]) / c.p[1];
    o.y.copy_from_slice(&[q, opening]);
}

pub static ON_OFF_VALVE: ComponentType = ComponentType {
    name: "on_off_valve",
    description: "2/2 on-off (shut-off) valve: laminar conductance times an opening that follows the command with a first-order lag",
    ports: &[port("a", Domain::Hydraulic, "side a"), port("b", Domain::Hydraulic, "side b")],
    params: &[
        required("gain", "m3/(s.Pa)", Bound::Positive, "conductance when fully open"),
        optional("tau", "s", 0.01, Bound::Positive, "time constant of the opening"),
        optional("open0", "1", 1.0, Bound::Within(0.0, 1.0), "initial opening"),
    ],
    inputs: &[signal("command", "1", "opening command, 0 closed .. 1 open")],
    outputs: &[signal("q", "m3/s", "flow from a to b"), signal("opening", "1", "opening, 0 .. 1")],
    states: &[(signal("opening_state", "1", "opening"), 1.0)],
    sites: SEAT,
    initial: |c, s| s[0] = c.p[2],
    eval: on_off_valve,
    // The flow's kinks where the opening's clamp to [0, 1] bites.
    indicators: 2,
    indicator: opening_indicators,
    ..ComponentType::DEFAULT
};

/// The clamp of a lagged opening (the component's first state) to [0, 1]: zero at either end.
pub(super) fn opening_indicators(c: &Ctx, z: &mut [f64]) {
    z.copy_from_slice(&[c.s[0], 1.0 - c.s[0]]);
}

fn laminar_leak(c: &Ctx, o: &mut Out) {
    let q = c.p[0] * (c.ports[0].p - c.ports[1].p);
    through(o, q);
    o.y[0] = q;
}

pub static LAMINAR_LEAK: ComponentType = ComponentType {
    name: "laminar_leak",
    description: "laminar leakage path K (p_a - p_b), e.g. a pump's or motor's case drain, a seal",
    ports: &[port("a", Domain::Hydraulic, "side a"), port("b", Domain::Hydraulic, "side b (the drain)")],
    params: &[required("K", "m3/(s.Pa)", Bound::NonNegative, "leakage coefficient")],
    outputs: &[signal("q", "m3/s", "flow from a to b")],
    eval: laminar_leak,
    ..ComponentType::DEFAULT
};
