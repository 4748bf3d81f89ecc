//! A plant in time: its state, held inputs and the stiff integrator that advances it.

use serde::{Deserialize, Serialize};

use super::{signals::Signal, state, Circuit, Drive, Evaluation, Inputs, Plant, PowerFlows, P_ATM};
use crate::effects::{self, LIBRARY};
use crate::engine::energy::{EnergyOutput, ENERGIES};
use crate::solver::{Integrator, OdeSystem, SolverError, Tolerance};

/// Default relative tolerance of the integrator.
pub const DEFAULT_RTOL: f64 = 1e-6;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Simulation {
    pub plant: Plant,
    pub inputs: Inputs,
    pub time: f64,
    pub state: Vec<f64>,
    /// Whether `energy` is integrated. Off by default: the counters
    /// cost about 9 % of the run time; the powers are there either way.
    pub energy_enabled: bool,
    /// The energy integrals of `energy::ENERGIES` since the start, J: quadratures of the
    /// integrator, so they do not change its steps (zero unless `energy_enabled`).
    pub energy: [f64; 5],
    pub rtol: f64,
    integrator: Integrator,
    /// The tolerance for the current parameters and rtol, set by `initialize`.
    tolerance: Tolerance,
}

/// The plant's ODE with the inputs held, as the solver sees it.
struct HeldInputs<'a> {
    plant: &'a Plant,
    circuit: Circuit,
    inputs: Inputs,
    /// Whether the energy integrals ride along.
    energy: bool,
}

impl OdeSystem for HeldInputs<'_> {
    fn dim(&self) -> usize {
        self.plant.n_states()
    }

    fn rhs(&self, _t: f64, y: &[f64], dydt: &mut [f64]) {
        self.plant.derivatives(&self.circuit, y, &self.inputs, dydt, &mut []);
    }

    fn quadratures(&self) -> usize {
        if self.energy {
            ENERGIES.len()
        } else {
            0
        }
    }

    fn rhs_with_quadratures(&self, _t: f64, y: &[f64], dydt: &mut [f64], dq: &mut [f64]) {
        self.plant.derivatives(&self.circuit, y, &self.inputs, dydt, dq);
    }
}

impl Simulation {
    pub fn new(drive: Drive) -> Self {
        let plant = Plant::new(drive);
        let inputs = Inputs::default();
        let state = plant.initial_state(&inputs);
        let integrator = Integrator::new(plant.n_states());
        let mut sim = Self {
            plant,
            inputs,
            time: 0.0,
            state,
            energy_enabled: false,
            energy: [0.0; 5],
            rtol: DEFAULT_RTOL,
            integrator,
            tolerance: Tolerance { rtol: DEFAULT_RTOL, atol: Vec::new() },
        };
        sim.tolerance = sim.tolerance();
        sim
    }

    /// Starts at `t0` from SPEC's initial state for the current parameters and inputs.
    pub fn initialize(&mut self, t0: f64) -> Result<(), String> {
        self.plant.params.check_consistency()?;
        if !(self.rtol > 0.0 && self.rtol < 1.0) {
            return Err(format!("relative tolerance {} must lie in (0, 1)", self.rtol));
        }
        self.time = t0;
        self.state = self.plant.initial_state(&self.inputs);
        self.energy = [0.0; 5];
        self.integrator = Integrator::new(self.plant.n_states());
        self.tolerance = self.tolerance();
        Ok(())
    }

    /// Absolute tolerances: the relative tolerance times each state's nominal magnitude.
    fn tolerance(&self) -> Tolerance {
        let p = &self.plant.params;
        let mut nominal = vec![0.0; self.plant.n_states()];
        nominal[state::X] = p.stroke;
        nominal[state::V] = 1e-2;
        nominal[state::P_A] = 10.0 * P_ATM;
        nominal[state::P_B] = 10.0 * P_ATM;
        nominal[state::V_FL] = p.V_acc;
        if self.plant.drive == Drive::Torque {
            nominal[state::W] = 100.0;
        }
        for (e, effect) in LIBRARY.iter().enumerate().filter(|(e, _)| self.plant.effects[*e].enabled) {
            let slot = self.plant.state_slot(e);
            for (k, s) in effect.states().iter().enumerate() {
                nominal[slot + k] = s.nominal;
            }
        }
        Tolerance { rtol: self.rtol, atol: nominal.iter().map(|n| n * self.rtol).collect() }
    }

