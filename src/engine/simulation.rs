//! A network in time: its state and the stiff integrator that advances it with the inputs held.

use std::borrow::Cow;
use std::cell::RefCell;

use serde::{Deserialize, Serialize};

use super::system::{Evaluation, HeldInputs, Layout, Network, Scratch};
use crate::solver::{Integrator, SolverError, Stats, Tolerance};

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Simulation {
    pub network: Network,
    pub time: f64,
    pub state: Vec<f64>,
    /// The energy integrals of `energy::ENERGIES` since the start, J: quadratures of the
    /// integrator, outside its Newton iteration and error test.
    pub energy: [f64; 5],
    pub rtol: f64,
    #[serde(skip)]
    layout: Option<Layout>,
    integrator: Integrator,
    tolerance: Tolerance,
    /// The integrator's rhs calls evaluate into this, so they allocate nothing.
    #[serde(skip)]
    scratch: Scratch,
}

impl Simulation {
    pub fn new(network: Network) -> Self {
        let layout = network.layout();
        let state = network.initial_state(&layout);
        let n = layout.n_states;
        let rtol = network.experiment.tolerance;
        Self {
            network,
            time: 0.0,
            state,
            energy: [0.0; 5],
            rtol,
            layout: Some(layout),
            integrator: Integrator::new(n),
            tolerance: Tolerance::uniform(rtol, rtol, n),
            scratch: Scratch::default(),
        }
    }

    /// The layout follows from the network's structure, which parameters do not change; it is
    /// rebuilt after deserialisation (borrowed otherwise: no copy per evaluation).
    pub fn layout(&self) -> Cow<'_, Layout> {
        match &self.layout {
            Some(l) => Cow::Borrowed(l),
            None => Cow::Owned(self.network.layout()),
        }
    }

    /// Starts at `t0` from the description's initial state for the current parameters.
    pub fn initialize(&mut self, t0: f64) -> Result<(), String> {
        if !(self.rtol > 0.0 && self.rtol < 1.0) {
            return Err(format!("relative tolerance {} must lie in (0, 1)", self.rtol));
        }
        let layout = self.network.layout();
        for c in &self.network.components {
            let ty = super::library::TYPES[c.ty];
            (ty.check)(&c.params, &c.options).map_err(|m| format!("{}: {m}", c.name))?;
        }
        self.time = t0;
        self.state = self.network.initial_state(&layout);
        self.energy = [0.0; 5];
        let e = self.network.evaluate(&layout, &self.state);
        self.network.check_evaluation(&layout, &e)?;
        let nominal = self.network.nominal(&layout);
        self.tolerance = Tolerance { rtol: self.rtol, atol: nominal.iter().map(|n| n * self.rtol).collect() };
        self.integrator = Integrator::new(layout.n_states);
        self.layout = Some(layout);
        Ok(())
    }

    pub fn step(&mut self, h: f64) -> Result<(), SolverError> {
        if self.layout.is_none() {
            self.layout = Some(self.network.layout());
        }
        let layout = self.layout.as_ref().expect("set above");
        let ode = HeldInputs { network: &self.network, layout, scratch: RefCell::new(&mut self.scratch) };
        let t1 = self.time + h;
        let result = self.integrator.advance_with_quadratures(
            &ode,
            self.time,
            t1,
            &mut self.state,
            &mut self.energy,
            &self.tolerance,
        );
        match &result {
            Ok(()) => self.time = t1,
            Err(e) => self.time = e.t,
        }
        result
    }

    pub fn evaluation(&self) -> Evaluation {
        self.network.evaluate(&self.layout(), &self.state)
    }

    pub fn solver_stats(&self) -> &Stats {
        self.integrator.stats()
    }

    /// Sets the input `input` of component `name` (for tests and tools that skip FMI).
    pub fn set_input(&mut self, name: &str, input: &str, value: f64) -> Result<(), String> {
        let c = self
            .network
            .components
            .iter_mut()
            .find(|c| c.name == name)
            .ok_or(format!("no component {name}"))?;
        let ty = super::library::TYPES[c.ty];
        let i =
            ty.inputs.iter().position(|s| s.name == input).ok_or(format!("{name} has no input {input}"))?;
        c.inputs[i] = value;
        Ok(())
    }

    /// The oil temperature of the thermal model, K (None without one).
    pub fn temperature(&self) -> Option<f64> {
        self.layout().temperature.map(|k| self.state[k])
    }

    /// An output of the energy accounting.
    pub fn energy(&self, o: super::system::EnergyOutput) -> f64 {
        super::system::energy(o, &self.energy, &self.evaluation())
    }

    /// Output `output` of component `name`, the pressure `<node>.p` or a component's `P_loss`.
    pub fn output(&self, name: &str, output: &str) -> Result<f64, String> {
        let e = self.evaluation();
        let layout = self.layout();
        if output == "p" {
            if let Some(n) = self.network.nodes.iter().position(|n| n.name == name) {
                return Ok(e.p[n]);
            }
        }
        let (i, c) = self
            .network
            .components
            .iter()
            .enumerate()
            .find(|(_, c)| c.name == name)
            .ok_or(format!("no component {name}"))?;
        if output == "P_loss" {
            return Ok(e.loss[i]);
        }
        let ty = super::library::TYPES[c.ty];
        let k = ty
            .outputs
            .iter()
            .position(|s| s.name == output)
            .ok_or(format!("{name} has no output {output}"))?;
        Ok(e.y[layout.component_output[i] + k])
    }
}
