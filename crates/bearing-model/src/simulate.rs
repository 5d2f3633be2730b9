//! High-level runs: model + integrator + duration + sample rate → acceleration signal.
//!
//! [`simulate`] starts the model **at rest in static equilibrium** (cage angle 0, see
//! [`BearingModel::static_equilibrium`]), integrates with Dormand-Prince 5(4) at the
//! tolerances of [`SimulationSettings`] and samples the dense output on the uniform grid
//! `t_k = k / f_s`, `k = 0..=floor(T f_s)`. At each sample it returns the inner race's
//! acceleration `(ẍ, ÿ)` in m/s², computed from the forces of the sampled state (not by
//! differencing), and the shaft angle (rad, for order analysis of a varying speed); with
//! a moving housing ([`crate::Housing`]) also the sensor's reading in m/s²
//! ([`Response::sensor`]). [`simulate_with`] does the same with any [`ode::Integrator`].
//!
//! ```
//! use bearing_model::{presets, simulate_with};
//! let model = presets::paper_table_i().unwrap();
//! let rk4 = ode::Rk4::new(2e-5).unwrap();
//! let out = simulate_with(&model, &rk4, 0.01, 10_000.0, false).unwrap();
//! assert_eq!(out.t.len(), 101);
//! ```

use crate::error::ModelError;
use crate::model::BearingModel;
use bearing_kinematics::check;
use ode::{DormandPrince54, Integrator, IntegratorExt};

/// Duration, output rate and tolerances of a [`simulate`] run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    duration_s: f64,
    sample_rate_hz: f64,
    rtol: f64,
    atol_m: f64,
    velocity_atol_m_per_s: f64,
    contact_forces: bool,
}

impl SimulationSettings {
    /// `duration_s` (s) sampled at `sample_rate_hz` (Hz); defaults rtol = 1e-6, absolute
    /// tolerances 1e-12 m on positions, 1e-8 m/s on velocities and 1e-9 rad on the angles,
    /// no contact-force output. (The velocity tolerance is still tighter than the position
    /// tolerance times the loaded balls' radial mode, ≈ 3e5 rad/s; it saves ≈ 20 % of the
    /// steps against 1e-12 everywhere at equal accuracy, see `docs/numerics.md`.)
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`duration_s`, `sample_rate_hz`) unless both are finite
    /// and positive.
    pub fn new(duration_s: f64, sample_rate_hz: f64) -> Result<Self, ModelError> {
        Ok(Self {
            duration_s: check::positive("duration_s", duration_s)?,
            sample_rate_hz: check::positive("sample_rate_hz", sample_rate_hz)?,
            rtol: 1e-6,
            atol_m: 1e-12,
            velocity_atol_m_per_s: 1e-8,
            contact_forces: false,
        })
    }
    /// Relative tolerance of the Dormand-Prince run.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`rtol`) unless finite and positive.
    pub fn with_rtol(mut self, rtol: f64) -> Result<Self, ModelError> {
        self.rtol = check::positive("rtol", rtol)?;
        Ok(self)
    }
    /// Absolute tolerance of the Dormand-Prince run on the positions, m (also used for
    /// the angles, in rad, if smaller than their default 1e-9 rad).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`atol_m`) unless finite and positive.
    pub fn with_atol_m(mut self, atol_m: f64) -> Result<Self, ModelError> {
        self.atol_m = check::positive("atol_m", atol_m)?;
        Ok(self)
    }
    /// Absolute tolerance of the Dormand-Prince run on the velocities, m/s.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] (`velocity_atol_m_per_s`) unless finite and positive.
    pub fn with_velocity_atol_m_per_s(mut self, atol: f64) -> Result<Self, ModelError> {
        self.velocity_atol_m_per_s = check::positive("velocity_atol_m_per_s", atol)?;
        Ok(self)
    }
    /// Also record the normal contact forces of every ball at each sample.
    ///
    /// # Errors
    /// None; the `Result` keeps every `with_*` setter alike.
    pub fn with_contact_forces(mut self, on: bool) -> Result<Self, ModelError> {
        self.contact_forces = on;
        Ok(self)
    }
    /// Per-component absolute tolerances for `model`'s state: positions (m), velocities
    /// (m/s), angles (rad).
    pub fn atol_vec(&self, model: &BearingModel) -> Vec<f64> {
        let l = model.state_layout();
        let mut a = vec![self.atol_m; l.state_dim()];
        a[l.velocities()].fill(self.velocity_atol_m_per_s);
        a[l.angles()].fill(self.atol_m.min(1e-9));
        a
    }
    /// Duration, s.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }
    /// Output sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }
    /// Relative tolerance.
    pub fn rtol(&self) -> f64 {
        self.rtol
    }
    /// Absolute tolerance on the positions, m.
    pub fn atol_m(&self) -> f64 {
        self.atol_m
    }
    /// Absolute tolerance on the velocities, m/s.
    pub fn velocity_atol_m_per_s(&self) -> f64 {
        self.velocity_atol_m_per_s
    }
    /// Whether the per-ball contact forces are recorded.
    pub fn contact_forces(&self) -> bool {
        self.contact_forces
    }
}

