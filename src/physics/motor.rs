//! The drive: a shaft with inertia when the motor torque is the input.

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShaftInertia {
    /// kg m^2, motor and pumps together.
    pub inertia: f64,
}

impl ShaftInertia {
    /// dw/dt for a driving torque and the torque the load takes from the shaft.
    pub fn acceleration(&self, driving_torque: f64, load_torque: f64) -> f64 {
        (driving_torque - load_torque) / self.inertia
    }
}

/// Viscous torque of a rotating shaft, B w.
pub fn viscous_torque(b: f64, w: f64) -> f64 {
    b * w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newton_for_rotation() {
        let s = ShaftInertia { inertia: 2e-3 };
        assert_eq!(s.acceleration(1.0, 0.5), 250.0);
        assert_eq!(viscous_torque(1e-3, 100.0), 0.1);
    }
}
