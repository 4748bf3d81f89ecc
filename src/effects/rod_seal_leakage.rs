use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};

/// Leakage past the rod seal to the outside, lost from the circuit: K_e (p_B - p_atm).
pub struct RodSealLeakage;

const PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "K_e",
    unit: "m3/(s.Pa)",
    default: 5e-13,
    bound: Bound::NonNegative,
    description: "laminar leakage coefficient of the rod seal",
    fit: Fit::Magnitude,
}];
const OUTPUTS: &[EffectOutput] = &[EffectOutput {
    name: "q",
    unit: "m3/s",
    description: "oil lost past the rod seal from chamber B",
    term: Term::ExternalLeakage,
}];

impl Effect for RodSealLeakage {
    fn name(&self) -> &'static str {
        "rod_seal_leakage"
    }
    fn description(&self) -> &'static str {
        "external leakage past the rod seal"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        t.q_external += p[0] * (op.p_b - op.p_atm);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn leaks_gauge_pressure_of_b() {
        // SPEC: q_e = 5e-13 * (7e5 - 1e5) = 3e-7 m^3/s.
        assert!((alone(&RodSealLeakage, &op()).q_external - 3e-7).abs() < 1e-19);
    }
}
