//! The effect library: every loss law a component may carry (leakage across a gap, friction of a
//! sliding or rotating part), each declared once with its parameters. A component type offers
//! sites (`Site`); a law applies at the sites it names. A description lists the effects a
//! component has, each with a switch; the FMU exposes the switch and the parameters, and the
//! effect's own output (its flow, force or torque).
//!
//! Adding an effect is one law (a function of the `Point` it sees and, for a law with states of
//! its own such as LuGre's, of those states) and one entry in `LIBRARY`.

use super::friction::{smooth_sign, stribeck};
use super::lugre::LuGre;
use super::pump_losses::{leak_motoring, leak_turbulent, LeakageRegression};
use super::table::{self, KNOTS};
use crate::meta::params::{Bound, Fit, ParamSpec};

/// Atmospheric pressure, Pa: where oil lost to the outside ends up.
pub const P_ATM: f64 = 1e5;

/// Whether a law is a flow or a force/torque.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A flow, m^3/s, in the site's positive direction.
    Leakage,
    /// A force (N) or torque (N m) opposing the motion.
    Friction,
    /// A compliance (dV/dp per unit volume, 1/Pa) that adds to the oil's.
    Compliance,
}

/// Where in a component a law acts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Site {
    /// Leakage of a pump or motor from its high port to its low one (`dp` = p_b - p_a).
    UnitLeak,
    /// Friction torque of a pump or motor that depends on its pressures (needs `d`, `dp`).
    UnitFriction,
    /// Friction torque of anything that rotates (needs the speed only).
    Rotary,
    /// Leakage across a piston, chamber a to chamber b (`dp` = p_a - p_b).
    PistonLeak,
    /// Leakage past a rod seal, from chamber b to the outside.
    RodSealLeak,
    /// Friction force on a rod (needs the speed and the chamber pressures).
    Rod,
    /// Leakage across a valve's seat, a to b, open or closed (`dp` = p_a - p_b).
    ValveLeak,
    /// The compliance of a hose's wall: added to the oil's, per unit of the hose's volume.
    HoseWall,
}

/// How a law depends on the oil's viscosity: its coefficients hold at the fluid's reference
/// temperature, and the law is scaled by mu_ref/mu (laminar flow) or mu/mu_ref (viscous drag) when
/// the oil's temperature moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Viscous {
    No,
    /// Flow through a laminar gap: proportional to 1/mu.
    Laminar,
    /// Viscous drag: proportional to mu.
    Drag,
}

/// What a law sees. Pressures absolute, Pa; speeds rad/s or m/s.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Point {
    /// The pressure difference that drives the site's flow (see `Site`).
    pub dp: f64,
    /// Speed of the rotating or sliding part.
    pub w: f64,
    /// Port pressures (a cylinder's chambers, a unit's ports).
    pub p_a: f64,
    pub p_b: f64,
    /// A unit's displacement per radian, m^3/rad (0 for a rod).
    pub d: f64,
    /// Dynamic viscosity, Pa s, and absolute temperature, K, of the oil.
    pub mu: f64,
    pub temperature: f64,
}

pub struct Effect {
    pub name: &'static str,
    pub description: &'static str,
    pub kind: Kind,
    pub sites: &'static [Site],
    pub params: &'static [ParamSpec],
    /// Unit and name of the output (its flow, force or torque).
    pub unit: &'static str,
    pub output: &'static str,
    pub viscous: Viscous,
    pub law: Law,
}

/// An effect's law: a function of the point it sees, or one with states of its own (a LuGre
/// brush's deflection), which the component carrying it integrates.
#[derive(Clone, Copy)]
pub enum Law {
    Static(fn(&[f64], &Point) -> f64),
    /// The value from the parameters, the point and the states `s`; writes ds/dt into `ds`.
    Dynamic {
        states: &'static [EffectState],
        law: fn(&[f64], &Point, &[f64], &mut [f64]) -> f64,
    },
}

/// A state of an effect: its name (the FMU variable `<component>.<effect>.<name>`), unit,
/// description and nominal magnitude (for the absolute error tolerance). It starts at 0.
#[derive(Clone, Copy, Debug)]
pub struct EffectState {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub nominal: f64,
}

/// How many sites there are (`Site as usize` indexes per-site sums).
pub const SITES: usize = 8;

