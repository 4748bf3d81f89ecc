//! The FMI 2.0 Co-Simulation layer. It knows nothing of hydraulics: it serves any [`FmuModel`]
//! (a built-in model, or one that the FMU's resources describe), enforces the standard's call
//! sequence, logs through the importer's callback and turns panics into `fmi2Fatal`. The model
//! description and the GUID are generated from the model's variable list, the one declaration of
//! the interface.

pub mod exports;
pub mod instance;
pub mod model;
pub mod model_description;
pub mod serialize;

pub use model::{
    Annotation, Causality, DefaultExperiment, FmuModel, VarType, Variability, Variable, Variant,
    DEFAULT_EXPERIMENT,
};
