//! The wheel-loader EHA's electric drive: a PMSM in dq with its current loops, speed loop and
//! position loop (`crate::physics::pmsm`), the inverter on a DC link, and its losses. Its
//! energy comes from the DC link (`supplied`); what it loses is copper, iron and inverter.

use super::*;
use crate::meta::math::Portable;
use crate::physics::load_holding::LoadHoldingValve;
use crate::physics::pmsm::{self, CurrentLoop, Inverter, IronLoss, Pmsm, PositionLoop, SpeedLoop};

const CONTROL: &[&str] = &["torque", "speed", "position"];

fn parts(p: &[f64]) -> (Pmsm, CurrentLoop, SpeedLoop, Inverter, IronLoss, PositionLoop) {
    let inverter = Inverter { efficiency: p[10], dc_link_voltage: p[9] };
    (
        Pmsm { r_s: p[0], l_d: p[1], l_q: p[1], pole_pairs: p[2], psi: p[3] },
        CurrentLoop { k_p: p[5], k_i: p[6], u_max: inverter.max_voltage() },
        SpeedLoop { k_p: p[7], k_i: p[8], i_max: p[11] },
        inverter,
        IronLoss { k_fe: 4.0, mass: p[12], eps: p[13] },
        PositionLoop { k_p: p[14], k_ff: p[15], w_pf: p[16], k_pf: p[17] },
    )
}

/// The load pressure the loops see, Pa, and the speed set point: the input, or (control =
/// position) the position loop's.
fn speed_set_point(c: &Ctx, position: &PositionLoop) -> (f64, f64) {
    let (d_pump, a_a, a_b) = (c.p[18], c.p[19], c.p[20]);
    let p_load = (c.ports[1].p - 1e5) - (c.ports[2].p - 1e5) * a_b / a_a;
    if c.options[0] != 2 {
        return (p_load, c.u[1]);
    }
    let x = c.ports[3].x;
    let v_cmd = position.output(c.s[5], c.u[2], c.u[3], x, p_load);
    // Eq. 3.19: the pump meters the chamber the load pressurises, A_a while the load pushes
    // the rod in (dp_L > 0), the annulus A_b when it pulls (dp_L <= 0); the accumulator
    // makes up the other side.
    let area = if p_load > 0.0 { a_a } else { a_b };
    // Eq. 3.18: no speed command while the load-holding valves are closed, so the loop does
    // not wind the shaft up against them. Their state follows their own rule.
    let open = LoadHoldingValve::WHEEL_LOADER.rule(c.u[4] > 0.5, c.u[2] - x);
    (p_load, if open { pmsm::motor_speed_for_rod_velocity(v_cmd, d_pump, area) } else { 0.0 })
}

fn eval(c: &Ctx, o: &mut Out) {
    let (m, current, speed, inverter, iron, position) = parts(c.p);
    let w = c.ports[0].w;
    let s = c.s;
    let (i, z) = ([s[0], s[1]], [s[2], s[3]]);
    let mode = c.options[0];
    let (p_load, w_ref) = speed_set_point(c, &position);
    if mode == 2 {
        o.ds[5] = position.rates(s[5], p_load);
    }
    let i_q_ref = if mode == 0 {
        m.q_current_for_torque(c.u[0]).clamp(-speed.i_max, speed.i_max)
    } else {
        o.ds[4] = speed.rates(s[4], w_ref, w);
        speed.output(s[4], w_ref, w)
    };
    let i_ref = [speed.d_current_ref(), i_q_ref];
    let u = current.output(&m, z, i_ref, i, w);
    let dz = current.rates(&m, z, i_ref, i, w);
    let di = m.current_rates(u[0], u[1], i[0], i[1], w);
    o.ds[..4].copy_from_slice(&[di[0], di[1], dz[0], dz[1]]);
    let t_em = m.torque(i[0], i[1]);
    // The iron loss P_Fe(w) taken off the shaft; w / (w^2 + 1) instead of 1 / w keeps it finite
    // (and its slope too) at standstill, where the loss itself vanishes.
    let p_iron = iron.power(m.pole_pairs, w);
    let t_iron = p_iron * w / (w * w + 1.0);
    o.ports[0].effort = t_em - t_iron;
    o.ports[0].inertia = c.p[4];
    let p_el = pmsm::electrical_power(u[0], u[1], i[0], i[1]);
    let p_dc = inverter.dc_power(p_el);
    o.power.supplied = p_dc;
    // The inductances' magnetic energy 3/4 L (i_d^2 + i_q^2) is stored, not lost.
    o.power.storing = 1.5 * m.l_d * (i[0] * di[0] + i[1] * di[1]);
    o.y.copy_from_slice(&[
        t_em,
        w,
        i[0],
        i[1],
        p_el,
        p_dc,
        m.copper_loss(i[0], i[1]),
        t_iron * w,
        inverter.loss(p_el),
        w_ref,
    ]);
}

