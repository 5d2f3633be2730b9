#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! Lumped-parameter 2-D dynamic model of a deep-groove ball bearing with Hertzian
//! contacts and raceway defects, after *A Numerical Analysis of the Bearing Vibration
//! Response under Varying Outer Race Defect Positions* (corrected; see `docs/model.md`).
//!
//! Degrees of freedom: inner-race centre `(x, y)` and the radial position `q_i` of each of
//! the `z` balls, which are carried round at the cage speed. Outer race fixed; angles
//! from +x counter-clockwise, 270° = bottom, where the radial load `W` pushes the inner
//! race. SI units throughout (m, kg, s, N, rad).
//!
//! # API at a glance
//!
//! * [`Geometry`] (validated), [`BearingModel::builder`] → [`ModelBuilder`] →
//!   [`BearingModel`]; presets [`presets::cwru_6205`], [`presets::paper_table_i`].
//! * Contacts: [`contact::ContactLaw`] (`F = K δ^n`), Hertz stiffness from geometry and
//!   [`contact::Material`] ([`ContactStiffness::Hertz`]).
//! * Defects: trait [`defect::DefectProfile`] (depth and slope), profiles
//!   [`defect::EdgeRadius`], [`defect::Rectangular`], [`defect::HalfSine`], placed with
//!   [`defect::Defect::outer`]; any number per model.
//! * Physics: [`BearingModel::derivatives`] (also `ode::System<S>` for any `ode::State`),
//!   [`BearingModel::inner_race_acceleration`], [`BearingModel::contact_forces`],
//!   [`BearingModel::energies`], [`BearingModel::generalized_forces`],
//!   [`BearingModel::residual`], [`BearingModel::static_equilibrium`].
//! * Runs: [`simulate()`] (model + integrator + duration + sample rate → [`Response`] with
//!   time and `x`/`y` acceleration of the inner race, starting at rest in equilibrium).
//!
//! ```
//! use bearing_model::{presets, simulate, SimulationSettings};
//! let model = presets::cwru_6205_builder().unwrap()
//!     .defect(presets::paper_defect(270f64.to_radians(), 7.94e-3 / 2.0).unwrap())
//!     .build().unwrap();
//! let settings = SimulationSettings::new(0.02, 48_000.0).unwrap();
//! let out = simulate(&model, &settings).unwrap();
//! assert_eq!(out.t.len(), out.ay.len());
//! assert!(out.ay.iter().all(|a| a.is_finite()));
//! ```

pub mod contact;
pub mod defect;
pub mod equilibrium;
pub mod error;
pub mod geometry;
pub mod model;
pub mod presets;
pub mod simulate;

pub use contact::{ContactLaw, Material};
pub use defect::{Defect, DefectProfile, EdgeRadius, HalfSine, Race, Rectangular};
pub use equilibrium::Equilibrium;
pub use error::ModelError;
pub use geometry::Geometry;
pub use model::{BearingModel, ContactStiffness, Energies, ModelBuilder};
pub use simulate::{simulate, simulate_with, Response, SimulationSettings};
