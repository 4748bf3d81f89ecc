//! Parameters of the reference plant (SPEC.md's table, the names are a contract).

use crate::meta::params::Bound::{NonNegative, Positive};
use crate::parameters;

parameters! {
    /// The reference EHA plant: 60/30 x 400 mm cylinder, two gear pumps on one shaft, accumulator
    /// as reservoir, anti-cavitation check valves and relief valves.
    pub struct PlantParams {
        d_piston: "m" = 0.060, Positive, "piston diameter";
        d_rod: "m" = 0.030, Positive, "rod diameter";
        stroke: "m" = 0.400, Positive, "cylinder stroke";
        V_A0: "m3" = 2.0e-4, Positive, "dead volume of chamber A with its hose";
        V_B0: "m3" = 2.0e-4, Positive, "dead volume of chamber B with its hose";
        mass: "kg" = 100.0, Positive, "moving mass of rod, piston and load";
        b_visc: "N.s/m" = 3000.0, NonNegative, "viscous friction coefficient of the cylinder";
        k_end: "N/m" = 1e8, Positive, "end-stop stiffness";
        b_end: "N.s/m" = 2e4, NonNegative, "end-stop damping";
        x0: "m" = 0.10, NonNegative, "initial rod position (0 = fully retracted)";
        D_A_rev: "m3/rev" = 13.03e-6, Positive, "displacement of pump A per revolution";
        D_B_rev: "m3/rev" = 9.35e-6, Positive, "displacement of pump B per revolution";
        K_leak_A: "m3/(s.Pa)" = 1e-12, NonNegative, "laminar leakage coefficient of pump A";
        K_leak_B: "m3/(s.Pa)" = 1e-12, NonNegative, "laminar leakage coefficient of pump B";
        B_pump: "N.m.s/rad" = 1e-3, NonNegative, "viscous torque coefficient of the pump shaft";
        beta: "Pa" = 0.8e9, Positive, "effective bulk modulus of the oil";
        V_acc: "m3" = 0.7e-3, Positive, "accumulator gas volume at precharge";
        p_pre: "Pa" = 4e5, Positive, "accumulator precharge pressure (absolute)";
        n_poly: "1" = 1.4, Positive, "polytropic exponent of the accumulator gas";
        p_R0: "Pa" = 6e5, Positive, "initial accumulator pressure (absolute)";
        cv_crack: "Pa" = 2.5e5, NonNegative, "cracking pressure of the check valves";
        K_cv: "m3/(s.Pa)" = 2e-9, NonNegative, "flow gain of the check valves above cracking";
        rv_set: "Pa" = 30e5, NonNegative, "relief valve setting above the accumulator pressure";
        K_rv: "m3/(s.Pa)" = 2e-9, NonNegative, "flow gain of the relief valves above the setting";
        J_motor: "kg.m2" = 2e-3, Positive, "inertia of motor and pump shaft (torque-driven variant)";
    }
}

impl PlantParams {
    /// Checks the relations between parameters that single bounds cannot express.
    pub fn check_consistency(&self) -> Result<(), String> {
        if self.d_rod >= self.d_piston {
            return Err(format!("d_rod = {} must be smaller than d_piston = {}", self.d_rod, self.d_piston));
        }
        if self.x0 > self.stroke {
            return Err(format!("x0 = {} must lie within the stroke [0, {}]", self.x0, self.stroke));
        }
        if self.p_R0 < self.p_pre {
            return Err(format!(
                "p_R0 = {} must be at least the precharge p_pre = {} (the accumulator cannot hold negative oil)",
                self.p_R0, self.p_pre
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn get_and_set_follow_the_table() {
        let mut p = PlantParams::default();
        let i = PlantParams::SPECS.iter().position(|s| s.name == "b_visc").unwrap();
        assert_eq!(p.get(i), 3000.0);
        p.set(i, 4500.0);
        assert_eq!(p.b_visc, 4500.0);
        for (k, s) in PlantParams::SPECS.iter().enumerate() {
            assert_eq!(PlantParams::default().get(k), s.default, "{}", s.name);
        }
    }

    #[test]
    fn inconsistent_geometry_is_named() {
        let p = PlantParams { d_rod: 0.07, ..Default::default() };
        assert!(p.check_consistency().unwrap_err().contains("d_rod"));
        let p = PlantParams { p_R0: 3e5, ..Default::default() };
        assert!(p.check_consistency().unwrap_err().contains("p_R0"));
        assert!(PlantParams::default().check_consistency().is_ok());
    }
}
