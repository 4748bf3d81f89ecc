use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};

/// Laminar leakage across the piston seal, from A to B: K_i (p_A - p_B).
pub struct CrossPistonLeakage;

const PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "K_i",
    unit: "m3/(s.Pa)",
    default: 2e-12,
    bound: Bound::NonNegative,
    description: "laminar leakage coefficient across the piston",
    fit: Fit::Magnitude,
}];
const OUTPUTS: &[EffectOutput] = &[EffectOutput {
    name: "q",
    unit: "m3/s",
    description: "leakage flow across the piston, A to B",
    term: Term::InternalLeakage,
}];

impl Effect for CrossPistonLeakage {
    fn name(&self) -> &'static str {
        "cross_piston_leakage"
    }
    fn description(&self) -> &'static str {
        "internal leakage across the piston"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        t.q_internal += p[0] * (op.p_a - op.p_b);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn flows_from_high_to_low() {
        // SPEC: q_i = 2e-12 * (40e5 - 7e5) = 6.6e-6 m^3/s.
        assert!((alone(&CrossPistonLeakage, &op()).q_internal - 6.6e-6).abs() < 1e-18);
    }
}
