//! Differential cylinder: two chambers whose volumes follow the rod, the pressure force, end
//! stops, the external load as an input and optional friction and leakage terms.

use super::terms::LINEAR;
use super::*;
use crate::physics::cylinder::{DifferentialCylinder, EndStops};

/// Pressure outside the cylinder, on the rod's annulus balance, Pa.
const P_ATM: f64 = 1e5;

fn geometry(p: &[f64]) -> DifferentialCylinder {
    let mut c = DifferentialCylinder::from_diameters(p[0], p[1], p[2], p[3], p[4]);
    // A through-rod on the A side makes a double-rod (balanced) jack.
    c.area_a -= std::f64::consts::PI / 4.0 * p[9] * p[9];
    c
}

fn eval(c: &Ctx, o: &mut Out) {
    let cyl = geometry(c.p);
    let stops = EndStops { stiffness: c.p[7], damping: c.p[8], stroke: c.p[2] };
    let (p_a, p_b, x, v) = (c.port_p[0], c.port_p[1], c.port_x[2], c.port_w[2]);
    let dp = p_a - p_b;
    let at = TermPoint { dp, w: v, mu: c.fluid.viscosity, temperature: c.fluid.temperature };
    let leak = sum_terms(c, o.term_y, LINEAR, TermKind::Leakage, &at);
    let friction = sum_terms(c, o.term_y, LINEAR, TermKind::Friction, &at);
    let f_p = cyl.pressure_force(p_a, p_b, P_ATM);
    let f_end = stops.force(x, v);
    o.flow[0] = -cyl.area_a * v - leak;
    o.flow[1] = cyl.area_b * v + leak;
    o.volume[0] = cyl.volume_a(x);
    o.volume[1] = cyl.volume_b(x);
    o.effort[2] = f_p - friction + f_end - c.u[0];
    o.inertia[2] = c.p[5];
    o.y.copy_from_slice(&[x, v, f_p, friction, f_end, f_p * v]);
    o.power.delivered = c.u[0] * v;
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
        numerical("k_stop", "N/m", 1e8, Bound::Positive, "end-stop stiffness"),
        numerical("d_stop", "N.s/m", 1e5, Bound::NonNegative, "end-stop damping"),
        optional(
            "d_rod_a",
            "m",
            0.0,
            Bound::NonNegative,
            "diameter of a second rod through chamber A (0: single-rod cylinder)",
        ),
    ],
    inputs: &[signal("load_force", "N", "external load on the rod, + opposing extension")],
    outputs: &[
        signal("x", "m", "rod position from the retracted stop"),
        signal("v", "m/s", "rod velocity, + extending"),
        signal("F_pressure", "N", "pressure force on the piston, + extending"),
        signal("F_friction", "N", "friction force of the enabled terms, + opposing extension"),
        signal("F_end", "N", "end-stop force, + extending"),
        signal("P_cylinder", "W", "power of the chamber pressures on the piston, F_pressure v"),
    ],
    terms: LINEAR,
    check,
    eval,
    ..ComponentType::DEFAULT
};

fn lugre(p: &[f64]) -> crate::physics::lugre::LuGre {
    crate::physics::lugre::LuGre { sigma0: p[0], sigma1: p[1], sigma2: p[2], f_c: p[3], f_s: p[4], v_s: p[5] }
}

fn lugre_eval(c: &Ctx, o: &mut Out) {
    let l = lugre(c.p);
    let (z, v) = (c.s[0], c.port_w[0]);
    let f = l.force(z, v);
    o.ds[0] = l.z_rate(z, v);
    o.effort[0] = -f;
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
