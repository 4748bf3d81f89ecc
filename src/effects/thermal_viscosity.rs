use super::{Effect, EffectOutput, OperatingPoint, StateSpec, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::viscosity::{OilDensity, Walther};

/// The oil warms with the power the plant dissipates and thins: a lumped heat balance
/// C dT/dt = P_loss - (T - T_sur) / R_th, and the viscosity of ASTM D341 (Walther) through the
/// oil's datasheet points at 40 and 100 degC. The plant's laminar leakage coefficients hold at T0
/// and scale with mu(T0)/mu(T); its viscous friction coefficients (cylinder and shaft) scale with
/// mu(T)/mu(T0). The effect's terms are those changes; the laminar leakages and frictions of other
/// effects are theirs and are not scaled.
///
/// The magnitude is the inverse heat capacity 1/C: at zero the oil keeps T0, the coefficients
/// keep their nominal values and the effect is absent; on a run shorter than R_th C the
/// temperature rise is nearly 1/C times the dissipated energy, so a fit sees it almost linearly.
pub struct ThermalViscosity;

const INV_C: usize = 0;
const R_TH: usize = 1;
const T_SUR: usize = 2;
const T0: usize = 3;
const NU_40: usize = 4;
const NU_100: usize = 5;

/// Volumetric thermal expansion of mineral oil, 1/K: the density's share of mu(T).
const ALPHA_OIL: f64 = 7e-4;
/// The temperatures of ISO 3448's datasheet viscosities, K.
const T_40: f64 = 313.15;
const T_100: f64 = 373.15;

const PARAMS: &[ParamSpec] = &[
    // 200 J/K is an accelerated test (a tenth of a litre of oil, no housing): the temperature
    // moves within a minute. A unit with its housing is nearer 5 kJ/K (2e-4 K/J).
    ParamSpec {
        name: "inv_C",
        unit: "K/J",
        default: 5e-3,
        bound: Bound::NonNegative,
        description: "inverse heat capacity 1/C of the oil and the parts it heats (0: the oil keeps T0)",
        fit: Fit::Magnitude,
    },
    // Not estimated by default: a run shorter than R_th C hardly shows it.
    ParamSpec {
        name: "R_th",
        unit: "K/W",
        default: 1.0,
        bound: Bound::Positive,
        description: "thermal resistance from the oil to the surroundings",
        fit: Fit::Fixed,
    },
    ParamSpec {
        name: "T_sur",
        unit: "K",
        default: T_40,
        bound: Bound::Positive,
        description: "temperature of the surroundings",
        fit: Fit::Fixed,
    },
    ParamSpec {
        name: "T0",
        unit: "K",
        default: T_40,
        bound: Bound::Positive,
        description:
            "initial oil temperature, at which the plant's leakage and viscous friction coefficients hold",
        fit: Fit::Fixed,
    },
    // ISO VG 46 mineral oil; Walther's double logarithm needs more than 0.3 cSt.
    ParamSpec {
        name: "nu_40",
        unit: "m2/s",
        default: 46e-6,
        bound: Bound::Within(1e-6, 1e-2),
        description: "kinematic viscosity of the oil at 40 degC (datasheet)",
        fit: Fit::Fixed,
    },
    ParamSpec {
        name: "nu_100",
        unit: "m2/s",
        default: 6.8e-6,
        bound: Bound::Within(1e-6, 1e-2),
        description: "kinematic viscosity of the oil at 100 degC (datasheet)",
        fit: Fit::Fixed,
    },
];
const STATES: &[StateSpec] =
    &[StateSpec { name: "T_oil", unit: "K", description: "oil temperature", nominal: 100.0 }];
const OUTPUTS: &[EffectOutput] = &[
    EffectOutput {
        name: "q_A",
        unit: "m3/s",
        description: "change of the laminar leakage of pump A with the oil's viscosity",
        term: Term::LeakPumpA,
    },
    EffectOutput {
        name: "q_B",
        unit: "m3/s",
        description: "change of the laminar leakage of pump B with the oil's viscosity",
        term: Term::LeakPumpB,
    },
    EffectOutput {
        name: "F",
        unit: "N",
        description: "change of the cylinder's viscous friction with the oil's viscosity, opposing extension",
        term: Term::FrictionForce,
    },
    EffectOutput {
        name: "T_visc",
        unit: "N.m",
        description: "change of the shaft's viscous torque with the oil's viscosity",
        term: Term::PumpTorque,
    },
];

/// mu(T0) / mu(T): how much more freely the oil flows at `t` than at T0.
fn fluidity(p: &[f64], t: f64) -> f64 {
    let oil = Walther::from_two_points(T_40, p[NU_40], T_100, p[NU_100])
        .expect("the bounds of nu_40 and nu_100 keep Walther's fit defined");
    let density = OilDensity { rho_ref: 1.0, t_ref: p[T0], alpha: ALPHA_OIL };
    oil.dynamic(p[T0], density.at(p[T0])) / oil.dynamic(t, density.at(t))
}

impl Effect for ThermalViscosity {
    fn name(&self) -> &'static str {
        "thermal_viscosity"
    }
    fn description(&self) -> &'static str {
        "oil heated by the losses thins (ASTM D341): more leakage, less viscous friction"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn states(&self) -> &'static [StateSpec] {
        STATES
    }
    fn initial(&self, p: &[f64], x: &mut [f64]) {
        x[0] = p[T0];
    }
    fn rates(&self, p: &[f64], x: &[f64], _op: &OperatingPoint, p_loss: f64, dxdt: &mut [f64]) {
        dxdt[0] = p[INV_C] * (p_loss - (x[0] - p[T_SUR]) / p[R_TH]);
    }
    fn apply(&self, p: &[f64], x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        let f = fluidity(p, x[0]);
        // Laminar leakage goes as 1/mu, viscous friction as mu; the terms are the changes.
        t.leak_pump_a += (f - 1.0) * op.k_leak_a * (op.p_a - op.p_r);
        t.leak_pump_b += (f - 1.0) * op.k_leak_b * (op.p_b - op.p_r);
        t.friction_force += (1.0 / f - 1.0) * op.b_visc * op.v;
        t.pump_torque += (1.0 / f - 1.0) * op.b_pump * op.w;
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone_at, op};
    use super::super::{defaults, initial_states};
    use super::*;

    #[test]
    fn absent_at_the_initial_temperature() {
        let e = ThermalViscosity;
        let x = initial_states(&e, &defaults(&e));
        assert_eq!(x, vec![313.15]);
        assert_eq!(alone_at(&e, &x, &op()), Terms::neutral(op().beta));
    }

    #[test]
    fn warmer_oil_leaks_more_and_rubs_less() {
        // ISO VG 46 at 60 degC: 20.6227 cSt (components::viscosity); the density falls by
        // 1 + 7e-4 * 20 = 1.014, so mu(40)/mu(60) = 46 / 20.6227 * 1.014 = 2.26178.
        let f = 46.0 / 20.6227 * 1.014;
        let t = alone_at(&ThermalViscosity, &[333.15], &op());
        let o = op();
        assert!((t.leak_pump_a / ((f - 1.0) * 1e-12 * (o.p_a - o.p_r)) - 1.0).abs() < 1e-4, "{t:?}");
        assert!((t.leak_pump_b / ((f - 1.0) * 1e-12 * (o.p_b - o.p_r)) - 1.0).abs() < 1e-4);
        assert!((t.friction_force / ((1.0 / f - 1.0) * 3000.0 * o.v) - 1.0).abs() < 1e-4);
        assert!((t.pump_torque / ((1.0 / f - 1.0) * 1e-3 * o.w) - 1.0).abs() < 1e-4);
        assert!(t.leak_pump_a > 0.0 && t.friction_force < 0.0);
    }

    #[test]
    fn heat_balance() {
        // C dT/dt = P_loss - (T - T_sur)/R_th: 50 W into 200 J/K at 10 K over the surroundings,
        // R_th = 1 K/W: (50 - 10) / 200 = 0.2 K/s; without loss it cools at 10 / 200 = 0.05 K/s.
        let (e, p) = (ThermalViscosity, defaults(&ThermalViscosity));
        let mut d = [0.0];
        e.rates(&p, &[323.15], &op(), 50.0, &mut d);
        assert!((d[0] - 0.2).abs() < 1e-12, "{d:?}");
        e.rates(&p, &[323.15], &op(), 0.0, &mut d);
        assert!((d[0] + 0.05).abs() < 1e-12, "{d:?}");
        let mut absent = p.clone();
        absent[INV_C] = 0.0;
        e.rates(&absent, &[323.15], &op(), 50.0, &mut d);
        assert_eq!(d[0], 0.0);
    }
}
