//! Gas-loaded accumulator with polytropic gas: p V_gas^n = p_pre V_acc^n.

use crate::meta::math::Portable;
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasAccumulator {
    /// Gas volume at precharge (no oil), m^3.
    pub gas_volume: f64,
    pub precharge: f64,
    pub polytropic_exponent: f64,
}

impl GasAccumulator {
    /// Gas pressure with `oil_volume` of oil inside. The gas volume is floored at 1e-3 of its
    /// precharge volume so that an over-full accumulator stays finite (a hard stop, in effect).
    pub fn pressure(&self, oil_volume: f64) -> f64 {
        let gas = (self.gas_volume - oil_volume).max(1e-3 * self.gas_volume);
        // exp2/log2 instead of powf: the same law, about twice as fast, and this runs in every rhs.
        self.precharge * (self.polytropic_exponent * (self.gas_volume / gas).log2_()).exp2_()
    }

    /// The oil volume at which the gas is at pressure `p` (the inverse of `pressure`).
    pub fn oil_volume_at(&self, p: f64) -> f64 {
        self.gas_volume * (1.0 - ((self.precharge / p).log2_() / self.polytropic_exponent).exp2_())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ACC: GasAccumulator =
        GasAccumulator { gas_volume: 0.7e-3, precharge: 4e5, polytropic_exponent: 1.4 };

    #[test]
    fn empty_accumulator_is_at_precharge() {
        assert_eq!(ACC.pressure(0.0), 4e5);
    }

    #[test]
    fn inverse_round_trips() {
        let v = ACC.oil_volume_at(6e5);
        // 0.7e-3 (1 - (4/6)^(1/1.4))
        assert!((v - 0.7e-3 * (1.0 - (4.0f64 / 6.0).powf_(1.0 / 1.4))).abs() < 1e-18);
        assert!((ACC.pressure(v) - 6e5).abs() < 1e-6);
    }

    #[test]
    fn over_full_accumulator_stays_finite() {
        let p = ACC.pressure(1.0);
        assert!(p.is_finite());
        assert!((p / (4e5 * 1e3f64.powf_(1.4)) - 1.0).abs() < 1e-14);
    }
}