impl Effect {
    pub fn applies_at(&self, sites: &[Site]) -> bool {
        self.sites.iter().any(|s| sites.contains(s))
    }

    /// The first of `sites` (a component type's) where the effect acts.
    pub fn site_in(&self, sites: &[Site]) -> Option<Site> {
        self.sites.iter().copied().find(|s| sites.contains(s))
    }

    /// The effect's own states (none for a static law).
    pub fn states(&self) -> &'static [EffectState] {
        match self.law {
            Law::Static(_) => &[],
            Law::Dynamic { states, .. } => states,
        }
    }

    /// The law's value at `at` with its states `s`, their rates written into `ds` (unscaled by
    /// the viscosity; see `evaluate`).
    pub fn value(&self, p: &[f64], at: &Point, s: &[f64], ds: &mut [f64]) -> f64 {
        match self.law {
            Law::Static(law) => law(p, at),
            Law::Dynamic { law, .. } => law(p, at, s, ds),
        }
    }

    /// The parameter that sizes the effect (zero: absent).
    pub fn magnitude(&self) -> &ParamSpec {
        self.params.iter().find(|p| p.fit == Fit::Magnitude).unwrap_or(&self.params[0])
    }
}

const fn magnitude(
    name: &'static str,
    unit: &'static str,
    default: f64,
    description: &'static str,
) -> ParamSpec {
    ParamSpec { name, unit, default, bound: Bound::NonNegative, description, fit: Fit::Magnitude }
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

fn laminar(p: &[f64], at: &Point) -> f64 {
    p[0] * at.dp
}

fn laminar_mu(p: &[f64], at: &Point) -> f64 {
    p[0] * at.dp / at.mu
}

fn turbulent(p: &[f64], at: &Point) -> f64 {
    leak_turbulent(p[0], at.dp, p[1])
}

fn speed_dependent(p: &[f64], at: &Point) -> f64 {
    p[0] * at.w.abs() * at.dp
}

fn regression(p: &[f64], at: &Point) -> f64 {
    let r = LeakageRegression { alpha0: p[0], beta1: p[1], beta2: p[2], beta3: p[3] };
    r.flow(at.dp, at.temperature, p[4])
}

fn rod_seal(p: &[f64], at: &Point) -> f64 {
    p[0] * (at.p_b - P_ATM)
}

fn motoring_bypass(p: &[f64], at: &Point) -> f64 {
    leak_motoring(p[0], at.dp, at.w, p[1])
}

fn wall_compliance(p: &[f64], _: &Point) -> f64 {
    p[0]
}

fn viscous(p: &[f64], at: &Point) -> f64 {
    p[0] * at.w
}

fn viscous_mu(p: &[f64], at: &Point) -> f64 {
    p[0] * at.mu * at.w
}

fn coulomb(p: &[f64], at: &Point) -> f64 {
    p[0] * smooth_sign(at.w, p[1])
}

fn stribeck_excess(p: &[f64], at: &Point) -> f64 {
    stribeck(p[0], at.w, p[1], p[2])
}

/// A fraction c_p of the unit's ideal torque D |dp|: the load on bearings and port plate.
fn pressure_torque(p: &[f64], at: &Point) -> f64 {
    p[0] * at.d * at.dp.abs() * smooth_sign(at.w, p[1])
}

fn pressure_torque_abs(p: &[f64], at: &Point) -> f64 {
    p[0] * at.dp.abs() * smooth_sign(at.w, p[1])
}

fn hydrodynamic(p: &[f64], at: &Point) -> f64 {
    p[0] * at.w * at.w.abs()
}

/// Seal friction growing with the chamber pressures above the atmosphere.
fn pressure_friction(p: &[f64], at: &Point) -> f64 {
    p[0] * ((at.p_a - P_ATM) + (at.p_b - P_ATM)) * smooth_sign(at.w, p[1])
}

/// A curve's level at its knots relative to its magnitude (1: flat, a Coulomb law or a laminar
/// leak).
const fn knot_shape(name: &'static str, description: &'static str) -> ParamSpec {
    ParamSpec { name, unit: "1", default: 1.0, bound: Bound::NonNegative, description, fit: Fit::Shape }
}

/// The curves' shapes: one per knot (`table::KNOTS`).
macro_rules! knot_shapes {
    ($what:literal) => {
        [
            knot_shape("s0", concat!($what, " at knot 0 (zero)")),
            knot_shape("s1", concat!($what, " at knot 1 (span / 49)")),
            knot_shape("s2", concat!($what, " at knot 2 (4 span / 49)")),
            knot_shape("s3", concat!($what, " at knot 3 (9 span / 49)")),
            knot_shape("s4", concat!($what, " at knot 4 (16 span / 49)")),
            knot_shape("s5", concat!($what, " at knot 5 (25 span / 49)")),
            knot_shape("s6", concat!($what, " at knot 6 (36 span / 49)")),
            knot_shape("s7", concat!($what, " at knot 7 (the span)")),
        ]
    };
}

const FRICTION_SHAPES: [ParamSpec; KNOTS] = knot_shapes!("level relative to the magnitude");
const LEAK_SHAPES: [ParamSpec; KNOTS] = knot_shapes!("slope relative to the magnitude, from this knot on");

/// The load part of a unit's torque-loss curve: 0 (no pressure dependence) until fitted.
const fn load_shape(name: &'static str, description: &'static str) -> ParamSpec {
    ParamSpec { name, unit: "1", default: 0.0, bound: Bound::NonNegative, description, fit: Fit::Shape }
}

const LOAD_SHAPES: [ParamSpec; KNOTS] = [
    load_shape("r0", "excess at the load dp_span relative to the magnitude, at knot 0 (zero)"),
    load_shape("r1", "excess at the load dp_span relative to the magnitude, at knot 1 (span / 49)"),
    load_shape("r2", "excess at the load dp_span relative to the magnitude, at knot 2 (4 span / 49)"),
    load_shape("r3", "excess at the load dp_span relative to the magnitude, at knot 3 (9 span / 49)"),
    load_shape("r4", "excess at the load dp_span relative to the magnitude, at knot 4 (16 span / 49)"),
    load_shape("r5", "excess at the load dp_span relative to the magnitude, at knot 5 (25 span / 49)"),
    load_shape("r6", "excess at the load dp_span relative to the magnitude, at knot 6 (36 span / 49)"),
    load_shape("r7", "excess at the load dp_span relative to the magnitude, at knot 7 (the span)"),
];

/// A friction curve: magnitude p[0], levels p[1..=KNOTS], span, sign smoothing.
fn friction_table(p: &[f64], at: &Point) -> f64 {
    p[0] * table::friction(&p[1..=KNOTS], p[KNOTS + 1], p[KNOTS + 2], at.w)
}

/// A torque-loss curve over speed and load: magnitude p[0], levels p[1..=KNOTS], load levels
/// p[KNOTS+1..=2 KNOTS], speed span, load span, sign smoothing. A shaft's friction away from a
/// unit sees no load (dp 0): the speed curve alone.
fn torque_table(p: &[f64], at: &Point) -> f64 {
    let k = KNOTS;
    p[0] * table::torque_loss(
        &p[1..=k],
        &p[k + 1..=2 * k],
        p[2 * k + 1],
        p[2 * k + 2],
        p[2 * k + 3],
        at.w,
        at.dp,
    )
}

/// A leakage curve: magnitude p[0], slopes p[1..=KNOTS], span.
fn leak_table(p: &[f64], at: &Point) -> f64 {
    p[0] * table::leak(&p[1..=KNOTS], p[KNOTS + 1], at.dp)
}

const ROTATING: &[Site] = &[Site::Rotary];

pub static LEAK_LAMINAR: Effect = Effect {
    name: "leak_laminar",
    description: "laminar leakage K dp across a unit's gaps or a valve's seat",
    kind: Kind::Leakage,
    sites: &[Site::UnitLeak, Site::ValveLeak],
    params: &[magnitude("K", "m3/(s.Pa)", 0.0, "laminar leakage coefficient")],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::Laminar,
    law: Law::Static(laminar),
};

pub static LEAK_LAMINAR_MU: Effect = Effect {
    name: "leak_laminar_mu",
    description: "laminar leakage K_mu dp / mu, growing as the oil thins with temperature",
    kind: Kind::Leakage,
    sites: &[Site::UnitLeak],
    params: &[magnitude("K_mu", "m3", 0.0, "leakage coefficient times the dynamic viscosity")],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::No,
    law: Law::Static(laminar_mu),
};

pub static LEAK_TURBULENT: Effect = Effect {
    name: "leak_turbulent",
    description: "turbulent (square-root) leakage K_t dp / sqrt(|dp| + dp_s) across the unit",
    kind: Kind::Leakage,
    sites: &[Site::UnitLeak],
    params: &[
        magnitude("K_t", "m3/(s.Pa0.5)", 0.0, "turbulent leakage coefficient"),
        smoothing("dp_s", "Pa", 1e4, "pressure below which the square root becomes linear"),
    ],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::No,
    law: Law::Static(turbulent),
};

pub static LEAK_SPEED: Effect = Effect {
    name: "leak_speed",
    description: "speed-dependent leakage C |w| dp across the unit",
    kind: Kind::Leakage,
    sites: &[Site::UnitLeak],
    params: &[magnitude("C", "m3/(s.Pa.rad/s)", 0.0, "leakage coefficient per unit of shaft speed")],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::No,
    law: Law::Static(speed_dependent),
};

pub static LEAK_REGRESSION: Effect = Effect {
    name: "leak_regression",
    description: "the thesis's regression alpha0 + beta1 |dp| + beta2 sqrt|dp| + beta3 ln T, clipped at 0, from the high port to the low one",
    kind: Kind::Leakage,
    sites: &[Site::UnitLeak],
    params: &[
        any("alpha0", "m3/s", "intercept"),
        any("beta1", "m3/(s.Pa)", "coefficient of |dp|"),
        any("beta2", "m3/(s.Pa0.5)", "coefficient of sqrt(|dp|)"),
        any("beta3", "m3/s", "coefficient of ln(T / 1 K)"),
        smoothing("dp_s", "Pa", 1e4, "pressure over which the leakage changes direction"),
    ],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::No,
    law: Law::Static(regression),
};

/// The vane-pump EHA's two-quadrant pumping (issue 13).
pub static LEAK_MOTORING: Effect = Effect {
    name: "leak_motoring",
    description: "two-quadrant pumping: where the pressure would drive the unit as a motor (w dp < 0) it bypasses K_m dp, opening over the motoring speed w_c",
    kind: Kind::Leakage,
    sites: &[Site::UnitLeak],
    params: &[
        magnitude("K_m", "m3/(s.Pa)", 0.0, "bypass coefficient of the unit driven as a motor"),
        smoothing("w_c", "rad/s", 2.0, "motoring speed over which the bypass opens"),
    ],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::No,
    law: Law::Static(motoring_bypass),
};

pub static TORQUE_VISCOUS: Effect = Effect {
    name: "torque_viscous",
    description: "viscous friction torque B w",
    kind: Kind::Friction,
    sites: ROTATING,
    params: &[magnitude("B", "N.m.s/rad", 0.0, "viscous friction coefficient")],
    unit: "N.m",
    output: "T",
    viscous: Viscous::Drag,
    law: Law::Static(viscous),
};

pub static TORQUE_VISCOUS_MU: Effect = Effect {
    name: "torque_viscous_mu",
    description: "viscous friction torque K_v mu w, proportional to the oil's dynamic viscosity",
    kind: Kind::Friction,
    sites: ROTATING,
    params: &[magnitude("K_v", "m3", 0.0, "viscous loss per viscosity (torque / (mu w))")],
    unit: "N.m",
    output: "T",
    viscous: Viscous::No,
    law: Law::Static(viscous_mu),
};

pub static TORQUE_COULOMB: Effect = Effect {
    name: "torque_coulomb",
    description: "Coulomb friction torque T_c tanh(w / w_c)",
    kind: Kind::Friction,
    sites: ROTATING,
    params: &[
        magnitude("T_c", "N.m", 0.0, "Coulomb friction torque"),
        smoothing("w_c", "rad/s", 1.0, "speed that smooths the sign"),
    ],
    unit: "N.m",
    output: "T",
    viscous: Viscous::No,
    law: Law::Static(coulomb),
};

pub static TORQUE_STRIBECK: Effect = Effect {
    name: "torque_stribeck",
    description: "Stribeck breakaway torque T_s exp(-(w/w_s)^2) tanh(w / w_c) on top of Coulomb",
    kind: Kind::Friction,
    sites: ROTATING,
    params: &[
        magnitude("T_s", "N.m", 0.0, "breakaway torque above Coulomb"),
        shape("w_s", "rad/s", 5.0, "Stribeck speed"),
        smoothing("w_c", "rad/s", 0.5, "speed that smooths the sign"),
    ],
    unit: "N.m",
    output: "T",
    viscous: Viscous::No,
    law: Law::Static(stribeck_excess),
};

pub static TORQUE_PRESSURE: Effect = Effect {
    name: "torque_pressure",
    description: "friction torque proportional to the pressure load, c_p D |dp| tanh(w / w_c): a fraction of the unit's ideal torque",
    kind: Kind::Friction,
    sites: &[Site::UnitFriction],
    params: &[
        magnitude("c_p", "1", 0.0, "friction torque as a fraction of the ideal torque D |dp|"),
        smoothing("w_c", "rad/s", 1.0, "speed that smooths the sign"),
    ],
    unit: "N.m",
    output: "T",
    viscous: Viscous::No,
    law: Law::Static(pressure_torque),
};

pub static TORQUE_PRESSURE_ABS: Effect = Effect {
    name: "torque_pressure_abs",
    description:
        "friction torque proportional to the pressure difference, K_m |dp| tanh(w / w_c) (K_m = c_p D)",
    kind: Kind::Friction,
    sites: &[Site::UnitFriction],
    params: &[
        magnitude("K_m", "m3/rad", 0.0, "torque per pressure difference"),
        smoothing("w_c", "rad/s", 1.0, "speed that smooths the sign"),
    ],
    unit: "N.m",
    output: "T",
    viscous: Viscous::No,
    law: Law::Static(pressure_torque_abs),
};

pub static TORQUE_HYDRODYNAMIC: Effect = Effect {
    name: "torque_hydrodynamic",
    description: "hydrodynamic (churning) torque K_h w |w|",
    kind: Kind::Friction,
    sites: ROTATING,
    params: &[magnitude("K_h", "N.m.s2/rad2", 0.0, "torque per speed squared")],
    unit: "N.m",
    output: "T",
    viscous: Viscous::No,
    law: Law::Static(hydrodynamic),
};

pub static LEAK_INTERNAL: Effect = Effect {
    name: "leak_internal",
    description: "laminar leakage K (p_a - p_b) across the piston",
    kind: Kind::Leakage,
    sites: &[Site::PistonLeak],
    params: &[magnitude("K", "m3/(s.Pa)", 0.0, "laminar leakage coefficient across the piston")],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::Laminar,
    law: Law::Static(laminar),
};

pub static LEAK_ROD_SEAL: Effect = Effect {
    name: "leak_rod_seal",
    description: "laminar leakage K (p_b - p_atm) past the rod seal, lost to the outside",
    kind: Kind::Leakage,
    sites: &[Site::RodSealLeak],
    params: &[magnitude("K", "m3/(s.Pa)", 0.0, "laminar leakage coefficient of the rod seal")],
    unit: "m3/s",
    output: "q",
    viscous: Viscous::Laminar,
    law: Law::Static(rod_seal),
};

pub static FRICTION_VISCOUS: Effect = Effect {
    name: "friction_viscous",
    description: "viscous friction force b v",
    kind: Kind::Friction,
    sites: &[Site::Rod],
    params: &[magnitude("b", "N.s/m", 0.0, "viscous friction coefficient")],
    unit: "N",
    output: "F",
    viscous: Viscous::Drag,
    law: Law::Static(viscous),
};

pub static FRICTION_COULOMB: Effect = Effect {
    name: "friction_coulomb",
    description: "Coulomb friction force F_c tanh(v / v_c)",
    kind: Kind::Friction,
    sites: &[Site::Rod],
    params: &[
        magnitude("F_c", "N", 0.0, "Coulomb friction force"),
        smoothing("v_c", "m/s", 1e-3, "velocity that smooths the sign"),
    ],
    unit: "N",
    output: "F",
    viscous: Viscous::No,
    law: Law::Static(coulomb),
};

pub static FRICTION_STRIBECK: Effect = Effect {
    name: "friction_stribeck",
    description: "Stribeck breakaway force F_s exp(-(v/v_s)^2) tanh(v / v_c) on top of Coulomb",
    kind: Kind::Friction,
    sites: &[Site::Rod],
    params: &[
        magnitude("F_s", "N", 0.0, "breakaway force above Coulomb"),
        shape("v_s", "m/s", 5e-3, "Stribeck velocity, over which the excess decays"),
        smoothing("v_c", "m/s", 1e-3, "velocity that smooths the sign"),
    ],
    unit: "N",
    output: "F",
    viscous: Viscous::No,
    law: Law::Static(stribeck_excess),
};

pub static FRICTION_PRESSURE: Effect = Effect {
    name: "friction_pressure",
    description:
        "seal friction growing with the chamber pressures, k_pf ((p_a - p_atm) + (p_b - p_atm)) tanh(v / v_c)",
    kind: Kind::Friction,
    sites: &[Site::Rod],
    params: &[
        magnitude("k_pf", "N/Pa", 0.0, "friction force per pascal of gauge chamber pressure"),
        smoothing("v_c", "m/s", 1e-3, "velocity that smooths the sign"),
    ],
    unit: "N",
    output: "F",
    viscous: Viscous::No,
    law: Law::Static(pressure_friction),
};

/// The tables (issue 12): the shape of a law the library lacks, as a piecewise-linear curve of one
/// port quantity over knots spread across the range the measurement covers (`v_span`, `dp_span`,
/// `w_span`, which the diagnosis sets). Odd; a leak's also monotone. Each starts as its family's
/// simplest law (all shapes 1: Coulomb friction, a laminar leak).
pub static FRICTION_TABLE: Effect = Effect {
    name: "friction_table",
    description: "friction force over the rod's speed, F_0 tanh(v / v_c) L(|v|), L piecewise linear through s0..s7 at the knots v_span (k/7)^2",
    kind: Kind::Friction,
    sites: &[Site::Rod],
    params: &{
        let s = FRICTION_SHAPES;
        [
            magnitude("F_0", "N", 0.0, "force scale of the curve"),
            s[0],
            s[1],
            s[2],
            s[3],
            s[4],
            s[5],
            s[6],
            s[7],
            smoothing("v_span", "m/s", 0.1, "speed of the last knot: the range the curve covers"),
            smoothing("v_c", "m/s", 1e-3, "velocity that smooths the sign"),
        ]
    },
    unit: "N",
    output: "F",
    viscous: Viscous::No,
    law: Law::Static(friction_table),
};

pub static LEAK_TABLE: Effect = Effect {
    name: "leak_table",
    description: "leakage over the pressure difference, K sign(dp) L(|dp|), L monotone and piecewise linear with slopes s0..s7 between the knots dp_span (k/8)^2",
    kind: Kind::Leakage,
    sites: &[Site::UnitLeak, Site::PistonLeak],
    params: &{
        let s = LEAK_SHAPES;
        [
            magnitude("K", "m3/(s.Pa)", 0.0, "leakage coefficient the slopes are relative to"),
            s[0],
            s[1],
            s[2],
            s[3],
            s[4],
            s[5],
            s[6],
            s[7],
            smoothing("dp_span", "Pa", 2e7, "pressure difference of the last knot: the range the curve covers"),
        ]
    },
    unit: "m3/s",
    output: "q",
    viscous: Viscous::No,
    law: Law::Static(leak_table),
};

pub static TORQUE_LOSS_TABLE: Effect = Effect {
    name: "torque_loss_table",
    description: "friction torque over the shaft's speed and the unit's pressure load, T_0 tanh(w / w_c) [L(|w|) + |dp| / dp_span M(|w|)], L through s0..s7 and M through r0..r7 at the knots w_span (k/7)^2 (no load away from a pump or motor)",
    kind: Kind::Friction,
    sites: ROTATING,
    params: &{
        let (s, r) = (FRICTION_SHAPES, LOAD_SHAPES);
        [
            magnitude("T_0", "N.m", 0.0, "torque scale of the curve"),
            s[0],
            s[1],
            s[2],
            s[3],
            s[4],
            s[5],
            s[6],
            s[7],
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[5],
            r[6],
            r[7],
            smoothing("w_span", "rad/s", 300.0, "speed of the last knot: the range the curve covers"),
            smoothing("dp_span", "Pa", 2e7, "pressure load at which the load curve M holds: the range the curve covers"),
            smoothing("w_c", "rad/s", 1.0, "speed that smooths the sign"),
        ]
    },
    unit: "N.m",
    output: "T",
    viscous: Viscous::No,
    law: Law::Static(torque_table),
};

/// Every effect, in a fixed order (it orders the FMU's variables of a component's effects).
/// An elastic hose wall: the bore widens with the pressure, dV/(V dp) = c_wall, on top of the oil's
/// 1/beta (a thin wall of Young's modulus E and thickness s: c_wall = d / (E s), see
/// `lines::thin_wall_bulk_modulus`; rubber hoses are far softer than steel tube).
pub static WALL_COMPLIANCE: Effect = Effect {
    name: "wall_compliance",
    description: "the hose wall's compliance c_wall = dV/(V dp), adding to the oil's 1/beta",
    kind: Kind::Compliance,
    sites: &[Site::HoseWall],
    params: &[magnitude("c_wall", "1/Pa", 0.0, "volumetric compliance of the wall per unit volume")],
    unit: "1/Pa",
    output: "c",
    viscous: Viscous::No,
    law: Law::Static(wall_compliance),
};

/// LuGre friction (`physics::lugre`, the law of the `lugre_friction` component) on a rod: a brush
/// of bristles of mean deflection z gives presliding, the Stribeck curve and frictional lag. Its
/// levels scale with F_c, so that the one magnitude sizes it: F_s = r_s F_c. The viscous part
/// is the `friction_viscous` effect's, so sigma2 is 0 here.
fn lugre_friction(p: &[f64], at: &Point, s: &[f64], ds: &mut [f64]) -> f64 {
    if p[0] <= 0.0 {
        // No brush: no force, and the deflection keeps (it starts at 0).
        ds[0] = 0.0;
        return 0.0;
    }
    let l = LuGre { sigma0: p[3], sigma1: p[4], sigma2: 0.0, f_c: p[0], f_s: p[1] * p[0], v_s: p[2] };
    ds[0] = l.z_rate(s[0], at.w);
    l.force(s[0], at.w)
}

pub static FRICTION_LUGRE: Effect = Effect {
    name: "friction_lugre",
    description: "LuGre friction force sigma0 z + sigma1 dz/dt, dz/dt = v - sigma0 |v| z / g(v), g = F_c (1 + (r_s - 1) exp(-(v/v_s)^2)): presliding, Stribeck curve, frictional lag",
    kind: Kind::Friction,
    sites: &[Site::Rod],
    params: &[
        magnitude("F_c", "N", 0.0, "Coulomb force"),
        shape("r_s", "1", 1.5, "static (breakaway) over Coulomb force, F_s / F_c"),
        smoothing("v_s", "m/s", 1e-3, "Stribeck velocity"),
        // Canudas de Wit et al.'s example brush (sigma0 = 1e5 N/m, sigma1 = sqrt(sigma0) at
        // F_c = 1 N: 10 um of presliding), scaled to a seal's 300 N at the same presliding range.
        smoothing("sigma0", "N/m", 3e7, "bristle stiffness"),
        smoothing("sigma1", "N.s/m", 5.48e3, "bristle damping"),
    ],
    unit: "N",
    output: "F",
    viscous: Viscous::No,
    law: Law::Dynamic {
        states: &[EffectState { name: "z", unit: "m", description: "mean bristle deflection", nominal: 1e-5 }],
        law: lugre_friction,
    },
};

pub static LIBRARY: &[&Effect] = &[
    &LEAK_LAMINAR,
    &LEAK_LAMINAR_MU,
    &LEAK_TURBULENT,
    &LEAK_SPEED,
    &LEAK_REGRESSION,
    &LEAK_MOTORING,
    &TORQUE_VISCOUS,
    &TORQUE_VISCOUS_MU,
    &TORQUE_COULOMB,
    &TORQUE_STRIBECK,
    &TORQUE_PRESSURE,
    &TORQUE_PRESSURE_ABS,
    &TORQUE_HYDRODYNAMIC,
    &LEAK_INTERNAL,
    &LEAK_ROD_SEAL,
    &FRICTION_VISCOUS,
    &FRICTION_COULOMB,
    &FRICTION_STRIBECK,
    &FRICTION_PRESSURE,
    &WALL_COMPLIANCE,
    &FRICTION_TABLE,
    &LEAK_TABLE,
    &TORQUE_LOSS_TABLE,
    &FRICTION_LUGRE,
];

/// The tables of `LIBRARY`: curves, fitted after a verdict of their family (not candidates of
/// their own, which would stand beside their family's simplest law as look-alikes).
pub const TABLES: &[&str] = &["friction_table", "leak_table", "torque_loss_table"];

/// The number of shape parameters of a table (its knots).
pub const TABLE_KNOTS: usize = KNOTS;

/// The effect of that name, by its index in `LIBRARY`.
pub fn find(name: &str) -> Option<usize> {
    LIBRARY.iter().position(|e| e.name == name)
}

/// The value of effect `e` at `at` with parameters `p`, scaled to the oil's viscosity:
/// `fluidity` is mu_ref / mu (1 at the reference temperature). Returns (value, the part of it
/// that the viscosity change makes).
#[inline]
pub fn evaluate(e: &Effect, p: &[f64], at: &Point, fluidity: f64, s: &[f64], ds: &mut [f64]) -> (f64, f64) {
    scaled(e, e.value(p, at, s, ds), fluidity)
}

/// The law's value `y` of effect `e` scaled to the oil's viscosity (see `evaluate`).
#[inline]
pub fn scaled(e: &Effect, y: f64, fluidity: f64) -> (f64, f64) {
    if fluidity == 1.0 {
        return (y, 0.0);
    }
    let scaled = match e.viscous {
        Viscous::No => y,
        Viscous::Laminar => y * fluidity,
        Viscous::Drag => y / fluidity,
    };
    (scaled, scaled - y)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::meta::math::Portable;

    fn point() -> Point {
        Point {
            dp: 34e5,
            w: 0.05,
            p_a: 40e5,
            p_b: 7e5,
            d: 13.03e-6 / (2.0 * std::f64::consts::PI),
            mu: 0.04,
            temperature: 313.15,
        }
    }

    #[test]
    fn names_are_unique_and_defaults_admissible() {
        for (i, e) in LIBRARY.iter().enumerate() {
            assert_eq!(find(e.name), Some(i), "{} twice", e.name);
            assert!(!e.sites.is_empty() && !e.params.is_empty(), "{}", e.name);
            for p in e.params {
                assert!(p.admits(p.default), "{}.{} default", e.name, p.name);
                assert!(!p.unit.is_empty() && !p.description.is_empty(), "{}.{}", e.name, p.name);
            }
        }
    }

    #[test]
    fn spec_forms() {
        // SPEC.md's effect table, at the trace values.
        let at = point();
        let f = |e: &Effect, p: &[f64]| e.value(p, &at, &[], &mut []);
        assert_eq!(f(&FRICTION_COULOMB, &[300.0, 1e-3]), 300.0 * 50.0f64.tanh_());
        let s = f(&FRICTION_STRIBECK, &[200.0, 5e-3, 1e-3]);
        assert!((s - 200.0 * (-100.0f64).exp_() * 50.0f64.tanh_()).abs() < 1e-40);
        let pf = f(&FRICTION_PRESSURE, &[1e-4, 1e-3]);
        assert!((pf - 1e-4 * (39e5 + 6e5) * 50.0f64.tanh_()).abs() < 1e-9);
        assert_eq!(f(&LEAK_INTERNAL, &[2e-12]), 2e-12 * 34e5);
        assert!((f(&LEAK_ROD_SEAL, &[5e-13]) - 5e-13 * 6e5).abs() < 1e-20);
        let t = f(&LEAK_TURBULENT, &[1.5e-9, 1e4]);
        assert!((t - 1.5e-9 * 34e5 / (34e5f64 + 1e4).sqrt()).abs() < 1e-18);
        assert_eq!(f(&LEAK_SPEED, &[5e-15]), 5e-15 * 0.05 * 34e5);
        let pt = f(&TORQUE_PRESSURE, &[0.05, 1.0]);
        assert!((pt - 0.05 * at.d * 34e5 * 0.05f64.tanh_()).abs() < 1e-12);
    }

    #[test]
    fn viscosity_scaling() {
        let at = point();
        // Oil twice as fluid: a laminar leak doubles, a viscous drag halves, others keep.
        assert_eq!(
            evaluate(&LEAK_LAMINAR, &[1e-12], &at, 2.0, &[], &mut []),
            (2.0 * 1e-12 * 34e5, 1e-12 * 34e5)
        );
        assert_eq!(evaluate(&FRICTION_VISCOUS, &[3000.0], &at, 2.0, &[], &mut []), (75.0, -75.0));
        let c = evaluate(&FRICTION_COULOMB, &[300.0, 1e-3], &at, 2.0, &[], &mut []);
        assert_eq!(c.1, 0.0);
        assert_eq!(evaluate(&LEAK_LAMINAR, &[1e-12], &at, 1.0, &[], &mut []), (1e-12 * 34e5, 0.0));
    }
}
