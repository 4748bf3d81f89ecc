//! Differential (single-rod) cylinder: areas, chamber volumes, the pressure force and end stops.

use std::f64::consts::PI;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DifferentialCylinder {
    /// Piston-side area A_A, m^2.
    pub area_a: f64,
    /// Rod-side (annulus) area A_B, m^2.
    pub area_b: f64,
    pub stroke: f64,
    /// Dead volumes of each chamber with its hose at the end of its stroke, m^3.
    pub dead_volume_a: f64,
    pub dead_volume_b: f64,
}

impl DifferentialCylinder {
    pub fn from_diameters(d_piston: f64, d_rod: f64, stroke: f64, v_a0: f64, v_b0: f64) -> Self {
        Self {
            area_a: PI / 4.0 * d_piston * d_piston,
            area_b: PI / 4.0 * (d_piston * d_piston - d_rod * d_rod),
            stroke,
            dead_volume_a: v_a0,
            dead_volume_b: v_b0,
        }
    }

    /// Volume of chamber A at rod position x (0 = fully retracted).
    pub fn volume_a(&self, x: f64) -> f64 {
        self.dead_volume_a + self.area_a * x
    }

    pub fn volume_b(&self, x: f64) -> f64 {
        self.dead_volume_b + self.area_b * (self.stroke - x)
    }

    /// Net hydraulic force on the rod, + extending; the rod's own area sees the atmosphere.
    pub fn pressure_force(&self, p_a: f64, p_b: f64, p_atm: f64) -> f64 {
        p_a * self.area_a - p_b * self.area_b - p_atm * (self.area_a - self.area_b)
    }
}

/// Spring-damper end stops at x = 0 and x = stroke.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EndStops {
    pub stiffness: f64,
    pub damping: f64,
    pub stroke: f64,
}

impl EndStops {
    /// Force on the rod, + extending; zero inside the stroke.
    pub fn force(&self, x: f64, v: f64) -> f64 {
        if x < 0.0 {
            -self.stiffness * x - self.damping * v
        } else if x > self.stroke {
            -self.stiffness * (x - self.stroke) - self.damping * v
        } else {
            0.0
        }
    }

    /// The spring's part of `force`: the energy it stores is this force against the motion.
    pub fn spring_force(&self, x: f64) -> f64 {
        if x < 0.0 {
            -self.stiffness * x
        } else if x > self.stroke {
            -self.stiffness * (x - self.stroke)
        } else {
            0.0
        }
    }

    /// Power the stops' damping dissipates, W (b v^2 in contact, else zero).
    pub fn damping_power(&self, x: f64, v: f64) -> f64 {
        if x < 0.0 || x > self.stroke {
            self.damping * v * v
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reference() -> DifferentialCylinder {
        DifferentialCylinder::from_diameters(0.060, 0.030, 0.400, 2e-4, 2e-4)
    }

    #[test]
    fn areas_of_the_60_30_cylinder() {
        let c = reference();
        assert!((c.area_a - 2.827_433_388e-3).abs() < 1e-12); // pi/4 0.06^2
        assert!((c.area_b - 2.120_575_041e-3).abs() < 1e-12); // pi/4 (0.06^2 - 0.03^2)
    }

    #[test]
    fn volumes_trade_with_position() {
        let c = reference();
        assert_eq!(c.volume_a(0.0), 2e-4);
        assert!((c.volume_b(0.4) - 2e-4).abs() < 1e-18);
        assert!((c.volume_a(0.1) - (2e-4 + c.area_a * 0.1)).abs() < 1e-18);
    }

    #[test]
    fn pressure_force_balances_at_equal_pressure_times_areas() {
        let c = reference();
        let p_b = 6e5;
        let p_a = (p_b * c.area_b + 1e5 * (c.area_a - c.area_b)) / c.area_a;
        assert!(c.pressure_force(p_a, p_b, 1e5).abs() < 1e-9);
    }

    #[test]
    fn end_stops_push_back_only_outside_the_stroke() {
        let s = EndStops { stiffness: 1e8, damping: 2e4, stroke: 0.4 };
        assert_eq!(s.force(0.2, 1.0), 0.0);
        assert_eq!(s.force(-1e-4, 0.0), 1e4);
        assert!((s.force(0.4 + 1e-4, 0.1) - (-1e4 - 2e3)).abs() < 1e-6);
    }
}
