//! Plants described in a file rather than in Rust: a library of component types, the network
//! that connects them, the oil, the description format that says which components, connected
//! how, the interface a plant publishes, and its simulation in time and energy accounting.

pub mod cavitation;
pub mod description;
pub mod energy;
pub mod fluid;
pub mod interface;
pub mod library;
pub mod network;
pub mod simulation;

pub use description::{parse, Description, DescriptionError};
pub use network::Network;
