//! A servo motor with its own cascade controller, so that an FMU can take a set point instead of
//! a torque: position -> load pressure -> speed -> torque. The chosen `control` says which set
//! point is the input; the loops below it run inside. The rod and chamber ports are sensors.

use super::*;

const CONTROL: &[&str] = &["torque", "speed", "pressure", "position"];

/// The cascade: (p_ref, e_p, w_ref, e_w, t_cmd), each loop's set point the input or the output
/// of the loop around it.
fn cascade(c: &Ctx) -> [f64; 5] {
    let (w, p_l, x) = (c.ports[0].w, c.ports[1].p - c.ports[2].p, c.ports[3].x);
    let mode = c.options[0];
    let [k_x, k_pp, k_ip, k_pw, k_iw] = [c.p[3], c.p[4], c.p[5], c.p[6], c.p[7]];
    let p_ref = if mode == 3 { k_x * (c.u[3] - x) } else { c.u[2] };
    let e_p = p_ref - p_l;
    let w_ref = if mode >= 2 { k_pp * e_p + k_ip * c.s[0] } else { c.u[1] };
    let e_w = w_ref - w;
    let t_cmd = if mode >= 1 { k_pw * e_w + k_iw * c.s[1] } else { c.u[0] };
    [p_ref, e_p, w_ref, e_w, t_cmd]
}

fn eval(c: &Ctx, o: &mut Out) {
    let (w, p_l) = (c.ports[0].w, c.ports[1].p - c.ports[2].p);
    let mode = c.options[0];
    let [j, b, t_max] = [c.p[0], c.p[1], c.p[2]];
    let [p_ref, e_p, w_ref, e_w, t_cmd] = cascade(c);
    let t = t_cmd.clamp(-t_max, t_max);
    o.ds[0] = if mode >= 2 { e_p } else { 0.0 };
    // Conditional integration: the speed integrator holds while the torque saturates outwards.
    o.ds[1] = if mode >= 1 && (t == t_cmd || e_w * t_cmd < 0.0) { e_w } else { 0.0 };
    o.ports[0].effort = t - b * w;
    o.ports[0].inertia = j;
    o.y.copy_from_slice(&[t, w, p_l, w_ref, p_ref, t * w]);
    o.power.supplied = t * w;
}

pub static SERVO_MOTOR: ComponentType = ComponentType {
    name: "servo_motor",
    description: "servo motor with rotor inertia, torque limit and a cascade controller (position -> pressure -> speed -> torque); `control` picks the set point",
    ports: &[
        port("shaft", Domain::Rotational, "motor shaft"),
        port("a", Domain::Hydraulic, "pressure sensor on the A side (load pressure p_a - p_b)"),
        port("b", Domain::Hydraulic, "pressure sensor on the B side"),
        port("rod", Domain::Translational, "position sensor on the rod"),
    ],
    params: &[
        required("J", "kg.m2", Bound::Positive, "rotor inertia"),
        optional("B", "N.m.s/rad", 0.0, Bound::NonNegative, "viscous loss of the rotor"),
        required("T_max", "N.m", Bound::Positive, "torque limit"),
        optional("K_x", "Pa/m", 0.0, Bound::NonNegative, "position loop gain: load pressure set point per position error"),
        optional("K_pp", "rad/(s.Pa)", 0.0, Bound::NonNegative, "pressure loop proportional gain"),
        optional("K_ip", "rad/(s2.Pa)", 0.0, Bound::NonNegative, "pressure loop integral gain"),
        optional("K_pw", "N.m.s/rad", 0.0, Bound::NonNegative, "speed loop proportional gain"),
        optional("K_iw", "N.m/rad", 0.0, Bound::NonNegative, "speed loop integral gain"),
    ],
    options: &[OptionDecl { name: "control", choices: CONTROL, description: "which set point is the input", default: None }],
    inputs: &[
        signal("torque_ref", "N.m", "torque command (control = torque)"),
        signal("speed_ref", "rad/s", "speed set point (control = speed)"),
        signal("pressure_ref", "Pa", "load pressure set point (control = pressure)"),
        signal("x_ref", "m", "rod position set point (control = position)"),
    ],
    outputs: &[
        signal("torque", "N.m", "motor torque after the limit"),
        signal("speed", "rad/s", "shaft speed"),
        signal("p_load", "Pa", "measured load pressure p_a - p_b"),
        signal("speed_set", "rad/s", "speed set point of the speed loop"),
        signal("pressure_set", "Pa", "load pressure set point of the pressure loop"),
        signal("P_shaft", "W", "mechanical power of the motor torque"),
    ],
    states: &[
        (signal("int_pressure", "Pa.s", "integral of the pressure error"), 1e5),
        (signal("int_speed", "rad", "integral of the speed error"), 1.0),
    ],
    has_input: |options, i| i == options[0],
    eval,
    // The torque limit's two ends (where the speed integrator also starts or stops holding);
    // with control = torque the command is the input, whose jumps are events already.
    indicators: 2,
    indicator: |c, z| {
        let (t_max, t_cmd) = (c.p[2], cascade(c)[4]);
        z.copy_from_slice(&[t_max - t_cmd, t_max + t_cmd]);
    },
    ..ComponentType::DEFAULT
};
