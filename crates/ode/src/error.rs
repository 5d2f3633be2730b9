//! The crate's single error type.

use thiserror::Error;

/// Everything that can go wrong when configuring or running an integrator.
///
/// Settings are validated when they are given (`with_*` methods return
/// `Result`), the time span and tolerance dimensions when a run starts, and
/// the state after every step. No method of this crate panics on user input.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum OdeError {
    /// A setting (step, tolerance, controller parameter, sample rate, ...) is
    /// outside its valid range.
    #[error("invalid setting `{name}` = {value}: {reason}")]
    InvalidSetting {
        /// Name of the setting, as spelled in the `with_*` method.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// What the valid range is.
        reason: &'static str,
    },
    /// The time span is not finite or runs backwards (`t_end < t0`; this
    /// crate integrates forward in time only).
    #[error("invalid time span: t0 = {t0}, t_end = {t_end} ({reason})")]
    InvalidSpan {
        /// Start time.
        t0: f64,
        /// End time.
        t_end: f64,
        /// Why the span is rejected.
        reason: &'static str,
    },
    /// A vector setting or buffer has the wrong length for the state.
    #[error("dimension mismatch for `{name}`: expected {expected}, found {found}")]
    DimensionMismatch {
        /// What has the wrong length (`"rtol"`, `"atol"`, `"out"`, ...).
        name: &'static str,
        /// The state dimension.
        expected: usize,
        /// The length that was given.
        found: usize,
    },
    /// The adaptive step size fell below `max(h_min, 10 ulp(t))` at time `t`:
    /// the problem is probably stiff or singular there.
    #[error("step size underflow at t = {t}: h = {h:e}")]
    StepSizeUnderflow {
        /// Time at which no acceptable step could be found.
        t: f64,
        /// The step size that was too small.
        h: f64,
    },
    /// The run needed more than `max_steps` attempted steps; it stopped at `t`.
    #[error("maximum number of steps ({steps}) reached at t = {t}")]
    MaxStepsReached {
        /// Time reached.
        t: f64,
        /// Number of steps attempted (accepted + rejected).
        steps: usize,
    },
    /// The state or its derivative became NaN or infinite at time `t`
    /// (for the initial state: `t = t0`).
    #[error("non-finite state or derivative at t = {t}")]
    NonFiniteState {
        /// Time at which the non-finite value appeared.
        t: f64,
    },
}

/// Returns `Ok(value)` if `value` is finite and `> 0`, else an
/// [`OdeError::InvalidSetting`] naming it.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, OdeError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(OdeError::InvalidSetting {
            name,
            value,
            reason: "must be finite and > 0",
        })
    }
}

/// Returns `Ok(value)` if `value` is finite and `>= 0`.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, OdeError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(OdeError::InvalidSetting {
            name,
            value,
            reason: "must be finite and >= 0",
        })
    }
}

/// Checks a time span: both ends finite and `t_end >= t0`.
pub(crate) fn check_span(t0: f64, t_end: f64) -> Result<(), OdeError> {
    if !t0.is_finite() || !t_end.is_finite() {
        return Err(OdeError::InvalidSpan {
            t0,
            t_end,
            reason: "both ends must be finite",
        });
    }
    if t_end < t0 {
        return Err(OdeError::InvalidSpan {
            t0,
            t_end,
            reason: "t_end must be >= t0 (forward integration only)",
        });
    }
    Ok(())
}
