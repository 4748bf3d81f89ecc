//! Loss terms of rotary machines and cylinders: each is a law with its own parameters, switched
//! on or off in the FMU, whose output is its own flow, torque or force. A description lists the
//! terms a component has; those it lists but switches off are what `eha diagnose` may propose.

use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::friction::smooth_sign;
use crate::physics::pump_losses::{self, LeakageRegression};

/// Where a term acts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TermKind {
    /// A flow from the high-pressure port to the low one, m^3/s.
    Leakage,
    /// A torque or force opposing the motion.
    Friction,
}

/// The operating point a term sees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TermPoint {
    /// Pressure difference that drives leakage, Pa (+ drives flow in the term's + direction).
    pub dp: f64,
    /// Speed (rad/s or m/s).
    pub w: f64,
    /// Dynamic viscosity, Pa s.
    pub mu: f64,
    /// Absolute temperature, K.
    pub temperature: f64,
}

pub struct TermDecl {
    pub name: &'static str,
    pub description: &'static str,
    pub kind: TermKind,
    pub params: &'static [ParamSpec],
    pub unit: &'static str,
    pub law: fn(&[f64], &TermPoint) -> f64,
}

const fn magnitude(name: &'static str, unit: &'static str, description: &'static str) -> ParamSpec {
    ParamSpec { name, unit, default: 0.0, bound: Bound::NonNegative, description, fit: Fit::Magnitude }
}

const fn shape(name: &'static str, unit: &'static str, default: f64, description: &'static str) -> ParamSpec {
    ParamSpec { name, unit, default, bound: Bound::Positive, description, fit: Fit::Shape }
}

const fn smoothing(
    name: &'static str,
    unit: &'static str,
    default: f64,
    description: &'static str,
) -> ParamSpec {
    ParamSpec { name, unit, default, bound: Bound::Positive, description, fit: Fit::Fixed }
}

const fn any(name: &'static str, unit: &'static str, description: &'static str) -> ParamSpec {
    ParamSpec { name, unit, default: 0.0, bound: Bound::Any, description, fit: Fit::Shape }
}

fn laminar(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * at.dp
}

fn turbulent(p: &[f64], at: &TermPoint) -> f64 {
    // sqrt(|dp|) blended into a line below dp_s, where its slope would be infinite.
    p[0] * smooth_sign(at.dp, p[1]) * at.dp.abs().sqrt()
}

fn laminar_mu(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * at.dp / at.mu
}

fn speed_dependent(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * at.w.abs() * at.dp
}

fn regression(p: &[f64], at: &TermPoint) -> f64 {
    let r = LeakageRegression { alpha0: p[0], beta1: p[1], beta2: p[2], beta3: p[3] };
    r.flow(at.dp, at.temperature, p[4])
}

fn viscous(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * at.w
}

fn viscous_mu(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * at.mu * at.w
}

fn coulomb(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * smooth_sign(at.w, p[1])
}

fn stribeck(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * (-(at.w / p[1]).powi(2)).exp() * smooth_sign(at.w, p[2])
}

fn pressure_friction(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * at.dp.abs() * smooth_sign(at.w, p[1])
}

fn hydrodynamic(p: &[f64], at: &TermPoint) -> f64 {
    p[0] * at.w * at.w.abs()
}

// The vane-pump EHA's laws (issue 13) that no other term gives.

fn motoring_bypass(p: &[f64], at: &TermPoint) -> f64 {
    pump_losses::leak_motoring(p[0], at.dp, at.w, p[1])
}

