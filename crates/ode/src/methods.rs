//! The integration methods and the [`Integrator`] trait they implement.
//!
//! | method | tableau | order (dense) | step control | rhs evals / step |
//! |---|---|---|---|---|
//! | [`Rk4`] | [`RK4`] | 4 (4, Hermite) | fixed `h` | 4 |
//! | [`Rk4StepDoubling`] | RK4 ×3 | 5 (4, Hermite) | Richardson | 11 |
//! | [`DormandPrince54`] | [`DOPRI5`] | 5 (4) | embedded 4 | 6 (FSAL) |
//! | [`Tsitouras54`] | [`TSIT5`] | 5 (4) | embedded 4 | 6 (FSAL) |
//! | [`Verner65`] | [`VERN6`] | 6 (3, Hermite) | embedded 5 | 8 (FSAL) |
//! | [`DormandPrince853`] | [`DOP853`] | 8 (7) | embedded 5 and 3 combined | 12 (FSAL; +3 where the dense output is used) |
//! | [`BogackiShampine32`] | [`BS32`] | 3 (3) | embedded 2 | 3 (FSAL) |
//! | [`CashKarp54`] | [`CASH_KARP`] | 5 (4, Hermite) | embedded 4 | 6 |
//! | [`FixedRk`] | yours | yours | fixed `h` | `s` (`s - 1` if FSAL) |
//! | [`AdaptiveRk`] | yours, with `e` | yours | embedded | `s` (`s - 1` if FSAL) |
//!
//! The named methods are thin configurations of the engine: each passes its
//! tableau, a compile-time constant, to the same fixed-step or adaptive
//! driver that [`FixedRk`] and [`AdaptiveRk`] pass a validated user tableau
//! to (there it is read at run time, which costs a little per step).
//!
//! All runs go forward in time (`t_end >= t0`; `t_end < t0` is
//! [`OdeError::InvalidSpan`]); `t_end == t0` returns `Ok` with no step.
//! Every run ends exactly at `t_end` unless the observer stops it.

use crate::dense::Observer;
use crate::engine::driver::{integrate_adaptive, integrate_fixed};
use crate::engine::scheme::Scheme;
use crate::error::{positive, OdeError, TableauError};
use crate::settings::{adaptive_builders, AdaptiveSettings, Controller};
use crate::stats::Stats;
use crate::tableau::{
    ButcherTableau, BS32, CASH_KARP, DOP853, DOP853_ESTIMATE, DOPRI5, RK4, TSIT5, VERN6,
};
use crate::{State, System};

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

/// Classic fixed-step RK4 ([`RK4`]); the last step is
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

/// `impl Integrator for $ty` by one of the two drivers:
/// `$driver::<UNROLL>` called with the two arguments that describe the
/// method, written with `$m` for it: `(tableau, h)` for `integrate_fixed`,
/// `(scheme, settings)` for `integrate_adaptive`. `UNROLL` is the stage
/// count of a compile-time tableau (only its stages are unrolled), 0 for
/// one read at run time.
macro_rules! integrate_with {
    ($ty:ident, $driver:ident::<$unroll:tt>(|$m:ident| $method:expr, $config:expr)) => {
        impl Integrator for $ty {
            fn integrate<S: State, Sys: System<S>, O: Observer<S>>(
                &self,
                system: &Sys,
                t0: f64,
                y0: &S,
                t_end: f64,
                observer: &mut O,
            ) -> Result<Stats, OdeError> {
                let $m = self;
                $driver::<$unroll, S, Sys, O>($method, $config, system, t0, y0, t_end, observer)
            }
        }
    };
}

integrate_with!(Rk4, integrate_fixed::<{ RK4.stages() }>(|m| &RK4, m.h));

