//! The one adapter between plants and the FMI layer: any plant description, with the interface
//! it publishes, as an `FmuModel`. The contract FMUs `eha_crane` and `eha_crane_torque` are
//! descriptions built into the binary; every other FMU carries its description as
//! `resources/plant.toml`, and the binary builds the plant from it when instantiated, so an FMU
//! generated from a description needs no compilation.
//!
//! It knows the engine's quantities, not what they mean: the FMI layer below it knows neither.
//!
//! Model Exchange sees a fixed state vector (the description declares it): the network's states
//! without the oil's temperature, in the network's order, then the temperature (while no model of
//! it is on, it holds its initial value with a zero derivative: the heating effect is a tunable
//! switch, which in co-simulation adds or removes the state), then the five energy integrals
//! (zero, with zero derivatives, unless `energy.enabled`). A state's variable is the published
//! output that stands for exactly that state's quantity (factor 1); a state that no output
//! publishes gets a local variable under the quantity's name, appended after the interface's
//! variables; then come the derivatives `der(<state's variable>)`, in the order of the states.

use std::cell::{Cell, RefCell};
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::engine::cavitation::CavitationWatch;
use crate::engine::energy::{self, EnergyOutput, ENERGIES};
use crate::engine::interface::{self as published, Access, Interface, Quantity};
use crate::engine::network::Scratch;
use crate::engine::simulation::Simulation;
use crate::engine::Description;
use crate::fmi::model::State;
use crate::fmi::{
    Annotation, Causality, DefaultExperiment, FmuModel, VarType, Variability, Variable, Variant,
};

/// The file in an FMU's resources that describes its plant.
pub const PLANT_FILE: &str = "plant.toml";

/// The plants built into the binary: the contract FMUs of SPEC.md, as descriptions.
pub const BUILTIN: &[(&str, &str)] = &[
    ("presets/eha_crane.toml", include_str!("../../presets/eha_crane.toml")),
    ("presets/eha_crane_torque.toml", include_str!("../../presets/eha_crane_torque.toml")),
];

/// A plant this binary can instantiate.
#[derive(Clone, Debug)]
pub struct Config(pub Arc<Description>);

impl Config {
    /// Reads a plant description (for the FMU's resources and for `eha build`).
    pub fn from_description(file: &std::path::Path) -> Result<Config, String> {
        let text = std::fs::read_to_string(file).map_err(|e| format!("{}: {e}", file.display()))?;
        Self::parse(&file.display().to_string(), &text)
    }

    pub fn parse(file: &str, text: &str) -> Result<Config, String> {
        crate::engine::parse(file, text).map(|d| Config(Arc::new(d))).map_err(|e| e.to_string())
    }

    pub fn interface(&self) -> &Interface {
        &self.0.interface
    }
}

/// What one value reference stands for.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Binding {
    name: String,
    access: Access,
    targets: Vec<(f64, Quantity)>,
    /// The derivative of Model Exchange's state of this index (then `targets` is empty).
    derivative: Option<usize>,
}

/// The nominal magnitude of an energy integral, J.
const ENERGY_NOMINAL: f64 = 1e3;

/// What Model Exchange adds to a plant's interface: its states' quantities, the variables it
/// appends (states no output publishes, then the derivatives) and each state's pair of value
/// references.
struct Exchange {
    quantities: Vec<Quantity>,
    appended: Vec<(Variable, Binding)>,
    states: Vec<State>,
}

