//! One run's settings, the one type that every layer running a simulation holds (the
//! [`crate::Scenario`], the rig presets, the paper study, the dataset engine):
//!
//! * **duration** `T` (s): the simulated time, from `t = 0` (the model at rest in its
//!   static equilibrium) to `T`, the settling time included;
//! * **settling time** `T_s` (s, `0 ≤ T_s`): the start-up transient at the start of the
//!   run, discarded before a record is analysed or written; what is kept is
//!   `t ∈ [T_s, T]`, [`RunSettings::record_s`] `= T − T_s` seconds from sample
//!   [`RunSettings::first_sample`] `= round(T_s f_s)`;
//! * **output sample rate** `f_s` (Hz) and the **oversampling** factor `q` (the model is
//!   sampled at `q f_s` and decimated to `f_s`; [`Oversampling::Auto`] is the smallest
//!   `q` with `q f_s ≥` [`AUTO_INTERNAL_RATE_HZ`]; see [`crate::scenario`]);
//! * the **integrator** (any [`ode::Integrator`]: method and tolerances; default
//!   [`bearing_model::default_integrator`], Dormand-Prince 5(4) at rtol 1e-6, atol 1e-12);
//! * how the **rolling elements** are modelled ([`RollingElements`]).
//!
//! `duration_s` means `T` everywhere: in [`crate::Scenario`], the rig presets, the paper
//! study, `simulate --duration` and Python's `simulate(duration_s=…)`; a dataset spec
//! gives the kept length, `record_s`.
//!
//! ```
//! use bearing_simulation::RunSettings;
//! let run = RunSettings::new().with_duration_s(1.1)?.with_sample_rate_hz(12_000.0)?;
//! assert_eq!((run.first_sample(), run.oversampling_factor()), (1200, 14));
//! assert!((run.record_s() - 1.0).abs() < 1e-12);
//! # Ok::<(), bearing_simulation::Error>(())
//! ```

use bearing_kinematics::check;
use bearing_kinematics::ParameterError;
use bearing_model::RollingElements;
use ode::{DormandPrince54, Integrator};

use crate::Error;

/// Lowest internal sample rate (Hz) of the automatic oversampling factor: the default
/// factor is the smallest integer `q` with `q · fs ≥ 160 kHz` (module docs of
/// [`crate::scenario`]).
pub const AUTO_INTERNAL_RATE_HZ: f64 = 160_000.0;

/// How finely the dense output is sampled before the anti-alias decimation to the output
/// rate (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Oversampling {
    /// The smallest integer `q` with `q · fs ≥` [`AUTO_INTERNAL_RATE_HZ`] (the default).
    Auto,
    /// A given factor `q ≥ 1`; `1` is point sampling at the output rate, which aliases.
    Factor(usize),
}

/// Duration, settling time, output rate, oversampling, integrator and rolling elements of
/// a run (module docs), built with validated `with_*` setters.
#[derive(Debug, Clone)]
pub struct RunSettings<I = DormandPrince54> {
    duration_s: f64,
    settle_s: f64,
    sample_rate_hz: f64,
    oversampling: Oversampling,
    integrator: I,
    rolling_elements: RollingElements,
}

impl RunSettings {
    /// 1.1 s at 20 kHz of which the first 0.1 s settles (a 1 s record), automatic
    /// oversampling, Dormand-Prince 5(4) at rtol 1e-6 / atol 1e-12, inertial rolling
    /// elements.
    pub fn new() -> Self {
        Self {
            duration_s: 1.1,
            settle_s: 0.1,
            sample_rate_hz: 20_000.0,
            oversampling: Oversampling::Auto,
            integrator: bearing_model::default_integrator(),
            rolling_elements: RollingElements::Inertial,
        }
    }
}

impl Default for RunSettings {
    fn default() -> Self {
        Self::new()
    }
}

impl<I: Integrator> RunSettings<I> {
    /// Sets the simulated duration `T` (s, > 0; the settling time included).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`duration_s`) unless finite and positive.
    pub fn with_duration_s(mut self, duration_s: f64) -> Result<Self, Error> {
        self.duration_s = check::positive("duration_s", duration_s)?;
        Ok(self)
    }

    /// Sets the settling time `T_s` discarded at the start (s, ≥ 0).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`settle_s`) if negative or not finite.
    pub fn with_settle_s(mut self, settle_s: f64) -> Result<Self, Error> {
        self.settle_s = check::non_negative("settle_s", settle_s)?;
        Ok(self)
    }

