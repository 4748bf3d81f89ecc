//! Electro-hydrostatic actuator (EHA) models as FMI 2.0 Co-Simulation FMUs.
//!
//! Layers, each ignorant of the ones above it:
//! - [`meta`]: declarations everything reads: parameters with units and ranges, units;
//! - [`physics`]: the physical laws (cylinder, pumps, valves, accumulator, fluid, friction,
//!   lines, thermal, PMSM), written once;
//! - [`solver`]: the embedded stiff integrator, generic;
//! - [`engine`]: plants described in a file: the component library, the network, the format,
//!   its simulation and energy accounting;
//! - [`fmu`]: the adapter that presents a plant as an FMU (variables, bindings);
//! - [`fmi`]: the FMI 2.0 Co-Simulation layer, generic over [`fmi::FmuModel`].

pub mod engine;
pub mod fmi;
pub mod fmu;
pub mod meta;
pub mod physics;
pub mod solver;
#[cfg(feature = "tools")]
pub mod tools;

export_fmi2!(fmu::Model);
