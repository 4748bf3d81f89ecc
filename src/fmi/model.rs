//! What the FMI layer needs from a model: the models it can be (built in, or described by the
//! FMU's resources), their variables (the index of a variable is its value reference), the
//! operations of a co-simulation slave and those of a model-exchange model (its continuous states,
//! their derivatives, its event indicators and its directional derivatives).

use serde::{de::DeserializeOwned, Serialize};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Boolean,
}

/// Default experiment written into the description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub stop_time: f64,
    pub tolerance: f64,
    pub step_size: f64,
}

/// A horizon and grid for models that name none.
pub const DEFAULT_EXPERIMENT: DefaultExperiment =
    DefaultExperiment { stop_time: 20.0, tolerance: 1e-6, step_size: 1e-3 };

/// One model variable as the FMI layer publishes it.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub name: String,
    pub var_type: VarType,
    pub causality: Causality,
    pub variability: Variability,
    /// SI unit (must be known to `units`); None for Booleans.
    pub unit: Option<&'static str>,
    pub description: String,
    /// Start value of parameters and inputs (Booleans as 0/1); None for calculated variables.
    pub start: Option<f64>,
    /// Admissible range, where the model declares one.
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// For the derivative of a continuous state: the value reference of the state's variable.
    pub derivative: Option<usize>,
}

/// An element of the model's vendor annotation (`<VendorAnnotations><Tool name="...">`), for
/// tools that read more than FMI says (the diagnosis tools read which parameters form an effect).
#[derive(Clone, Debug, PartialEq)]
pub struct Annotation {
    pub tag: String,
    pub attributes: Vec<(String, String)>,
}

impl Variable {
    /// Whether the variable may be set in the given phase of the FMI call sequence.
    pub fn settable(&self, phase: Phase) -> bool {
        matches!(
            (self.causality, self.variability, phase),
            (Causality::Parameter, Variability::Fixed, Phase::Instantiated | Phase::Initialization)
                | (
                    Causality::Parameter,
                    Variability::Tunable,
                    Phase::Instantiated | Phase::Initialization | Phase::Stepping
                )
                | (Causality::Input, _, Phase::Instantiated | Phase::Initialization | Phase::Stepping)
                | (Causality::Input, Variability::Continuous, Phase::ContinuousTime)
        )
    }
}

/// The phases in which values may be set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    /// Between steps (Co-Simulation) and in event mode (Model Exchange).
    Stepping,
    /// Model Exchange's continuous-time mode: only continuous inputs may change.
    ContinuousTime,
}

/// The names of a model this binary can instantiate (it is selected by the GUID the importer passes).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Variant {
    pub model_identifier: String,
    pub model_name: String,
    pub description: String,
}

/// The interface an instance serves (the importer chooses it in fmi2Instantiate).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Kind {
    ModelExchange,
    CoSimulation,
}

/// A continuous state as Model Exchange sees it: the value references of its variable and of its
/// derivative's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct State {
    pub variable: usize,
    pub derivative: usize,
}

