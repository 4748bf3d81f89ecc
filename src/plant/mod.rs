//! The reference EHA plant: the components of `crate::physics` connected as in SPEC.md, with
//! the effects of `crate::effects` switchable on top. It knows nothing of FMI; `simulation` adds
//! time, state and the integrator. The state vector is SPEC's (`state`), followed by the states of
//! the enabled effects in the order of `effects::LIBRARY`.

pub mod params;
pub mod signals;
pub mod simulation;

use serde::{Deserialize, Serialize};

use crate::effects::{self, Effect, OperatingPoint, Terms, LIBRARY};
use crate::physics::{
    accumulator::GasAccumulator,
    cylinder::{DifferentialCylinder, EndStops},
    fluid, friction,
    motor::{self, ShaftInertia},
    pump::{self, FixedDisplacementPump},
    valves::{CheckValve, ReliefValve},
};
pub use params::PlantParams;

/// Atmospheric pressure, Pa (pressures are absolute).
pub const P_ATM: f64 = 1e5;

/// Indices into the state vector.
pub mod state {
    pub const X: usize = 0;
    pub const V: usize = 1;
    pub const P_A: usize = 2;
    pub const P_B: usize = 3;
    pub const V_FL: usize = 4;
    /// Shaft speed, a state of the torque-driven variant only.
    pub const W: usize = 5;
}

/// Indices into `PowerFlows::losses`: where the plant dissipates power.
pub mod loss {
    pub const PUMP_A: usize = 0;
    pub const PUMP_B: usize = 1;
    pub const SHAFT: usize = 2;
    pub const CHECK_VALVE_A: usize = 3;
    pub const CHECK_VALVE_B: usize = 4;
    pub const RELIEF_VALVE_A: usize = 5;
    pub const RELIEF_VALVE_B: usize = 6;
    pub const CYLINDER: usize = 7;
    pub const END_STOPS: usize = 8;
    pub const COUNT: usize = 9;
}

/// What drives the pump shaft.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Drive {
    /// The shaft speed is imposed (an ideal speed-controlled motor).
    Speed,
    /// The motor torque is imposed; the shaft speed follows from the inertia.
    Torque,
}

/// Inputs held over a step. `motor_speed` is used by the speed drive, `motor_torque` by the torque drive.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    pub motor_speed: f64,
    pub motor_torque: f64,
    pub load_force: f64,
}

/// Whether an effect is on, and its parameter values in the order of its `params()`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EffectSetting {
    pub enabled: bool,
    pub values: Vec<f64>,
}

/// The plant as configured: drive, parameters and effects.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    pub drive: Drive,
    pub params: PlantParams,
    /// One entry per effect of `effects::LIBRARY`, in its order. Once a simulation runs, switch
    /// through `Simulation::set_effect_enabled`: an effect's states join the state vector.
    pub effects: Vec<EffectSetting>,
}

/// The components assembled from the parameters, ready for the hot path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Circuit {
    pub cylinder: DifferentialCylinder,
    pub end_stops: EndStops,
    pub pump_a: FixedDisplacementPump,
    pub pump_b: FixedDisplacementPump,
    pub accumulator: GasAccumulator,
    pub check_valve: CheckValve,
    pub relief_valve: ReliefValve,
    pub shaft: ShaftInertia,
}

/// Everything the plant computes at one instant: flows, forces, torques and derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Evaluation {
    pub w: f64,
    pub p_r: f64,
    /// Net flows of pump A into chamber A and of chamber B into pump B (SPEC's q_A, q_B).
    pub q_pump_a: f64,
    pub q_pump_b: f64,
    /// Total leakage of each pump (laminar plus effects), to the reservoir.
    pub q_leak_a: f64,
    pub q_leak_b: f64,
    pub q_check_a: f64,
    pub q_check_b: f64,
    pub q_relief_a: f64,
    pub q_relief_b: f64,
    pub q_internal: f64,
    pub q_external: f64,
    pub beta_a: f64,
    pub beta_b: f64,
    /// Total friction force on the rod (viscous plus effects), opposing +v.
    pub f_friction: f64,
    pub f_end: f64,
    /// Torque the pumps take from the shaft (SPEC's motor_torque, T_shaft).
    pub t_shaft: f64,
    /// The part of `t_shaft` that is friction (viscous and effects), N m.
    pub t_friction: f64,
    /// Power dissipated in the oil: throttling in leaks and valves, friction of rod and shaft, W.
    pub p_loss: f64,
    /// dx/dt for SPEC's states (the last entry only for the torque drive); the effects' states
    /// have theirs from `Plant::derivatives`.
    pub derivative: [f64; 6],
}

