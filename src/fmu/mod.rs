//! What the FMU binary exports: the built-in reference plant (`builtin`) or a plant that the FMU's
//! `resources/plant.toml` describes (`described`). One binary serves both, so an FMU generated
//! from a description needs no compilation: it is this binary, that file and its description.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

pub mod builtin;
pub mod described;

use crate::engine::Network;
use crate::fmi::{Annotation, DefaultExperiment, FmuModel, Variable, Variant};
use builtin::EhaFmu;
use described::NetworkFmu;

/// The file in an FMU's resources that describes its plant.
pub const PLANT_FILE: &str = "plant.toml";

#[derive(Clone, Debug)]
pub enum Config {
    /// A variant of the built-in reference plant.
    Builtin(usize),
    Described(Arc<Network>),
}

// One model per instance, allocated once: the size difference of the variants does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, Serialize, Deserialize)]
pub enum Model {
    Builtin(EhaFmu),
    Described(NetworkFmu),
}

impl Config {
    /// Reads a plant description (for the FMU's resources and for `eha build`).
    pub fn from_description(file: &std::path::Path) -> Result<Config, String> {
        let text = std::fs::read_to_string(file).map_err(|e| format!("{}: {e}", file.display()))?;
        crate::engine::parse(&file.display().to_string(), &text)
            .map(|n| Config::Described(Arc::new(n)))
            .map_err(|e| e.to_string())
    }
}

macro_rules! dispatch {
    ($self:expr, $m:ident => $e:expr) => {
        match $self {
            Model::Builtin($m) => $e,
            Model::Described($m) => $e,
        }
    };
}

impl FmuModel for Model {
    type Config = Config;

    fn builtin() -> Vec<Config> {
        EhaFmu::builtin().into_iter().map(Config::Builtin).collect()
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
        match config {
            Config::Builtin(v) => EhaFmu::variant(v),
            Config::Described(n) => {
                let [model_identifier, model_name, description] = described::identity(n);
                Variant { model_identifier, model_name, description }
            }
        }
    }

    fn new(config: &Config) -> Self {
        match config {
            Config::Builtin(v) => Model::Builtin(EhaFmu::new(v)),
            Config::Described(n) => Model::Described(NetworkFmu::new(n)),
        }
    }

    fn variables(config: &Config) -> Vec<Variable> {
        match config {
            Config::Builtin(v) => EhaFmu::variables(v),
            Config::Described(n) => described::variables(n),
        }
    }

    fn annotations(config: &Config) -> (&'static str, Vec<Annotation>) {
        match config {
            Config::Builtin(v) => EhaFmu::annotations(v),
            Config::Described(n) => ("eha", described::annotations(n)),
        }
    }

    fn default_experiment(config: &Config) -> DefaultExperiment {
        match config {
            Config::Builtin(v) => EhaFmu::default_experiment(v),
            Config::Described(n) => DefaultExperiment {
                stop_time: n.experiment.stop_time,
                tolerance: n.experiment.tolerance,
                step_size: n.experiment.step_size,
            },
        }
    }

    fn get_real(&self, index: usize) -> f64 {
        dispatch!(self, m => m.get_real(index))
    }

    fn check_real(&self, index: usize, value: f64) -> Result<(), String> {
        dispatch!(self, m => m.check_real(index, value))
    }

    fn set_real(&mut self, index: usize, value: f64) -> Result<(), String> {
        dispatch!(self, m => m.set_real(index, value))
    }

    fn get_boolean(&self, index: usize) -> bool {
        dispatch!(self, m => m.get_boolean(index))
    }

    fn check_boolean(&self, index: usize, value: bool) -> Result<(), String> {
        dispatch!(self, m => m.check_boolean(index, value))
    }

    fn set_boolean(&mut self, index: usize, value: bool) -> Result<(), String> {
        dispatch!(self, m => m.set_boolean(index, value))
    }

    fn initialize(&mut self, start_time: f64, tolerance: Option<f64>) -> Result<(), String> {
        dispatch!(self, m => m.initialize(start_time, tolerance))
    }

    fn do_step(&mut self, h: f64) -> Result<(), String> {
        dispatch!(self, m => m.do_step(h))
    }

    fn take_warnings(&mut self) -> Vec<String> {
        dispatch!(self, m => m.take_warnings())
    }

    fn time(&self) -> f64 {
        dispatch!(self, m => m.time())
    }

    fn solver_summary(&self) -> String {
        dispatch!(self, m => m.solver_summary())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model_description::model_description;

    #[test]
    fn committed_preset_descriptions_are_current() {
        // build.rs writes modelDescription/<name>.xml for every preset; a stale copy means the
        // interface changed unseen (run `cargo build --release` and commit the result).
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let mut n = 0;
        for entry in std::fs::read_dir(root.join("presets")).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "toml") {
                let config = Config::from_description(&path).unwrap();
                let id = Model::variant(&config).model_identifier;
                let committed = std::fs::read_to_string(root.join(format!("modelDescription/{id}.xml")))
                    .unwrap_or_else(|e| panic!("modelDescription/{id}.xml: {e}"));
                assert_eq!(committed, model_description::<Model>(&config), "{id}");
                n += 1;
            }
        }
        assert!(n >= 5, "the presets are missing");
    }

    #[test]
    fn builtin_guids_are_those_of_the_reference_plant() {
        use crate::fmi::model_description::guid;
        for (k, c) in Model::builtin().iter().enumerate() {
            assert_eq!(guid::<Model>(c), guid::<EhaFmu>(&k));
        }
    }
}
