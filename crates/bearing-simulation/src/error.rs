//! The simulation's error type: the lower crates' errors nested, plus the scenario's own.

/// An error of building, running or analysing a [`crate::Scenario`].
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The integrator rejected its settings or failed.
    #[error("integrator error: {0}")]
    Ode(#[from] ode::OdeError),
    /// The bearing model rejected its parameters or its run failed.
    #[error("model error: {0}")]
    Model(#[from] bearing_model::ModelError),
    /// The signal processing rejected its input.
    #[error("diagnostics error: {0}")]
    Diagnostics(#[from] diagnostics::DiagnosticsError),
    /// A parameter is out of range (the message names it and its value).
    #[error(transparent)]
    Parameter(#[from] bearing_kinematics::ParameterError),
    /// A bearing preset name that [`crate::Bearing::from_name`] does not know.
    #[error("`bearing` = {name}: unknown preset (known presets: paper_table_i, cwru_6205)")]
    UnknownPreset {
        /// The name given.
        name: String,
    },
    /// A resonance was added to a rigid housing.
    #[error("`resonance`: needs a moving housing (call with_housing first)")]
    ResonanceWithoutHousing,
}
