use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::friction;

/// Friction torque of the pumps proportional to their load: c_p (D_A |dp_A| + D_B |dp_B|) tanh(w/w_c).
pub struct PumpPressureTorque;

const PARAMS: &[ParamSpec] = &[
    ParamSpec {
        name: "c_p",
        unit: "1",
        default: 0.05,
        bound: Bound::NonNegative,
        description: "friction torque as a fraction of the ideal pump torques",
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
    description: "pressure-dependent friction torque taken from the shaft",
    term: Term::PumpTorque,
}];

impl Effect for PumpPressureTorque {
    fn name(&self) -> &'static str {
        "pump_pressure_torque"
    }
    fn description(&self) -> &'static str {
        "pump friction torque proportional to the pressure load"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        let load = op.d_a * (op.p_a - op.p_r).abs() + op.d_b * (op.p_b - op.p_r).abs();
        t.pump_torque += p[0] * load * friction::smooth_sign(op.w, p[1]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn fraction_of_ideal_torque() {
        // SPEC: 0.05 (D_A |34e5| + D_B |1e5|).
        let o = op();
        let expected = 0.05 * (o.d_a * 34e5 + o.d_b * 1e5) * 100.0f64.tanh();
        assert!((alone(&PumpPressureTorque, &o).pump_torque - expected).abs() < 1e-12);
    }
}
