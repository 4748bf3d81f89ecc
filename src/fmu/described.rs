//! A described plant presented as an FMU: its variables follow from the network (the
//! components' inputs, outputs, parameters and terms, the node pressures, the oil), in that
//! order; the value reference is the position. The FMI layer reaches it through `crate::model`.

use serde::{Deserialize, Serialize};

use crate::engine::library::{TermKind, TYPES};
use crate::engine::simulation::Simulation;
use crate::engine::system::{energy, EnergyOutput, Evaluation, Layout, FLUID, THERMAL};
use crate::engine::Network;
use crate::fmi::{Annotation, Causality, VarType, Variability, Variable};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::fluid::CavitationWatch;

/// What a value reference stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Binding {
    Input(usize, usize),
    Output(usize, usize),
    Param(usize, usize),
    TermEnabled(usize, usize),
    TermParam(usize, usize, usize),
    TermOutput(usize, usize),
    Pressure(usize),
    /// A component's dissipated power.
    Loss(usize),
    Energy(EnergyOutput),
    Fluid(usize),
    Thermal(usize),
    /// The oil temperature and the heat shed to the ambient (with a thermal model).
    Temperature,
    HeatRejected,
    Rtol,
}

pub fn bindings(net: &Network) -> Vec<Binding> {
    let mut b = Vec::new();
    for (ci, c) in net.components.iter().enumerate() {
        let ty = TYPES[c.ty];
        b.extend(
            (0..ty.inputs.len()).filter(|&i| (ty.has_input)(&c.options, i)).map(|i| Binding::Input(ci, i)),
        );
    }
    b.extend((0..net.nodes.len()).map(Binding::Pressure));
    for (ci, c) in net.components.iter().enumerate() {
        b.extend((0..TYPES[c.ty].outputs.len()).map(|k| Binding::Output(ci, k)));
        b.push(Binding::Loss(ci));
    }
    b.extend(EnergyOutput::all().map(Binding::Energy));
    for (ci, c) in net.components.iter().enumerate() {
        b.extend((0..TYPES[c.ty].params.len()).map(|i| Binding::Param(ci, i)));
        for (t, setting) in c.terms.iter().enumerate() {
            b.push(Binding::TermEnabled(ci, t));
            let n = TYPES[c.ty].terms[setting.term].params.len();
            b.extend((0..n).map(|k| Binding::TermParam(ci, t, k)));
            b.push(Binding::TermOutput(ci, t));
        }
    }
    b.extend((0..FLUID.len()).map(Binding::Fluid));
    if net.thermal.is_some() {
        b.extend((0..THERMAL.len()).map(Binding::Thermal));
        b.extend([Binding::Temperature, Binding::HeatRejected]);
    }
    b.push(Binding::Rtol);
    b
}

fn term_output_name(kind: TermKind, unit: &str) -> &'static str {
    match (kind, unit) {
        (TermKind::Leakage, _) => "q",
        (TermKind::Friction, "N") => "F",
        (TermKind::Friction, _) => "T",
    }
}

fn param_var(name: String, variability: Variability, s: &ParamSpec, value: f64) -> Variable {
    let (min, max) = match s.bound {
        Bound::Any => (None, None),
        Bound::Positive | Bound::NonNegative => (Some(0.0), None),
        Bound::Within(lo, hi) => (Some(lo), Some(hi)),
    };
    Variable {
        name,
        var_type: VarType::Real,
        causality: Causality::Parameter,
        variability,
        unit: Some(s.unit),
        description: s.description.into(),
        start: Some(value),
        min,
        max,
    }
}

fn real(
    name: String,
    causality: Causality,
    unit: &'static str,
    description: String,
    start: Option<f64>,
) -> Variable {
    Variable {
        name,
        var_type: VarType::Real,
        causality,
        variability: Variability::Continuous,
        unit: Some(unit),
        description,
        start,
        min: None,
        max: None,
    }
}

