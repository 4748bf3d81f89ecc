//! Differential cylinder: two chambers whose volumes follow the rod, the pressure force, end
//! stops, the external load as an input and the effects of the library that act on a piston,
//! a rod seal and a rod. End stops may also be a part of their own (`end_stops`), so that their
//! loss is apart from the cylinder's.

use super::*;
use crate::physics::cylinder::{DifferentialCylinder, EndStops};
use crate::physics::effects::P_ATM;

fn geometry(p: &[f64]) -> DifferentialCylinder {
    let mut c = DifferentialCylinder::from_diameters(p[0], p[1], p[2], p[3], p[4]);
    // A through-rod on the A side makes a double-rod (balanced) jack.
    c.area_a -= std::f64::consts::PI / 4.0 * p[9] * p[9];
    c
}

const SITES: &[Site] = &[Site::PistonLeak, Site::RodSealLeak, Site::Rod];

fn eval(c: &Ctx, o: &mut Out) {
    let cyl = geometry(c.p);
    let stops = EndStops { stiffness: c.p[7], damping: c.p[8], stroke: c.p[2] };
    let (p_a, p_b, x, v) = (c.ports[0].p, c.ports[1].p, c.ports[2].x, c.ports[2].w);
    let at = Point {
        dp: p_a - p_b,
        w: v,
        p_a,
        p_b,
        d: 0.0,
        mu: c.fluid.viscosity,
        temperature: c.fluid.temperature,
    };
    let s = sum_terms(c, o, &at);
    let (leak, lost, friction) =
        (s[Site::PistonLeak as usize], s[Site::RodSealLeak as usize], s[Site::Rod as usize]);
    let f_p = cyl.pressure_force(p_a, p_b, P_ATM);
    let f_end = stops.force(x, v);
    o.ports[0].flow = -cyl.area_a * v - leak;
    o.ports[1].flow = cyl.area_b * v + leak - lost;
    o.ports[0].volume = cyl.volume_a(x);
    o.ports[1].volume = cyl.volume_b(x);
    o.ports[2].effort = f_p - friction + f_end - c.u[0];
    o.ports[2].inertia = c.p[5];
    o.y.copy_from_slice(&[x, v, f_p, friction, f_end, f_p * v]);
    o.power.delivered = c.u[0] * v;
    // The stops' springs store what they take; only their damping is lost.
    o.power.storing = -stops.spring_force(x) * v;
}

fn check(p: &[f64], _: &[usize]) -> Result<(), String> {
    if p[1] >= p[0] {
        return Err(format!("d_rod = {} m must be smaller than d_piston = {} m", p[1], p[0]));
    }
    if p[9] >= p[0] {
        return Err(format!("d_rod_a = {} m must be smaller than d_piston = {} m", p[9], p[0]));
    }
    if !(0.0..=p[2]).contains(&p[6]) {
        return Err(format!("x0 = {} m must lie within the stroke [0, {}] m", p[6], p[2]));
    }
    Ok(())
}

/// With `start = "at_rest"`, chamber a starts at the pressure that holds the rod at rest against
/// chamber b and the load: p_a A_a = p_b A_b + p_atm (A_a - A_b) + F_load (no friction at rest,
/// no stop within the stroke).
fn settle(c: &Ctx) -> Option<(usize, f64)> {
    (c.options[0] == 1).then(|| {
        let cyl = geometry(c.p);
        (0, (c.ports[1].p * cyl.area_b + P_ATM * (cyl.area_a - cyl.area_b) + c.u[0]) / cyl.area_a)
    })
}