pub static PMSM_DRIVE: ComponentType = ComponentType {
    name: "pmsm_drive",
    description: "PMSM servo drive in dq with inverter, current, speed and position loops (the wheel-loader EHA's); `control` picks the set point",
    ports: &[
        port("shaft", Domain::Rotational, "motor shaft"),
        port("a", Domain::Hydraulic, "pressure sensor, piston side (load-pressure feedback)"),
        port("b", Domain::Hydraulic, "pressure sensor, rod side"),
        port("rod", Domain::Translational, "position sensor on the rod"),
    ],
    params: &[
        optional("R_s", "Ohm", Pmsm::WHEEL_LOADER.r_s, Bound::Positive, "stator phase resistance"),
        optional("L_s", "H", Pmsm::WHEEL_LOADER.l_d, Bound::Positive, "stator inductance (surface magnets, L_d = L_q)"),
        optional("pole_pairs", "1", Pmsm::WHEEL_LOADER.pole_pairs, Bound::Positive, "pole pairs"),
        optional("psi", "Wb", Pmsm::WHEEL_LOADER.psi, Bound::Positive, "magnet flux linkage (peak)"),
        optional("J", "kg.m2", 0.0035, Bound::Positive, "rotor inertia J_PM"),
        optional("K_pc", "V/A", 3.15, Bound::NonNegative, "current loop proportional gain"),
        optional("K_ic", "V/(A.s)", 106.0, Bound::NonNegative, "current loop integral gain"),
        optional("K_ps", "A.s/rad", 2.28, Bound::NonNegative, "speed loop proportional gain"),
        optional("K_is", "A/rad", 115.0, Bound::NonNegative, "speed loop integral gain"),
        optional("U_dc", "V", 650.0, Bound::Positive, "DC-link voltage"),
        optional("eta_inv", "1", 0.97, Bound::Within(0.5, 1.0), "inverter efficiency, one way motoring, the other regenerating"),
        optional("i_max", "A", 300.0, Bound::Positive, "current limit"),
        optional("m_Fe", "kg", 25.0, Bound::NonNegative, "machine mass in the iron-loss law"),
        optional("eps_Fe", "1", 0.5, Bound::Within(0.0, 1.0), "iron fraction of that mass"),
        optional("K_p", "1/s", 2.0, Bound::NonNegative, "position loop gain"),
        optional("K_ff", "1", 1.0, Bound::NonNegative, "velocity feedforward gain"),
        optional("w_pf", "rad/s", 6.6, Bound::Positive, "corner of the high-pass load-pressure feedback"),
        optional("K_pf", "m/(s.Pa)", 1.5e-9, Bound::NonNegative, "load-pressure feedback gain (1.5e-4 m/(s bar))"),
        optional("D_pump", "m3/rev", 50.7e-6, Bound::Positive, "pump displacement (rod velocity to motor speed)"),
        optional("A_a", "m2", 100.5e-4, Bound::Positive, "piston area (rod velocity to motor speed, load pressure)"),
        optional("A_b", "m2", 68.7e-4, Bound::Positive, "annulus area (load pressure)"),
        optional("p_load0", "Pa", 0.0, Bound::Any, "initial state of the pressure filter: the load pressure at the start"),
        optional("T0", "N.m", 0.0, Bound::Any, "torque the loops hold at the start (their integrators preset to it)"),
    ],
    options: &[OptionDecl { name: "control", choices: CONTROL, description: "which set point is the input", default: None }],
    inputs: &[
        signal("torque_ref", "N.m", "torque command (control = torque)"),
        signal("speed_ref", "rad/s", "speed set point (control = speed)"),
        signal("x_ref", "m", "rod position set point (control = position)"),
        signal("v_ref", "m/s", "rod velocity feedforward (control = position)"),
        signal(
            "lhv_command",
            "1",
            "the open command (> 0.5) the load-holding valves get (control = position): while they are closed by their rule the speed set point is 0",
        ),
    ],
    outputs: &[
        signal("torque", "N.m", "electromagnetic torque"),
        signal("speed", "rad/s", "shaft speed"),
        signal("i_d", "A", "d-axis current"),
        signal("i_q", "A", "q-axis current"),
        signal("P_el", "W", "electrical power at the machine terminals"),
        signal("P_dc", "W", "power drawn from the DC link (negative: regenerating)"),
        signal("P_copper", "W", "copper loss 3/2 R_s (i_d^2 + i_q^2)"),
        signal("P_iron", "W", "iron loss K_Fe m eps |p w|^1.5 / (1000 pi^1.5)"),
        signal("P_inverter", "W", "inverter loss"),
        signal("speed_set", "rad/s", "speed set point of the speed loop"),
    ],
    states: &[
        (signal("i_d", "A", "d-axis current"), 10.0),
        (signal("i_q", "A", "q-axis current"), 10.0),
        (signal("z_d", "A.s", "current loop integral, d"), 0.1),
        (signal("z_q", "A.s", "current loop integral, q"), 0.1),
        (signal("z_w", "rad", "speed loop integral"), 1.0),
        (signal("p_f", "Pa", "low-passed load pressure"), 1e6),
    ],
    has_input: |options, i| match options[0] {
        0 => i == 0,
        1 => i == 1,
        _ => i >= 2,
    },
    // Start in equilibrium with T0 at standstill: i_q = T0 / K_t, the current integrator holding
    // u_q = R_s i_q, the speed integrator holding i_q.
    initial: |c, s| {
        let p = c.p;
        let (m, current, speed, ..) = parts(p);
        let i_q = m.q_current_for_torque(p[22]);
        s.copy_from_slice(&[0.0, i_q, 0.0, m.r_s * i_q / current.k_i, i_q / speed.k_i, p[21]]);
    },
    eval,
    indicators: 7,
    indicator: pmsm_indicators,
    ..ComponentType::DEFAULT
};