    /// Sets the output sample rate (Hz, > 0).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`sample_rate_hz`) unless finite and positive.
    pub fn with_sample_rate_hz(mut self, sample_rate_hz: f64) -> Result<Self, Error> {
        self.sample_rate_hz = check::positive("sample_rate_hz", sample_rate_hz)?;
        Ok(self)
    }

    /// Sets the oversampling factor `q ≥ 1` (`1` is point sampling, which aliases).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`oversampling`) for `factor = 0`.
    pub fn with_oversampling(mut self, factor: usize) -> Result<Self, Error> {
        if factor == 0 {
            return Err(ParameterError::new(
                "oversampling",
                0.0,
                "must be an integer >= 1 (1 = point sampling)",
            )
            .into());
        }
        self.oversampling = Oversampling::Factor(factor);
        Ok(self)
    }

    /// Uses the automatic oversampling factor (the default).
    pub fn with_auto_oversampling(mut self) -> Self {
        self.oversampling = Oversampling::Auto;
        self
    }

    /// Sets the integrator: any [`ode::Integrator`], e.g. `ode::Rk4::new(1e-6)?`.
    pub fn with_integrator<J: Integrator>(self, integrator: J) -> RunSettings<J> {
        RunSettings {
            duration_s: self.duration_s,
            settle_s: self.settle_s,
            sample_rate_hz: self.sample_rate_hz,
            oversampling: self.oversampling,
            integrator,
            rolling_elements: self.rolling_elements,
        }
    }

    /// Sets how the balls are modelled.
    pub fn with_rolling_elements(mut self, rolling: RollingElements) -> Self {
        self.rolling_elements = rolling;
        self
    }

    /// The simulated duration `T`, s (the settling time included).
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }
    /// The settling time `T_s`, s.
    pub fn settle_s(&self) -> f64 {
        self.settle_s
    }
    /// The output sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }
    /// The oversampling setting.
    pub fn oversampling(&self) -> Oversampling {
        self.oversampling
    }
    /// The integrator.
    pub fn integrator(&self) -> &I {
        &self.integrator
    }
    /// How the balls are modelled.
    pub fn rolling_elements(&self) -> RollingElements {
        self.rolling_elements
    }

    /// The kept length after settling, `T − T_s`, s.
    pub fn record_s(&self) -> f64 {
        self.duration_s - self.settle_s
    }

    /// Index of the first sample after settling, `round(T_s f_s)`.
    pub fn first_sample(&self) -> usize {
        (self.settle_s * self.sample_rate_hz).round() as usize
    }

    /// The oversampling factor used: the given one, or the smallest `q` with
    /// `q · fs ≥` [`AUTO_INTERNAL_RATE_HZ`].
    pub fn oversampling_factor(&self) -> usize {
        match self.oversampling {
            Oversampling::Factor(q) => q,
            Oversampling::Auto => {
                ((AUTO_INTERNAL_RATE_HZ / self.sample_rate_hz).ceil() as usize).max(1)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_settings_name_their_parameter() {
        let name = |e: Error| match e {
            Error::Parameter(p) => p.name,
            other => panic!("{other}"),
        };
        let run = RunSettings::new();
        assert_eq!(
            name(run.clone().with_duration_s(0.0).unwrap_err()),
            "duration_s"
        );
        assert_eq!(
            name(run.clone().with_settle_s(-1.0).unwrap_err()),
            "settle_s"
        );
        assert_eq!(
            name(run.clone().with_sample_rate_hz(f64::NAN).unwrap_err()),
            "sample_rate_hz"
        );
        assert_eq!(name(run.with_oversampling(0).unwrap_err()), "oversampling");
    }

    #[test]
    fn the_default_integrator_has_the_stated_tolerances() {
        let want = DormandPrince54::new()
            .with_rtol(1e-6)
            .unwrap()
            .with_atol(1e-12)
            .unwrap();
        assert_eq!(RunSettings::new().integrator(), &want);
    }

    #[test]
    fn the_automatic_factor_reaches_160_khz() {
        // 12 kHz → 14 (168 kHz), 20 kHz → 8, 48 kHz → 4, 200 kHz → 1
        for (fs, q) in [(12_000.0, 14), (20_000.0, 8), (48_000.0, 4), (200_000.0, 1)] {
            let run = RunSettings::new().with_sample_rate_hz(fs).unwrap();
            assert_eq!(run.oversampling_factor(), q, "{fs}");
        }
    }
}
