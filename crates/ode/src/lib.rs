//! Generic explicit Runge-Kutta integrators for `y' = f(t, y)`: fixed-step
//! RK4, adaptive RK4 by step doubling, Dormand-Prince 5(4) (the method of
//! MATLAB's `ode45` and SciPy's `RK45`), Bogacki-Shampine 3(2),
//! Cash-Karp 5(4), Tsitouras 5(4), Verner 6(5) and Hairer's DOP853
//! (Dormand-Prince 8(5,3), SciPy's `DOP853`), all Butcher-tableau data
//! ([`tableau`]) driven by one
//! engine, which also runs any valid tableau of your own; with dense output,
//! uniform sampling, event location and run statistics. No allocation
//! inside a step; no panic on user input.
//!
//! # API at a glance
//!
//! * Problem: implement [`System<S>`] (`fn rhs(&self, t, y: &S, dydt: &mut S)`)
//!   or pass a closure `|t, y: &S, dydt: &mut S| ...`; the state `S:`
//!   [`State`] is `[f64; N]`, `Vec<f64>`, `nalgebra::SVector<f64, N>` or
//!   `DVector<f64>`.
//! * Methods (structs, validated settings returning `Result<Self, OdeError>`):
//!   [`Rk4::new(h)`](Rk4::new) (fixed step, last step shortened to land on
//!   `t_end`), [`Rk4StepDoubling::new()`](Rk4StepDoubling::new),
//!   [`DormandPrince54::new()`](DormandPrince54::new),
//!   [`BogackiShampine32::new()`](BogackiShampine32::new),
//!   [`CashKarp54::new()`](CashKarp54::new),
//!   [`Tsitouras54::new()`](Tsitouras54::new),
//!   [`Verner65::new()`](Verner65::new) (Verner's 6(5) pair, 8 evaluations
//!   per step, Hermite dense output),
//!   [`DormandPrince853::new()`](DormandPrince853::new) (Hairer's DOP853: 12
//!   evaluations per step, the 5th- and 3rd-order estimates combined, dense
//!   output of order 7 for 3 more evaluations in the steps where it is used;
//!   default controller [`Controller::HAIRER_DOP853`], that of `dop853.f`).
//!   Adaptive settings:
//!   `with_rtol(f64)` (default 1e-6), `with_atol(f64)` (default 1e-9),
//!   `with_rtol_vec(Vec<f64>)`, `with_atol_vec(Vec<f64>)`, `with_h_init(f64)`
//!   (default: automatic, Hairer's starting step), `with_h_min(f64)`,
//!   `with_h_max(f64)`, `with_max_steps(usize)` (default 10^7),
//!   `with_controller(`[`Controller`]`)`: `Controller::HairerPi { safety,
//!   facmin, facmax, beta }` (default 0.9, 0.2, 10, 0.04) or
//!   `Controller::ScipyRk45` (SciPy's `RK45` step-size logic, same steps as
//!   `solve_ivp`), `with_switch_location(bool)` (default `false`: step onto
//!   the switches of a system's optional switching functions
//!   [`System::switches`] instead of rejecting into them).
//! * Your own tableau: a `static` [`tableau::ButcherTableau`] (public fields
//!   `c`, `a`, `b`, `e`, `order`, `error_order`, `fsal`, `interpolant`),
//!   run with [`FixedRk::new(&TAB, h)`](FixedRk::new) or
//!   [`AdaptiveRk::new(&TAB)`](AdaptiveRk::new) (plus the adaptive `with_*`
//!   settings above). Both validate it first
//!   ([`ButcherTableau::validate`](tableau::ButcherTableau::validate)): a
//!   malformed tableau is [`OdeError::InvalidTableau`] with a
//!   [`TableauError`] naming the field.
//! * Core entry point, trait [`Integrator`]:
//!   `integrate(&system, t0, &y0, t_end, &mut observer) -> Result<Stats, OdeError>`;
//!   the [`Observer`] (or closure `|step: &DenseStep<S>| -> Control`) sees
//!   every accepted step as a [`DenseStep`] (`t_prev()`, `t_new()`,
//!   `y_prev()`, `y_new()`, `eval(t, &mut [f64]) -> Result<(), OdeError>`,
//!   an error only for a buffer of the wrong length) and may return
//!   [`Control::Stop`].
//! * Conveniences, extension trait [`IntegratorExt`] (in scope with
//!   `use ode::IntegratorExt`): `sample_uniform(&sys, t0, &y0, t_end, fs,
//!   |t, y: &[f64]| ..)` (dense output on `t0 + k/fs`, nothing stored),
//!   `solve_uniform(..) -> Solution<S>`, `solve_steps(..) -> Solution<S>`,
//!   `solve_events(.., &mut [`[`events::Event`]`]) -> EventSolution<S>`.
//! * [`Stats`]: `accepted`, `rejected`, `rhs_evals`, `h_min_taken`,
//!   `h_max_taken`, `t_final`. Errors: one enum [`OdeError`]
//!   (`#[non_exhaustive]`; a tableau's [`TableauError`] is its source).
//! * Time runs forward: `t_end < t0` is [`OdeError::InvalidSpan`];
//!   `t_end == t0` is `Ok` with no step (uniform sampling yields `y0`).
//!
//! # Example
//!
//! ```
//! use ode::{DormandPrince54, Integrator, IntegratorExt, OdeError, Rk4};
//!
//! // Van der Pol oscillator, mu = 1
//! let vdp = |_t: f64, y: &[f64; 2], dy: &mut [f64; 2]| {
//!     dy[0] = y[1];
//!     dy[1] = (1.0 - y[0] * y[0]) * y[1] - y[0];
//! };
//! let solver = DormandPrince54::new().with_rtol(1e-8)?.with_atol(1e-10)?;
//! // an evenly sampled signal at 100 Hz from an adaptive run
//! let sol = solver.solve_uniform(&vdp, 0.0, &[2.0, 0.0], 10.0, 100.0)?;
//! assert_eq!(sol.t.len(), 1001);
//! assert_eq!(sol.t[1000], 10.0);
//! println!("{} steps, {} rhs evaluations", sol.stats.accepted, sol.stats.rhs_evals);
//!
//! // streaming, without storing anything
//! let mut peak = 0.0f64;
//! Rk4::new(1e-3)?.sample_uniform(&vdp, 0.0, &[2.0, 0.0], 10.0, 1000.0, |_t, y| {
//!     peak = peak.max(y[0].abs());
//! })?;
//! assert!((peak - 2.0).abs() < 0.05);
//!
//! // bad settings are typed errors, not panics
//! assert!(matches!(Rk4::new(-1.0), Err(OdeError::InvalidSetting { name: "h", .. })));
//! # Ok::<(), OdeError>(())
//! ```
//!
//! See `docs/numerics.md` for the numerics (tableau sources, error norm,
//! controllers, dense output orders, events, bringing your own tableau).
//! Source layout: `methods.rs` (the method structs), `tableau.rs` (the
//! data, `tableau/validate.rs`), `engine/` (`kernel.rs` stages and
//! combinations, `norm.rs` error norm, `hinit.rs` initial step,
//! `control.rs` controllers, `scheme.rs`, `switch.rs` switch location,
//! `driver.rs` fixed and adaptive drivers), `dense.rs`, `events.rs`, `ext.rs`, `settings.rs`, `stats.rs`.
//!
//! Work-precision benchmark against `ode_solvers` and SciPy:
//! `cargo bench -p ode --bench work_precision` (see `README.md`).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod dense;
mod engine;
pub mod error;
pub mod events;
pub mod ext;
pub mod methods;
pub mod settings;
pub mod stats;
pub mod system;
pub mod tableau;

pub use dense::{Control, DenseStep, Observer};
pub use error::{OdeError, TableauError};
pub use events::{Direction, Event, EventHit, EventSolution};
pub use ext::{IntegratorExt, Solution};
pub use methods::{
    AdaptiveRk, BogackiShampine32, CashKarp54, DormandPrince54, DormandPrince853, FixedRk,
    Integrator, Rk4, Rk4StepDoubling, Tsitouras54, Verner65,
};
pub use settings::{AdaptiveSettings, Controller, Tolerance};
pub use stats::Stats;
pub use system::{State, System};
