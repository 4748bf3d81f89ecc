//! Fixed-displacement pump (4-quadrant): ideal flow and torque, and laminar leakage.

/// A fixed-displacement pump of displacement `D` per radian.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedDisplacementPump {
    /// m^3/rad (the datasheet's m^3/rev divided by 2 pi).
    pub displacement: f64,
}

impl FixedDisplacementPump {
    pub fn from_displacement_per_rev(d_rev: f64) -> Self {
        Self { displacement: d_rev / (2.0 * std::f64::consts::PI) }
    }

    /// Geometric flow at shaft speed w (rad/s).
    pub fn ideal_flow(&self, w: f64) -> f64 {
        self.displacement * w
    }

    /// Geometric torque to hold a pressure rise dp across the pump.
    pub fn ideal_torque(&self, dp: f64) -> f64 {
        self.displacement * dp
    }
}

/// Laminar leakage K dp, from the high-pressure to the low-pressure port.
pub fn laminar_leakage(k: f64, dp: f64) -> f64 {
    k * dp
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn displacement_per_radian() {
        let p = FixedDisplacementPump::from_displacement_per_rev(13.03e-6);
        // One revolution (2 pi rad) delivers D_rev.
        assert!((p.ideal_flow(2.0 * std::f64::consts::PI) - 13.03e-6).abs() < 1e-18);
        assert!((p.ideal_torque(1e6) - 13.03e-6 * 1e6 / (2.0 * std::f64::consts::PI)).abs() < 1e-12);
    }

    #[test]
    fn leakage_follows_pressure_sign() {
        assert_eq!(laminar_leakage(1e-12, 1e6), 1e-6);
        assert_eq!(laminar_leakage(1e-12, -1e6), -1e-6);
    }
}
