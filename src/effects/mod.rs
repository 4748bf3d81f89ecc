//! The effect library: physical effects that the base plant lacks and that a measurement may show.
//!
//! An effect is one small piece of code: its parameters (`params`), its switch (held by the plant),
//! and the term it adds (`apply`), which is also its own output. An effect may carry states of its
//! own (`states`, `initial`, `rates`, e.g. the oil temperature): the plant appends those of the
//! enabled effects to its state vector. Adding an effect means adding a file here and one line to
//! `LIBRARY`; nothing else in the plant, the FMU or the tools changes.

use crate::meta::params::ParamSpec;

mod cross_piston_leakage;
mod cylinder_coulomb;
mod cylinder_pressure_friction;
mod cylinder_stribeck;
mod entrained_air;
mod pump_coulomb_torque;
mod pump_pressure_torque;
mod rod_seal_leakage;
mod speed_dependent_leakage;
mod thermal_viscosity;
mod turbulent_pump_leakage;

/// Where the plant stands when an effect is evaluated (SI, pressures absolute).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OperatingPoint {
    /// Rod velocity, + extending.
    pub v: f64,
    /// Shaft speed, rad/s.
    pub w: f64,
    pub p_a: f64,
    pub p_b: f64,
    /// Reservoir (accumulator) pressure.
    pub p_r: f64,
    pub p_atm: f64,
    /// Pump displacements per radian.
    pub d_a: f64,
    pub d_b: f64,
    /// Bulk modulus of the oil without effects.
    pub beta: f64,
    /// The plant's viscous coefficients (laminar pump leakage, cylinder and shaft viscous
    /// friction) at its nominal oil temperature, for effects that change the viscosity.
    pub k_leak_a: f64,
    pub k_leak_b: f64,
    pub b_visc: f64,
    pub b_pump: f64,
}

/// The places where effects act. Additive terms start at zero; bulk moduli start at the oil's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Terms {
    /// Friction force on the rod, opposing +v, N.
    pub friction_force: f64,
    /// Torque taken from the shaft by the pumps, N m.
    pub pump_torque: f64,
    /// Extra leakage of pump A, from its chamber side to the reservoir, m^3/s.
    pub leak_pump_a: f64,
    /// Extra leakage of pump B, from its chamber side to the reservoir, m^3/s.
    pub leak_pump_b: f64,
    /// Leakage across the piston, A -> B, m^3/s.
    pub q_internal: f64,
    /// Leakage past the rod seal, B -> outside, m^3/s.
    pub q_external: f64,
    /// Effective bulk modulus in chamber A and B, Pa.
    pub beta_a: f64,
    pub beta_b: f64,
}

impl Terms {
    pub fn neutral(beta: f64) -> Self {
        Self {
            friction_force: 0.0,
            pump_torque: 0.0,
            leak_pump_a: 0.0,
            leak_pump_b: 0.0,
            q_internal: 0.0,
            q_external: 0.0,
            beta_a: beta,
            beta_b: beta,
        }
    }

    pub fn get(&self, term: Term) -> f64 {
        match term {
            Term::FrictionForce => self.friction_force,
            Term::PumpTorque => self.pump_torque,
            Term::LeakPumpA => self.leak_pump_a,
            Term::LeakPumpB => self.leak_pump_b,
            Term::InternalLeakage => self.q_internal,
            Term::ExternalLeakage => self.q_external,
            Term::BulkModulusA => self.beta_a,
            Term::BulkModulusB => self.beta_b,
        }
    }
}

/// Names a field of `Terms`, so that an effect can say which of them is its output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Term {
    FrictionForce,
    PumpTorque,
    LeakPumpA,
    LeakPumpB,
    InternalLeakage,
    ExternalLeakage,
    BulkModulusA,
    BulkModulusB,
}

/// One output of an effect: its own contribution, read from the `Terms` it alone produced.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EffectOutput {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    pub term: Term,
}

/// A state an effect carries (its value is also an output of the FMU).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateSpec {
    pub name: &'static str,
    pub unit: &'static str,
    pub description: &'static str,
    /// Typical magnitude: the integrator's absolute tolerance is rtol times this.
    pub nominal: f64,
}

pub trait Effect: Sync {
    fn name(&self) -> &'static str;
    fn description(&self) -> &'static str;
    fn params(&self) -> &'static [ParamSpec];
    fn outputs(&self) -> &'static [EffectOutput];
    /// Adds the effect's terms at `op`, with parameter values `p` in the order of `params()` and
    /// the effect's own states `x` in the order of `states()` (empty for most effects).
    fn apply(&self, p: &[f64], x: &[f64], op: &OperatingPoint, terms: &mut Terms);
    /// The effect's own states; most effects have none.
    fn states(&self) -> &'static [StateSpec] {
        &[]
    }
    /// Writes the initial values of the states into `x`.
    fn initial(&self, _p: &[f64], _x: &mut [f64]) {}
    /// Writes dx/dt into `dxdt`, given `p_loss`, the power the plant dissipates at `op` (W).
    fn rates(&self, _p: &[f64], _x: &[f64], _op: &OperatingPoint, _p_loss: f64, _dxdt: &mut [f64]) {}
}

