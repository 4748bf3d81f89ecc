//! Hard stops of a gas accumulator. Its oil volume is physically limited to [0, V_max]: empty, the
//! bladder (or piston) seals the oil port; full, the remaining gas V_gas0 margin cannot be
//! compressed further. The bare polytropic law knows neither: past empty it keeps delivering oil
//! at a falling pressure (the accumulator "sucks vacuum"), and towards full its pressure blows up
//! as (V_gas0 - V)^-n. Here the law is continued linearly past each stop and a stiff penalty
//! k x^2 / (x + delta) of the overshoot x is added (full) or subtracted (empty): zero with zero
//! slope at the stop, slope k once x >> delta, so the pressure is C1 and the flow that pushes
//! past a stop stops within a negligible volume.

use super::accumulator::GasAccumulator;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StoppedAccumulator {
    pub gas: GasAccumulator,
    /// Fraction of the precharge gas volume left at the full stop, in (0, 1).
    pub margin: f64,
    /// Penalty slope k far past a stop, Pa/m^3.
    pub stop_stiffness: f64,
    /// Overshoot delta over which the penalty builds up to its slope, m^3.
    pub stop_smoothing: f64,
}

impl StoppedAccumulator {
    /// V_max = V_gas0 (1 - margin).
    pub fn max_oil_volume(&self) -> f64 {
        self.gas.gas_volume * (1.0 - self.margin)
    }

    /// k x^2 / (x + delta) for an overshoot x > 0, else 0.
    fn penalty(&self, x: f64) -> f64 {
        if x > 0.0 {
            self.stop_stiffness * x * x / (x + self.stop_smoothing)
        } else {
            0.0
        }
    }

    /// The polytropic law and its slope n p / V_gas at oil volume `v` within the stops.
    fn gas_law(&self, v: f64) -> (f64, f64) {
        let p = self.gas.pressure(v);
        (p, self.gas.polytropic_exponent * p / (self.gas.gas_volume - v))
    }

    /// Oil-side pressure at oil volume `v`: the gas law between the stops, its tangent continued
    /// past them, minus the penalty below empty and plus it above full.
    pub fn pressure(&self, v: f64) -> f64 {
        let v_max = self.max_oil_volume();
        if v < 0.0 {
            let (p, dp) = self.gas_law(0.0);
            p + dp * v - self.penalty(-v)
        } else if v > v_max {
            let (p, dp) = self.gas_law(v_max);
            p + dp * (v - v_max) + self.penalty(v - v_max)
        } else {
            self.gas.pressure(v)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ACC: StoppedAccumulator = StoppedAccumulator {
        gas: GasAccumulator { gas_volume: 0.7e-3, precharge: 4e5, polytropic_exponent: 1.4 },
        margin: 0.1,
        stop_stiffness: 1e13,
        stop_smoothing: 1e-8,
    };

    #[test]
    fn between_the_stops_it_is_the_gas_law() {
        for v in [0.0, 0.3e-3, ACC.max_oil_volume()] {
            assert_eq!(ACC.pressure(v), ACC.gas.pressure(v));
        }
        assert!((ACC.max_oil_volume() - 0.63e-3).abs() < 1e-18);
    }

    #[test]
    fn empty_stop_cuts_the_delivery_instead_of_sucking_vacuum() {
        // 1e-7 m^3 past empty: 4e5 - (1.4 * 4e5 / 0.7e-3) 1e-7 - 1e13 * 1e-14 / 1.1e-7 Pa.
        let expected = 4e5 - 8e8 * 1e-7 - 1e13 * 1e-14 / 1.1e-7;
        assert!((ACC.pressure(-1e-7) - expected).abs() < 1e-6);
        // The port pressure has fallen below atmospheric once 1e-4 of V_gas0 (7e-8 m^3) is
        // overdrawn, so a circuit at >= 1 bar cannot draw the accumulator further.
        assert!(ACC.pressure(-7e-8) < 1e5);
        // The bare law would still deliver at 2.3 bar with a whole V_gas0 / 2 overdrawn.
        assert!(ACC.gas.pressure(-0.35e-3) > 2e5);
    }

    #[test]
    fn full_stop_keeps_the_pressure_finite_and_stiff() {
        let v_max = ACC.max_oil_volume();
        // At the stop: 4e5 (0.7 / 0.07)^1.4 = 4e5 * 10^1.4.
        let p_max = 4e5 * 10f64.powf(1.4);
        assert!((ACC.pressure(v_max) / p_max - 1.0).abs() < 1e-12);
        // Filled to V_gas0 the bare law is at the 1e-3 floor, 4e5 * 1000^1.4 = 6.3 GPa; with
        // the stop: p_max + (1.4 p_max / 0.07e-3) 0.07e-3 + 1e13 (0.07e-3)^2 / (0.07e-3 + 1e-8).
        let x = 0.7e-3 - v_max;
        let expected = p_max + 1.4 * p_max + 1e13 * x * x / (x + 1e-8);
        assert!((ACC.pressure(0.7e-3) / expected - 1.0).abs() < 1e-12);
        assert!(ACC.pressure(2.0 * 0.7e-3).is_finite());
        // Stiff: 2e-6 m^3 (0.3 % of V_gas0) over the stop more than doubles the pressure
        // (penalty 1e13 * 4e-12 / 2.01e-6 = 2e7 Pa on top of 1e7 Pa).
        assert!(ACC.pressure(v_max + 2e-6) > 2.0 * p_max);
    }

    #[test]
    fn pressure_is_continuous_and_monotone_across_both_stops() {
        let v_max = ACC.max_oil_volume();
        assert!((ACC.pressure(-1e-15) - 4e5).abs() < 1e-3);
        assert!((ACC.pressure(v_max + 1e-15) - ACC.pressure(v_max)).abs() < 1e-1);
        let p: Vec<f64> = (0..=2000).map(|i| ACC.pressure(-2e-6 + 0.34e-6 * i as f64)).collect();
        assert!(p.windows(2).all(|w| w[1] > w[0]));
    }
}
