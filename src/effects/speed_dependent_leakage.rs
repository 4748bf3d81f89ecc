use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};

/// Leakage of each pump that grows with its speed: C2 |w| dp.
pub struct SpeedDependentLeakage;

const PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "C2",
    unit: "m3/(s.Pa.rad/s)",
    default: 5e-15,
    bound: Bound::NonNegative,
    description: "leakage coefficient per unit of shaft speed",
    fit: Fit::Magnitude,
}];
const OUTPUTS: &[EffectOutput] = &[
    EffectOutput {
        name: "q_A",
        unit: "m3/s",
        description: "speed-dependent leakage of pump A to the reservoir",
        term: Term::LeakPumpA,
    },
    EffectOutput {
        name: "q_B",
        unit: "m3/s",
        description: "speed-dependent leakage of pump B to the reservoir",
        term: Term::LeakPumpB,
    },
];

impl Effect for SpeedDependentLeakage {
    fn name(&self) -> &'static str {
        "speed_dependent_leakage"
    }
    fn description(&self) -> &'static str {
        "pump leakage growing with shaft speed"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        t.leak_pump_a += p[0] * op.w.abs() * (op.p_a - op.p_r);
        t.leak_pump_b += p[0] * op.w.abs() * (op.p_b - op.p_r);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn grows_with_speed() {
        // SPEC: 5e-15 * 100 rad/s * 34e5 Pa = 1.7e-6 m^3/s.
        let t = alone(&SpeedDependentLeakage, &op());
        assert!((t.leak_pump_a - 1.7e-6).abs() < 1e-18);
    }
}
