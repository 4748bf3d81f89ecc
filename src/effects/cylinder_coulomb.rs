use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::friction;

/// Coulomb friction of the cylinder seals: F_c tanh(v / v_c).
pub struct CylinderCoulomb;

const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "F_c",
        unit: "N",
        default: 300.0,
        bound: Bound::NonNegative,
        description: "Coulomb friction force of the cylinder",
        fit: Fit::Magnitude,
    },
    ParamSpec {
        name: "v_c",
        unit: "m/s",
        default: 1e-3,
        bound: Bound::Positive,
        description: "velocity that smooths the sign of the Coulomb force",
        fit: Fit::Fixed,
    },
];
const OUTPUTS: &[EffectOutput] = &[EffectOutput {
    name: "F",
    unit: "N",
    description: "Coulomb friction force on the rod, opposing extension",
    term: Term::FrictionForce,
}];

impl Effect for CylinderCoulomb {
    fn name(&self) -> &'static str {
        "cylinder_coulomb"
    }
    fn description(&self) -> &'static str {
        "Coulomb friction of the cylinder seals"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        t.friction_force += friction::coulomb(p[0], op.v, p[1]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn full_force_when_sliding() {
        // SPEC: F_fric += F_c tanh(v/v_c), F_c = 300 N, v_c = 1e-3, at v = 0.05 m/s.
        let f = alone(&CylinderCoulomb, &op()).friction_force;
        assert!((f - 300.0 * 50.0f64.tanh()).abs() < 1e-12);
    }
}