pub fn describe(net: &Network, b: Binding) -> Variable {
    let comp = |ci: usize| (&net.components[ci], TYPES[net.components[ci].ty]);
    match b {
        Binding::Input(ci, i) => {
            let (c, ty) = comp(ci);
            let s = &ty.inputs[i];
            real(format!("{}.{}", c.name, s.name), Causality::Input, s.unit, s.description.into(), Some(c.inputs[i]))
        }
        Binding::Output(ci, k) => {
            let (c, ty) = comp(ci);
            let s = &ty.outputs[k];
            real(format!("{}.{}", c.name, s.name), Causality::Output, s.unit, format!("{} ({})", s.description, c.name), None)
        }
        Binding::Pressure(n) => real(
            format!("{}.p", net.nodes[n].name),
            Causality::Output,
            "Pa",
            format!("absolute pressure of node {}", net.nodes[n].name),
            None,
        ),
        Binding::Param(ci, i) => {
            let (c, ty) = comp(ci);
            let s = &ty.params[i].spec;
            param_var(format!("{}.{}", c.name, s.name), Variability::Fixed, s, c.params[i])
        }
        Binding::TermEnabled(ci, t) => {
            let (c, ty) = comp(ci);
            let d = &ty.terms[c.terms[t].term];
            Variable {
                name: format!("{}.{}.enabled", c.name, d.name),
                var_type: VarType::Boolean,
                causality: Causality::Parameter,
                variability: Variability::Tunable,
                unit: None,
                description: format!("switches on the term of {}: {}", c.name, d.description),
                start: Some(if c.terms[t].enabled { 1.0 } else { 0.0 }),
                min: None,
                max: None,
            }
        }
        Binding::TermParam(ci, t, k) => {
            let (c, ty) = comp(ci);
            let d = &ty.terms[c.terms[t].term];
            param_var(format!("{}.{}.{}", c.name, d.name, d.params[k].name), Variability::Tunable, &d.params[k], c.terms[t].values[k])
        }
        Binding::TermOutput(ci, t) => {
            let (c, ty) = comp(ci);
            let d = &ty.terms[c.terms[t].term];
            real(
                format!("{}.{}.{}", c.name, d.name, term_output_name(d.kind, d.unit)),
                Causality::Output,
                d.unit,
                format!("{} (the term's own contribution; 0 when it is off)", d.description),
                None,
            )
        }
        Binding::Loss(ci) => real(
            format!("{}.P_loss", net.components[ci].name),
            Causality::Output,
            "W",
            format!("power dissipated in {}", net.components[ci].name),
            None,
        ),
        Binding::Energy(o) => {
            let (name, unit, description) = o.describe();
            real(name, Causality::Output, unit, description.into(), None)
        }
        Binding::Fluid(i) => param_var(format!("fluid.{}", FLUID[i].name), Variability::Fixed, &FLUID[i], net.fluid[i]),
        Binding::Thermal(i) => {
            let t = net.thermal.as_ref().expect("bound only with a thermal model");
            param_var(format!("thermal.{}", THERMAL[i].name), Variability::Fixed, &THERMAL[i], t[i])
        }
        Binding::Temperature => real(
            "thermal.T".into(),
            Causality::Output,
            "K",
            "oil temperature (the viscosity follows it; fluid.temperature is then unused)".into(),
            None,
        ),
        Binding::HeatRejected => real(
            "thermal.P_rejected".into(),
            Causality::Output,
            "W",
            "heat shed to the ambient by convection and radiation".into(),
            None,
        ),
        Binding::Rtol => Variable {
            min: Some(0.0),
            max: Some(1.0),
            variability: Variability::Fixed,
            ..param_var(
                "solver.rtol".into(),
                Variability::Fixed,
                &ParamSpec {
                    name: "rtol",
                    unit: "1",
                    default: net.experiment.tolerance,
                    bound: Bound::Within(0.0, 1.0),
                    description: "relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one",
                    fit: Fit::Fixed,
                },
                net.experiment.tolerance,
            )
        },
    }
}

/// modelIdentifier, modelName and description.
pub fn identity(net: &Network) -> [String; 3] {
    let description = if net.description.is_empty() {
        format!("plant {} generated from its description", net.name)
    } else {
        net.description.clone()
    };
    [net.name.clone(), net.name.clone(), description]
}

pub fn variables(net: &Network) -> Vec<Variable> {
    bindings(net).into_iter().map(|b| describe(net, b)).collect()
}