/// Every effect of the library, in a fixed order (it fixes the FMU's value references).
pub const LIBRARY: &[&dyn Effect] = &[
    &cylinder_coulomb::CylinderCoulomb,
    &cylinder_stribeck::CylinderStribeck,
    &cylinder_pressure_friction::CylinderPressureFriction,
    &cross_piston_leakage::CrossPistonLeakage,
    &rod_seal_leakage::RodSealLeakage,
    &pump_coulomb_torque::PumpCoulombTorque,
    &pump_pressure_torque::PumpPressureTorque,
    &entrained_air::EntrainedAir,
    &turbulent_pump_leakage::TurbulentPumpLeakage,
    &speed_dependent_leakage::SpeedDependentLeakage,
    &thermal_viscosity::ThermalViscosity,
];

/// The index of an effect in `LIBRARY` by name.
pub fn index_of(name: &str) -> Option<usize> {
    LIBRARY.iter().position(|e| e.name() == name)
}

/// Default parameter values of an effect, in the order of its `params()`.
pub fn defaults(effect: &dyn Effect) -> Vec<f64> {
    effect.params().iter().map(|p| p.default).collect()
}

/// The initial states of an effect for parameter values `p`.
pub fn initial_states(effect: &dyn Effect, p: &[f64]) -> Vec<f64> {
    let mut x = vec![0.0; effect.states().len()];
    effect.initial(p, &mut x);
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    pub(crate) fn op() -> OperatingPoint {
        OperatingPoint {
            v: 0.05,
            w: 100.0,
            p_a: 40e5,
            p_b: 7e5,
            p_r: 6e5,
            p_atm: 1e5,
            d_a: 13.03e-6 / (2.0 * std::f64::consts::PI),
            d_b: 9.35e-6 / (2.0 * std::f64::consts::PI),
            beta: 0.8e9,
            k_leak_a: 1e-12,
            k_leak_b: 1e-12,
            b_visc: 3000.0,
            b_pump: 1e-3,
        }
    }

    /// Applies one effect alone at its defaults, its states (if any) at `x`.
    pub(crate) fn alone_at(e: &dyn Effect, x: &[f64], op: &OperatingPoint) -> Terms {
        let mut t = Terms::neutral(op.beta);
        e.apply(&defaults(e), x, op, &mut t);
        t
    }

    /// Applies one effect alone at its defaults, its states moved off their initial values by a
    /// tenth of their nominal magnitude (at the initial values a drifting effect does nothing yet).
    pub(crate) fn alone(e: &dyn Effect, op: &OperatingPoint) -> Terms {
        let x: Vec<f64> = initial_states(e, &defaults(e))
            .iter()
            .zip(e.states())
            .map(|(x, s)| x + 0.1 * s.nominal)
            .collect();
        alone_at(e, &x, op)
    }

    #[test]
    fn names_are_unique_and_parameters_declared() {
        for (i, e) in LIBRARY.iter().enumerate() {
            assert_eq!(index_of(e.name()), Some(i), "{} twice", e.name());
            assert!(!e.outputs().is_empty(), "{} has no output", e.name());
            for p in e.params() {
                assert!(p.bound.admits(p.default), "{}.{} default", e.name(), p.name);
                assert!(!p.unit.is_empty() && !p.description.is_empty());
            }
            let names: Vec<&str> =
                e.params().iter().map(|p| p.name).chain(e.outputs().iter().map(|o| o.name)).collect();
            for s in e.states() {
                assert!(s.nominal > 0.0 && !s.unit.is_empty() && !s.description.is_empty());
                assert!(!names.contains(&s.name), "{}.{} twice", e.name(), s.name);
            }
        }
    }

    #[test]
    fn each_effect_changes_only_its_own_outputs() {
        let op = op();
        let neutral = Terms::neutral(op.beta);
        let all = [
            Term::FrictionForce,
            Term::PumpTorque,
            Term::LeakPumpA,
            Term::LeakPumpB,
            Term::InternalLeakage,
            Term::ExternalLeakage,
            Term::BulkModulusA,
            Term::BulkModulusB,
        ];
        for e in LIBRARY {
            let t = alone(*e, &op);
            let own: Vec<Term> = e.outputs().iter().map(|o| o.term).collect();
            for term in all {
                if own.contains(&term) {
                    assert_ne!(t.get(term), neutral.get(term), "{} does nothing", e.name());
                } else {
                    assert_eq!(t.get(term), neutral.get(term), "{} touches {term:?}", e.name());
                }
            }
        }
    }
}