/// Where the power goes at one instant, W: computed from an evaluation only where it is asked
/// for (outputs, energy counters), so the plain rhs does not pay for it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PowerFlows {
    /// The motor gives the shaft, T w (negative: the shaft drives the motor).
    pub shaft: f64,
    /// The pumps' hydraulic power: their net flows times their pressure rises.
    pub hydraulic: f64,
    /// The chamber pressures on the piston, counted from the atmosphere, F_p v.
    pub cylinder: f64,
    /// The rod gives the external load, load_force v (negative: the load drives).
    pub load: f64,
    /// Each part's dissipated power (indices in `loss`): the oil's `p_loss` split by where it
    /// arises, and the end stops' damping, which heats the stops rather than the oil.
    pub losses: [f64; loss::COUNT],
}

impl PowerFlows {
    /// The powers of the energy accounting: the motor supplies, the load takes, the parts lose.
    pub fn totals(&self) -> crate::engine::energy::Powers {
        crate::engine::energy::Powers {
            supplied: self.shaft,
            delivered: self.load,
            loss: self.losses.iter().sum(),
        }
    }
}

impl Plant {
    pub fn new(drive: Drive) -> Self {
        Self {
            drive,
            params: PlantParams::default(),
            effects: LIBRARY
                .iter()
                .map(|e| EffectSetting { enabled: false, values: effects::defaults(*e) })
                .collect(),
        }
    }

    /// SPEC's states, without those of the effects.
    pub fn n_base_states(&self) -> usize {
        match self.drive {
            Drive::Speed => 5,
            Drive::Torque => 6,
        }
    }

    pub fn n_states(&self) -> usize {
        self.n_base_states() + self.enabled().map(|(e, _)| e.states().len()).sum::<usize>()
    }

    /// The enabled effects with their parameter values, in the order of `LIBRARY`.
    fn enabled(&self) -> impl Iterator<Item = (&'static dyn Effect, &[f64])> {
        LIBRARY.iter().zip(&self.effects).filter(|(_, s)| s.enabled).map(|(e, s)| (*e, &s.values[..]))
    }

    /// Where the states of effect `e` are in the state vector (or would be, were it enabled).
    pub fn state_slot(&self, e: usize) -> usize {
        self.n_base_states()
            + LIBRARY[..e]
                .iter()
                .zip(&self.effects)
                .filter(|(_, s)| s.enabled)
                .map(|(effect, _)| effect.states().len())
                .sum::<usize>()
    }

    pub fn circuit(&self) -> Circuit {
        let p = &self.params;
        Circuit {
            cylinder: DifferentialCylinder::from_diameters(p.d_piston, p.d_rod, p.stroke, p.V_A0, p.V_B0),
            end_stops: EndStops { stiffness: p.k_end, damping: p.b_end, stroke: p.stroke },
            pump_a: FixedDisplacementPump::from_displacement_per_rev(p.D_A_rev),
            pump_b: FixedDisplacementPump::from_displacement_per_rev(p.D_B_rev),
            accumulator: GasAccumulator {
                gas_volume: p.V_acc,
                precharge: p.p_pre,
                polytropic_exponent: p.n_poly,
            },
            check_valve: CheckValve { cracking_pressure: p.cv_crack, gain: p.K_cv },
            relief_valve: ReliefValve { setting: p.rv_set, gain: p.K_rv },
            shaft: ShaftInertia { inertia: p.J_motor },
        }
    }

