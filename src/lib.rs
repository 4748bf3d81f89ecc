//! Electro-hydrostatic actuator (EHA) models as FMI 2.0 Co-Simulation FMUs.
//!
//! Layers, each ignorant of the ones above it:
//! - [`components`]: physical laws (cylinder, pumps, valves, accumulator, fluid, friction, motor);
//! - [`effects`]: the switchable effect library, one file per effect;
//! - [`plant`]: the reference plant that connects them, and its simulation in time;
//! - [`solver`]: the embedded stiff integrator, generic;
//! - [`energy`]: the energy accounting every plant reports, named once;
//! - [`fmi`]: the FMI 2.0 Co-Simulation layer, generic over [`fmi::FmuModel`];
//! - [`network`]: plants described in a file: the component library, the network, the format;
//! - [`eha_fmu`], [`network_fmu`]: the bridges that present either as an FMU (variants,
//!   variables); [`model`] joins them into the one model the binary exports.

pub mod components;
pub mod effects;
pub mod eha_fmu;
pub mod energy;
pub mod fmi;
pub mod model;
pub mod network;
pub mod network_fmu;
pub mod plant;
pub mod solver;
#[cfg(feature = "tools")]
pub mod tools;

export_fmi2!(model::Model);
