#![forbid(unsafe_code)]
//! Generic explicit Runge-Kutta integrators (work in progress).
pub mod system;
pub use system::{State, System};
