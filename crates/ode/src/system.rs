//! The two small traits every integrator in this crate is written against.
//!
//! * [`State`]: a contiguous vector of `f64` the integrator may clone (once per
//!   run, for its work space) and view as a slice. It is implemented for
//!   `[f64; N]`, `Vec<f64>`, nalgebra's `SVector<f64, N>` and `DVector<f64>`.
//! * [`System`]: the right-hand side `dy/dt = f(t, y)` of an ordinary
//!   differential equation, written *in place* into caller-owned storage so
//!   that a step never allocates. Closures `Fn(f64, &S, &mut S)` are systems.
//!   Two optional methods name switching functions `g_i(t, y)` where the
//!   right-hand side jumps (default: none).
//!
//! ```
//! use ode::System;
//! // y' = -2 y as a closure over `[f64; 1]`
//! let decay = |_t: f64, y: &[f64; 1], dydt: &mut [f64; 1]| dydt[0] = -2.0 * y[0];
//! let mut d = [0.0];
//! decay.rhs(0.0, &[1.0], &mut d);
//! assert_eq!(d[0], -2.0);
//!
//! // a user type implements the trait directly
//! struct Oscillator { omega: f64 }
//! impl System<Vec<f64>> for Oscillator {
//!     fn rhs(&self, _t: f64, y: &Vec<f64>, dydt: &mut Vec<f64>) {
//!         dydt[0] = y[1];
//!         dydt[1] = -self.omega * self.omega * y[0];
//!     }
//! }
//! let mut d = vec![0.0; 2];
//! Oscillator { omega: 2.0 }.rhs(0.0, &vec![1.0, 0.0], &mut d);
//! assert_eq!(d, vec![0.0, -4.0]);
//! ```

use nalgebra::{DVector, SVector};

/// A state vector: contiguous `f64` storage of a fixed length for the whole run.
///
/// Integrators clone the initial state to build their stage storage once per
/// run, then work on the slices; nothing is allocated inside a step.
pub trait State: Clone {
    /// The components as a slice.
    fn as_slice(&self) -> &[f64];
    /// The components as a mutable slice.
    fn as_mut_slice(&mut self) -> &mut [f64];
    /// Number of components.
    fn dim(&self) -> usize {
        self.as_slice().len()
    }
}

impl<const N: usize> State for [f64; N] {
    fn as_slice(&self) -> &[f64] {
        self
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
}

impl State for Vec<f64> {
    fn as_slice(&self) -> &[f64] {
        self
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        self
    }
}

impl<const N: usize> State for SVector<f64, N> {
    fn as_slice(&self) -> &[f64] {
        nalgebra::Matrix::as_slice(self)
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        nalgebra::Matrix::as_mut_slice(self)
    }
}

impl State for DVector<f64> {
    fn as_slice(&self) -> &[f64] {
        nalgebra::Matrix::as_slice(self)
    }
    fn as_mut_slice(&mut self) -> &mut [f64] {
        nalgebra::Matrix::as_mut_slice(self)
    }
}

/// The right-hand side of `dy/dt = f(t, y)`, evaluated in place.
///
/// Implementations must write every component of `dydt` and must not
/// allocate if the integrator is to stay allocation-free per step.
///
/// A right-hand side that jumps (or kinks) where a scalar `g_i(t, y)`
/// changes sign may say so through the two optional methods
/// [`switch_count`](System::switch_count) and
/// [`switches`](System::switches) (default: none). An adaptive method with
/// [`with_switch_location(true)`](crate::DormandPrince54::with_switch_location)
/// then steps onto such a switch instead of rejecting steps into it
/// (`docs/numerics.md` §1.14); every other run ignores them.
pub trait System<S: State> {
    /// Writes `f(t, y)` into `dydt`.
    fn rhs(&self, t: f64, y: &S, dydt: &mut S);

    /// Number of switching functions `g_i` (default 0).
    fn switch_count(&self) -> usize {
        0
    }

    /// Writes the switching functions `g_i(t, y)`, `i < switch_count()`,
    /// into `g` (of length `switch_count()`): the right-hand side is smooth
    /// while no `g_i` changes sign (`g_i > 0` against `g_i <= 0`). Called
    /// once per attempted step and during the location of a switch; it must
    /// not allocate if the run is to stay allocation-free. Default: nothing.
    fn switches(&self, _t: f64, _y: &S, _g: &mut [f64]) {}
}

impl<S: State, F: Fn(f64, &S, &mut S)> System<S> for F {
    fn rhs(&self, t: f64, y: &S, dydt: &mut S) {
        self(t, y, dydt)
    }
}
