//! The crate's single error type.

/// Everything that can go wrong when building or running a bearing model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A parameter is out of its physical range (the message names it and its value).
    #[error("invalid parameter `{field}` = {value}: {reason}")]
    InvalidParameter {
        /// Name of the offending parameter (the builder method without `with_`).
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// A state slice of the wrong length was passed.
    #[error("state has length {got}, the model needs {expected}")]
    StateLength {
        /// Length the model expects ([`crate::BearingModel::state_dim`]).
        expected: usize,
        /// Length that was passed.
        got: usize,
    },
    /// The static-equilibrium Newton iteration did not converge.
    #[error("static equilibrium did not converge in {iterations} iterations (force residual {residual} N)")]
    EquilibriumNotConverged {
        /// Newton iterations performed.
        iterations: usize,
        /// Euclidean norm of the remaining force residual on the inner race, N.
        residual: f64,
    },
    /// The integrator reported an error (message of the `ode` crate).
    #[error("integration failed: {0}")]
    Integration(String),
}

pub(crate) fn check_positive(field: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(ModelError::InvalidParameter {
            field,
            value,
            reason: "must be finite and > 0",
        })
    }
}

pub(crate) fn check_non_negative(field: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(ModelError::InvalidParameter {
            field,
            value,
            reason: "must be finite and >= 0",
        })
    }
}

pub(crate) fn check_finite(field: &'static str, value: f64) -> Result<f64, ModelError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ModelError::InvalidParameter {
            field,
            value,
            reason: "must be finite",
        })
    }
}