/// The named adaptive methods, one entry each: `Name => scheme;`, or with
/// settings other than the default `Name => scheme, settings, "what they
/// are";`. Each is a struct holding its settings, with `Default`, `new`,
/// the `with_*` builders and an `Integrator` running its constant scheme.
macro_rules! adaptive_methods {
    (@method $(#[$doc:meta])* $ty:ident, $scheme:expr) => {
        adaptive_methods!(
            @method $(#[$doc])* $ty,
            $scheme,
            AdaptiveSettings::default(),
            "rtol 1e-6, atol 1e-9, automatic first step, Hairer's PI controller \
             ([`Controller::HAIRER_DEFAULT`]), no `h_max`, 10^7 steps at most"
        );
    };
    (@method $(#[$doc:meta])* $ty:ident, $scheme:expr, $settings:expr, $defaults:literal) => {
        $(#[$doc])*
        #[derive(Debug, Clone, PartialEq)]
        pub struct $ty {
            settings: AdaptiveSettings,
        }

        impl Default for $ty {
            fn default() -> Self {
                $ty { settings: $settings }
            }
        }

        impl $ty {
            #[doc = concat!("The method with default settings: ", $defaults, ".")]
            pub fn new() -> Self {
                Self::default()
            }
        }

        adaptive_builders!($ty);

        integrate_with!(
            $ty,
            integrate_adaptive::<{ $scheme.unroll() }>(|m| &$scheme, &m.settings)
        );
    };
    ($($(#[$doc:meta])* $ty:ident => $scheme:expr $(, $settings:expr, $defaults:literal)?;)*) => {
        $(adaptive_methods!(@method $(#[$doc])* $ty, $scheme $(, $settings, $defaults)?);)*
    };
}

adaptive_methods! {
    /// Dormand-Prince 5(4) ([`DOPRI5`]): the method of
    /// MATLAB's `ode45` and SciPy's `RK45`. FSAL, 5th-order solution,
    /// 4th-order dense output.
    DormandPrince54 => Scheme::Embedded(&DOPRI5);
    /// Tsitouras 5(4) ([`TSIT5`]): the cost of Dormand-Prince (FSAL, 6
    /// evaluations per step, 5th-order solution, 4th-order dense output)
    /// with smaller 5th-order error coefficients; OrdinaryDiffEq.jl's
    /// `Tsit5`.
    Tsitouras54 => Scheme::Embedded(&TSIT5);
    /// Verner's "most efficient" 6(5) pair ([`VERN6`]; OrdinaryDiffEq.jl's
    /// `Vern6`): FSAL, 8 evaluations per step, 6th-order solution with a
    /// 5th-order embedded estimate; cubic Hermite dense output (Verner's
    /// own interpolants need extra stages, which the engine does not
    /// evaluate). Fewer steps than the 5(4) pairs where the step is set by
    /// accuracy at tight tolerances.
    Verner65 => Scheme::Embedded(&VERN6);
    /// Hairer's DOP853 ([`DOP853`]): the Dormand-Prince 8(5,3) pair
    /// (SciPy's `DOP853`, `ode_solvers`' `Dop853`). FSAL, 12 evaluations per
    /// step, 8th-order solution; the error estimate combines the 5th- and
    /// 3rd-order estimates ([`DOP853_ESTIMATE`], behaves like `h^8`, so the
    /// controller's exponent is 1/8); the dense output of order 7 costs 3
    /// more evaluations in each step where it is used
    /// ([`DOP853_DENSE`](crate::tableau::DOP853_DENSE)).
    /// Default controller: that of `dop853.f`
    /// ([`Controller::HAIRER_DOP853`]: safety 0.9, step ratio in [1/3, 6],
    /// no PI term). For tight tolerances and smooth problems.
    DormandPrince853 => Scheme::Combined(&DOP853, &DOP853_ESTIMATE),
        AdaptiveSettings {
            controller: Controller::HAIRER_DOP853,
            ..AdaptiveSettings::default()
        },
        "rtol 1e-6, atol 1e-9, automatic first step, the controller of `dop853.f` \
         ([`Controller::HAIRER_DOP853`]), no `h_max`, 10^7 steps at most";
    /// Bogacki-Shampine 3(2) ([`BS32`]): MATLAB's
    /// `ode23`, SciPy's `RK23`. Cheap for loose tolerances.
    BogackiShampine32 => Scheme::Embedded(&BS32);
    /// Cash-Karp 5(4) ([`CASH_KARP`]), 5th-order
    /// solution, Hermite dense output.
    CashKarp54 => Scheme::Embedded(&CASH_KARP);
    /// Adaptive RK4 by step doubling: each step is taken once with `h` and
    /// twice with `h/2`; the difference gives the Richardson error estimate
    /// `(y_{h/2} - y_h)/15` of the two-half-step result, which is then
    /// locally extrapolated (`y_{h/2} + (y_{h/2} - y_h)/15`, order 5;
    /// HNW I Sec. II.4). 11 evaluations per step; Hermite dense output.
    Rk4StepDoubling => Scheme::StepDoubling;
}

/// Fixed-step explicit Runge-Kutta with any valid [`ButcherTableau`], e.g.
/// one of your own: the driver of [`Rk4`] with the tableau read at run time.
/// The last step is shortened to land exactly on `t_end`; the error weights
/// `e`, if any, are not used. Dense output: the tableau's interpolant.
///
/// ```
/// use ode::tableau::{ButcherTableau, Interpolant};
/// use ode::{FixedRk, IntegratorExt};
/// /// Heun's method (explicit trapezoidal rule): K. Heun, Z. Math. Phys. 45
/// /// (1900) 23-38; Hairer, Nørsett & Wanner I, Sec. II.1.
/// static HEUN: ButcherTableau = ButcherTableau {
///     name: "Heun",
///     source: "Heun 1900; HNW I Sec. II.1",
///     c: &[0.0, 1.0],
///     a: &[&[], &[1.0]],
///     b: &[0.5, 0.5],
///     e: None,
///     order: 2,
///     error_order: 2,
///     fsal: false,
///     interpolant: Interpolant::Hermite,
/// };
/// let decay = |_t: f64, y: &[f64; 1], d: &mut [f64; 1]| d[0] = -y[0];
/// let sol = FixedRk::new(&HEUN, 0.01)?.solve_steps(&decay, 0.0, &[1.0], 1.0)?;
/// assert!((sol.y[100][0] - (-1.0f64).exp()).abs() < 1e-5);
/// # Ok::<(), ode::OdeError>(())
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedRk {
    tableau: &'static ButcherTableau,
    h: f64,
}

impl FixedRk {
    /// `tableau` with the fixed step `h` (time units).
    ///
    /// # Errors
    /// [`OdeError::InvalidTableau`] if [`ButcherTableau::validate`] rejects
    /// the tableau, [`OdeError::InvalidSetting`] unless `h` is finite and
    /// `> 0`.
    pub fn new(tableau: &'static ButcherTableau, h: f64) -> Result<Self, OdeError> {
        tableau.validate()?;
        Ok(FixedRk {
            tableau,
            h: positive("h", h)?,
        })
    }
    /// The step size.
    pub fn h(&self) -> f64 {
        self.h
    }
    /// The tableau.
    pub fn tableau(&self) -> &'static ButcherTableau {
        self.tableau
    }
}

integrate_with!(FixedRk, integrate_fixed::<0>(|m| m.tableau, m.h));

/// Adaptive explicit Runge-Kutta with any valid embedded pair, e.g. one of
/// your own: the driver of [`DormandPrince54`] with the tableau read at run
/// time. The error estimate is `h Σ_i e_i k_i`, the controller exponent
/// `1/(error_order + 1)`; the settings are those of every adaptive method
/// (`with_rtol`, `with_atol`, ..., `with_controller`).
///
/// ```
/// use ode::tableau::{ButcherTableau, Interpolant};
/// use ode::{AdaptiveRk, IntegratorExt};
/// /// Heun-Euler 2(1): Heun's method with the explicit Euler step embedded.
/// static HEUN_EULER: ButcherTableau = ButcherTableau {
///     name: "Heun-Euler 2(1)",
///     source: "Heun 1900; explicit Euler embedded, b̂ = (1, 0)",
///     c: &[0.0, 1.0],
///     a: &[&[], &[1.0]],
///     b: &[0.5, 0.5],
///     e: Some(&[-0.5, 0.5]),
///     order: 2,
///     error_order: 1,
///     fsal: false,
///     interpolant: Interpolant::Hermite,
/// };
/// let decay = |_t: f64, y: &[f64; 1], d: &mut [f64; 1]| d[0] = -y[0];
/// let method = AdaptiveRk::new(&HEUN_EULER)?.with_rtol(1e-6)?;
/// let sol = method.solve_steps(&decay, 0.0, &[1.0], 1.0)?;
/// assert!((sol.y[sol.y.len() - 1][0] - (-1.0f64).exp()).abs() < 1e-4);
/// # Ok::<(), ode::OdeError>(())
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveRk {
    tableau: &'static ButcherTableau,
    settings: AdaptiveSettings,
}

impl AdaptiveRk {
    /// The embedded pair `tableau` with the default settings of every
    /// adaptive method (rtol 1e-6, atol 1e-9, automatic first step, Hairer's
    /// PI controller, no `h_max`, 10^7 steps at most).
    ///
    /// # Errors
    /// [`OdeError::InvalidTableau`] if [`ButcherTableau::validate`] rejects
    /// the tableau or it has no error weights `e`
    /// ([`TableauError::NoErrorEstimate`]).
    pub fn new(tableau: &'static ButcherTableau) -> Result<Self, OdeError> {
        tableau.validate()?;
        if tableau.e.is_none() {
            return Err(TableauError::NoErrorEstimate {
                reason: "`e` is None; an adaptive method needs error weights",
            }
            .into());
        }
        Ok(AdaptiveRk {
            tableau,
            settings: AdaptiveSettings::default(),
        })
    }
    /// The tableau.
    pub fn tableau(&self) -> &'static ButcherTableau {
        self.tableau
    }
}

adaptive_builders!(AdaptiveRk);

integrate_with!(
    AdaptiveRk,
    integrate_adaptive::<0>(|m| &Scheme::Embedded(m.tableau), &m.settings)
);
