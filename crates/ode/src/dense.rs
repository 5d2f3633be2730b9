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
//! * a user tableau ([`FixedRk`](crate::FixedRk),
//!   [`AdaptiveRk`](crate::AdaptiveRk)): its own
//!   [`interpolant`](crate::tableau::ButcherTableau::interpolant), one of
//!   the two forms above.
//!
//! Both are exact at the step ends.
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

use crate::engine::kernel::combine;
use crate::error::OdeError;
use crate::tableau::{Interpolant, MAX_STAGES};
use crate::State;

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
                combine(out, y0, 1.0, &w[..m], self.k);
            }
        }
        Ok(())
    }
}
