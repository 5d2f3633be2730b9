//! Observing accepted steps and their dense (continuous) output.
//!
//! After every accepted step `[t_prev, t_new]` the integrator hands the
//! [`Observer`] a [`DenseStep`]: the end values and a polynomial interpolant
//! `u(t)` of the solution on the step, evaluated in place with
//! [`DenseStep::eval`]. Nothing is stored by the integrator; the observer
//! decides what to keep and may stop the run by returning [`Control::Stop`].
//!
//! Interpolants (`θ = (t - t_prev)/h`, `h = t_new - t_prev`):
//!
//! * Dormand-Prince 5(4) and Bogacki-Shampine 3(2): the method's continuous
//!   extension `u = y + h Σ_i k_i Σ_j P_ij θ^(j+1)` (degree 4, resp. 3);
//! * RK4, RK4 step doubling, Cash-Karp and Verner 6(5): cubic Hermite through
//!   `(y_prev, f_prev)` and `(y_new, f_new)`:
//!   `u = (1-θ) y0 + θ y1 + θ(θ-1) [(1-2θ)(y1-y0) + (θ-1) h f0 + θ h f1]`;
//! * Dormand-Prince 8(5,3): the continuous extension of order 7 of Hairer's
//!   `dop853.f`, the same form over the 13 stages of the step and 3 extra
//!   stages, which are evaluated when a step's dense output is first used
//!   (3 evaluations per step, none for a run that only reads the step ends);
//! * a user tableau ([`FixedRk`](crate::FixedRk),
//!   [`AdaptiveRk`](crate::AdaptiveRk)): its own
//!   [`interpolant`](crate::tableau::ButcherTableau::interpolant), one of
//!   the forms above.
//!
//! All are exact at the step ends.
//!
//! ```
//! use ode::{Control, DenseStep, Integrator, Rk4};
//! let decay = |_t: f64, y: &[f64; 1], d: &mut [f64; 1]| d[0] = -y[0];
//! let mut mid = Vec::new();
//! let mut obs = |s: &DenseStep<'_, [f64; 1]>| {
//!     let mut u = [0.0];
//!     s.eval(0.5 * (s.t_prev() + s.t_new()), &mut u).unwrap();
//!     mid.push(u[0]);
//!     Control::Continue
//! };
//! let stats = Rk4::new(0.1).unwrap().integrate(&decay, 0.0, &[1.0], 1.0, &mut obs).unwrap();
//! assert_eq!(stats.accepted, 10);
//! assert!((mid[0] - (-0.05f64).exp()).abs() < 1e-6);
//! ```

use std::cell::{Cell, RefCell};

use crate::engine::kernel::{combine, combine_two};
use crate::error::OdeError;
use crate::tableau::{ExtraStages, Interpolant, MAX_STAGES};
use crate::State;

/// The right-hand side as the extra stages call it.
pub(crate) type Rhs<'a, S> = &'a dyn Fn(f64, &S, &mut S);

/// Work space of the extra stages of an [`Interpolant::Extended`] for one
/// run: built once (from `y0`), the stages evaluated on the first `eval` of
/// each step (interior mutability: [`DenseStep::eval`] takes `&self`).
pub(crate) struct ExtraWork<'a, S> {
    stages: &'static ExtraStages,
    rhs: Rhs<'a, S>,
    /// `m` stage buffers and the stage argument.
    k: RefCell<(Vec<S>, S)>,
    ready: Cell<bool>,
    evals: Cell<usize>,
}

impl<S> std::fmt::Debug for ExtraWork<'_, S> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExtraWork")
            .field("ready", &self.ready.get())
            .field("evals", &self.evals.get())
            .finish_non_exhaustive()
    }
}

impl<'a, S: State> ExtraWork<'a, S> {
    /// The work space for `interpolant`, or `None` if it needs no extra stages.
    pub(crate) fn new(interpolant: Interpolant, rhs: Rhs<'a, S>, y0: &S) -> Option<Self> {
        match interpolant {
            Interpolant::Extended(stages) => Some(ExtraWork {
                stages,
                rhs,
                k: RefCell::new((vec![y0.clone(); stages.c.len()], y0.clone())),
                ready: Cell::new(false),
                evals: Cell::new(0),
            }),
            _ => None,
        }
    }

    /// A new step: its extra stages are not evaluated yet.
    pub(crate) fn begin_step(&self) {
        self.ready.set(false);
    }

    /// Evaluations made so far.
    pub(crate) fn evals(&self) -> usize {
        self.evals.get()
    }

    /// Evaluates the extra stages of `step` unless done.
    fn ensure(&self, step: &DenseStep<'_, S>) {
        if self.ready.get() {
            return;
        }
        let mut work = self.k.borrow_mut();
        let (k, arg) = &mut *work;
        let (y0, h, s) = (step.y_prev.as_slice(), step.h(), step.k.len());
        for (j, (row, &c)) in self.stages.a.iter().zip(self.stages.c).enumerate() {
            let (done, rest) = k.split_at_mut(j);
            let (main, extra) = row.split_at(s.min(row.len()));
            combine_two(arg.as_mut_slice(), y0, h, (main, step.k), (extra, done));
            (self.rhs)(step.t_prev + c * h, arg, &mut rest[0]);
        }
        self.evals.set(self.evals.get() + self.stages.c.len());
        self.ready.set(true);
    }
}