/// A co-simulation slave and a model-exchange model. Errors are messages that name what was wrong (they go to the logger).
pub trait FmuModel: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// One model this binary can instantiate: a built-in variant, or one that a file in the FMU's
    /// resources describes.
    type Config: Clone + Send + Sync + std::fmt::Debug + 'static;
    /// The built-in models.
    fn builtin() -> Vec<Self::Config>;
    /// The model described by the FMU's resources folder, if it holds a description (Ok(None) if
    /// not). Errors name the file, line and key. Default: Ok(None).
    fn from_resources(_resources: &std::path::Path) -> Result<Option<Self::Config>, String> {
        Ok(None)
    }
    /// The file in the resources folder that `from_resources` reads (for the message when it is
    /// missing). Default: None, no such file.
    fn description_file() -> Option<&'static str> {
        None
    }
    fn variant(config: &Self::Config) -> Variant;
    fn new(config: &Self::Config) -> Self;
    fn variables(config: &Self::Config) -> Vec<Variable>;
    /// The tool name and elements of the vendor annotation (none by default).
    fn annotations(_config: &Self::Config) -> (&'static str, Vec<Annotation>) {
        ("", Vec::new())
    }
    /// The default experiment written into modelDescription.xml.
    fn default_experiment(_config: &Self::Config) -> DefaultExperiment {
        DEFAULT_EXPERIMENT
    }
    /// Real value of variable `index` (a value reference into `variables`), of type Real.
    fn get_real(&self, index: usize) -> f64;
    /// Whether `value` would be accepted by `set_real` (names the variable and the rule if not).
    fn check_real(&self, index: usize, value: f64) -> Result<(), String>;
    /// Sets a Real variable; rejects non-physical values without changing anything.
    fn set_real(&mut self, index: usize, value: f64) -> Result<(), String>;
    fn get_boolean(&self, index: usize) -> bool;
    fn check_boolean(&self, index: usize, value: bool) -> Result<(), String>;
    fn set_boolean(&mut self, index: usize, value: bool) -> Result<(), String>;
    /// Computes the initial state from the current parameters and inputs (called on entering
    /// initialization mode, after each value set there, and on leaving it).
    fn initialize(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), String>;
    /// Advances from `time()` by `h` with the inputs held.
    fn do_step(&mut self, h: f64) -> Result<(), String>;
    /// What the last `do_step` found not quite right, though the run can go on (the step then
    /// returns fmi2Warning and the messages go to the logger's warning category).
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }
    fn time(&self) -> f64;
    /// A one-line summary of solver work so far, for the solver log category.
    fn solver_summary(&self) -> String;

    // Model Exchange. The number of states and of event indicators is fixed per model (the
    // description declares it); a model without states has none of either by default.

    /// The continuous states, in the order of fmi2GetContinuousStates.
    fn states(_config: &Self::Config) -> Vec<State> {
        Vec::new()
    }
    /// Whether `directional_derivative` is implemented (the capability flag of both interfaces).
    fn provides_directional_derivative() -> bool {
        false
    }
    /// The number of event indicators.
    fn event_indicators(_config: &Self::Config) -> usize {
        0
    }
    /// For ModelStructure: the value references of the states and inputs that the derivative or
    /// output `index` depends on (None: on all of them, the standard's default).
    fn dependencies(_config: &Self::Config, _index: usize) -> Option<Vec<usize>> {
        None
    }
    /// Continuous-time mode: sets the time (the model holds its inputs).
    fn set_time(&mut self, _t: f64) {}
    fn get_states(&self, _x: &mut [f64]) {}
    /// Sets the continuous states (all finite, checked by the caller); refuses what the model
    /// cannot take, changing nothing.
    fn set_states(&mut self, x: &[f64]) -> Result<(), String> {
        if x.is_empty() {
            Ok(())
        } else {
            Err("the model has no continuous states".into())
        }
    }
    /// The nominal magnitude of each state.
    fn nominals(&self, out: &mut [f64]) {
        out.iter_mut().for_each(|x| *x = 1.0);
    }
    fn get_event_indicators(&self, _z: &mut [f64]) {}
    /// The directional derivative sum_j (d unknown_i / d known_j) seed_j of Real variables
    /// (knowns: states and inputs) at the current state, from the model's own Jacobian.
    fn directional_derivative(
        &self,
        _unknowns: &[usize],
        _knowns: &[usize],
        _seed: &[f64],
        _out: &mut [f64],
    ) -> Result<(), String> {
        Err("this model provides no directional derivatives".into())
    }
    /// Model Exchange: an integrator step was completed at the current time and state (the
    /// model may check what it watches; warnings go to `take_warnings`).
    fn completed_integrator_step(&mut self) {}
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use serde::Deserialize;

    /// The smallest model the FMI layer can serve, for its own tests: dx/dt = -gain x, the output
    /// x, two variants that differ in their identifier only.
    #[derive(Clone, Debug, Serialize, Deserialize)]
    pub struct Toy {
        x: f64,
        gain: f64,
        t: f64,
    }

    impl FmuModel for Toy {
        type Config = usize;
        fn builtin() -> Vec<usize> {
            vec![0, 1]
        }
        fn variant(c: &usize) -> Variant {
            Variant {
                model_identifier: format!("toy{c}"),
                model_name: "toy".into(),
                description: "a decay".into(),
            }
        }
        fn new(_: &usize) -> Self {
            Toy { x: 1.0, gain: 2.0, t: 0.0 }
        }
        fn variables(_: &usize) -> Vec<Variable> {
            let v = |name: &str, causality, variability, start, min, max| Variable {
                name: name.into(),
                var_type: VarType::Real,
                causality,
                variability,
                unit: Some(if name == "x" { "m" } else { "1/s" }),
                description: format!("the {name}"),
                start,
                min,
                max,
                derivative: None,
            };
            vec![
                v("x", Causality::Output, Variability::Continuous, None, None, None),
                v("gain", Causality::Parameter, Variability::Fixed, Some(2.0), Some(0.0), Some(10.0)),
            ]
        }
        fn get_real(&self, i: usize) -> f64 {
            [self.x, self.gain][i]
        }
        fn check_real(&self, i: usize, v: f64) -> Result<(), String> {
            if i == 1 && (0.0..=10.0).contains(&v) {
                Ok(())
            } else {
                Err(format!("{v} is not admissible"))
            }
        }
        fn set_real(&mut self, i: usize, v: f64) -> Result<(), String> {
            self.check_real(i, v)?;
            self.gain = v;
            Ok(())
        }
        fn get_boolean(&self, _: usize) -> bool {
            false
        }
        fn check_boolean(&self, _: usize, _: bool) -> Result<(), String> {
            Err("no Booleans".into())
        }
        fn set_boolean(&mut self, _: usize, _: bool) -> Result<(), String> {
            Err("no Booleans".into())
        }
        fn initialize(&mut self, t: f64, _: Option<f64>) -> Result<(), String> {
            self.t = t;
            self.x = 1.0;
            Ok(())
        }
        fn do_step(&mut self, h: f64) -> Result<(), String> {
            self.x *= (-self.gain * h).exp();
            self.t += h;
            Ok(())
        }
        fn time(&self) -> f64 {
            self.t
        }
        fn solver_summary(&self) -> String {
            String::new()
        }
    }
}
