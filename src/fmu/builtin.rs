//! The EHA plant presented as an FMU: its two variants (speed- and torque-driven) and the one
//! table of its variables. Value references are positions in that table.

use serde::{Deserialize, Serialize};

use crate::effects::LIBRARY;
use crate::engine::energy::EnergyOutput;
use crate::fmi::{Annotation, Causality, FmuModel, VarType, Variability, Variable, Variant};
use crate::meta::params::{Bound, Fit, ParamSpec};
use crate::physics::fluid::CavitationWatch;
use crate::plant::signals::{Input, Signal, INPUTS, SIGNALS};
use crate::plant::simulation::{Simulation, DEFAULT_RTOL};
use crate::plant::{state, Drive, Evaluation, PlantParams, PowerFlows};

/// The built-in variants (modelIdentifier, modelName, description); a variant is its index here.
const VARIANTS: &[(&str, &str, &str)] = &[
    (
        "eha_crane",
        "EHA test crane (speed-driven)",
        "Electro-hydrostatic actuator of the energy-recovery test crane: two gear pumps on one speed-controlled shaft, 60/30x400 mm differential cylinder, accumulator, check and relief valves, with a switchable effect library",
    ),
    (
        "eha_crane_torque",
        "EHA test crane (torque-driven)",
        "Electro-hydrostatic actuator of the energy-recovery test crane, driven by the motor torque through the shaft inertia (for an external speed controller), with a switchable effect library",
    ),
];

fn drive_of(variant: usize) -> Drive {
    if variant == 0 {
        Drive::Speed
    } else {
        Drive::Torque
    }
}

/// What a value reference stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Binding {
    Input(Input),
    Signal(Signal),
    Energy(EnergyOutput),
    EnergyEnabled,
    PlantParam(usize),
    EffectEnabled(usize),
    EffectParam(usize, usize),
    EffectOutput(usize, usize),
    EffectState(usize, usize),
    Rtol,
}

/// The J_motor inertia only exists where the shaft speed is a state.
fn has_plant_param(drive: Drive, name: &str) -> bool {
    drive == Drive::Torque || name != "J_motor"
}

fn bindings(drive: Drive) -> Vec<Binding> {
    let mut b: Vec<Binding> =
        INPUTS.iter().filter(|i| i.exists_for(drive)).map(|i| Binding::Input(i.input)).collect();
    b.extend(SIGNALS.iter().filter(|s| s.exists_for(drive)).map(|s| Binding::Signal(s.signal)));
    b.push(Binding::EnergyEnabled);
    b.extend(EnergyOutput::all().map(Binding::Energy));
    b.extend(
        PlantParams::SPECS
            .iter()
            .enumerate()
            .filter(|(_, s)| has_plant_param(drive, s.name))
            .map(|(i, _)| Binding::PlantParam(i)),
    );
    for (e, effect) in LIBRARY.iter().enumerate() {
        b.push(Binding::EffectEnabled(e));
        b.extend((0..effect.params().len()).map(|k| Binding::EffectParam(e, k)));
        b.extend((0..effect.outputs().len()).map(|k| Binding::EffectOutput(e, k)));
        b.extend((0..effect.states().len()).map(|k| Binding::EffectState(e, k)));
    }
    b.push(Binding::Rtol);
    b
}