impl Exchange {
    fn of(config: &Config) -> Exchange {
        let net = &config.0.network;
        let i = config.interface();
        let sim = Simulation::new(net.clone());
        let mut quantities: Vec<Quantity> =
            sim.state_quantities().into_iter().filter(|q| *q != Quantity::Temperature).collect();
        quantities.push(Quantity::Temperature);
        quantities.extend((0..ENERGIES.len()).map(|k| Quantity::Energy(EnergyOutput::Integral(k))));
        let mut appended: Vec<(Variable, Binding)> = Vec::new();
        let mut vrs = Vec::with_capacity(quantities.len());
        let n = i.variables.len();
        for q in &quantities {
            let found = i.variables.iter().position(|v| {
                v.info.access == Access::Output && v.targets.len() == 1 && v.targets[0] == (1.0, *q)
            });
            vrs.push(found.unwrap_or_else(|| {
                let info = published::describe(net, *q);
                let b = published::Published { info, targets: vec![(1.0, *q)] };
                let mut var = variable(&b);
                var.causality = Causality::Local;
                appended.push((var, binding(&b)));
                n + appended.len() - 1
            }));
        }
        let mut states = Vec::with_capacity(vrs.len());
        for (k, &vr) in vrs.iter().enumerate() {
            let state = if vr < n { variable(&i.variables[vr]) } else { appended[vr - n].0.clone() };
            let unit = state.unit.and_then(crate::meta::units::per_second);
            let var = Variable {
                name: format!("der({})", state.name),
                var_type: VarType::Real,
                causality: Causality::Local,
                variability: Variability::Continuous,
                unit,
                description: format!("rate of change of {}", state.name),
                start: None,
                min: None,
                max: None,
                derivative: Some(vr),
            };
            let b = Binding {
                name: var.name.clone(),
                access: Access::Output,
                targets: Vec::new(),
                derivative: Some(k),
            };
            appended.push((var, b));
            states.push(State { variable: vr, derivative: n + appended.len() - 1 });
        }
        // The restart parameters (the tools' multiple shooting) last of all, unless the
        // interface publishes them: no value reference before them moves.
        for q in published::start_quantities(net) {
            let info = published::describe(net, q);
            let taken = i
                .variables
                .iter()
                .any(|v| v.targets.iter().any(|(_, t)| *t == q) || v.info.name == info.name);
            if !taken {
                let b = published::Published { info, targets: vec![(1.0, q)] };
                appended.push((variable(&b), binding(&b)));
            }
        }
        Exchange { quantities, appended, states }
    }
}