    /// Switches effect `e` on or off. The states of an effect that has some join the state vector
    /// at their initial values, or leave it, and the integrator restarts on the new vector.
    pub fn set_effect_enabled(&mut self, e: usize, on: bool) {
        if self.plant.effects[e].enabled == on {
            return;
        }
        let n = LIBRARY[e].states().len();
        let slot = self.plant.state_slot(e);
        if on {
            let x0 = effects::initial_states(LIBRARY[e], &self.plant.effects[e].values);
            self.state.splice(slot..slot, x0);
        } else {
            self.state.drain(slot..slot + n);
        }
        self.plant.effects[e].enabled = on;
        if n > 0 {
            self.integrator = Integrator::new(self.plant.n_states());
            self.tolerance = self.tolerance();
        }
    }

    /// Advances by `h` with the inputs held. On failure the state stays at the last accepted step.
    pub fn step(&mut self, h: f64) -> Result<(), SolverError> {
        let tol = &self.tolerance;
        let ode = HeldInputs {
            plant: &self.plant,
            circuit: self.plant.circuit(),
            inputs: self.inputs,
            energy: self.energy_enabled,
        };
        let t1 = self.time + h;
        let energy = if self.energy_enabled { &mut self.energy[..] } else { &mut [] };
        let result =
            self.integrator.advance_with_quadratures(&ode, self.time, t1, &mut self.state, energy, tol);
        match &result {
            Ok(()) => self.time = t1,
            Err(e) => self.time = e.t,
        }
        result
    }

    pub fn evaluation(&self) -> Evaluation {
        self.plant.evaluate(&self.plant.circuit(), &self.state, &self.inputs)
    }

    pub fn power_flows(&self, e: &Evaluation) -> PowerFlows {
        self.plant.power_flows(&self.plant.circuit(), &self.state, &self.inputs, e)
    }

    pub fn signal(&self, s: Signal) -> f64 {
        let e = self.evaluation();
        let f = std::cell::OnceCell::new();
        s.value(&self.state, &e, || f.get_or_init(|| self.power_flows(&e)))
    }

    /// An output of the energy accounting.
    pub fn energy(&self, o: EnergyOutput) -> f64 {
        o.value(&self.energy, self.power_flows(&self.evaluation()).totals())
    }

    pub fn effect_output(&self, effect: usize, k: usize) -> f64 {
        self.plant.effect_output(&self.plant.circuit(), effect, k, &self.state, &self.inputs)
    }

    pub fn effect_state(&self, effect: usize, k: usize) -> f64 {
        self.plant.effect_state(effect, k, &self.state)
    }