    /// SPEC's initial state: rod at x0 at rest, B and the accumulator at p_R0, A in static
    /// equilibrium with the load force at the start time, shaft at rest.
    pub fn initial_state(&self, inputs: &Inputs) -> Vec<f64> {
        let c = self.circuit();
        let p = &self.params;
        let p_b = p.p_R0;
        let p_a =
            (p_b * c.cylinder.area_b + P_ATM * (c.cylinder.area_a - c.cylinder.area_b) + inputs.load_force)
                / c.cylinder.area_a;
        let mut y = vec![p.x0, 0.0, p_a, p_b, c.accumulator.oil_volume_at(p.p_R0)];
        if self.drive == Drive::Torque {
            y.push(0.0);
        }
        for (effect, values) in self.enabled() {
            y.extend(effects::initial_states(effect, values));
        }
        y
    }

    /// Evaluates the plant at state `y` with inputs `u`: one code path for derivatives and outputs.
    #[inline]
    pub fn evaluate(&self, c: &Circuit, y: &[f64], u: &Inputs) -> Evaluation {
        use state::*;
        let p = &self.params;
        let op = self.operating_point(c, y, u);
        let (x, v, p_a, p_b, w, p_r) = (y[X], op.v, op.p_a, op.p_b, op.w, op.p_r);
        let mut terms = Terms::neutral(p.beta);
        let mut slot = self.n_base_states();
        for (effect, values) in self.enabled() {
            let n = effect.states().len();
            effect.apply(values, &y[slot..slot + n], &op, &mut terms);
            slot += n;
        }

        let q_leak_a = pump::laminar_leakage(p.K_leak_A, p_a - p_r) + terms.leak_pump_a;
        let q_leak_b = pump::laminar_leakage(p.K_leak_B, p_b - p_r) + terms.leak_pump_b;
        let q_pump_a = c.pump_a.ideal_flow(w) - q_leak_a;
        let q_pump_b = c.pump_b.ideal_flow(w) + q_leak_b;
        let q_check_a = c.check_valve.flow(p_r, p_a);
        let q_check_b = c.check_valve.flow(p_r, p_b);
        let q_relief_a = c.relief_valve.flow(p_a, p_r);
        let q_relief_b = c.relief_valve.flow(p_b, p_r);
        let (q_i, q_e) = (terms.q_internal, terms.q_external);

        let cyl = &c.cylinder;
        let f_friction = friction::viscous(p.b_visc, v) + terms.friction_force;
        let f_end = c.end_stops.force(x, v);
        let t_shaft = c.pump_a.ideal_torque(p_a - p_r) - c.pump_b.ideal_torque(p_b - p_r)
            + motor::viscous_torque(p.B_pump, w)
            + terms.pump_torque;
        let t_friction = motor::viscous_torque(p.B_pump, w) + terms.pump_torque;
        // Every term is a flow times the pressure it falls through, or a friction times its speed
        // (the end stops' damping is left out: it heats the stops, not the oil). The same terms,
        // apart, are `PowerFlows::losses`.
        let p_loss = q_leak_a * (p_a - p_r)
            + q_leak_b * (p_b - p_r)
            + q_check_a * (p_r - p_a)
            + q_check_b * (p_r - p_b)
            + q_relief_a * (p_a - p_r)
            + q_relief_b * (p_b - p_r)
            + q_i * (p_a - p_b)
            + q_e * (p_b - P_ATM)
            + f_friction * v
            + (motor::viscous_torque(p.B_pump, w) + terms.pump_torque) * w;

        let mut d = [0.0; 6];
        d[X] = v;
        d[V] = (cyl.pressure_force(p_a, p_b, P_ATM) - u.load_force - f_friction + f_end) / p.mass;
        d[P_A] = fluid::pressure_rate(
            terms.beta_a,
            cyl.volume_a(x),
            q_pump_a + q_check_a - q_relief_a - cyl.area_a * v - q_i,
        );
        d[P_B] = fluid::pressure_rate(
            terms.beta_b,
            cyl.volume_b(x),
            -q_pump_b + q_check_b - q_relief_b + cyl.area_b * v + q_i - q_e,
        );
        d[V_FL] = q_pump_b - q_pump_a - q_check_a - q_check_b + q_relief_a + q_relief_b;
        if self.drive == Drive::Torque {
            d[W] = c.shaft.acceleration(u.motor_torque, t_shaft);
        }

        Evaluation {
            w,
            p_r,
            q_pump_a,
            q_pump_b,
            q_leak_a,
            q_leak_b,
            q_check_a,
            q_check_b,
            q_relief_a,
            q_relief_b,
            q_internal: q_i,
            q_external: q_e,
            beta_a: terms.beta_a,
            beta_b: terms.beta_b,
            f_friction,
            f_end,
            t_shaft,
            t_friction,
            p_loss,
            derivative: d,
        }
    }