/// What an observer asks the integrator to do after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Control {
    /// Carry on to `t_end`.
    #[default]
    Continue,
    /// End the run now (the run returns `Ok` with the statistics so far).
    Stop,
}

/// Receives every accepted step. Closures `FnMut(&DenseStep<S>) -> Control`
/// are observers.
pub trait Observer<S: State> {
    /// Called once per accepted step, in time order.
    fn observe(&mut self, step: &DenseStep<'_, S>) -> Control;
}

impl<S: State, F: FnMut(&DenseStep<'_, S>) -> Control> Observer<S> for F {
    fn observe(&mut self, step: &DenseStep<'_, S>) -> Control {
        self(step)
    }
}

/// A view of one accepted step with its continuous output. Borrowed from
/// the integrator's work space; valid only during the observer call.
#[derive(Debug, Clone, Copy)]
pub struct DenseStep<'a, S> {
    pub(crate) t_prev: f64,
    pub(crate) t_new: f64,
    pub(crate) y_prev: &'a S,
    pub(crate) y_new: &'a S,
    /// Stage derivatives `k_i` of the step (`k[0] = f(t_prev, y_prev)`).
    pub(crate) k: &'a [S],
    /// `f(t_new, y_new)`.
    pub(crate) f_new: &'a S,
    pub(crate) interpolant: Interpolant,
    /// The extra stages, for an [`Interpolant::Extended`].
    pub(crate) extra: Option<&'a ExtraWork<'a, S>>,
}

impl<'a, S: State> DenseStep<'a, S> {
    /// Start of the step.
    pub fn t_prev(&self) -> f64 {
        self.t_prev
    }
    /// End of the step.
    pub fn t_new(&self) -> f64 {
        self.t_new
    }
    /// Step size `t_new - t_prev`.
    pub fn h(&self) -> f64 {
        self.t_new - self.t_prev
    }
    /// State at `t_prev`.
    pub fn y_prev(&self) -> &'a S {
        self.y_prev
    }
    /// State at `t_new`.
    pub fn y_new(&self) -> &'a S {
        self.y_new
    }
    /// Derivative `f(t_new, y_new)`.
    pub fn f_new(&self) -> &'a S {
        self.f_new
    }

    /// Writes the interpolated state at time `t` into `out`.
    ///
    /// `t` should lie in `[t_prev, t_new]`; outside it the polynomial is
    /// extrapolated without accuracy guarantee. No allocation.
    ///
    /// # Errors
    /// [`OdeError::DimensionMismatch`] if `out.len()` differs from the state
    /// dimension.
    pub fn eval(&self, t: f64, out: &mut [f64]) -> Result<(), OdeError> {
        let y0 = self.y_prev.as_slice();
        if out.len() != y0.len() {
            return Err(OdeError::DimensionMismatch {
                name: "out",
                expected: y0.len(),
                found: out.len(),
            });
        }
        let h = self.h();
        if t == self.t_new || h == 0.0 {
            out.copy_from_slice(self.y_new.as_slice());
            return Ok(());
        }
        let theta = (t - self.t_prev) / h;
        match self.interpolant {
            Interpolant::Hermite => {
                let y1 = self.y_new.as_slice();
                let f0 = self.k[0].as_slice();
                let f1 = self.f_new.as_slice();
                let w = theta * (theta - 1.0);
                let (c0, c1) = ((theta - 1.0) * h, theta * h);
                let d = 1.0 - 2.0 * theta;
                for i in 0..out.len() {
                    let dy = y1[i] - y0[i];
                    out[i] = y0[i] + theta * dy + w * (d * dy + c0 * f0[i] + c1 * f1[i]);
                }
            }
            Interpolant::Polynomial(p) => {
                // weight of stage i: h * Σ_j P_ij θ^(j+1) (Horner)
                let mut w = [0.0; MAX_STAGES];
                for (wi, row) in w.iter_mut().zip(p) {
                    *wi = h * theta * row.iter().rev().fold(0.0, |acc, &c| acc * theta + c);
                }
                let m = p.len().min(MAX_STAGES);
                combine::<0, S>(out, y0, 1.0, &w[..m], self.k);
            }
            Interpolant::Extended(x) => {
                let Some(extra) = self.extra else {
                    // only the drivers build steps, always with the work space
                    return Err(OdeError::DimensionMismatch {
                        name: "extra stages",
                        expected: x.c.len(),
                        found: 0,
                    });
                };
                extra.ensure(self);
                let mut w = [0.0; MAX_STAGES];
                for (wi, row) in w.iter_mut().zip(x.p) {
                    *wi = h * theta * row.iter().rev().fold(0.0, |acc, &c| acc * theta + c);
                }
                let s = self.k.len().min(MAX_STAGES);
                let m = x.p.len().min(MAX_STAGES);
                let work = extra.k.borrow();
                combine_two(out, y0, 1.0, (&w[..s], self.k), (&w[s..m], &work.0));
            }
        }
        Ok(())
    }
}