fn describe(binding: Binding) -> Variable {
    use Causality::*;
    use Variability::*;
    let real = |name: String, causality, variability, unit, description: String, start| Variable {
        name,
        var_type: VarType::Real,
        causality,
        variability,
        unit: Some(unit),
        description,
        start,
        min: None,
        max: None,
    };
    let param = |name: String, variability, s: &ParamSpec| {
        let (min, max) = match s.bound {
            Bound::Any => (None, None),
            Bound::Positive | Bound::NonNegative => (Some(0.0), None),
            Bound::Within(lo, hi) => (Some(lo), Some(hi)),
        };
        Variable {
            min,
            max,
            ..real(name, Parameter, variability, s.unit, s.description.into(), Some(s.default))
        }
    };
    let effect_output = |e: usize, name: &str, unit, description: &str, when: &str| {
        let name = format!("{}.{name}", LIBRARY[e].name());
        real(name, Output, Continuous, unit, format!("{description} ({when})"), None)
    };
    match binding {
        Binding::Input(i) => {
            let s = INPUTS.iter().find(|s| s.input == i).expect("every input is declared");
            real(s.name.into(), Input, Continuous, s.unit, s.description.into(), Some(0.0))
        }
        Binding::Signal(sig) => {
            let s = SIGNALS.iter().find(|s| s.signal == sig).expect("every signal is declared");
            real(s.name.into(), Output, Continuous, s.unit, s.description.into(), None)
        }
        Binding::Energy(o) => {
            let (name, unit, description) = o.describe();
            let description = match o {
                EnergyOutput::Integral(_) | EnergyOutput::Stored | EnergyOutput::CycleEfficiency => {
                    format!("{description} (0 unless energy.enabled)")
                }
                _ => description.into(),
            };
            real(name, Output, Continuous, unit, description, None)
        }
        Binding::EnergyEnabled => Variable {
            name: "energy.enabled".into(),
            var_type: VarType::Boolean,
            causality: Parameter,
            variability: Fixed,
            unit: None,
            description: "integrates the energy counters energy.E_* (and so E_stored and eta_cycle), at about 9 % of the run time; the powers and losses are outputs either way".into(),
            start: Some(0.0),
            min: None,
            max: None,
        },
        Binding::PlantParam(i) => {
            let s = &PlantParams::SPECS[i];
            param(s.name.into(), Fixed, s)
        }
        Binding::EffectEnabled(e) => Variable {
            name: format!("{}.enabled", LIBRARY[e].name()),
            var_type: VarType::Boolean,
            causality: Parameter,
            variability: Tunable,
            unit: None,
            description: format!("switches on the effect: {}", LIBRARY[e].description()),
            start: Some(0.0),
            min: None,
            max: None,
        },
        Binding::EffectParam(e, k) => {
            let s = &LIBRARY[e].params()[k];
            param(format!("{}.{}", LIBRARY[e].name(), s.name), Tunable, s)
        }
        Binding::EffectOutput(e, k) => {
            let o = &LIBRARY[e].outputs()[k];
            effect_output(
                e,
                o.name,
                o.unit,
                o.description,
                "the effect's own contribution; neutral when it is off",
            )
        }
        Binding::EffectState(e, k) => {
            let s = &LIBRARY[e].states()[k];
            effect_output(
                e,
                s.name,
                s.unit,
                s.description,
                "the effect's state; its initial value when the effect is off",
            )
        }
        Binding::Rtol => Variable {
            min: Some(0.0),
            max: Some(1.0),
            ..real(
                "solver.rtol".into(),
                Parameter,
                Fixed,
                "1",
                "relative tolerance of the embedded integrator, used unless fmi2SetupExperiment defines one"
                    .into(),
                Some(DEFAULT_RTOL),
            )
        },
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EhaFmu {
    variant: usize,
    bindings: Vec<Binding>,
    sim: Simulation,
    /// The `solver.rtol` parameter (the experiment's tolerance overrides it).
    rtol: f64,
    /// The plant evaluated at the current state and inputs, for outputs; cleared on any change.
    #[serde(skip)]
    evaluation: std::cell::OnceCell<Evaluation>,
    #[serde(skip)]
    power_flows: std::cell::OnceCell<PowerFlows>,
    /// The chambers' pressures against cavitation, and what the last step found.
    cavitation: CavitationWatch,
    #[serde(skip)]
    warnings: Vec<String>,
}

impl EhaFmu {
    fn changed(&mut self) {
        self.evaluation.take();
        self.power_flows.take();
    }

    /// Lent, not copied: outputs are read one by one, many per step.
    fn evaluation(&self) -> &Evaluation {
        self.evaluation.get_or_init(|| self.sim.evaluation())
    }

    fn power_flows(&self) -> &PowerFlows {
        self.power_flows.get_or_init(|| self.sim.power_flows(self.evaluation()))
    }

    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }
}

impl FmuModel for EhaFmu {
    /// The index into `VARIANTS`.
    type Config = usize;

    fn builtin() -> Vec<usize> {
        (0..VARIANTS.len()).collect()
    }

    fn variant(&variant: &usize) -> Variant {
        let (id, name, description) = VARIANTS[variant];
        Variant { model_identifier: id.into(), model_name: name.into(), description: description.into() }
    }

    fn new(&variant: &usize) -> Self {
        let drive = drive_of(variant);
        Self {
            variant,
            bindings: bindings(drive),
            sim: Simulation::new(drive),
            rtol: DEFAULT_RTOL,
            evaluation: Default::default(),
            power_flows: Default::default(),
            cavitation: Default::default(),
            warnings: Vec::new(),
        }
    }

    fn variables(&variant: &usize) -> Vec<Variable> {
        bindings(drive_of(variant)).into_iter().map(describe).collect()
    }

    /// For the diagnosis tools: which parameters form each effect (its switch, its magnitude, the
    /// parameters to estimate) and which plant parameters may be wrong.
    fn annotations(&variant: &usize) -> (&'static str, Vec<Annotation>) {
        let attr = |k: &str, v: String| (k.to_string(), v);
        let mut out = Vec::new();
        for effect in LIBRARY {
            let full = |p: &ParamSpec| format!("{}.{}", effect.name(), p.name);
            let params = effect.params();
            let magnitude =
                params.iter().find(|p| p.fit == Fit::Magnitude).expect("every effect has a magnitude");
            let fitted: Vec<String> = params.iter().filter(|p| p.fit != Fit::Fixed).map(full).collect();
            out.push(Annotation {
                tag: "Effect".into(),
                attributes: vec![
                    attr("name", effect.name().into()),
                    attr("switch", format!("{}.enabled", effect.name())),
                    attr("magnitude", full(magnitude)),
                    attr("fit", fitted.join(" ")),
                ],
            });
        }
        for s in PlantParams::SPECS.iter().filter(|s| has_plant_param(drive_of(variant), s.name)) {
            out.push(Annotation {
                tag: "PlantParameter".into(),
                attributes: vec![attr("name", s.name.into())],
            });
        }
        ("eha", out)
    }

    fn get_real(&self, index: usize) -> f64 {
        let plant = &self.sim.plant;
        match self.bindings[index] {
            Binding::Input(i) => i.get(&self.sim.inputs),
            Binding::Signal(s) => s.value(&self.sim.state, self.evaluation(), || self.power_flows()),
            Binding::Energy(o) => o.value(&self.sim.energy, self.power_flows().totals()),
            Binding::PlantParam(i) => plant.params.get(i),
            Binding::EffectParam(e, k) => plant.effects[e].values[k],
            Binding::EffectOutput(e, k) => self.sim.effect_output(e, k),
            Binding::EffectState(e, k) => self.sim.effect_state(e, k),
            Binding::Rtol => self.rtol,
            Binding::EffectEnabled(_) | Binding::EnergyEnabled => f64::NAN,
        }
    }

    fn check_real(&self, index: usize, value: f64) -> Result<(), String> {
        let name = || describe(self.bindings[index]).name;
        if !value.is_finite() {
            return Err(format!("{} = {value} is not a finite number", name()));
        }
        match self.bindings[index] {
            Binding::Input(_) => Ok(()),
            Binding::PlantParam(i) => PlantParams::SPECS[i].check(value),
            Binding::EffectParam(e, k) => {
                LIBRARY[e].params()[k].check(value).map_err(|m| format!("{}.{m}", LIBRARY[e].name()))
            }
            Binding::Rtol if value > 0.0 && value < 1.0 => Ok(()),
            Binding::Rtol => Err(format!("solver.rtol = {value} must lie in (0, 1)")),
            Binding::Signal(_)
            | Binding::Energy(_)
            | Binding::EffectOutput(..)
            | Binding::EffectState(..)
            | Binding::EnergyEnabled
            | Binding::EffectEnabled(_) => Err(format!("{} cannot be set", name())),
        }
    }

    fn set_real(&mut self, index: usize, value: f64) -> Result<(), String> {
        self.check_real(index, value)?;
        match self.bindings[index] {
            Binding::Input(i) => i.set(&mut self.sim.inputs, value),
            Binding::PlantParam(i) => self.sim.plant.params.set(i, value),
            Binding::EffectParam(e, k) => self.sim.plant.effects[e].values[k] = value,
            Binding::Rtol => self.rtol = value,
            Binding::Signal(_)
            | Binding::Energy(_)
            | Binding::EffectOutput(..)
            | Binding::EffectState(..)
            | Binding::EnergyEnabled
            | Binding::EffectEnabled(_) => {}
        }
        self.changed();
        Ok(())
    }

    fn check_boolean(&self, index: usize, _value: bool) -> Result<(), String> {
        match self.bindings[index] {
            Binding::EffectEnabled(_) | Binding::EnergyEnabled => Ok(()),
            b => Err(format!("{} is not a Boolean", describe(b).name)),
        }
    }

    fn get_boolean(&self, index: usize) -> bool {
        match self.bindings[index] {
            Binding::EffectEnabled(e) => self.sim.plant.effects[e].enabled,
            Binding::EnergyEnabled => self.sim.energy_enabled,
            _ => false,
        }
    }

    fn set_boolean(&mut self, index: usize, value: bool) -> Result<(), String> {
        match self.bindings[index] {
            Binding::EffectEnabled(e) => self.sim.set_effect_enabled(e, value),
            Binding::EnergyEnabled => self.sim.energy_enabled = value,
            b => return Err(format!("{} is not a Boolean", describe(b).name)),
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
        let y = &self.sim.state;
        self.warnings =
            self.cavitation.check(self.sim.time, [("p_A", y[state::P_A]), ("p_B", y[state::P_B])]);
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

    #[test]
    fn every_variable_has_a_unit_and_description_and_a_unique_name() {
        for variant in EhaFmu::builtin() {
            let vars = EhaFmu::variables(&variant);
            for (i, v) in vars.iter().enumerate() {
                assert!(!v.description.is_empty(), "{}", v.name);
                assert!(v.var_type == VarType::Boolean || v.unit.is_some(), "{}", v.name);
                assert!(vars[i + 1..].iter().all(|w| w.name != v.name), "{} twice", v.name);
            }
        }
    }

    #[test]
    fn readme_lists_every_variable() {
        let readme = include_str!("../../README.md");
        for variant in EhaFmu::builtin() {
            for v in EhaFmu::variables(&variant) {
                assert!(readme.contains(&format!("`{}`", v.name)), "README.md does not list {}", v.name);
            }
        }
    }

    #[test]
    fn contract_names_exist() {
        // SPEC.md "FMI names (a contract)".
        let speed: Vec<String> = EhaFmu::variables(&0).into_iter().map(|v| v.name).collect();
        for n in [
            "motor_speed",
            "load_force",
            "x_rod",
            "v_rod",
            "p_A",
            "p_B",
            "p_R",
            "motor_torque",
            "b_visc",
            "beta",
            "K_leak_A",
            "cylinder_coulomb.enabled",
            "cylinder_coulomb.F_c",
            "entrained_air.X0",
        ] {
            assert!(speed.iter().any(|s| s == n), "{n}");
        }
        let torque: Vec<String> = EhaFmu::variables(&1).into_iter().map(|v| v.name).collect();
        assert!(torque.iter().any(|s| s == "J_motor") && !speed.iter().any(|s| s == "J_motor"));
    }

    #[test]
    fn bad_values_are_rejected_by_name_and_change_nothing() {
        let mut m = EhaFmu::new(&0);
        let vars = EhaFmu::variables(&0);
        let stroke = vars.iter().position(|v| v.name == "stroke").unwrap();
        let err = m.set_real(stroke, -1.0).unwrap_err();
        assert!(err.contains("stroke"), "{err}");
        assert_eq!(m.get_real(stroke), 0.4);
        let speed = vars.iter().position(|v| v.name == "motor_speed").unwrap();
        assert!(m.set_real(speed, f64::NAN).unwrap_err().contains("motor_speed"));
    }
}
