//! Declarations that every layer reads: parameters (name, SI unit, default, admissible range,
//! description, role in fitting) and the SI units the FMUs declare.

pub mod math;
pub mod params;
pub mod units;
