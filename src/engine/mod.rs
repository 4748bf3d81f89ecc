//! Plants described in a file rather than in Rust: a library of component types, the network
//! that connects them, and the description format that says which components, connected how;
//! their simulation in time and their energy accounting.

pub mod description;
pub mod energy;
pub mod library;
pub mod simulation;
pub mod system;

pub use description::{parse, DescriptionError};
pub use system::Network;
