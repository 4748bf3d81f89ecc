use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::friction;

/// Seal friction that grows with the chamber pressures: k_pf ((p_A - p_atm) + (p_B - p_atm)) tanh(v/v_c).
pub struct CylinderPressureFriction;

const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "k_pf",
        unit: "N/Pa",
        default: 1e-4,
        bound: Bound::NonNegative,
        description: "friction force per pascal of gauge chamber pressure",
        fit: Fit::Magnitude,
    },
    ParamSpec {
        name: "v_c",
        unit: "m/s",
        default: 1e-3,
        bound: Bound::Positive,
        description: "velocity that smooths the sign of the force",
        fit: Fit::Fixed,
    },
];
const OUTPUTS: &[EffectOutput] = &[EffectOutput {
    name: "F",
    unit: "N",
    description: "pressure-dependent seal friction on the rod, opposing extension",
    term: Term::FrictionForce,
}];

impl Effect for CylinderPressureFriction {
    fn name(&self) -> &'static str {
        "cylinder_pressure_friction"
    }
    fn description(&self) -> &'static str {
        "seal friction proportional to the chamber pressures"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        let gauge = (op.p_a - op.p_atm) + (op.p_b - op.p_atm);
        t.friction_force += p[0] * gauge * friction::smooth_sign(op.v, p[1]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn proportional_to_gauge_pressures() {
        // SPEC: 1e-4 N/Pa * (39e5 + 6e5) Pa = 450 N (times tanh(50)).
        let f = alone(&CylinderPressureFriction, &op()).friction_force;
        assert!((f - 450.0 * 50.0f64.tanh()).abs() < 1e-9);
    }
}