/// The switches of the drive's laws (each 1 where its law has no such switch in the chosen
/// control): the speed loop's current limit (both signs), the voltage limit, (control =
/// position) the sign of the load pressure, which picks the metered area, and the load-holding
/// rule's 1 mm error, which zeroes the speed set point, and the current loops' conditional
/// integration while the voltage saturates (d and q).
fn pmsm_indicators(c: &Ctx, out: &mut [f64]) {
    let (m, current, speed, _, _, position) = parts(c.p);
    let (w, s, mode) = (c.ports[0].w, c.s, c.options[0]);
    let (p_load, w_ref) = speed_set_point(c, &position);
    let (i_q_ref, i_unlimited) = if mode == 0 {
        (m.q_current_for_torque(c.u[0]).clamp(-speed.i_max, speed.i_max), None)
    } else {
        (speed.output(s[4], w_ref, w), Some(speed.unlimited(s[4], w_ref, w)))
    };
    let i_ref = [speed.d_current_ref(), i_q_ref];
    let u = current.unlimited(&m, [s[2], s[3]], i_ref, [s[0], s[1]], w);
    let error = LoadHoldingValve::WHEEL_LOADER.error_threshold;
    // While the voltage saturates, each current integrator holds when its error pushes its own
    // voltage further out (`CurrentLoop::rates`): the sign of e_k u_k switches it.
    let saturated = u[0].hypot_(u[1]) > current.u_max;
    let windup = |k: usize| if saturated { (i_ref[k] - s[k]) * u[k] } else { 1.0 };
    out.copy_from_slice(&[
        i_unlimited.map_or(1.0, |i| speed.i_max - i),
        i_unlimited.map_or(1.0, |i| speed.i_max + i),
        current.u_max - u[0].hypot_(u[1]),
        if mode == 2 { p_load } else { 1.0 },
        if mode == 2 { (c.u[2] - c.ports[3].x).abs() - error } else { 1.0 },
        windup(0),
        windup(1),
    ]);
}