/// Output of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Shaft angle `θ_s` at each sample, rad (unwrapped, 0 at `t = 0`; for order
    /// analysis).
    pub shaft_angle: Vec<f64>,
    /// Inner-race acceleration along x, m/s².
    pub ax: Vec<f64>,
    /// Inner-race acceleration along y (vertical, positive up), m/s².
    pub ay: Vec<f64>,
    /// With a moving housing: the sensor's reading at each sample, m/s² (the absolute
    /// acceleration of the chain's last body along the sensor direction,
    /// [`BearingModel::sensor_acceleration`]); `None` for a rigid housing.
    pub sensor: Option<Vec<f64>>,
    /// If requested: inner-contact normal force of each ball, sample-major
    /// (`inner_forces[k * z + i]`), N.
    pub inner_forces: Vec<f64>,
    /// If requested: outer-contact normal force of each ball, sample-major, N.
    pub outer_forces: Vec<f64>,
    /// Integrator statistics.
    pub stats: ode::Stats,
}

/// Runs `model` from static equilibrium with Dormand-Prince 5(4) (see the module docs).
///
/// # Errors
/// [`ModelError::EquilibriumNotConverged`] if the start state cannot be found,
/// [`ModelError::Integration`] (with the integrator's error as its source) if the
/// integrator rejects the tolerances or fails.
pub fn simulate(
    model: &BearingModel,
    settings: &SimulationSettings,
) -> Result<Response, ModelError> {
    let dp = DormandPrince54::new()
        .with_rtol(settings.rtol)?
        .with_atol_vec(settings.atol_vec(model))?;
    simulate_with(
        model,
        &dp,
        settings.duration_s,
        settings.sample_rate_hz,
        settings.contact_forces,
    )
}

/// Runs `model` from static equilibrium with any integrator, sampling at `sample_rate_hz`
/// (Hz) for `duration_s` (s); `contact_forces` also records the per-ball contact forces.
///
/// # Errors
/// As [`simulate`], plus [`ModelError::Parameter`] (`duration_s`, `sample_rate_hz`) for a
/// non-positive duration or sample rate.
pub fn simulate_with<I: Integrator>(
    model: &BearingModel,
    integrator: &I,
    duration_s: f64,
    sample_rate_hz: f64,
    contact_forces: bool,
) -> Result<Response, ModelError> {
    let duration = check::positive("duration_s", duration_s)?;
    let sample_rate = check::positive("sample_rate_hz", sample_rate_hz)?;
    let y0 = model.static_equilibrium()?.state;
    let n_samples = (duration * sample_rate).floor() as usize + 1;
    let z = model.n_balls();
    let mut out = Response {
        t: Vec::with_capacity(n_samples),
        shaft_angle: Vec::with_capacity(n_samples),
        ax: Vec::with_capacity(n_samples),
        ay: Vec::with_capacity(n_samples),
        sensor: model.housing().map(|_| Vec::with_capacity(n_samples)),
        inner_forces: Vec::with_capacity(if contact_forces { n_samples * z } else { 0 }),
        outer_forces: Vec::with_capacity(if contact_forces { n_samples * z } else { 0 }),
        stats: ode::Stats::default(),
    };
    let mut fi = vec![0.0; z];
    let mut fo = vec![0.0; z];
    let shaft_index = model.state_layout().shaft_angle_index();
    let mut scratch = Vec::new();
    let stats =
        integrator.sample_uniform(model, 0.0, &y0, duration, sample_rate, |t, y: &[f64]| {
            let a = model.inner_race_acceleration_unchecked(t, y);
            out.t.push(t);
            out.shaft_angle.push(y[shaft_index]);
            out.ax.push(a[0]);
            out.ay.push(a[1]);
            if let (Some(v), Some(a)) = (
                out.sensor.as_mut(),
                model.sensor_acceleration_unchecked(t, y, &mut scratch),
            ) {
                v.push(a);
            }
            if contact_forces && model.contact_forces(t, y, &mut fi, &mut fo).is_ok() {
                out.inner_forces.extend_from_slice(&fi);
                out.outer_forces.extend_from_slice(&fo);
            }
        })?;
    out.stats = stats;
    Ok(out)
}
