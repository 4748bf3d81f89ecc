//! The measurement tools around the FMU. Imports run one way, from the bottom up:
//! format, settings, signal -> fmu_info -> settle -> fmu -> pool -> data, units, sensors ->
//! experiment, plausible -> problem -> shooting -> fit -> curve -> diagnosis -> improve -> compare -> report; metrics, stats and
//! the file helpers beside them.

pub mod build_fmu;
pub mod compare;
pub mod curve;
pub mod data;
pub mod diagnosis;
pub mod experiment;
pub mod fit;
pub mod fmu;
pub mod fmu_info;
pub mod format;
pub mod improve;
pub mod metrics;
pub mod output;
pub mod plausible;
pub mod pool;
pub mod problem;
pub mod report;
pub mod sensors;
pub mod settings;
pub mod settle;
pub mod shooting;
pub mod signal;
pub mod stats;
pub mod synth;
pub mod units;
pub mod write_fmu;
