//! High-level runs: model + integrator + duration + sample rate → acceleration signal.
//!
//! [`simulate`] starts the model **at rest in static equilibrium** (cage angle 0, see
//! [`BearingModel::static_equilibrium`]), integrates with Dormand-Prince 5(4) at the
//! tolerances of [`SimulationSettings`] and samples the dense output on the uniform grid
//! `t_k = k / f_s`, `k = 0..=floor(T f_s)`. At each sample it returns the inner race's
//! acceleration `(ẍ, ÿ)` in m/s², computed from the forces of the sampled state (not by
//! differencing). [`simulate_with`] does the same with any [`ode::Integrator`].
//!
//! ```
//! use bearing_model::{presets, simulate_with};
//! let model = presets::paper_table_i().unwrap();
//! let rk4 = ode::Rk4::new(2e-5).unwrap();
//! let out = simulate_with(&model, &rk4, 0.01, 10_000.0, false).unwrap();
//! assert_eq!(out.t.len(), 101);
//! ```

use crate::error::{check_positive, ModelError};
use crate::model::BearingModel;
use ode::{DormandPrince54, Integrator, IntegratorExt};

/// Duration, output rate and tolerances of a [`simulate`] run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationSettings {
    duration: f64,
    sample_rate: f64,
    rtol: f64,
    atol: f64,
    atol_velocity: f64,
    contact_forces: bool,
}

impl SimulationSettings {
    /// `duration` (s) sampled at `sample_rate` (Hz); defaults rtol = 1e-6, absolute
    /// tolerances 1e-12 m on positions, 1e-8 m/s on velocities and 1e-9 rad on the angles,
    /// no contact-force output. (The velocity tolerance is still tighter than the position
    /// tolerance times the loaded balls' radial mode, ≈ 3e5 rad/s; it saves ≈ 20 % of the
    /// steps against 1e-12 everywhere at equal accuracy, see `docs/numerics.md`.)
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] unless both are finite and positive.
    pub fn new(duration: f64, sample_rate: f64) -> Result<Self, ModelError> {
        Ok(Self {
            duration: check_positive("duration", duration)?,
            sample_rate: check_positive("sample_rate", sample_rate)?,
            rtol: 1e-6,
            atol: 1e-12,
            atol_velocity: 1e-8,
            contact_forces: false,
        })
    }
    /// Relative tolerance of the Dormand-Prince run.
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] unless finite and positive.
    pub fn with_rtol(mut self, rtol: f64) -> Result<Self, ModelError> {
        self.rtol = check_positive("rtol", rtol)?;
        Ok(self)
    }
    /// Absolute tolerance of the Dormand-Prince run on the positions, m (also used for
    /// the angles if smaller than their default 1e-9 rad).
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] unless finite and positive.
    pub fn with_atol(mut self, atol: f64) -> Result<Self, ModelError> {
        self.atol = check_positive("atol", atol)?;
        Ok(self)
    }
    /// Absolute tolerance of the Dormand-Prince run on the velocities, m/s.
    ///
    /// # Errors
    /// [`ModelError::InvalidParameter`] unless finite and positive.
    pub fn with_velocity_atol(mut self, atol: f64) -> Result<Self, ModelError> {
        self.atol_velocity = check_positive("atol_velocity", atol)?;
        Ok(self)
    }
    /// Per-component absolute tolerances for `model`'s state: positions, velocities,
    /// angles.
    pub fn atol_vec(&self, model: &BearingModel) -> Vec<f64> {
        let n = model.n_dof();
        let mut a = vec![self.atol; model.state_dim()];
        for v in &mut a[n..2 * n] {
            *v = self.atol_velocity;
        }
        a[2 * n] = self.atol.min(1e-9);
        a[2 * n + 1] = self.atol.min(1e-9);
        a
    }
    /// Also record the normal contact forces of every ball at each sample.
    pub fn with_contact_forces(mut self, on: bool) -> Self {
        self.contact_forces = on;
        self
    }
    /// Duration, s.
    pub fn duration(&self) -> f64 {
        self.duration
    }
    /// Output sample rate, Hz.
    pub fn sample_rate(&self) -> f64 {
        self.sample_rate
    }
}

/// Output of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Sample times, s.
    pub t: Vec<f64>,
    /// Inner-race acceleration along x, m/s².
    pub ax: Vec<f64>,
    /// Inner-race acceleration along y (vertical, positive up), m/s².
    pub ay: Vec<f64>,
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
/// [`ModelError::Integration`] if the integrator fails, [`ModelError::InvalidParameter`]
/// for invalid tolerances.
pub fn simulate(
    model: &BearingModel,
    settings: &SimulationSettings,
) -> Result<Response, ModelError> {
    let dp = DormandPrince54::new()
        .with_rtol(settings.rtol)
        .and_then(|d| d.with_atol_vec(settings.atol_vec(model)))
        .map_err(|e| ModelError::Integration(e.to_string()))?;
    simulate_with(
        model,
        &dp,
        settings.duration,
        settings.sample_rate,
        settings.contact_forces,
    )
}

/// Runs `model` from static equilibrium with any integrator, sampling at `sample_rate`
/// (Hz) for `duration` (s); `contact_forces` also records the per-ball contact forces.
///
/// # Errors
/// As [`simulate`], plus [`ModelError::InvalidParameter`] for a non-positive duration or
/// sample rate.
pub fn simulate_with<I: Integrator>(
    model: &BearingModel,
    integrator: &I,
    duration: f64,
    sample_rate: f64,
    contact_forces: bool,
) -> Result<Response, ModelError> {
    check_positive("duration", duration)?;
    check_positive("sample_rate", sample_rate)?;
    let y0 = model.static_equilibrium()?.state;
    let n_samples = (duration * sample_rate).floor() as usize + 1;
    let z = model.n_balls();
    let mut out = Response {
        t: Vec::with_capacity(n_samples),
        ax: Vec::with_capacity(n_samples),
        ay: Vec::with_capacity(n_samples),
        inner_forces: Vec::with_capacity(if contact_forces { n_samples * z } else { 0 }),
        outer_forces: Vec::with_capacity(if contact_forces { n_samples * z } else { 0 }),
        stats: ode::Stats::default(),
    };
    let mut fi = vec![0.0; z];
    let mut fo = vec![0.0; z];
    let stats = integrator
        .sample_uniform(model, 0.0, &y0, duration, sample_rate, |t, y: &[f64]| {
            let a = model.inner_race_acceleration_unchecked(y);
            out.t.push(t);
            out.ax.push(a[0]);
            out.ay.push(a[1]);
            if contact_forces && model.contact_forces(y, &mut fi, &mut fo).is_ok() {
                out.inner_forces.extend_from_slice(&fi);
                out.outer_forces.extend_from_slice(&fo);
            }
        })
        .map_err(|e| ModelError::Integration(e.to_string()))?;
    out.stats = stats;
    Ok(out)
}