pub static CYLINDER: ComponentType = ComponentType {
    name: "cylinder",
    description:
        "differential (or, with d_rod_a, double-rod) cylinder with end stops; the load force is an input",
    ports: &[
        port("a", Domain::Hydraulic, "piston-side chamber"),
        port("b", Domain::Hydraulic, "rod-side chamber"),
        port("rod", Domain::Translational, "the rod (+ extending)"),
    ],
    params: &[
        required("d_piston", "m", Bound::Positive, "piston diameter"),
        required("d_rod", "m", Bound::Positive, "rod diameter"),
        required("stroke", "m", Bound::Positive, "stroke"),
        optional("V_a0", "m3", 5e-5, Bound::Positive, "dead volume of chamber A at x = 0 (with its hose)"),
        optional(
            "V_b0",
            "m3",
            5e-5,
            Bound::Positive,
            "dead volume of chamber B at x = stroke (with its hose)",
        ),
        required("mass", "kg", Bound::Positive, "moving mass of piston, rod and the load carried by it"),
        optional("x0", "m", 0.0, Bound::NonNegative, "initial rod position"),
        numerical("k_stop", "N/m", 1e8, Bound::NonNegative, "end-stop stiffness (0: no stops, or an end_stops part)"),
        numerical("d_stop", "N.s/m", 1e5, Bound::NonNegative, "end-stop damping"),
        optional(
            "d_rod_a",
            "m",
            0.0,
            Bound::NonNegative,
            "diameter of a second rod through chamber A (0: single-rod cylinder)",
        ),
    ],
    options: &[OptionDecl {
        name: "start",
        choices: &["given", "at_rest"],
        description: "the initial pressure of chamber a: the node's p0, or the one that holds the rod at rest against chamber b and the load",
        default: Some(0),
    }],
    inputs: &[signal("load_force", "N", "external load on the rod, + opposing extension")],
    outputs: &[
        signal("x", "m", "rod position from the retracted stop"),
        signal("v", "m/s", "rod velocity, + extending"),
        signal("F_pressure", "N", "pressure force on the piston, + extending"),
        signal("F_friction", "N", "friction force of the enabled terms, + opposing extension"),
        signal("F_end", "N", "end-stop force, + extending"),
        signal("P_cylinder", "W", "power of the chamber pressures on the piston, F_pressure v"),
    ],
    sites: SITES,
    check,
    settle,
    eval,
    // The stops' contact (the damping makes the force jump there).
    indicators: 2,
    indicator: |c, z| z.copy_from_slice(&[c.ports[2].x, c.p[2] - c.ports[2].x]),
    ..ComponentType::DEFAULT
};

fn end_stops(c: &Ctx, o: &mut Out) {
    let stops = EndStops { stiffness: c.p[1], damping: c.p[2], stroke: c.p[0] };
    let (x, v) = (c.ports[0].x, c.ports[0].w);
    let f = stops.force(x, v);
    o.ports[0].effort = f;
    o.y.copy_from_slice(&[f, stops.damping_power(x, v)]);
    o.power.storing = -stops.spring_force(x) * v;
}

/// The stops at both ends of a stroke as a part of their own: a stiff spring and a damper outside
/// [0, stroke]. Their damping heats the stops, not the oil.
pub static END_STOPS: ComponentType = ComponentType {
    name: "end_stops",
    description:
        "end stops of a rod: spring and damper outside [0, stroke]; their loss heats the stops, not the oil",
    ports: &[port("rod", Domain::Translational, "the rod (+ extending)")],
    params: &[
        required("stroke", "m", Bound::Positive, "stroke: the stops are at 0 and here"),
        optional("k", "N/m", 1e8, Bound::Positive, "end-stop stiffness"),
        optional("b", "N.s/m", 2e4, Bound::NonNegative, "end-stop damping"),
    ],
    outputs: &[
        signal("F", "N", "end-stop force on the rod, + extending"),
        signal("P_damping", "W", "power the damping dissipates"),
    ],
    heats_oil: false,
    eval: end_stops,
    // Contact with either stop (the damping makes the force jump there).
    indicators: 2,
    indicator: |c, z| z.copy_from_slice(&[c.ports[0].x, c.p[0] - c.ports[0].x]),
    ..ComponentType::DEFAULT
};

fn lugre(p: &[f64]) -> crate::physics::lugre::LuGre {
    crate::physics::lugre::LuGre { sigma0: p[0], sigma1: p[1], sigma2: p[2], f_c: p[3], f_s: p[4], v_s: p[5] }
}

fn lugre_eval(c: &Ctx, o: &mut Out) {
    let l = lugre(c.p);
    let (z, v) = (c.s[0], c.ports[0].w);
    let f = l.force(z, v);
    o.ds[0] = l.z_rate(z, v);
    o.ports[0].effort = -f;
    o.y[0] = f;
}

fn lugre_check(p: &[f64], _: &[usize]) -> Result<(), String> {
    if p[4] < p[3] {
        return Err(format!("F_s = {} N must not be below F_c = {} N", p[4], p[3]));
    }
    Ok(())
}

pub static LUGRE_FRICTION: ComponentType = ComponentType {
    name: "lugre_friction",
    description: "LuGre friction on a rod (bristle model: presliding, Stribeck curve, frictional lag)",
    ports: &[port("rod", Domain::Translational, "the sliding rod")],
    params: &[
        required("sigma0", "N/m", Bound::Positive, "bristle stiffness"),
        required("sigma1", "N.s/m", Bound::NonNegative, "bristle damping"),
        required("sigma2", "N.s/m", Bound::NonNegative, "viscous friction"),
        required("F_c", "N", Bound::Positive, "Coulomb force"),
        required("F_s", "N", Bound::Positive, "static (breakaway) force"),
        required("v_s", "m/s", Bound::Positive, "Stribeck velocity"),
    ],
    outputs: &[signal("F", "N", "friction force, + opposing extension")],
    states: &[(signal("z", "m", "mean bristle deflection"), 1e-5)],
    check: lugre_check,
    eval: lugre_eval,
    ..ComponentType::DEFAULT
};