/// The terms of pumps and motors (torques in N m, speeds in rad/s).
pub const ROTARY: &[TermDecl] = &[
    TermDecl {
        name: "leak_laminar",
        description: "laminar leakage K dp across the unit",
        kind: TermKind::Leakage,
        params: &[magnitude("K", "m3/(s.Pa)", "laminar leakage coefficient")],
        unit: "m3/s",
        law: laminar,
    },
    TermDecl {
        name: "leak_laminar_mu",
        description: "laminar leakage K_mu dp / mu, growing as the oil thins with temperature",
        kind: TermKind::Leakage,
        params: &[magnitude("K_mu", "m3", "leakage coefficient times the dynamic viscosity")],
        unit: "m3/s",
        law: laminar_mu,
    },
    TermDecl {
        name: "leak_turbulent",
        description: "turbulent leakage K_t sign(dp) sqrt(|dp|) across the unit",
        kind: TermKind::Leakage,
        params: &[
            magnitude("K_t", "m3/(s.Pa0.5)", "turbulent leakage coefficient"),
            smoothing("dp_s", "Pa", 1e4, "pressure below which the square root becomes linear"),
        ],
        unit: "m3/s",
        law: turbulent,
    },
    TermDecl {
        name: "leak_speed",
        description: "speed-dependent leakage C |w| dp across the unit",
        kind: TermKind::Leakage,
        params: &[magnitude("C", "m3/(Pa.rad)", "leakage per pressure and shaft speed")],
        unit: "m3/s",
        law: speed_dependent,
    },
    TermDecl {
        name: "leak_regression",
        description: "the thesis's regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one",
        kind: TermKind::Leakage,
        params: &[
            any("alpha0", "m3/s", "intercept"),
            any("beta1", "m3/(s.Pa)", "coefficient of |dp|"),
            any("beta2", "m3/(s.Pa0.5)", "coefficient of sqrt(|dp|)"),
            any("beta3", "m3/s", "coefficient of ln(T / 1 K)"),
            smoothing("dp_s", "Pa", 1e4, "pressure over which the leakage changes direction"),
        ],
        unit: "m3/s",
        law: regression,
    },
    TermDecl {
        name: "torque_viscous",
        description: "viscous friction torque B w",
        kind: TermKind::Friction,
        params: &[magnitude("B", "N.m.s/rad", "viscous friction coefficient")],
        unit: "N.m",
        law: viscous,
    },
    TermDecl {
        name: "torque_viscous_mu",
        description: "viscous friction torque K_v mu w, proportional to the oil's dynamic viscosity",
        kind: TermKind::Friction,
        params: &[magnitude("K_v", "m3", "viscous loss per viscosity (torque / (mu w))")],
        unit: "N.m",
        law: viscous_mu,
    },
    TermDecl {
        name: "torque_coulomb",
        description: "Coulomb friction torque T_c sign(w)",
        kind: TermKind::Friction,
        params: &[
            magnitude("T_c", "N.m", "Coulomb friction torque"),
            smoothing("w_c", "rad/s", 1.0, "speed that smooths the sign"),
        ],
        unit: "N.m",
        law: coulomb,
    },
    TermDecl {
        name: "torque_stribeck",
        description: "Stribeck breakaway torque T_s exp(-(w/w_s)^2) sign(w) on top of Coulomb",
        kind: TermKind::Friction,
        params: &[
            magnitude("T_s", "N.m", "breakaway torque above Coulomb"),
            shape("w_s", "rad/s", 5.0, "Stribeck speed"),
            smoothing("w_c", "rad/s", 0.5, "speed that smooths the sign"),
        ],
        unit: "N.m",
        law: stribeck,
    },
    TermDecl {
        name: "torque_pressure",
        description: "pressure-proportional friction torque K_m |dp| sign(w)",
        kind: TermKind::Friction,
        params: &[
            magnitude("K_m", "m3/rad", "torque per pressure difference"),
            smoothing("w_c", "rad/s", 1.0, "speed that smooths the sign"),
        ],
        unit: "N.m",
        law: pressure_friction,
    },
    TermDecl {
        name: "torque_hydrodynamic",
        description: "hydrodynamic (churning) torque K_h w |w|",
        kind: TermKind::Friction,
        params: &[magnitude("K_h", "N.m.s2/rad2", "torque per speed squared")],
        unit: "N.m",
        law: hydrodynamic,
    },
    // Issue 13's block.
    TermDecl {
        name: "leak_motoring",
        description: "two-quadrant pumping: where the pressure would drive the unit as a motor (w dp < 0) it bypasses K_m dp, opening over the motoring speed w_c",
        kind: TermKind::Leakage,
        params: &[
            magnitude("K_m", "m3/(s.Pa)", "bypass coefficient of the unit driven as a motor"),
            smoothing("w_c", "rad/s", 2.0, "motoring speed over which the bypass opens"),
        ],
        unit: "m3/s",
        law: motoring_bypass,
    },
];

/// The terms of cylinders (forces in N, velocities in m/s).
pub const LINEAR: &[TermDecl] = &[
    TermDecl {
        name: "leak_internal",
        description: "laminar leakage K (p_a - p_b) across the piston",
        kind: TermKind::Leakage,
        params: &[magnitude("K", "m3/(s.Pa)", "laminar leakage coefficient")],
        unit: "m3/s",
        law: laminar,
    },
    TermDecl {
        name: "friction_viscous",
        description: "viscous friction force b v",
        kind: TermKind::Friction,
        params: &[magnitude("b", "N.s/m", "viscous friction coefficient")],
        unit: "N",
        law: viscous,
    },
    TermDecl {
        name: "friction_coulomb",
        description: "Coulomb friction force F_c sign(v)",
        kind: TermKind::Friction,
        params: &[
            magnitude("F_c", "N", "Coulomb friction force"),
            smoothing("v_c", "m/s", 1e-3, "velocity that smooths the sign"),
        ],
        unit: "N",
        law: coulomb,
    },
    TermDecl {
        name: "friction_stribeck",
        description: "Stribeck breakaway force F_s exp(-(v/v_s)^2) sign(v) on top of Coulomb",
        kind: TermKind::Friction,
        params: &[
            magnitude("F_s", "N", "breakaway force above Coulomb"),
            shape("v_s", "m/s", 0.01, "Stribeck velocity"),
            smoothing("v_c", "m/s", 5e-4, "velocity that smooths the sign"),
        ],
        unit: "N",
        law: stribeck,
    },
    TermDecl {
        name: "friction_pressure",
        description: "seal friction growing with the load pressure, K_p |p_a - p_b| sign(v)",
        kind: TermKind::Friction,
        params: &[
            magnitude("K_p", "m2", "friction force per pressure difference"),
            smoothing("v_c", "m/s", 1e-3, "velocity that smooths the sign"),
        ],
        unit: "N",
        law: pressure_friction,
    },
];
