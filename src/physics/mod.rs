//! Physical components of hydraulic drives. They know nothing of FMI nor of the solver: each is a
//! small law with SI inputs and outputs, tested on its own.

pub mod accumulator;
pub mod accumulator_stops;
pub mod cylinder;
pub mod drives;
pub mod effects;
pub mod fluid;
pub mod friction;
pub mod hydraulic_motor;
pub mod kinematics;
pub mod lines;
pub mod load_holding;
pub mod loss_table;
pub mod lugre;
pub mod motor;
pub mod orifice;
pub mod pmsm;
pub mod pump;
pub mod pump_losses;
pub mod thermal;
pub mod valves;
pub mod viscosity;