    /// Where the power goes at state `y` with inputs `u`, from the evaluation `e` there.
    pub fn power_flows(&self, c: &Circuit, y: &[f64], u: &Inputs, e: &Evaluation) -> PowerFlows {
        use state::*;
        let (x, v, p_a, p_b, p_r, w) = (y[X], y[V], y[P_A], y[P_B], e.p_r, e.w);
        let mut losses = [0.0; loss::COUNT];
        losses[loss::PUMP_A] = e.q_leak_a * (p_a - p_r);
        losses[loss::PUMP_B] = e.q_leak_b * (p_b - p_r);
        losses[loss::SHAFT] = e.t_friction * w;
        losses[loss::CHECK_VALVE_A] = e.q_check_a * (p_r - p_a);
        losses[loss::CHECK_VALVE_B] = e.q_check_b * (p_r - p_b);
        losses[loss::RELIEF_VALVE_A] = e.q_relief_a * (p_a - p_r);
        losses[loss::RELIEF_VALVE_B] = e.q_relief_b * (p_b - p_r);
        // Oil lost past the rod seal leaves at chamber B's pressure above the atmosphere.
        losses[loss::CYLINDER] = e.f_friction * v + e.q_internal * (p_a - p_b) + e.q_external * (p_b - P_ATM);
        losses[loss::END_STOPS] = c.end_stops.damping_power(x, v);
        PowerFlows {
            shaft: match self.drive {
                Drive::Speed => e.t_shaft * w,
                Drive::Torque => u.motor_torque * w,
            },
            hydraulic: e.q_pump_a * (p_a - p_r) + e.q_pump_b * (p_r - p_b),
            cylinder: c.cylinder.pressure_force(p_a, p_b, P_ATM) * v,
            load: u.load_force * v,
            losses,
        }
    }

    /// dy/dt at state `y` with inputs `u`: SPEC's states, then those of the enabled effects; and,
    /// unless `energy_rates` is empty, d/dt of the energy integrals (`energy::rates`).
    #[inline]
    pub fn derivatives(
        &self,
        c: &Circuit,
        y: &[f64],
        u: &Inputs,
        dydt: &mut [f64],
        energy_rates: &mut [f64],
    ) {
        let e = self.evaluate(c, y, u);
        let n = self.n_base_states();
        dydt[..n].copy_from_slice(&e.derivative[..n]);
        if dydt.len() > n {
            let op = self.operating_point(c, y, u);
            let mut slot = n;
            for (effect, values) in self.enabled() {
                let k = effect.states().len();
                let (x, dxdt) = (&y[slot..slot + k], &mut dydt[slot..slot + k]);
                effect.rates(values, x, &op, e.p_loss, dxdt);
                slot += k;
            }
        }
        if !energy_rates.is_empty() {
            energy_rates
                .copy_from_slice(&crate::engine::energy::rates(self.power_flows(c, y, u, &e).totals()));
        }
    }

    /// Where the plant stands at state `y` with inputs `u`, as the effects see it.
    #[inline]
    pub fn operating_point(&self, c: &Circuit, y: &[f64], u: &Inputs) -> OperatingPoint {
        use state::*;
        OperatingPoint {
            v: y[V],
            w: match self.drive {
                Drive::Speed => u.motor_speed,
                Drive::Torque => y[W],
            },
            p_a: y[P_A],
            p_b: y[P_B],
            p_r: c.accumulator.pressure(y[V_FL]),
            p_atm: P_ATM,
            d_a: c.pump_a.displacement,
            d_b: c.pump_b.displacement,
            beta: self.params.beta,
            k_leak_a: self.params.K_leak_A,
            k_leak_b: self.params.K_leak_B,
            b_visc: self.params.b_visc,
            b_pump: self.params.B_pump,
        }
    }

