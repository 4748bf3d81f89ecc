use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};

/// Turbulent (square-root) leakage of each pump: K_t dp / sqrt(|dp| + 1e4 Pa).
pub struct TurbulentPumpLeakage;

/// Regularises the square root near dp = 0 (SPEC).
const DP_SMOOTH: f64 = 1e4;

const PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "K_t",
    unit: "m3/(s.Pa0.5)",
    default: 1.5e-9,
    bound: Bound::NonNegative,
    description: "turbulent leakage coefficient of each pump",
    fit: Fit::Magnitude,
}];
const OUTPUTS: &[EffectOutput] = &[
    EffectOutput {
        name: "q_A",
        unit: "m3/s",
        description: "turbulent leakage of pump A to the reservoir",
        term: Term::LeakPumpA,
    },
    EffectOutput {
        name: "q_B",
        unit: "m3/s",
        description: "turbulent leakage of pump B to the reservoir",
        term: Term::LeakPumpB,
    },
];

fn turbulent(k: f64, dp: f64) -> f64 {
    k * dp / (dp.abs() + DP_SMOOTH).sqrt()
}

impl Effect for TurbulentPumpLeakage {
    fn name(&self) -> &'static str {
        "turbulent_pump_leakage"
    }
    fn description(&self) -> &'static str {
        "turbulent (square-root) leakage of the pumps"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        t.leak_pump_a += turbulent(p[0], op.p_a - op.p_r);
        t.leak_pump_b += turbulent(p[0], op.p_b - op.p_r);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn square_root_law() {
        // SPEC: 1.5e-9 * 34e5 / sqrt(34e5 + 1e4).
        let t = alone(&TurbulentPumpLeakage, &op());
        assert!((t.leak_pump_a - 1.5e-9 * 34e5 / (34e5f64 + 1e4).sqrt()).abs() < 1e-18);
        assert!((t.leak_pump_b - 1.5e-9 * 1e5 / (1e5f64 + 1e4).sqrt()).abs() < 1e-18);
    }
}
