#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # bearing-simulation — the high-level simulate path
//!
//! A [`Scenario`] is a bearing, an operating point, defects and run settings, each set by a
//! validated `with_*` setter; [`Scenario::simulate`] integrates the model of
//! [`bearing_model`] with an [`ode`] integrator and samples it as an accelerometer and DAQ
//! would (oversampled dense output, zero-phase anti-alias filter, decimation), and
//! [`Scenario::run`] adds the envelope analysis of [`analysis`].
//!
//! | module | what it holds |
//! |---|---|
//! | [`scenario`] | [`Scenario`] → [`Signal`] → [`ScenarioResult`]; oversampling and anti-aliasing |
//! | [`analysis`] | band-pass → envelope → envelope spectrum → fault-line amplitudes with a local background ([`EnvelopeAnalysis`]) |
//! | [`sweep`] | parallel, deterministic sweeps of defect angle, speed or load |
//! | [`error`] | [`Error`], nesting the lower crates' errors |
//!
//! The rigs (`bearing-rig`), the dataset engine (`bearing-dataset`) and the facade
//! (`bearing-vibration`, which re-exports everything here at the same paths) run their
//! simulations through this crate.

pub mod analysis;
pub mod error;
pub mod run;
pub mod scenario;
pub mod sweep;

pub use analysis::{EnvelopeAnalysis, EnvelopeResult};
pub use error::Error;
pub use run::RunSettings;
pub use scenario::{
    Bearing, DefectPlacement, Oversampling, Scenario, ScenarioResult, Signal, AUTO_INTERNAL_RATE_HZ,
};
