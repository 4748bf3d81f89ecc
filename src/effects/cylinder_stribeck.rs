use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::friction;

/// Stribeck friction of the cylinder: the breakaway excess F_s exp(-(v/v_s)^2) tanh(v/v_c).
pub struct CylinderStribeck;

const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "F_s",
        unit: "N",
        default: 200.0,
        bound: Bound::NonNegative,
        description: "Stribeck (breakaway) excess force of the cylinder",
        fit: Fit::Magnitude,
    },
    ParamSpec {
        name: "v_s",
        unit: "m/s",
        default: 5e-3,
        bound: Bound::Positive,
        description: "Stribeck velocity, over which the excess decays",
        fit: Fit::Shape,
    },
    ParamSpec {
        name: "v_c",
        unit: "m/s",
        default: 1e-3,
        bound: Bound::Positive,
        description: "velocity that smooths the sign of the Stribeck force",
        fit: Fit::Fixed,
    },
];
const OUTPUTS: &[EffectOutput] = &[EffectOutput {
    name: "F",
    unit: "N",
    description: "Stribeck friction force on the rod, opposing extension",
    term: Term::FrictionForce,
}];

impl Effect for CylinderStribeck {
    fn name(&self) -> &'static str {
        "cylinder_stribeck"
    }
    fn description(&self) -> &'static str {
        "Stribeck (breakaway) friction of the cylinder"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        t.friction_force += friction::stribeck(p[0], op.v, p[1], p[2]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn excess_fades_at_speed() {
        // SPEC: F_s exp(-(v/v_s)^2) tanh(v/v_c) at v = 0.05 = 10 v_s: exp(-100).
        let mut o = op();
        let f = alone(&CylinderStribeck, &o).friction_force;
        assert!((f - 200.0 * (-100.0f64).exp() * 50.0f64.tanh()).abs() < 1e-50);
        o.v = 2e-3;
        let f = alone(&CylinderStribeck, &o).friction_force;
        assert!((f - 200.0 * (-0.16f64).exp() * 2.0f64.tanh()).abs() < 1e-12);
    }
}
