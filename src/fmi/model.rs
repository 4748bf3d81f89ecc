//! What the FMI layer needs from a model: the models it can be (built in, or described by the
//! FMU's resources), their variables (the index of a variable is its value reference) and the
//! operations of a co-simulation slave.

use serde::{de::DeserializeOwned, Serialize};

use super::model_description::{DefaultExperiment, DEFAULT_EXPERIMENT};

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
                | (Causality::Parameter, Variability::Tunable, _)
                | (Causality::Input, _, _)
        )
    }
}

/// The phases in which values may be set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    Stepping,
}

/// The names of a model this binary can instantiate (it is selected by the GUID the importer passes).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Variant {
    pub model_identifier: String,
    pub model_name: String,
    pub description: String,
}

/// A co-simulation slave. Errors are messages that name what was wrong (they go to the logger).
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
}
