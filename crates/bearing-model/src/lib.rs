#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! Lumped-parameter 2-D dynamic model of a deep-groove ball bearing with Hertzian
//! contacts and raceway defects, after *A Numerical Analysis of the Bearing Vibration
//! Response under Varying Outer Race Defect Positions* (corrected; see `docs/model.md`).
//!
//! Degrees of freedom: inner-race centre `(x, y)` and the radial position `q_i` of each of
//! the `z` balls, which are carried round at the cage speed; optionally a moving housing
//! and its resonances ([`housing`]). Outer race fixed by default; angles
//! from +x counter-clockwise, 270° = bottom, where the radial load `W` pushes the inner
//! race. SI units throughout (m, kg, s, N, rad; speeds in rad/s — users give rpm, the
//! caller converts once with [`bearing_kinematics::units`]).
//!
//! # API at a glance
//!
//! * [`Geometry`] (from [`bearing_kinematics`], re-exported), [`BearingModel::builder`] →
//!   [`ModelBuilder`] (validated `with_*` setters) → [`BearingModel`]; presets
//!   [`presets::cwru_6205`], [`presets::paper_table_i`], [`presets::paper_defect`].
//! * Contacts: [`ContactLaw`] (`F = K δ^n`), Hertz stiffness from geometry and
//!   [`Material`] ([`ContactStiffness::Hertz`]).
//! * Defects: trait [`DefectProfile`] (the drop of the ball centre; implement it for your
//!   own shapes), profiles [`EdgeRadius`], [`Rectangular`], [`HalfSine`], placed on a
//!   [`Race`] (outer, inner, a ball) with [`Defect::outer`] / [`Defect::inner`] /
//!   [`Defect::ball`] / [`Defect::new`]; any number per model, in any mix of races.
//! * Speed: trait [`SpeedProfile`] with [`ConstantSpeed`], [`LinearRamp`],
//!   [`SinusoidalSpeed`], [`PiecewiseLinearSpeed`] ([`ModelBuilder::with_speed_profile`]);
//!   seeded smooth slip of the cage, [`Slip`] ([`ModelBuilder::with_slip`]).
//! * Housing: [`Housing`] (mass, support stiffness and damping of the housing the outer
//!   race sits in, [`ModelBuilder::with_housing`]) with a chain of [`Resonance`]s and the
//!   sensor on its last body ([`BearingModel::sensor_acceleration`], [`Response::sensor`]);
//!   rigid by default.
//! * Rolling elements: [`RollingElements`] ([`ModelBuilder::with_rolling_elements`]):
//!   inertial balls with a radial degree of freedom each (default) or quasi-static
//!   (massless) balls, each a nonlinear spring between the races ([`quasi_static`]).
//! * State: [`StateLayout`] (which index holds what).
//! * Physics: [`BearingModel::derivatives`] (also `ode::System<S>` for any `ode::State`),
//!   [`BearingModel::inner_race_acceleration`], [`BearingModel::contact_forces`],
//!   [`BearingModel::energies`], [`BearingModel::generalized_forces`],
//!   [`BearingModel::residual`], [`BearingModel::static_equilibrium`].
//! * Runs: [`simulate_with`] (model + any `ode` integrator + duration + sample rate →
//!   [`Response`] with time, shaft angle and `x`/`y` acceleration of the inner race,
//!   starting at rest in equilibrium) and [`simulate()`] (the same with
//!   [`default_integrator`], the workspace's one default).
//! * Errors: [`ModelError`], keeping a [`ParameterError`] or an [`ode::OdeError`] as its
//!   source.
//!
//! # Modules
//!
//! [`model`] (the model and its accessors) with, below it and re-exported here, the
//! modules that read its private fields: [`builder`] (validation, derived constants),
//! [`kernel`] (the right-hand side), [`energies`] (energies, generalised forces, residual,
//! contact outputs), [`equilibrium`], [`outputs`] (switching functions, the ring's and the
//! sensor's acceleration), [`quasi_static`] (massless balls); [`state`] (state layout), [`housing`] (the housing, its resonances, the sensor), [`defect`] (profiles, races, placed defects), `drops` (the balls on
//! the defects and their drops), [`speed`] (speed profiles, the drive), [`slip`], [`axis_wander`] (the balls' wandering spin axis), [`seed`] (SplitMix64 streams),
//! [`contact`] (laws, Hertz stiffness, the contact ellipse), [`contact_patch`] (a pit seen through the finite contact), [`presets`], [`simulate`](mod@simulate),
//! [`error`].
//!
//! ```
//! use bearing_model::{presets, simulate};
//! let model = presets::cwru_6205_builder()?
//!     .with_defect(presets::paper_defect(270f64.to_radians())?)?
//!     .build()?;
//! let out = simulate(&model, 0.02, 48_000.0)?;
//! assert_eq!(out.t.len(), out.ay.len());
//! assert!(out.ay.iter().all(|a| a.is_finite()));
//! # Ok::<(), bearing_model::ModelError>(())
//! ```

pub mod axis_wander;
pub mod contact;
pub mod contact_patch;
pub mod defect;
mod drops;
pub mod error;
pub mod fault;
pub mod housing;
pub mod model;
pub mod presets;
pub mod rotor;
pub mod seed;
pub mod simulate;
pub mod slip;
pub mod speed;
pub mod state;
pub mod surface;

#[doc(inline)]
pub use model::{builder, energies, equilibrium, kernel, outputs, quasi_static};

pub use axis_wander::BallAxisWander;
pub use bearing_kinematics::{Geometry, ParameterError};
pub use builder::{ContactStiffness, ModelBuilder};
pub use contact::{ContactLaw, Material};
pub use contact_patch::ContactPatch;
pub use defect::{Defect, DefectProfile, EdgeRadius, HalfSine, Race, Rectangular};
pub use energies::Energies;
pub use equilibrium::Equilibrium;
pub use error::ModelError;
pub use fault::{Fault, Profile, Shape};
pub use housing::{Housing, Resonance};
pub use model::BearingModel;
pub use quasi_static::RollingElements;
pub use rotor::Rotor;
pub use simulate::{
    component_atol, default_integrator, simulate, simulate_with, velocity_tolerance_integrator,
    Response, DEFAULT_ATOL, DEFAULT_RTOL, VELOCITY_ATOL_M_PER_S,
};
pub use slip::Slip;
pub use speed::{ConstantSpeed, LinearRamp, PiecewiseLinearSpeed, SinusoidalSpeed, SpeedProfile};
pub use state::StateLayout;
pub use surface::{Roughness, Surfaces, Waviness};
