//! Physical components of hydraulic drives. They know nothing of FMI nor of the solver: each is a
//! small law with SI inputs and outputs, tested on its own.

pub mod accumulator;
pub mod cylinder;
pub mod effects;
pub mod fluid;
pub mod friction;
pub mod kinematics;
pub mod lines;
pub mod load_holding;
pub mod lugre;
pub mod orifice;
pub mod pmsm;
pub mod pump_losses;
pub mod table;
pub mod thermal;
pub mod valves;
pub mod viscosity;
