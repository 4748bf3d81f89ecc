use super::{Effect, EffectOutput, OperatingPoint, Term, Terms};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::fluid;

/// Free air in the oil softens it at low pressure (Nykanen): beta(p) = max(B_N(p), 1e-3 beta).
pub struct EntrainedAir;

/// Polytropic exponent of the air (SPEC: N = 1.4).
const N_AIR: f64 = 1.4;

const PARAMS: &[ParamSpec] = &[ParamSpec {
    name: "X0",
    unit: "1",
    default: 0.02,
    bound: Bound::Within(0.0, 0.99),
    description: "volume fraction of free air at atmospheric pressure",
    fit: Fit::Magnitude,
}];
const OUTPUTS: &[EffectOutput] = &[
    EffectOutput {
        name: "beta_A",
        unit: "Pa",
        description: "effective bulk modulus in chamber A",
        term: Term::BulkModulusA,
    },
    EffectOutput {
        name: "beta_B",
        unit: "Pa",
        description: "effective bulk modulus in chamber B",
        term: Term::BulkModulusB,
    },
];

impl Effect for EntrainedAir {
    fn name(&self) -> &'static str {
        "entrained_air"
    }
    fn description(&self) -> &'static str {
        "entrained air in the oil (Nykanen bulk modulus)"
    }
    fn params(&self) -> &'static [ParamSpec] {
        PARAMS
    }
    fn outputs(&self) -> &'static [EffectOutput] {
        OUTPUTS
    }
    fn apply(&self, p: &[f64], _x: &[f64], op: &OperatingPoint, t: &mut Terms) {
        let modulus = |pressure| {
            fluid::nykanen_bulk_modulus(pressure, p[0], op.beta, N_AIR, op.p_atm).max(1e-3 * op.beta)
        };
        t.beta_a = modulus(op.p_a);
        t.beta_b = modulus(op.p_b);
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{alone, op};
    use super::*;

    #[test]
    fn softer_at_low_pressure() {
        let t = alone(&EntrainedAir, &op());
        assert!(t.beta_b < t.beta_a && t.beta_a < op().beta);
        // SPEC's formula at p_B = 7e5, X0 = 0.02.
        let r = (1e5f64 / 7e5).powf(1.0 / 1.4);
        let expected = (r * 0.02 + 0.98f64).powi(2) / (0.02 / (1.4 * 7e5) * r + 0.98 / 0.8e9);
        assert!((t.beta_b - expected).abs() / expected < 1e-12);
    }
}