fn binding(v: &published::Published) -> Binding {
    Binding { name: v.info.name.clone(), access: v.info.access, targets: v.targets.clone(), derivative: None }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Model {
    bindings: Vec<Binding>,
    sim: Simulation,
    /// The `solver.rtol` parameter (the experiment's tolerance overrides it).
    rtol: f64,
    /// The plant evaluated at the current state and inputs, for outputs, and whether it is
    /// current (any change makes it stale).
    #[serde(skip)]
    scratch: RefCell<Scratch>,
    #[serde(skip)]
    evaluated: Cell<bool>,
    /// The pressures against cavitation, and what the last step found.
    cavitation: CavitationWatch,
    /// Each node's pressure under the name the FMU publishes it (the node's name if none).
    pressure_names: Vec<String>,
    #[serde(skip)]
    warnings: Vec<String>,
    /// Model Exchange's state quantities (see the module's documentation) and the value
    /// references of their variables.
    exchange: Vec<Quantity>,
    state_vrs: Vec<usize>,
}

fn variable(b: &crate::engine::interface::Published) -> Variable {
    let info = &b.info;
    let (causality, variability, var_type) = match info.access {
        Access::Input => (Causality::Input, Variability::Continuous, VarType::Real),
        Access::Output => (Causality::Output, Variability::Continuous, VarType::Real),
        Access::Parameter { tunable } => (
            Causality::Parameter,
            if tunable { Variability::Tunable } else { Variability::Fixed },
            VarType::Real,
        ),
        Access::Switch { tunable } => (
            Causality::Parameter,
            if tunable { Variability::Tunable } else { Variability::Fixed },
            VarType::Boolean,
        ),
    };
    let (min, max) = info.range.map_or((None, None), |(lo, hi)| (Some(lo), Some(hi)));
    Variable {
        name: info.name.clone(),
        var_type,
        causality,
        variability,
        unit: info.unit,
        description: info.description.clone(),
        start: info.start,
        min,
        max,
        derivative: None,
    }
}

impl Model {
    /// The pressures that fell below cavitation since the last look, under their published names.
    fn watch_cavitation(&mut self) {
        let names = &self.pressure_names;
        self.warnings =
            self.cavitation.check(self.sim.time, self.sim.pressures().map(|(n, p)| (names[n].as_str(), p)));
    }

    fn changed(&mut self) {
        self.evaluated.set(false);
    }

    /// The value of a quantity that needs no evaluation, if it is one.
    fn stored(&self, q: Quantity) -> Option<f64> {
        use Quantity::*;
        match q {
            Rtol => Some(self.rtol),
            Input(..) | Param(..) | TermEnabled(..) | TermParam(..) | InitialPressure(_)
            | StartPressure(_) | StartSpeed(_) | EnergyEnabled | Fluid(_) | FluidEnabled(_)
            | FluidParam(..) | Thermal(_) | Temperature | BodyPosition(_) | BodySpeed(_)
            | ComponentState(..) => Some(self.sim.value_without_evaluation(q)),
            _ => None,
        }
    }

    fn read(&self, q: Quantity) -> f64 {
        if let Some(v) = self.stored(q) {
            return v;
        }
        let mut scratch = self.scratch.borrow_mut();
        if !self.evaluated.get() {
            self.sim.evaluate(&mut scratch);
            self.evaluated.set(true);
        }
        self.sim.value(q, &scratch.evaluation)
    }

    fn binding(&self, index: usize) -> &Binding {
        &self.bindings[index]
    }

    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// The simulation, to change its state between steps (tests and tools that study it).
    pub fn simulation_mut(&mut self) -> &mut Simulation {
        self.changed();
        &mut self.sim
    }

    /// Model Exchange's derivative of state `k` at the current state and inputs.
    fn derivative(&self, k: usize) -> f64 {
        let n0 = self.sim.states_without_temperature();
        let temperature = self.sim.layout().temperature;
        if k > n0 && !self.sim.network.energy {
            return 0.0;
        }
        if k == n0 && temperature.is_none() {
            return 0.0;
        }
        let mut scratch = self.scratch.borrow_mut();
        if !self.evaluated.get() {
            self.sim.evaluate(&mut scratch);
            self.evaluated.set(true);
        }
        let e = &scratch.evaluation;
        match k {
            k if k < n0 => e.derivative[k],
            k if k == n0 => e.derivative[temperature.expect("checked above")],
            k => energy::rates(e.totals())[k - n0 - 1],
        }
    }

    /// How far state or input `index` (a known of a directional derivative) is moved to
    /// difference the plant: the cube root of the machine epsilon, the optimum of central
    /// differences, times its magnitude or its nominal one.
    fn perturbation(&self, known: Known) -> f64 {
        let (value, scale) = match known {
            Known::State(k) => {
                let mut nominals = vec![0.0; self.exchange.len()];
                self.nominals(&mut nominals);
                let mut x = vec![0.0; self.exchange.len()];
                self.get_states(&mut x);
                (x[k], nominals[k])
            }
            Known::Input(i) => {
                let q = self.bindings[i].targets[0].1;
                let unit = match q {
                    Quantity::Input(c, j) => {
                        crate::engine::library::TYPES[self.sim.network.components[c].ty].inputs[j].unit
                    }
                    _ => "1",
                };
                let (_, hi) = crate::meta::params::range(crate::meta::params::Bound::Any, unit);
                (self.read(q), if hi.is_finite() { 1e-4 * hi } else { 1.0 })
            }
        };
        f64::EPSILON.cbrt() * value.abs().max(scale)
    }

    /// Sets a known to `base + delta`, the others as they were (the states `x`).
    fn perturb(&mut self, known: Known, x: &[f64], base: f64, delta: f64) -> Result<(), String> {
        match known {
            Known::State(k) => {
                let mut y = x.to_vec();
                y[k] = base + delta;
                self.set_states(&y)
            }
            Known::Input(i) => {
                let value = base + delta;
                for (_, q) in self.bindings[i].targets.clone() {
                    self.sim
                        .set(q, value)
                        .map_err(|m| format!("{} = {value}: {m}", self.bindings[i].name))?;
                }
                self.changed();
                Ok(())
            }
        }
    }
}

/// A known of a directional derivative: a state (its index) or an input (its value reference).
#[derive(Clone, Copy)]
enum Known {
    State(usize),
    Input(usize),
}

impl FmuModel for Model {
    type Config = Config;

    fn builtin() -> Vec<Config> {
        BUILTIN
            .iter()
            .map(|(file, text)| {
                Config::parse(file, text).expect("the built-in descriptions parse (a unit test checks)")
            })
            .collect()
    }

    fn from_resources(resources: &std::path::Path) -> Result<Option<Config>, String> {
        let file = resources.join(PLANT_FILE);
        // Only a missing file means "no description"; one that cannot be read is an error.
        if !file.exists() {
            return Ok(None);
        }
        Config::from_description(&file).map(Some)
    }

    fn description_file() -> Option<&'static str> {
        Some(PLANT_FILE)
    }

    fn variant(config: &Config) -> Variant {
        let i = config.interface();
        Variant {
            model_identifier: config.0.network.name.clone(),
            model_name: i.model_name.clone(),
            description: i.description.clone(),
        }
    }

    fn new(config: &Config) -> Self {
        let net = &config.0.network;
        let exchange = Exchange::of(config);
        Model {
            bindings: config
                .interface()
                .variables
                .iter()
                .map(binding)
                .chain(exchange.appended.into_iter().map(|(_, b)| b))
                .collect(),
            rtol: net.experiment.tolerance,
            sim: Simulation::new(net.clone()),
            scratch: RefCell::new(Scratch::default()),
            evaluated: Cell::new(false),
            cavitation: CavitationWatch::default(),
            pressure_names: (0..net.nodes.len())
                .map(|n| {
                    let published = config.interface().variables.iter().find(
                        |v| matches!(v.targets[..], [(f, Quantity::Pressure(m))] if f == 1.0 && m == n),
                    );
                    published.map_or_else(|| net.nodes[n].name.clone(), |v| v.info.name.clone())
                })
                .collect(),
            warnings: Vec::new(),
            state_vrs: exchange.states.iter().map(|s| s.variable).collect(),
            exchange: exchange.quantities,
        }
    }

    fn variables(config: &Config) -> Vec<Variable> {
        let mut vars: Vec<Variable> = config.interface().variables.iter().map(variable).collect();
        vars.extend(Exchange::of(config).appended.into_iter().map(|(v, _)| v));
        vars
    }

    fn states(config: &Config) -> Vec<State> {
        Exchange::of(config).states
    }

    fn provides_directional_derivative() -> bool {
        true
    }

    fn event_indicators(config: &Config) -> usize {
        Simulation::event_indicator_count(&config.0.network)
    }

    fn get_event_indicators(&self, z: &mut [f64]) {
        let mut scratch = self.scratch.borrow_mut();
        if !self.evaluated.get() {
            self.sim.evaluate(&mut scratch);
            self.evaluated.set(true);
        }
        self.sim.event_indicators(&scratch.evaluation, z);
    }

    fn set_time(&mut self, t: f64) {
        self.sim.time = t;
    }

    fn get_states(&self, x: &mut [f64]) {
        let n0 = self.sim.states_without_temperature();
        x[..n0].copy_from_slice(&self.sim.state[..n0]);
        x[n0] = self.sim.value_without_evaluation(Quantity::Temperature);
        x[n0 + 1..].copy_from_slice(&self.sim.energy);
    }

    /// The temperature is taken only while it is a state, the energies only while they are
    /// integrated: otherwise they keep their values (and their derivatives are 0).
    fn set_states(&mut self, x: &[f64]) -> Result<(), String> {
        let n0 = self.sim.states_without_temperature();
        if x.len() != self.exchange.len() {
            return Err(format!("{} states given, the model has {}", x.len(), self.exchange.len()));
        }
        self.sim.state[..n0].copy_from_slice(&x[..n0]);
        if let Some(t) = self.sim.layout().temperature {
            self.sim.state[t] = x[n0];
        }
        if self.sim.network.energy {
            self.sim.energy.copy_from_slice(&x[n0 + 1..]);
        }
        self.changed();
        Ok(())
    }

    fn nominals(&self, out: &mut [f64]) {
        let n0 = self.sim.states_without_temperature();
        let nominal = self.sim.nominals();
        for (k, o) in out.iter_mut().enumerate() {
            *o = match k {
                k if k < n0 => nominal[k],
                k if k == n0 => 100.0,
                _ => ENERGY_NOMINAL,
            };
        }
    }

    /// J v by central differences of the plant's equations, one known at a time (its column of
    /// the Jacobian), on a copy of the model: the engine's own Jacobian, not the FMU's C API.
    fn directional_derivative(
        &self,
        unknowns: &[usize],
        knowns: &[usize],
        seed: &[f64],
        out: &mut [f64],
    ) -> Result<(), String> {
        let mut classified = Vec::with_capacity(knowns.len());
        for &vr in knowns {
            let known = if let Some(k) = self.state_vrs.iter().position(|&s| s == vr) {
                Known::State(k)
            } else if self.bindings[vr].access == Access::Input {
                Known::Input(vr)
            } else {
                return Err(format!(
                    "{} (value reference {vr}) is neither a continuous state nor an input: no known of a directional derivative",
                    self.bindings[vr].name
                ));
            };
            classified.push(known);
        }
        out.iter_mut().for_each(|o| *o = 0.0);
        let mut m = self.clone();
        let mut x = vec![0.0; self.exchange.len()];
        self.get_states(&mut x);
        let mut plus = vec![0.0; unknowns.len()];
        for (&known, &s) in classified.iter().zip(seed) {
            if s == 0.0 {
                continue;
            }
            let h = self.perturbation(known);
            let base = match known {
                Known::State(k) => x[k],
                Known::Input(i) => self.read(self.bindings[i].targets[0].1),
            };
            m.perturb(known, &x, base, h)?;
            for (p, &u) in plus.iter_mut().zip(unknowns) {
                *p = m.get_real(u);
            }
            m.perturb(known, &x, base, -h)?;
            for ((o, p), &u) in out.iter_mut().zip(&plus).zip(unknowns) {
                *o += s * (p - m.get_real(u)) / (2.0 * h);
            }
            m.perturb(known, &x, base, 0.0)?;
        }
        Ok(())
    }

    fn completed_integrator_step(&mut self) {
        self.watch_cavitation();
    }

    /// For the diagnosis tools: which parameters form each effect (its switch, its magnitude, the
    /// parameters to estimate) and which plant parameters may be wrong.
    fn annotations(config: &Config) -> (&'static str, Vec<Annotation>) {
        let attr = |k: &str, v: String| (k.to_string(), v);
        let i = config.interface();
        let mut out = Vec::new();
        for e in &i.effects {
            out.push(Annotation {
                tag: "Effect".into(),
                attributes: vec![
                    attr("name", e.name.clone()),
                    attr("switch", e.switch.clone()),
                    attr("magnitude", e.magnitude.clone()),
                    attr("fit", e.fit.join(" ")),
                ],
            });
        }
        for p in &i.plant_parameters {
            out.push(Annotation { tag: "PlantParameter".into(), attributes: vec![attr("name", p.clone())] });
        }
        // The energy counters' switch and the outputs it feeds: a tool that reads none of them
        // runs with the counters off (every other output is the same to the bit).
        let has =
            |v: &published::Published, f: &dyn Fn(Quantity) -> bool| v.targets.iter().any(|(_, q)| f(*q));
        if let Some(switch) = i.variables.iter().find(|v| has(v, &|q| q == Quantity::EnergyEnabled)) {
            let counters: Vec<String> = i
                .variables
                .iter()
                .filter(|v| {
                    v.info.access == Access::Output
                        && has(v, &|q| matches!(q, Quantity::Energy(o) if o.integrated()))
                })
                .map(|v| v.info.name.clone())
                .collect();
            out.push(Annotation {
                tag: "EnergyCounters".into(),
                attributes: vec![
                    attr("switch", switch.info.name.clone()),
                    attr("outputs", counters.join(" ")),
                ],
            });
        }
        ("eha", out)
    }

    fn default_experiment(config: &Config) -> DefaultExperiment {
        let e = &config.0.network.experiment;
        DefaultExperiment { stop_time: e.stop_time, tolerance: e.tolerance, step_size: e.step_size }
    }

    fn get_real(&self, index: usize) -> f64 {
        let b = self.binding(index);
        if let Some(k) = b.derivative {
            return self.derivative(k);
        }
        match b.access {
            Access::Output => b.targets.iter().map(|(f, q)| f * self.read(*q)).sum(),
            _ => self.read(b.targets[0].1),
        }
    }

    fn check_real(&self, index: usize, value: f64) -> Result<(), String> {
        let b = self.binding(index);
        match b.access {
            Access::Output | Access::Switch { .. } => Err(format!("{} cannot be set", b.name)),
            _ => {
                for (_, q) in &b.targets {
                    if *q != Quantity::Rtol {
                        self.sim.check(*q, value).map_err(|m| format!("{} = {value}: {m}", b.name))?;
                    } else if !(value > 0.0 && value < 1.0) {
                        return Err(format!("solver.rtol = {value} must lie in (0, 1)"));
                    }
                }
                Ok(())
            }
        }
    }

    fn set_real(&mut self, index: usize, value: f64) -> Result<(), String> {
        // The importer's values were checked (`check_real`) before any is set; what is checked
        // again here is only what `Simulation::set` checks itself, at every step's inputs.
        let Model { bindings, sim, rtol, .. } = self;
        let b = &bindings[index];
        if matches!(b.access, Access::Output | Access::Switch { .. }) {
            return Err(format!("{} cannot be set", b.name));
        }
        for (_, q) in &b.targets {
            if *q == Quantity::Rtol {
                if !(value > 0.0 && value < 1.0) {
                    return Err(format!("solver.rtol = {value} must lie in (0, 1)"));
                }
                *rtol = value;
            } else {
                sim.set(*q, value).map_err(|m| format!("{} = {value}: {m}", b.name))?;
            }
        }
        self.changed();
        Ok(())
    }

    fn get_boolean(&self, index: usize) -> bool {
        let b = self.binding(index);
        matches!(b.access, Access::Switch { .. }) && self.read(b.targets[0].1) != 0.0
    }

    fn check_boolean(&self, index: usize, _value: bool) -> Result<(), String> {
        let b = self.binding(index);
        match b.access {
            Access::Switch { .. } => Ok(()),
            _ => Err(format!("{} is not a Boolean", b.name)),
        }
    }

    fn set_boolean(&mut self, index: usize, value: bool) -> Result<(), String> {
        self.check_boolean(index, value)?;
        let targets = self.bindings[index].targets.clone();
        let name = self.bindings[index].name.clone();
        for (_, q) in targets {
            self.sim.set_switch(q, value).map_err(|m| format!("{name}: {m}"))?;
        }
        self.changed();
        Ok(())
    }

    fn initialize(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), String> {
        self.sim.rtol = tolerance.unwrap_or(self.rtol);
        self.changed();
        self.cavitation = CavitationWatch::default();
        self.sim.initialize(start_time)
    }

    fn do_step(&mut self, h: f64) -> Result<(), String> {
        self.changed();
        self.sim.step(h).map_err(|e| format!("the integrator failed: {e}"))?;
        self.watch_cavitation();
        Ok(())
    }

    fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    fn time(&self) -> f64 {
        self.sim.time
    }

    fn solver_summary(&self) -> String {
        self.sim.solver_stats().summary(self.sim.time)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model_description::model_description;
    use crate::meta::units;

    fn presets() -> Vec<Config> {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut out = Vec::new();
        for entry in std::fs::read_dir(root.join("presets")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                out.push(Config::from_description(&path).unwrap_or_else(|e| panic!("{e}")));
            }
        }
        out
    }

    #[test]
    fn committed_descriptions_are_current() {
        // build.rs writes modelDescription/<name>.xml for every preset; a stale copy means the
        // interface changed unseen (run `cargo build --release` and commit the result).
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let configs = presets();
        assert!(configs.len() >= 7, "the presets are missing");
        for config in configs {
            let id = Model::variant(&config).model_identifier;
            let committed = std::fs::read_to_string(root.join(format!("modelDescription/{id}.xml")))
                .unwrap_or_else(|e| panic!("modelDescription/{id}.xml: {e}"));
            assert_eq!(committed, model_description::<Model>(&config), "{id}");
        }
    }

    #[test]
    fn every_variable_has_a_known_unit_a_description_and_a_unique_name() {
        for config in presets() {
            let vars = Model::variables(&config);
            for (i, v) in vars.iter().enumerate() {
                assert!(!v.description.is_empty(), "{}", v.name);
                match v.unit {
                    Some(u) => assert!(units::lookup(u).is_some(), "{}: unit {u} undeclared", v.name),
                    None => assert_eq!(v.var_type, VarType::Boolean, "{}", v.name),
                }
                assert!(
                    vars[i + 1..].iter().all(|w| w.name != v.name),
                    "{}: {} twice",
                    config.0.network.name,
                    v.name
                );
            }
        }
    }

    #[test]
    fn the_builtin_plants_are_the_contract_presets() {
        let ids: Vec<String> = Model::builtin().iter().map(|c| Model::variant(c).model_identifier).collect();
        assert_eq!(ids, ["eha_crane", "eha_crane_torque"]);
    }

    #[test]
    fn bad_values_are_rejected_by_name_and_change_nothing() {
        let config = presets().into_iter().find(|c| c.0.network.name == "hst").unwrap();
        let mut m = Model::new(&config);
        let vars = Model::variables(&config);
        let d = vars.iter().position(|v| v.name == "pump.D").unwrap();
        let err = m.set_real(d, -1.0).unwrap_err();
        assert!(err.contains("pump.D"), "{err}");
        assert_eq!(m.get_real(d), 10.55e-6);
        let out = vars.iter().position(|v| v.name == "P1.p").unwrap();
        assert!(m.set_real(out, 1.0).unwrap_err().contains("P1.p cannot be set"));
    }
}
