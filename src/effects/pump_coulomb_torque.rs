use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::friction;

/// Constant (Coulomb) friction torque of the pumps: T_c tanh(w / w_c).
pub struct PumpCoulombTorque;

const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "T_c",
        unit: "N.m",
        default: 0.3,
        bound: Bound::NonNegative,
        description: "Coulomb friction torque of the pump shaft",
        fit: Fit::Magnitude,
    },
    ParamSpec {
        name: "w_c",
        unit: "rad/s",
        default: 1.0,
        bound: Bound::Positive,
        description: "speed that smooths the sign of the torque",
        fit: Fit::Fixed,
    },
];
const OUTPUTS: &[EffectOutput] = &[EffectOutput {
    name: "T",
    unit: "N.m",
    description: "Coulomb friction torque taken from the shaft",
    term: Term::PumpTorque,
}];

impl Effect for PumpCoulombTorque {
    fn name(&self) -> &'static str {
        "pump_coulomb_torque"
    }
    fn description(&self) -> &'static str {
        "Coulomb friction torque of the pumps"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        t.pump_torque += friction::coulomb(p[0], op.w, p[1]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn constant_torque_at_speed() {
        // SPEC: T_c tanh(w/w_c) = 0.3 tanh(100).
        assert!((alone(&PumpCoulombTorque, &op()).pump_torque - 0.3).abs() < 1e-12);
    }
}