    /// The output `k` of effect `e` (its own contribution): zero (or the oil's modulus) when off.
    pub fn effect_output(&self, c: &Circuit, e: usize, k: usize, y: &[f64], u: &Inputs) -> f64 {
        let effect = LIBRARY[e];
        let op = self.operating_point(c, y, u);
        let mut terms = Terms::neutral(op.beta);
        if self.effects[e].enabled {
            let slot = self.state_slot(e);
            effect.apply(&self.effects[e].values, &y[slot..slot + effect.states().len()], &op, &mut terms);
        }
        terms.get(effect.outputs()[k].term)
    }

    /// The state `k` of effect `e`: its initial value when the effect is off.
    pub fn effect_state(&self, e: usize, k: usize, y: &[f64]) -> f64 {
        if self.effects[e].enabled {
            y[self.state_slot(e) + k]
        } else {
            effects::initial_states(LIBRARY[e], &self.effects[e].values)[k]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_state_is_in_force_equilibrium() {
        // SPEC: with p_A in static equilibrium and the shaft at rest, the rod does not accelerate;
        // only pump A's laminar leakage bleeds chamber A (the reference trace falls by ~943 Pa in
        // its first millisecond).
        for drive in [Drive::Speed, Drive::Torque] {
            let plant = Plant::new(drive);
            let u = Inputs { load_force: 2000.0, ..Default::default() };
            let y = plant.initial_state(&u);
            let c = plant.circuit();
            let e = plant.evaluate(&c, &y, &u);
            assert!((e.p_r - 6e5).abs() < 1e-6);
            let d = &e.derivative[..plant.n_states()];
            assert!(d[state::V].abs() < 1e-9, "{d:?}");
            let leak = 1e-12 * (y[state::P_A] - 6e5);
            let expected = -0.8e9 / c.cylinder.volume_a(0.1) * leak;
            assert!((d[state::P_A] - expected).abs() < 1e-6 * expected.abs(), "{d:?}");
            assert!((expected * 1e-3 + 943.0).abs() < 30.0, "{expected}");
            assert_eq!(d[state::P_B], 0.0);
        }
    }

    #[test]
    fn pumps_move_oil_from_accumulator_into_a() {
        let plant = Plant::new(Drive::Speed);
        let u = Inputs { motor_speed: 100.0, ..Default::default() };
        let y = plant.initial_state(&u);
        let e = plant.evaluate(&plant.circuit(), &y, &u);
        // + speed: oil into A (pressure rises), out of B, accumulator loses the difference.
        assert!(e.derivative[state::P_A] > 0.0 && e.derivative[state::P_B] < 0.0);
        let c = plant.circuit();
        let dv = (c.pump_b.displacement - c.pump_a.displacement) * 100.0 + e.q_leak_a + e.q_leak_b;
        assert!((e.derivative[state::V_FL] - dv).abs() < 1e-15);
    }

    #[test]
    fn torque_drive_accelerates_the_shaft() {
        let plant = Plant::new(Drive::Torque);
        let u = Inputs { motor_torque: 1.0, ..Default::default() };
        let y = plant.initial_state(&u);
        let e = plant.evaluate(&plant.circuit(), &y, &u);
        // J dw/dt = T - T_shaft, T_shaft = D_A (p_A - p_R) - D_B (p_B - p_R) at rest.
        let expected = (1.0 - e.t_shaft) / 2e-3;
        assert!((e.derivative[state::W] - expected).abs() < 1e-9);
    }

    #[test]
    fn effects_only_act_when_enabled() {
        let mut plant = Plant::new(Drive::Speed);
        let u = Inputs::default();
        let mut y = plant.initial_state(&u);
        y[state::V] = 0.05;
        let c = plant.circuit();
        let e = effects::index_of("cylinder_coulomb").unwrap();
        let off = plant.evaluate(&c, &y, &u).f_friction;
        assert_eq!(plant.effect_output(&c, e, 0, &y, &u), 0.0);
        plant.effects[e].enabled = true;
        let on = plant.evaluate(&c, &y, &u).f_friction;
        // SPEC: F_c tanh(v/v_c) with F_c = 300 N.
        assert!((on - off - 300.0 * 50.0f64.tanh()).abs() < 1e-9);
        assert_eq!(plant.effect_output(&c, e, 0, &y, &u), on - off);
    }
}
