//! The integration methods and the [`Integrator`] trait they implement.
//!
//! | method | tableau | order (dense) | step control | rhs evals / step |
//! |---|---|---|---|---|
//! | [`Rk4`] | [`RK4`](crate::tableau::RK4) | 4 (4, Hermite) | fixed `h` | 4 |
//! | [`Rk4StepDoubling`] | RK4 ×3 | 5 (4, Hermite) | Richardson | 11 |
//! | [`DormandPrince54`] | [`DOPRI5`] | 5 (4) | embedded 4 | 6 (FSAL) |
//! | [`BogackiShampine32`] | [`BS32`] | 3 (3) | embedded 2 | 3 (FSAL) |
//! | [`CashKarp54`] | [`CASH_KARP`] | 5 (4, Hermite) | embedded 4 | 6 |
//!
//! All runs go forward in time (`t_end >= t0`; `t_end < t0` is
//! [`OdeError::InvalidSpan`]); `t_end == t0` returns `Ok` with no step.
//! Every run ends exactly at `t_end` unless the observer stops it.

use crate::dense::Observer;
use crate::engine;
use crate::error::{positive, OdeError};
use crate::settings::{adaptive_builders, AdaptiveSettings, Controller};
use crate::tableau::{BS32, CASH_KARP, DOPRI5};
use crate::{State, System};

/// Statistics of one run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps (adaptive methods only).
    pub rejected: usize,
    /// Right-hand-side evaluations, including the automatic initial step's.
    pub rhs_evals: usize,
    /// Smallest accepted step (`+inf` if no step was taken).
    pub h_min_taken: f64,
    /// Largest accepted step (0 if no step was taken).
    pub h_max_taken: f64,
    /// Time reached (`t_end`, or earlier if the observer stopped the run).
    pub t_final: f64,
}

impl Stats {
    pub(crate) fn new(t0: f64) -> Self {
        Stats {
            h_min_taken: f64::INFINITY,
            t_final: t0,
            ..Stats::default()
        }
    }
    pub(crate) fn record_step(&mut self, h: f64, t_new: f64) {
        self.accepted += 1;
        self.h_min_taken = self.h_min_taken.min(h);
        self.h_max_taken = self.h_max_taken.max(h);
        self.t_final = t_new;
    }
}

/// An integration method: advances `y' = f(t, y)` from `(t0, y0)` to `t_end`,
/// handing every accepted step to `observer`.
///
/// This is the small trait for implementers; users mostly call the
/// conveniences of [`IntegratorExt`](crate::IntegratorExt).
pub trait Integrator {
    /// Integrates from `t0` to `t_end`. Work vectors are cloned from `y0`
    /// once; steps do not allocate.
    ///
    /// # Errors
    /// [`OdeError::InvalidSpan`] for a non-finite or backward span,
    /// [`OdeError::DimensionMismatch`] for per-component tolerances of the
    /// wrong length, [`OdeError::NonFiniteState`] when the state or its
    /// derivative becomes NaN/inf, [`OdeError::StepSizeUnderflow`] and
    /// [`OdeError::MaxStepsReached`] for adaptive runs that cannot proceed.
    fn integrate<S: State, Sys: System<S>, O: Observer<S>>(
        &self,
        system: &Sys,
        t0: f64,
        y0: &S,
        t_end: f64,
        observer: &mut O,
    ) -> Result<Stats, OdeError>;
}

/// Classic fixed-step RK4 ([`RK4`](crate::tableau::RK4)); the last step is
/// shortened to land exactly on `t_end`. Dense output: cubic Hermite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rk4 {
    h: f64,
}

impl Rk4 {
    /// Fixed step `h` (time units).
    ///
    /// # Errors
    /// [`OdeError::InvalidSetting`] unless `h` is finite and `> 0`.
    pub fn new(h: f64) -> Result<Self, OdeError> {
        Ok(Rk4 {
            h: positive("h", h)?,
        })
    }
    /// The step size.
    pub fn h(&self) -> f64 {
        self.h
    }
}

impl Integrator for Rk4 {
    fn integrate<S: State, Sys: System<S>, O: Observer<S>>(
        &self,
        system: &Sys,
        t0: f64,
        y0: &S,
        t_end: f64,
        observer: &mut O,
    ) -> Result<Stats, OdeError> {
        engine::integrate_fixed(self.h, system, t0, y0, t_end, observer)
    }
}

macro_rules! adaptive_method {
    ($(#[$doc:meta])* $ty:ident, $scheme:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq, Default)]
        pub struct $ty {
            settings: AdaptiveSettings,
        }

        impl $ty {
            /// The method with default settings: rtol 1e-6, atol 1e-9,
            /// automatic first step, Hairer's PI controller, no `h_max`,
            /// 10^7 steps at most.
            pub fn new() -> Self {
                Self::default()
            }
        }

        adaptive_builders!($ty);

        impl Integrator for $ty {
            fn integrate<S: State, Sys: System<S>, O: Observer<S>>(
                &self,
                system: &Sys,
                t0: f64,
                y0: &S,
                t_end: f64,
                observer: &mut O,
            ) -> Result<Stats, OdeError> {
                engine::integrate_adaptive(&$scheme, &self.settings, system, t0, y0, t_end, observer)
            }
        }
    };
}

adaptive_method!(
    /// Dormand-Prince 5(4) ([`DOPRI5`]): the method of
    /// MATLAB's `ode45` and SciPy's `RK45`. FSAL, 5th-order solution,
    /// 4th-order dense output.
    DormandPrince54,
    engine::Scheme::Embedded(&DOPRI5)
);
adaptive_method!(
    /// Bogacki-Shampine 3(2) ([`BS32`]): MATLAB's
    /// `ode23`, SciPy's `RK23`. Cheap for loose tolerances.
    BogackiShampine32,
    engine::Scheme::Embedded(&BS32)
);
adaptive_method!(
    /// Cash-Karp 5(4) ([`CASH_KARP`]), 5th-order
    /// solution, Hermite dense output.
    CashKarp54,
    engine::Scheme::Embedded(&CASH_KARP)
);
adaptive_method!(
    /// Adaptive RK4 by step doubling: each step is taken once with `h` and
    /// twice with `h/2`; the difference gives the Richardson error estimate
    /// `(y_{h/2} - y_h)/15` of the two-half-step result, which is then
    /// locally extrapolated (`y_{h/2} + (y_{h/2} - y_h)/15`, order 5;
    /// HNW I Sec. II.4). 11 evaluations per step; Hermite dense output.
    Rk4StepDoubling,
    engine::Scheme::StepDoubling
);