/// For the diagnosis tools: every term is an effect (switch, magnitude, fitted parameters) and
/// every physical parameter of a component may be wrong.
pub fn annotations(net: &Network) -> Vec<Annotation> {
    let attr = |k: &str, v: String| (k.to_string(), v);
    let mut out = Vec::new();
    for c in &net.components {
        let ty = TYPES[c.ty];
        for s in &c.terms {
            let d = &ty.terms[s.term];
            let full = |p: &ParamSpec| format!("{}.{}.{}", c.name, d.name, p.name);
            let magnitude = d.params.iter().find(|p| p.fit == Fit::Magnitude).unwrap_or(&d.params[0]);
            let fitted: Vec<String> = d.params.iter().filter(|p| p.fit != Fit::Fixed).map(full).collect();
            out.push(Annotation {
                tag: "Effect".into(),
                attributes: vec![
                    attr("name", format!("{}.{}", c.name, d.name)),
                    attr("switch", format!("{}.{}.enabled", c.name, d.name)),
                    attr("magnitude", full(magnitude)),
                    attr("fit", fitted.join(" ")),
                ],
            });
        }
    }
    for c in &net.components {
        for p in TYPES[c.ty].params.iter().filter(|p| p.spec.fit == Fit::Shape) {
            out.push(Annotation {
                tag: "PlantParameter".into(),
                attributes: vec![attr("name", format!("{}.{}", c.name, p.spec.name))],
            });
        }
    }
    out
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct NetworkFmu {
    bindings: Vec<Binding>,
    sim: Simulation,
    rtol: f64,
    #[serde(skip)]
    cache: std::cell::RefCell<Option<Evaluation>>,
    /// The nodes' pressures against cavitation, and what the last step found.
    cavitation: CavitationWatch,
    #[serde(skip)]
    warnings: Vec<String>,
}

impl NetworkFmu {
    pub fn new(net: &Network) -> Self {
        let sim = Simulation::new(net.clone());
        Self {
            bindings: bindings(net),
            rtol: net.experiment.tolerance,
            sim,
            cache: Default::default(),
            cavitation: Default::default(),
            warnings: Vec::new(),
        }
    }

    fn changed(&mut self) {
        self.cache.replace(None);
    }

    fn with_evaluation<T>(&self, f: impl FnOnce(&Layout, &Evaluation) -> T) -> T {
        let mut cache = self.cache.borrow_mut();
        let e = cache.get_or_insert_with(|| self.sim.evaluation());
        f(&self.sim.layout(), e)
    }

    fn name(&self, index: usize) -> String {
        describe(&self.sim.network, self.bindings[index]).name
    }

    pub fn get_real(&self, index: usize) -> f64 {
        let net = &self.sim.network;
        match self.bindings[index] {
            Binding::Input(c, i) => net.components[c].inputs[i],
            Binding::Param(c, i) => net.components[c].params[i],
            Binding::TermParam(c, t, k) => net.components[c].terms[t].values[k],
            Binding::Fluid(i) => net.fluid[i],
            Binding::Thermal(i) => net.thermal.as_ref().map_or(f64::NAN, |t| t[i]),
            Binding::Temperature => {
                self.with_evaluation(|l, _| l.temperature.map_or(f64::NAN, |k| self.sim.state[k]))
            }
            Binding::HeatRejected => self.with_evaluation(|_, e| e.heat_rejected),
            Binding::Rtol => self.rtol,
            Binding::Output(c, k) => self.with_evaluation(|l, e| e.y[l.component_output[c] + k]),
            Binding::TermOutput(c, t) => self.with_evaluation(|l, e| e.term_y[l.component_term[c] + t]),
            Binding::Pressure(n) => self.with_evaluation(|_, e| e.p[n]),
            Binding::Loss(c) => self.with_evaluation(|_, e| e.loss[c]),
            Binding::Energy(o) => self.with_evaluation(|_, e| energy(o, &self.sim.energy, e)),
            Binding::TermEnabled(..) => f64::NAN,
        }
    }

    pub fn check_real(&self, index: usize, value: f64) -> Result<(), String> {
        let net = &self.sim.network;
        if !value.is_finite() {
            return Err(format!("{} = {value} is not a finite number", self.name(index)));
        }
        let qualified = |r: Result<(), String>, prefix: String| r.map_err(|m| format!("{prefix}.{m}"));
        match self.bindings[index] {
            Binding::Input(..) => Ok(()),
            Binding::Param(c, i) => {
                let comp = &net.components[c];
                qualified(TYPES[comp.ty].params[i].spec.check(value), comp.name.clone())
            }
            Binding::TermParam(c, t, k) => {
                let comp = &net.components[c];
                let d = &TYPES[comp.ty].terms[comp.terms[t].term];
                qualified(d.params[k].check(value), format!("{}.{}", comp.name, d.name))
            }
            Binding::Fluid(i) => qualified(FLUID[i].check(value), "fluid".into()),
            Binding::Thermal(i) => qualified(THERMAL[i].check(value), "thermal".into()),
            Binding::Rtol if value > 0.0 && value < 1.0 => Ok(()),
            Binding::Rtol => Err(format!("solver.rtol = {value} must lie in (0, 1)")),
            _ => Err(format!("{} cannot be set", self.name(index))),
        }
    }

    pub fn set_real(&mut self, index: usize, value: f64) -> Result<(), String> {
        self.check_real(index, value)?;
        let net = &mut self.sim.network;
        match self.bindings[index] {
            Binding::Input(c, i) => net.components[c].inputs[i] = value,
            Binding::Param(c, i) => net.components[c].params[i] = value,
            Binding::TermParam(c, t, k) => net.components[c].terms[t].values[k] = value,
            Binding::Fluid(i) => net.fluid[i] = value,
            Binding::Thermal(i) => {
                if let Some(t) = net.thermal.as_mut() {
                    t[i] = value;
                }
            }
            Binding::Rtol => self.rtol = value,
            _ => {}
        }
        self.changed();
        Ok(())
    }

    pub fn check_boolean(&self, index: usize, _value: bool) -> Result<(), String> {
        match self.bindings[index] {
            Binding::TermEnabled(..) => Ok(()),
            _ => Err(format!("{} is not a Boolean", self.name(index))),
        }
    }

    pub fn get_boolean(&self, index: usize) -> bool {
        match self.bindings[index] {
            Binding::TermEnabled(c, t) => self.sim.network.components[c].terms[t].enabled,
            _ => false,
        }
    }

    pub fn set_boolean(&mut self, index: usize, value: bool) -> Result<(), String> {
        self.check_boolean(index, value)?;
        if let Binding::TermEnabled(c, t) = self.bindings[index] {
            self.sim.network.components[c].terms[t].enabled = value;
        }
        self.changed();
        Ok(())
    }

    pub fn initialize(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), String> {
        self.sim.rtol = tolerance.unwrap_or(self.rtol);
        self.changed();
        self.cavitation = CavitationWatch::default();
        self.sim.initialize(start_time)
    }

    pub fn do_step(&mut self, h: f64) -> Result<(), String> {
        self.changed();
        self.sim.step(h).map_err(|e| format!("the integrator failed: {e}"))?;
        let (sim, layout) = (&self.sim, self.sim.layout());
        let nodes = sim.network.nodes.iter().zip(&layout.node_state);
        let pressures = nodes.filter_map(|(node, k)| k.map(|k| (node.name.as_str(), sim.state[k])));
        self.warnings = self.cavitation.check(sim.time, pressures);
        Ok(())
    }

    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    pub fn time(&self) -> f64 {
        self.sim.time
    }

    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    pub fn solver_summary(&self) -> String {
        self.sim.solver_stats().summary(self.sim.time)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::meta::units;

    fn presets() -> Vec<Network> {
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/presets");
        let mut out = Vec::new();
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                let text = std::fs::read_to_string(&path).unwrap();
                out.push(
                    crate::engine::parse(&path.display().to_string(), &text)
                        .unwrap_or_else(|e| panic!("{e}")),
                );
            }
        }
        out
    }

    #[test]
    fn every_variable_has_a_known_unit_a_description_and_a_unique_name() {
        for net in presets() {
            let vars = variables(&net);
            for (i, v) in vars.iter().enumerate() {
                assert!(!v.description.is_empty(), "{}", v.name);
                if let Some(u) = v.unit {
                    assert!(units::lookup(u).is_some(), "{}: unit {u} undeclared", v.name);
                } else {
                    assert_eq!(v.var_type, VarType::Boolean, "{}", v.name);
                }
                assert!(vars[i + 1..].iter().all(|w| w.name != v.name), "{}: {} twice", net.name, v.name);
            }
        }
    }

    #[test]
    fn bad_values_are_rejected_by_name_and_change_nothing() {
        let net = presets().into_iter().find(|n| n.name == "hst").unwrap();
        let mut m = NetworkFmu::new(&net);
        let vars = variables(&net);
        let d = vars.iter().position(|v| v.name == "pump.D").unwrap();
        let err = m.set_real(d, -1.0).unwrap_err();
        assert!(err.contains("pump.D"), "{err}");
        assert_eq!(m.get_real(d), 10.55e-6);
        let out = vars.iter().position(|v| v.name == "P1.p").unwrap();
        assert!(m.set_real(out, 1.0).unwrap_err().contains("P1.p cannot be set"));
    }
}
