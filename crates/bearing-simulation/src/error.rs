//! The simulation's error type: the lower crates' errors nested, plus the scenario's own.
//!
//! The crates above (the rigs, the facade) nest this type once and reach the integrator's,
//! the model's and the signal processing's errors through it: [`crate::nest_errors!`] writes
//! their `From` conversions.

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
    #[error(
        "`bearing` = {name}: unknown preset (known presets: paper_table_i, cwru_6205, cwru_6203)"
    )]
    UnknownPreset {
        /// The name given.
        name: String,
    },
    /// A resonance was added to a rigid housing.
    #[error("`resonance`: needs a moving housing (call with_housing first)")]
    ResonanceWithoutHousing,
}

/// `impl From<E> for $target` for each error type `E` listed, nesting it as
/// `$target::$variant(<$inner>::from(e))`: a crate's error that nests a lower crate's
/// error type (`$inner`) once, and reaches that type's own nested errors through it.
///
/// ```
/// # mod rig {
/// #[derive(Debug)]
/// pub enum Error {
///     Simulation(bearing_simulation::Error),
/// }
/// bearing_simulation::nest_errors!(
///     Error::Simulation(bearing_simulation::Error): bearing_model::ModelError
/// );
/// # }
/// let e = bearing_model::ModelError::EquilibriumNotConverged { iterations: 3, residual: 1.0 };
/// assert!(matches!(
///     rig::Error::from(e),
///     rig::Error::Simulation(bearing_simulation::Error::Model(_))
/// ));
/// ```
#[macro_export]
macro_rules! nest_errors {
    ($target:ident :: $variant:ident ($inner:ty) : $($t:ty),+ $(,)?) => {
        $(
            impl From<$t> for $target {
                fn from(e: $t) -> Self {
                    $target::$variant(<$inner>::from(e))
                }
            }
        )+
    };
}
