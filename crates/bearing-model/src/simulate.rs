//! Runs: model + integrator + duration + sample rate → acceleration signal.
//!
//! [`simulate_with`] starts the model **at rest in static equilibrium** (cage angle 0, see
//! [`BearingModel::static_equilibrium`]), integrates with the given [`ode::Integrator`]
//! and samples the dense output on the uniform grid `t_k = k / f_s`,
//! `k = 0..=floor(T f_s)`, `T` the duration (s). At each sample it returns the inner
//! race's acceleration `(ẍ, ÿ)` in m/s², computed from the forces of the sampled state
//! (not by differencing), and the shaft angle (rad, for order analysis of a varying
//! speed); with a moving housing ([`crate::Housing`]) also the sensor's reading in m/s²
//! ([`Response::sensor`]). [`simulate`] does the same with [`default_integrator`].
//!
//! This is the model's own integrate-and-sample step. The settings of a whole run
//! (settling time, oversampling and decimation, rolling elements) are
//! `bearing_simulation::RunSettings`, the one run-settings type of the workspace, whose
//! default integrator is [`default_integrator`].
//!
//! **Tolerances.** The default is Dormand-Prince 5(4) at rtol [`DEFAULT_RTOL`] = 1e-6 and
//! one absolute tolerance [`DEFAULT_ATOL`] = 1e-12 on every state component (m, m/s,
//! rad). [`velocity_tolerance_integrator`] loosens the velocities' to
//! [`VELOCITY_ATOL_M_PER_S`] = 1e-8 m/s, which saves ≈ 20 % of the steps at equal accuracy
//! (`docs/numerics.md`, where the studies use it); it is not the default, which would
//! change every record the workspace has written.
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

/// The default integrator's relative tolerance.
pub const DEFAULT_RTOL: f64 = 1e-6;
/// The default integrator's absolute tolerance, on every state component in its own unit
/// (m on positions, m/s on velocities, rad on angles).
pub const DEFAULT_ATOL: f64 = 1e-12;
/// The velocities' absolute tolerance of [`velocity_tolerance_integrator`], m/s. (Still
/// tighter than [`DEFAULT_ATOL`] times the loaded balls' radial mode, ≈ 3e5 rad/s.)
pub const VELOCITY_ATOL_M_PER_S: f64 = 1e-8;

/// The workspace's default integrator: Dormand-Prince 5(4) at rtol [`DEFAULT_RTOL`] and
/// atol [`DEFAULT_ATOL`] (module docs); that of [`simulate`] and of every run's settings.
pub fn default_integrator() -> DormandPrince54 {
    // valid constants: the fallback (the method's own defaults) is never taken
    DormandPrince54::new()
        .with_rtol(DEFAULT_RTOL)
        .and_then(|i| i.with_atol(DEFAULT_ATOL))
        .unwrap_or_default()
}

/// Per-component absolute tolerances for `model`'s state: `position_m` on the positions
/// (m), `velocity_m_per_s` on the velocities (m/s), `min(position_m, 1e-9)` on the
/// angles (rad).
pub fn component_atol(model: &BearingModel, position_m: f64, velocity_m_per_s: f64) -> Vec<f64> {
    let l = model.state_layout();
    let mut a = vec![position_m; l.state_dim()];
    a[l.velocities()].fill(velocity_m_per_s);
    a[l.angles()].fill(position_m.min(1e-9));
    a
}

/// Dormand-Prince 5(4) at rtol `rtol` with [`component_atol`]`(model, `[`DEFAULT_ATOL`]`,
/// `[`VELOCITY_ATOL_M_PER_S`]`)`: the per-component tolerances of the numerical studies
/// (module docs).
///
/// # Errors
/// [`ModelError::Integration`] (`rtol`) unless `rtol` is finite and non-negative.
pub fn velocity_tolerance_integrator(
    model: &BearingModel,
    rtol: f64,
) -> Result<DormandPrince54, ModelError> {
    Ok(DormandPrince54::new()
        .with_rtol(rtol)?
        .with_atol_vec(component_atol(model, DEFAULT_ATOL, VELOCITY_ATOL_M_PER_S))?)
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

/// Runs `model` from static equilibrium with [`default_integrator`] for `duration_s` (s),
/// sampled at `sample_rate_hz` (Hz) (module docs).
///
/// # Errors
/// As [`simulate_with`].
pub fn simulate(
    model: &BearingModel,
    duration_s: f64,
    sample_rate_hz: f64,
) -> Result<Response, ModelError> {
    simulate_with(
        model,
        &default_integrator(),
        duration_s,
        sample_rate_hz,
        false,
    )
}

/// Runs `model` from static equilibrium with any integrator, sampling at `sample_rate_hz`
/// (Hz) for `duration_s` (s); `contact_forces` also records the per-ball contact forces.
///
/// # Errors
/// [`ModelError::Parameter`] (`duration_s`, `sample_rate_hz`) unless both are finite and
/// positive, [`ModelError::EquilibriumNotConverged`] if the start state cannot be found,
/// [`ModelError::Integration`] (with the integrator's error as its source) if the
/// integrator fails.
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::presets;

    #[test]
    fn component_tolerances_follow_the_state_layout() {
        let m = presets::paper_table_i().unwrap();
        let l = m.state_layout();
        let a = component_atol(&m, 1e-12, 1e-8);
        assert_eq!(a.len(), l.state_dim());
        assert!(a[l.velocities()].iter().all(|&v| v == 1e-8));
        assert!(a[l.angles()].iter().all(|&v| v == 1e-12));
        assert!(component_atol(&m, 1e-6, 1e-8)[l.angles()]
            .iter()
            .all(|&v| v == 1e-9));
        let positions = a.iter().filter(|&&v| v == 1e-12).count();
        assert_eq!(positions, l.state_dim() - l.velocities().len());
    }

    #[test]
    fn the_integrators_hold_the_stated_tolerances() {
        use ode::Tolerance;
        let m = presets::paper_table_i().unwrap();
        let d = default_integrator();
        assert_eq!(d.settings().rtol, Tolerance::Scalar(1e-6));
        assert_eq!(d.settings().atol, Tolerance::Scalar(1e-12));
        let v = velocity_tolerance_integrator(&m, 1e-7).unwrap();
        assert_eq!(v.settings().rtol, Tolerance::Scalar(1e-7));
        assert_eq!(
            v.settings().atol,
            Tolerance::PerComponent(component_atol(&m, 1e-12, 1e-8))
        );
        assert!(velocity_tolerance_integrator(&m, f64::NAN).is_err());
    }
}