    pub fn solver_stats(&self) -> &crate::solver::Stats {
        self.integrator.stats()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::{loss, state};

    /// The energy the plant holds at `sim`'s state above its initial one, computed from the state
    /// alone (not from the accounting): kinetic energy of the rod and the shaft, the end stops'
    /// spring, the accumulator's gas and the oil's compression, with pressures counted from the
    /// atmosphere as the accounting counts them.
    fn stored_from_state(sim: &Simulation, y0: &[f64]) -> f64 {
        let (plant, c) = (&sim.plant, sim.plant.circuit());
        let p = &plant.params;
        let held = |y: &[f64]| {
            let (x, v) = (y[state::X], y[state::V]);
            let kinetic = 0.5 * p.mass * v * v
                + if plant.drive == Drive::Torque { 0.5 * p.J_motor * y[state::W].powi(2) } else { 0.0 };
            let pen = if x < 0.0 { -x } else { (x - p.stroke).max(0.0) };
            let spring = 0.5 * p.k_end * pen * pen;
            // Polytropic gas: the work pushed into it, int p dV_oil = p V_gas / (n - 1) + const,
            // less the atmosphere's share.
            let p_r = c.accumulator.pressure(y[state::V_FL]);
            let gas = p_r * (p.V_acc - y[state::V_FL]) / (p.n_poly - 1.0) - P_ATM * y[state::V_FL];
            let compression = |pa: f64, vol: f64| (pa - P_ATM).powi(2) * vol / (2.0 * p.beta);
            let oil = compression(y[state::P_A], c.cylinder.volume_a(x))
                + compression(y[state::P_B], c.cylinder.volume_b(x));
            kinetic + spring + gas + oil
        };
        held(&sim.state) - held(y0)
    }

    /// Runs `phases` of (duration s, shaft speed rad/s or torque N m, load force N) with 1 ms
    /// steps. Returns the compression energy the chambers' oil carried out as the piston moved,
    /// int (p - p_atm)^2/(2 beta) dV (trapezoids over the steps): what p q accounting leaves out.
    fn run(sim: &mut Simulation, phases: &[(f64, f64, f64)]) -> f64 {
        let c = sim.plant.circuit();
        let beta = sim.plant.params.beta;
        let density = |p: f64| (p - P_ATM).powi(2) / (2.0 * beta);
        let mut carried = 0.0;
        for &(duration, drive, load) in phases {
            sim.inputs.motor_speed = drive;
            sim.inputs.motor_torque = drive;
            sim.inputs.load_force = load;
            for _ in 0..(duration / 1e-3).round() as usize {
                let y = sim.state.clone();
                sim.step(1e-3).unwrap();
                let (a, b) = (|y: &[f64]| density(y[state::P_A]), |y: &[f64]| density(y[state::P_B]));
                let dx = sim.state[state::X] - y[state::X];
                carried += 0.5 * (a(&y) + a(&sim.state)) * c.cylinder.area_a * dx
                    - 0.5 * (b(&y) + b(&sim.state)) * c.cylinder.area_b * dx;
            }
        }
        carried
    }

    /// (stored by the accounting, from the state, from the state less what the oil carried).
    fn assert_balance_closes(sim: &Simulation, y0: &[f64], carried: f64) -> (f64, f64, f64) {
        let accounted = sim.energy(EnergyOutput::Stored);
        let from_state = stored_from_state(sim, y0);
        let supplied = sim.energy[0];
        // The test: to 0.5 % of the energy put in.
        assert!(
            (accounted - from_state).abs() < 5e-3 * supplied,
            "stored {accounted} J by the accounting vs {from_state} J from the state, of {supplied} J supplied"
        );
        // The residual is the compression energy the moving oil carries, p^2/(2 beta) per volume
        // (p q counts the flow work only), of order p/(2 beta) of the flow work; with it the
        // balance closes to the integration error.
        let closed = from_state - carried;
        assert!(
            (accounted - closed).abs() < 1e-5 * supplied,
            "stored {accounted} J by the accounting vs {closed} J from the state less {carried} J carried"
        );
        (accounted, from_state, closed)
    }

    #[test]
    fn energy_balance_closes_over_a_lift_and_lower_cycle() {
        // Speed drive, 5 kN against extension: 2 s out at 100 rad/s (resistive), 1 s held, 2 s
        // back (assistive: the load drives the pumps), 1 s held. With every effect on that
        // dissipates (frictions, leakages, pump torques).
        let mut sim = Simulation::new(Drive::Speed);
        sim.energy_enabled = true;
        for name in [
            "cylinder_coulomb",
            "cylinder_pressure_friction",
            "cross_piston_leakage",
            "rod_seal_leakage",
            "pump_coulomb_torque",
            "pump_pressure_torque",
        ] {
            sim.set_effect_enabled(effects::index_of(name).unwrap(), true);
        }
        sim.inputs.load_force = 5000.0;
        sim.initialize(0.0).unwrap();
        let y0 = sim.state.clone();
        let carried = run(
            &mut sim,
            &[(2.0, 100.0, 5000.0), (1.0, 0.0, 5000.0), (2.0, -100.0, 5000.0), (1.0, 0.0, 5000.0)],
        );
        let e = |k: usize| sim.energy[k];
        let (supplied, regenerated, delivered, assisted, lost) = (e(0), e(1), e(2), e(3), e(4));
        // A constant load takes F times the net displacement (the leaks let the rod sink a little
        // while held, so it does not come back exactly).
        let net = 5000.0 * (sim.state[state::X] - y0[state::X]);
        assert!((delivered - assisted - net).abs() < 1e-4 * delivered, "{delivered} {assisted} {net}");
        assert!(supplied > delivered && regenerated > 0.0 && lost > 0.0);
        let (accounted, from_state, closed) = assert_balance_closes(&sim, &y0, carried);
        let eta = sim.energy(EnergyOutput::CycleEfficiency);
        assert!(eta > 0.0 && eta < 1.0);
        eprintln!(
            "supplied {supplied:.1} J, regenerated {regenerated:.1} J, delivered {delivered:.1} J, assisted \
             {assisted:.1} J, lost {lost:.1} J; stored {accounted:.4} J vs {from_state:.4} J from the state, \
             {closed:.4} J less what the oil carried; eta {eta:.3}"
        );
    }

    #[test]
    fn energy_balance_closes_against_the_end_stop_and_the_relief_valve() {
        // Torque drive pushing the rod into its end stop: the shaft accelerates, the rod hits the
        // stop, the pressure in A rises to the relief setting (9 N m over D_A/(2 pi) = 2.07e-6
        // m3/rad is 4.3 MPa, above p_R + 3 MPa) and oil circulates through it.
        let mut sim = Simulation::new(Drive::Torque);
        sim.energy_enabled = true;
        sim.initialize(0.0).unwrap();
        let y0 = sim.state.clone();
        let carried = run(&mut sim, &[(6.0, 9.0, 1000.0)]);
        let ev = sim.power_flows(&sim.evaluation());
        assert!(sim.state[state::X] > sim.plant.params.stroke, "at the stop");
        assert!(ev.losses[loss::RELIEF_VALVE_A] > 0.0, "relief valve A open: {ev:?}");
        let (accounted, from_state, closed) = assert_balance_closes(&sim, &y0, carried);
        eprintln!(
            "supplied {:.1} J, lost {:.1} J (relief A {:.1} W, stops {:.3} W now); stored {accounted:.4} J vs \
             {from_state:.4} J from the state, {closed:.4} J less what the oil carried",
            sim.energy[0],
            sim.energy[4],
            ev.losses[loss::RELIEF_VALVE_A],
            ev.losses[loss::END_STOPS]
        );
    }

    #[test]
    fn losses_add_up_to_the_oils_share_and_the_stops() {
        let mut sim = Simulation::new(Drive::Speed);
        sim.initialize(0.0).unwrap();
        run(&mut sim, &[(0.5, 150.0, 2000.0)]);
        let (e, f) = (sim.evaluation(), sim.power_flows(&sim.evaluation()));
        let oil: f64 = f.losses[..loss::END_STOPS].iter().sum();
        assert!((oil - e.p_loss).abs() < 1e-12 * e.p_loss, "{oil} {}", e.p_loss);
        assert_eq!(f.totals().loss, oil + f.losses[loss::END_STOPS]);
        // The shaft power goes into the pumps' hydraulic power plus their losses.
        let pumps = f.losses[loss::PUMP_A] + f.losses[loss::PUMP_B] + f.losses[loss::SHAFT];
        assert!((f.shaft - f.hydraulic - pumps).abs() < 1e-9 * f.shaft.abs(), "{f:?}");
    }
}
