//! Check and relief valves with a linear opening above their cracking pressure.

fn ramp(y: f64) -> f64 {
    y.max(0.0)
}

/// Opens from `inlet` to `outlet` when the pressure drop exceeds the cracking pressure.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CheckValve {
    pub cracking_pressure: f64,
    /// Flow gain above cracking, m^3/(s Pa).
    pub gain: f64,
}

impl CheckValve {
    pub fn flow(&self, p_inlet: f64, p_outlet: f64) -> f64 {
        self.gain * ramp(p_inlet - p_outlet - self.cracking_pressure)
    }
}

/// Relieves `p` to a reference pressure when it exceeds the reference by the setting.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReliefValve {
    pub setting: f64,
    pub gain: f64,
}

impl ReliefValve {
    pub fn flow(&self, p: f64, p_ref: f64) -> f64 {
        self.gain * ramp(p - p_ref - self.setting)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn check_valve_is_closed_below_cracking() {
        let cv = CheckValve { cracking_pressure: 2.5e5, gain: 2e-9 };
        assert_eq!(cv.flow(6e5, 4e5), 0.0);
        assert_eq!(cv.flow(6e5, 6e5), 0.0);
        assert!((cv.flow(6e5, 2.5e5) - 2e-9 * 1e5).abs() < 1e-20);
    }

    #[test]
    fn relief_valve_opens_above_setting() {
        let rv = ReliefValve { setting: 30e5, gain: 2e-9 };
        assert_eq!(rv.flow(35e5, 6e5), 0.0);
        assert!((rv.flow(40e5, 6e5) - 2e-9 * 4e5).abs() < 1e-20);
    }
}
