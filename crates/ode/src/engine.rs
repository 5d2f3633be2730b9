//! The single explicit Runge-Kutta engine that drives every method of the
//! crate, split by concept:
//!
//! * `kernel`: one step's stages `k_i = f(t + c_i h, y + h Σ_{j<i} a_ij k_j)`
//!   and the stage combinations `y + h Σ_j w_j k_j` (dense output uses them
//!   too);
//! * `norm`: the run's tolerances, Hairer's error norm and the finiteness
//!   checks;
//! * `hinit`: the automatic initial step;
//! * `control`: the step-size controllers;
//! * `scheme`: what an adaptive step is made of (an embedded tableau or RK4
//!   step doubling);
//! * `switch`: stepping onto the switches of a system's switching functions
//!   (opt-in, adaptive driver only);
//! * `driver`: the fixed-step and the adaptive driver.
//!
//! Imports run one way: `kernel` needs only the tableau and the state traits,
//! `dense.rs` needs `kernel`, and the drivers need the rest and `dense.rs`.
//! Work vectors are cloned from `y0` once per run; a step never allocates.

pub(crate) mod control;
pub(crate) mod driver;
pub(crate) mod hinit;
pub(crate) mod kernel;
pub(crate) mod norm;
pub(crate) mod scheme;
pub(crate) mod switch;
