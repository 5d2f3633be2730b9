//! The high-level path: bearing + operating point + defects + run settings → simulated
//! signal → envelope analysis, in a few lines.
//!
//! A [`Scenario`] holds the values at the user's edge (so that a sweep can vary one of
//! them), each set by a validated `with_*` setter: the bearing ([`Bearing`] preset or a
//! custom [`bearing_model::ModelBuilder`]), shaft speed in rpm (constant, or a speed
//! profile: a ramp, a sinusoidal fluctuation, tacho samples, any
//! [`bearing_model::SpeedProfile`]), radial load in N (acting towards 270°, i.e.
//! downwards), the defects (any [`Race`] — outer, inner, a ball — and any
//! [`DefectProfile`], the user's own included, at a position in degrees in the paper's
//! convention: 0° = +x, 90° top, 180°, 270° bottom = centre of the load zone; its meaning
//! per race on [`bearing_model::Defect::new`]), the cage slip in percent with its seed,
//! the duration and output sample rate, the integrator (any [`ode::Integrator`]: a named
//! method, or [`ode::AdaptiveRk`]/[`ode::FixedRk`] with the user's own tableau) and the
//! [`EnvelopeAnalysis`] settings. Degrees, rpm and percent are converted to radians,
//! rad/s and fractions once, when the model is built.
//!
//! [`Scenario::simulate`] builds the model once, starts it at rest in static equilibrium and
//! integrates ([`bearing_model::simulate_with`]), returning the time, the inner race's
//! acceleration `(ẍ, ÿ)` in m/s² and the shaft angle in rad (for order analysis). [`Scenario::run`] also analyses the vertical
//! acceleration `ÿ` (the paper's Fig. 4 and 5 are vertical responses) after discarding
//! the first [`Scenario::settle_s`] seconds (start-up transient from the static state).
//!
//! ## Sampling: band-limited, as an accelerometer and DAQ record it
//!
//! The acceleration of a bearing with Hertz contacts has most of its power far above
//! typical output rates (`cwru_6205`: ball contact modes near 45 kHz, about 60 % of the
//! power above 10 kHz). Reading the integrator's dense output only at the output rate
//! `fs` would fold that content into `[0, fs/2]` (aliasing), where envelope analysis
//! demodulates it into spurious lines at `(fs mod BPFO)` and `k·BPFO ± n·(fs mod BPFO)`
//! and inflates peak and kurtosis. So, like a real acquisition chain, the scenario
//! samples the dense output at the *internal* rate `q·fs` and reduces it to `fs` with
//! [`diagnostics::resample::decimate`] (zero-phase order-16 Butterworth at 0.8 × fs/2,
//! then every q-th sample; flat to 0.35·fs, −6 dB at 0.4·fs, −62 dB at fs/2). The
//! oversampling factor `q` ([`Scenario::with_oversampling`]) is by default the smallest
//! integer with `q·fs ≥` [`AUTO_INTERNAL_RATE_HZ`] = 160 kHz (12 kHz → 14, 20 kHz → 8,
//! 48 kHz → 4). `q = 1` is plain point sampling of the dense output, **which aliases**;
//! it is kept for comparison and for models without high-frequency content. The output
//! time grid is `t_k = k / fs ≤ duration` either way; with oversampling the integration
//! runs 160 output periods past the duration so that the zero-phase filter's end effect
//! falls on discarded samples.
//!
//! ```
//! use bearing_simulation::{Bearing, Scenario};
//! use diagnostics::frequencies::Line;
//! # fn main() -> Result<(), bearing_simulation::Error> {
//! let result = Scenario::new(Bearing::Cwru6205)?
//!     .with_shaft_rpm(1797.0)?
//!     .with_load_n(1000.0)?
//!     .with_paper_defect_deg(270.0)?
//!     .with_duration_s(0.12)?
//!     .with_sample_rate_hz(20_000.0)?
//!     .run()?;
//! let bpfo = result.analysis.line(Line::Bpfo).unwrap();
//! println!("BPFO {:.2} Hz (expected {:.2} Hz), amplitude {:.3e} m/s²",
//!          bpfo.detected_hz, bpfo.expected_hz, bpfo.amplitude);
//! assert!(result.signal.ay.iter().all(|a| a.is_finite()));
//! # Ok(())
//! # }
//! ```

use std::sync::Arc;

use bearing_kinematics::{check, units, ParameterError};
use bearing_model::{
    BallAxisWander, BearingModel, Defect, DefectProfile, Fault, Housing, LinearRamp, ModelBuilder,
    PiecewiseLinearSpeed, Race, Resonance, RollingElements, Rotor, Roughness, SinusoidalSpeed,
    Slip, SpeedProfile, Surfaces,
};
use diagnostics::frequencies::FaultFrequencies;
use ode::{DormandPrince54, Integrator};

use crate::analysis::{EnvelopeAnalysis, EnvelopeResult};
use crate::Error;

use crate::run::RunSettings;
pub use crate::run::{Oversampling, AUTO_INTERNAL_RATE_HZ};

/// Output periods integrated beyond the requested duration when oversampling, then
/// discarded: the decimation filter's end transient (its slowest pole pair decays by
/// e^-1 in 4.1–5.4 output periods) has died out by e^-30 at the last kept sample.
const END_MARGIN_SAMPLES: usize = 160;

/// The bearing: a named preset of `bearing_model::presets` or a custom model builder.
#[derive(Debug, Clone)]
pub enum Bearing {
    /// The source paper's Table I (corrected; see `docs/model.md`).
    PaperTableI,
    /// The CWRU drive-end SKF 6205-2RS with Hertz contacts.
    Cwru6205,
    /// The CWRU fan-end SKF 6203-2RS with Hertz contacts
    /// (`bearing_model::presets::cwru_6203`).
    Cwru6203,
    /// Any model: geometry, masses, stiffnesses, damping. Its speed, load and defects are
    /// overridden by the scenario's.
    Custom(Box<ModelBuilder>),
}

impl Bearing {
    /// Preset by name: `paper_table_i`, `cwru_6205` or `cwru_6203` (also accepts `-` for
    /// `_`).
    ///
    /// # Errors
    /// [`Error::UnknownPreset`] for an unknown name.
    pub fn from_name(name: &str) -> Result<Self, Error> {
        match name.replace('-', "_").to_ascii_lowercase().as_str() {
            "paper_table_i" | "paper" => Ok(Bearing::PaperTableI),
            "cwru_6205" => Ok(Bearing::Cwru6205),
            "cwru_6203" => Ok(Bearing::Cwru6203),
            _ => Err(Error::UnknownPreset {
                name: name.to_owned(),
            }),
        }
    }

    /// Name used in tables and JSON (`paper_table_i`, `cwru_6205`, `cwru_6203`, `custom`).
    pub fn name(&self) -> &'static str {
        match self {
            Bearing::PaperTableI => "paper_table_i",
            Bearing::Cwru6205 => "cwru_6205",
            Bearing::Cwru6203 => "cwru_6203",
            Bearing::Custom(_) => "custom",
        }
    }

    /// The model builder of this bearing (healthy, at the preset's speed and load).
    ///
    /// # Errors
    /// [`Error::Model`] if the preset cannot be built.
    pub fn builder(&self) -> Result<ModelBuilder, Error> {
        Ok(match self {
            Bearing::PaperTableI => bearing_model::presets::paper_table_i_builder()?,
            Bearing::Cwru6205 => bearing_model::presets::cwru_6205_builder()?,
            Bearing::Cwru6203 => bearing_model::presets::cwru_6203_builder()?,
            Bearing::Custom(b) => (**b).clone(),
        })
    }
}

/// A defect as the scenario holds it: the race, the position in degrees (the user's
/// unit, converted to radians once when the model is built) and the profile, which may be
/// any [`DefectProfile`], the user's own included.
#[derive(Debug, Clone)]
pub struct DefectPlacement {
    race: Race,
    position_deg: f64,
    profile: Arc<dyn DefectProfile>,
}

impl DefectPlacement {
    /// The race.
    pub fn race(&self) -> Race {
        self.race
    }
    /// Position in degrees (0° = +x, 90° top, 270° bottom = load zone).
    pub fn position_deg(&self) -> f64 {
        self.position_deg
    }
    /// The profile.
    pub fn profile(&self) -> &dyn DefectProfile {
        &*self.profile
    }

    fn to_defect(&self) -> Result<Defect, Error> {
        Ok(Defect::new(
            self.race,
            self.position_deg.to_radians(),
            Arc::clone(&self.profile),
        )?)
    }
}

/// Largest accepted slip, percent (literature: 1–2 %).
const MAX_SLIP_PERCENT: f64 = 10.0;

/// `rms_um` if it is a valid rms roughness of the rolling surfaces, µm: finite and in
/// `[0, 10]`.
///
/// # Errors
/// [`ParameterError`] (`roughness_um`) otherwise.
pub fn check_roughness_um(rms_um: f64) -> Result<f64, ParameterError> {
    check::in_range(
        "roughness_um",
        rms_um,
        0.0..=MAX_ROUGHNESS_UM,
        "an rms roughness in [0, 10] µm",
    )
}

/// `clearance_um` if `bearing`'s geometry takes it as its diametral clearance (µm:
/// finite, above the preload limit `−0.001 D`).
///
/// # Errors
/// [`Error::Parameter`] (`diametral_clearance_um`, the value in µm) otherwise.
pub fn check_clearance_um(bearing: &Bearing, clearance_um: f64) -> Result<f64, Error> {
    let named = |expected| {
        Error::Parameter(ParameterError::new(
            "diametral_clearance_um",
            clearance_um,
            expected,
        ))
    };
    if !clearance_um.is_finite() {
        return Err(named("must be finite"));
    }
    match bearing
        .builder()?
        .with_diametral_clearance_m(clearance_um / 1e6)
    {
        Ok(_) => Ok(clearance_um),
        Err(bearing_model::ModelError::Parameter(p)) => Err(named(p.expected)),
        Err(e) => Err(e.into()),
    }
}

/// The largest accepted rms roughness, µm.
pub const MAX_ROUGHNESS_UM: f64 = 10.0;

/// The rotor's forces of a run in the units users give them ([`bearing_model::rotor`]),
/// the spec's, the CLI's and Python's fields of one name each. The default is no forces
/// (and 60 Hz mains).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RotorForces {
    /// The unbalance, g·mm (ISO 21940-11).
    pub unbalance_g_mm: f64,
    /// The misalignment's 2× force, N.
    pub misalignment_n: f64,
    /// The misalignment's 4× force, N.
    pub misalignment_4x_n: f64,
    /// The magnetic pull's amplitude at twice the mains frequency, N.
    pub mains_pull_n: f64,
    /// The mains frequency, Hz.
    pub mains_hz: f64,
}

impl Default for RotorForces {
    fn default() -> Self {
        Self::DEFAULT
    }
}

impl RotorForces {
    /// No forces, 60 Hz mains.
    pub const DEFAULT: Self = Self {
        unbalance_g_mm: 0.0,
        misalignment_n: 0.0,
        misalignment_4x_n: 0.0,
        mains_pull_n: 0.0,
        mains_hz: 60.0,
    };

    /// The field names, in the order of [`RotorForces::values`].
    pub const NAMES: [&'static str; 5] = [
        "unbalance_g_mm",
        "misalignment_n",
        "misalignment_4x_n",
        "mains_pull_n",
        "mains_hz",
    ];

    /// The closed range of each field, in [`RotorForces::NAMES`] order (the mains
    /// frequency's lower end stands for "above 0").
    const LIMITS: [(f64, f64); 5] = [
        (0.0, 1e5),
        (0.0, 1e4),
        (0.0, 1e4),
        (0.0, 1e4),
        (f64::MIN_POSITIVE, 1e3),
    ];

    /// The rule each field obeys, in [`RotorForces::NAMES`] order.
    pub const RULES: [&'static str; 5] = [
        "an unbalance in [0, 100 000] g·mm",
        "a force in [0, 10 000] N",
        "a force in [0, 10 000] N",
        "a force in [0, 10 000] N",
        "a mains frequency in (0, 1000] Hz",
    ];

    /// The values, in the order of [`RotorForces::NAMES`].
    pub fn values(&self) -> [f64; 5] {
        [
            self.unbalance_g_mm,
            self.misalignment_n,
            self.misalignment_4x_n,
            self.mains_pull_n,
            self.mains_hz,
        ]
    }

    /// The forces of `values`, in [`RotorForces::NAMES`] order.
    pub fn from_values(values: [f64; 5]) -> Self {
        let [unbalance_g_mm, misalignment_n, misalignment_4x_n, mains_pull_n, mains_hz] = values;
        Self {
            unbalance_g_mm,
            misalignment_n,
            misalignment_4x_n,
            mains_pull_n,
            mains_hz,
        }
    }

    /// `value` if it obeys the rule of field `index` ([`RotorForces::RULES`]).
    ///
    /// # Errors
    /// [`ParameterError`] naming the field otherwise (and for an index ≥ 5).
    pub fn check_field(index: usize, value: f64) -> Result<f64, ParameterError> {
        match (Self::NAMES.get(index), Self::LIMITS.get(index)) {
            (Some(&name), Some(&(low, high))) => {
                check::in_range(name, value, low..=high, Self::RULES[index])
            }
            _ => Err(ParameterError::new(
                "rotor field",
                index as f64,
                "an index below 5",
            )),
        }
    }

    /// Adds the five fields of `rotor` to the metadata object `meta`, when it has any
    /// force (a run without forces keeps the metadata it always had).
    pub fn add_to_metadata(rotor: &Rotor, meta: &mut serde_json::Value) {
        if let (false, serde_json::Value::Object(map)) = (rotor.is_none(), meta) {
            let fields = Self::of(rotor);
            for (key, value) in Self::NAMES.into_iter().zip(fields.values()) {
                map.insert(key.into(), value.into());
            }
        }
    }

    /// The model's rotor: the unbalance converted to kg·m, the pull downwards (270°: the
    /// rotor sags under its weight, so the narrowest air gap, towards which it pulls, is
    /// at the bottom). The phases of the unbalance and the misalignment are drawn from the
    /// run's seed by [`Scenario::model`].
    ///
    /// # Errors
    /// [`ParameterError`] naming the first field that breaks its rule
    /// ([`RotorForces::RULES`]).
    pub fn rotor(&self) -> Result<Rotor, ParameterError> {
        let v = self.values();
        for (i, &x) in v.iter().enumerate() {
            Self::check_field(i, x)?;
        }
        let [u, m2, m4, pull, hz] = v;
        let rotor = Rotor::default()
            .with_unbalance_kg_m(units::g_mm_to_kg_m(u))
            .and_then(|r| r.with_misalignment_n(m2, m4))
            .and_then(|r| r.with_mains_pull(hz, pull))
            .and_then(|r| r.with_mains_direction_deg(270.0))
            .expect("checked above");
        Ok(rotor)
    }

    /// The user-unit fields of `rotor` (inverse of [`RotorForces::rotor`]; 60 Hz mains
    /// for a rotor without a pull).
    pub fn of(rotor: &Rotor) -> Self {
        let (hz, mains_pull_n) = rotor.mains_pull();
        let [misalignment_n, misalignment_4x_n] = rotor.misalignment_n();
        Self {
            unbalance_g_mm: rotor.unbalance_kg_m() / units::g_mm_to_kg_m(1.0),
            misalignment_n,
            misalignment_4x_n,
            mains_pull_n,
            mains_hz: if hz > 0.0 { hz } else { Self::DEFAULT.mains_hz },
        }
    }
}

/// `percent` if it is a valid random slip, rms percent of the cage speed: finite and in
/// `[0, 10]`.
///
/// # Errors
/// [`ParameterError`] (`slip_percent`) otherwise.
pub fn check_slip_percent(percent: f64) -> Result<f64, ParameterError> {
    check::in_range(
        "slip_percent",
        percent,
        0.0..=MAX_SLIP_PERCENT,
        "a percentage in [0, 10]",
    )
}

/// A complete simulate-then-analyse description (see the module docs), generic over the
/// integrator `I` (default Dormand-Prince 5(4)).
#[derive(Debug, Clone)]
pub struct Scenario<I = DormandPrince54> {
    bearing: Bearing,
    shaft_rpm: f64,
    speed_profile: Option<Arc<dyn SpeedProfile>>,
    slip_percent: f64,
    ball_axis_wander_deg: f64,
    roughness_um: f64,
    diametral_clearance_um: Option<f64>,
    rotor: Rotor,
    seed: u64,
    load_n: f64,
    defects: Vec<DefectPlacement>,
    run: RunSettings<I>,
    analysis: EnvelopeAnalysis,
    housing: Option<Housing>,
    sensor_direction_deg: Option<f64>,
}

/// A simulated signal: time, inner-race acceleration and, with a moving housing, the
/// sensor's channel.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Signal {
    /// Sample times, s (uniform, from 0).
    pub t: Vec<f64>,
    /// Horizontal acceleration `ẍ` of the inner race, m/s².
    pub ax: Vec<f64>,
    /// Vertical acceleration `ÿ` of the inner race, m/s² (positive up).
    pub ay: Vec<f64>,
    /// With a moving housing ([`Scenario::with_housing`]): the accelerometer's channel,
    /// m/s² — the absolute acceleration of the last body of the housing's resonance chain
    /// along the sensor direction ([`Scenario::with_sensor_direction_deg`]), band-limited
    /// and decimated like `ax`, `ay`. `None` for a rigid housing. In g:
    /// [`Signal::sensor_g`].
    #[serde(skip_serializing_if = "Option::is_none")]
    pub sensor: Option<Vec<f64>>,
    /// Shaft angle at each sample, rad (unwrapped, 0 at `t = 0`; sampled, not filtered).
    pub shaft_angle: Vec<f64>,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Oversampling factor used: simulated at `oversampling · sample_rate_hz`, then
    /// anti-alias decimated (1 = point-sampled).
    pub oversampling: usize,
    /// Integrator statistics (accepted/rejected steps, evaluations).
    #[serde(skip)]
    pub stats: ode::Stats,
}

impl Signal {
    /// The sensor channel in g (`g = 9.80665 m/s²`,
    /// [`units::STANDARD_GRAVITY_M_S2`]), `None` for a rigid housing.
    pub fn sensor_g(&self) -> Option<Vec<f64>> {
        self.sensor
            .as_ref()
            .map(|v| v.iter().map(|a| a / units::STANDARD_GRAVITY_M_S2).collect())
    }
}

/// Result of [`Scenario::run`].
#[derive(Debug, Clone)]
pub struct ScenarioResult {
    /// Preset name (`paper_table_i`, `cwru_6205`, `cwru_6203`, `custom`).
    pub bearing: &'static str,
    /// Shaft speed, rpm.
    pub shaft_rpm: f64,
    /// Radial load, N.
    pub load_n: f64,
    /// Defect positions, degrees, as set.
    pub defect_deg: Vec<f64>,
    /// Kinematic fault frequencies at this speed, Hz.
    pub frequencies: FaultFrequencies,
    /// The whole simulated signal (including the settling part).
    pub signal: Signal,
    /// Index of the first analysed sample (after settling).
    pub analysed_from: usize,
    /// Envelope analysis of the vertical acceleration after settling.
    pub analysis: EnvelopeResult,
}

impl Scenario {
    /// A scenario for `bearing` at the preset's speed and load, no defect, 1 s at
    /// 20 kHz (automatic oversampling: simulated at 160 kHz, decimated) with 0.1 s
    /// settling, Dormand-Prince 5(4) at rtol 1e-6 / atol 1e-12, and the default
    /// [`EnvelopeAnalysis`].
    ///
    /// # Errors
    /// [`Error::Model`] if the bearing's model cannot be built.
    pub fn new(bearing: Bearing) -> Result<Self, Error> {
        let m = bearing.builder()?.build()?;
        Ok(Self {
            shaft_rpm: units::rad_per_s_to_rpm(m.shaft_speed_rad_s()),
            speed_profile: None,
            slip_percent: 0.0,
            ball_axis_wander_deg: 0.0,
            roughness_um: 0.0,
            diametral_clearance_um: None,
            rotor: Rotor::default(),
            seed: 0,
            load_n: m.load_n(),
            bearing,
            defects: Vec::new(),
            run: RunSettings::new()
                .with_duration_s(1.0)?
                .with_rolling_elements(m.rolling_elements()),
            analysis: EnvelopeAnalysis::default(),
            housing: m.housing().cloned(),
            sensor_direction_deg: None,
        })
    }
}

impl<I: Integrator> Scenario<I> {
    /// Sets a constant shaft speed (rpm, > 0; replaces a speed profile).
    ///
    /// # Errors
    /// [`Error::Parameter`] if not finite and positive.
    pub fn with_shaft_rpm(mut self, rpm: f64) -> Result<Self, Error> {
        self.shaft_rpm = check::positive("shaft_rpm", rpm)?;
        self.speed_profile = None;
        Ok(self)
    }

    /// Sets a time-varying shaft speed (any [`SpeedProfile`], in rad/s as the model's
    /// profiles are; the `with_rpm_*` setters build the common ones from rpm). The
    /// scenario's reference speed [`Scenario::shaft_rpm`] — that of the kinematic
    /// frequencies of the analysis — becomes the profile's mean over the run.
    ///
    /// # Errors
    /// None here; the model checks the profile when it is built.
    pub fn with_speed_profile<P: SpeedProfile + 'static>(self, profile: P) -> Result<Self, Error> {
        self.with_shared_speed_profile(Arc::new(profile))
    }

    /// [`Scenario::with_speed_profile`] with a shared profile.
    ///
    /// # Errors
    /// As [`Scenario::with_speed_profile`].
    pub fn with_shared_speed_profile(
        mut self,
        profile: Arc<dyn SpeedProfile>,
    ) -> Result<Self, Error> {
        self.speed_profile = Some(profile);
        Ok(self)
    }

    /// A linear speed ramp from `start_rpm` at `t = 0` to `end_rpm` at `ramp_s` (s), then
    /// constant.
    ///
    /// # Errors
    /// [`Error::Model`] from [`LinearRamp::new`] (`ramp_duration_s`, and the speeds
    /// unless finite).
    pub fn with_rpm_ramp(self, start_rpm: f64, end_rpm: f64, ramp_s: f64) -> Result<Self, Error> {
        let w = units::rpm_to_rad_per_s;
        self.with_speed_profile(LinearRamp::new(w(start_rpm), w(end_rpm), ramp_s)?)
    }

    /// A sinusoidal speed fluctuation `mean_rpm + amplitude_rpm · sin(2π frequency_hz t)`.
    ///
    /// # Errors
    /// [`Error::Model`] from [`SinusoidalSpeed::new`].
    pub fn with_rpm_fluctuation(
        self,
        mean_rpm: f64,
        amplitude_rpm: f64,
        frequency_hz: f64,
    ) -> Result<Self, Error> {
        let w = units::rpm_to_rad_per_s;
        self.with_speed_profile(SinusoidalSpeed::new(
            w(mean_rpm),
            w(amplitude_rpm),
            frequency_hz,
        )?)
    }

    /// A piecewise-linear speed through samples `(t_s, rpm)` (a measured tacho).
    ///
    /// # Errors
    /// [`Error::Model`] from [`PiecewiseLinearSpeed::new`].
    pub fn with_rpm_samples(self, samples: &[(f64, f64)]) -> Result<Self, Error> {
        let rad: Vec<(f64, f64)> = samples
            .iter()
            .map(|&(t, rpm)| (t, units::rpm_to_rad_per_s(rpm)))
            .collect();
        self.with_speed_profile(PiecewiseLinearSpeed::new(&rad)?)
    }

    /// Sets the random slip of the rolling elements, rms in percent of the cage speed
    /// (`0` = none, the literature's 1–2 % typical; see [`bearing_model::slip`]).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`slip_percent`) unless finite and in `[0, 10]`.
    pub fn with_slip_percent(mut self, percent: f64) -> Result<Self, Error> {
        self.slip_percent = check_slip_percent(percent)?;
        Ok(self)
    }

    /// Sets the rms latitude of a ball defect against the rolling track, degrees: the
    /// balls' wandering spin axis ([`bearing_model::axis_wander`]; `0` = a fixed axis,
    /// the default), seeded with the scenario's seed.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`ball_axis_wander_deg`) unless finite and in `[0, 180]`.
    pub fn with_ball_axis_wander_deg(mut self, rms_deg: f64) -> Result<Self, Error> {
        BallAxisWander::new(rms_deg, self.seed)?;
        self.ball_axis_wander_deg = rms_deg;
        Ok(self)
    }

    /// Sets the rms roughness of both races and every ball, µm: seeded random profiles
    /// ([`bearing_model::surface`], amplitudes ∝ 1/order from order 2 to the contact's
    /// width), their phases from the scenario's seed; `0` = smooth surfaces, the default.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`roughness_um`) unless finite and in `[0, 10]`.
    pub fn with_roughness_um(mut self, rms_um: f64) -> Result<Self, Error> {
        self.roughness_um = check_roughness_um(rms_um)?;
        Ok(self)
    }

    /// Sets the bearing's operating diametral clearance, µm (negative: an interference,
    /// every ball preloaded): the clearance left once the bearing is mounted, its fits
    /// having taken up part of what it was made with (`docs/model.md` §14, *Operating
    /// clearance*). Unset, the default, the bearing keeps its geometry's.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`diametral_clearance_um`) unless finite and above the
    /// geometry's preload limit (`−0.001 D`, `Geometry::with_diametral_clearance_m`).
    pub fn with_diametral_clearance_um(mut self, clearance_um: f64) -> Result<Self, Error> {
        self.diametral_clearance_um = Some(check_clearance_um(&self.bearing, clearance_um)?);
        Ok(self)
    }

    /// Sets the rotor's forces on the inner race (unbalance, misalignment, the motor's
    /// magnetic pull; [`bearing_model::rotor`], in user units by [`RotorForces`]); their
    /// phases are drawn from the scenario's seed. No forces, the default, is the model
    /// without them.
    ///
    /// # Errors
    /// None (the forces are validated by their constructor); the `Result` keeps every
    /// setter alike.
    pub fn with_rotor(mut self, rotor: Rotor) -> Result<Self, Error> {
        self.rotor = rotor;
        Ok(self)
    }

    /// Sets the seed of the slip (same seed, same run, to the last bit).
    ///
    /// # Errors
    /// None; the `Result` keeps every `with_*` setter alike.
    pub fn with_seed(mut self, seed: u64) -> Result<Self, Error> {
        self.seed = seed;
        Ok(self)
    }

    /// Sets the radial load (N, ≥ 0).
    ///
    /// # Errors
    /// [`Error::Parameter`] if negative or not finite.
    pub fn with_load_n(mut self, load_n: f64) -> Result<Self, Error> {
        self.load_n = check::non_negative("load_n", load_n)?;
        Ok(self)
    }

    /// Adds a defect of shape `profile` on `race` at `position_deg` (degrees: on the outer
    /// race its fixed position, 0° = +x, 90° top, 270° bottom = load zone).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a non-finite position. The profile is checked against the
    /// model's balls when the model is built ([`Scenario::model`]).
    pub fn with_defect<P: DefectProfile + 'static>(
        self,
        race: Race,
        position_deg: f64,
        profile: P,
    ) -> Result<Self, Error> {
        self.with_shared_defect(race, position_deg, Arc::new(profile))
    }

    /// [`Scenario::with_defect`] with a shared profile.
    ///
    /// # Errors
    /// As [`Scenario::with_defect`].
    pub fn with_shared_defect(
        mut self,
        race: Race,
        position_deg: f64,
        profile: Arc<dyn DefectProfile>,
    ) -> Result<Self, Error> {
        self.defects.push(DefectPlacement {
            race,
            position_deg: check::finite("position_deg", position_deg)?,
            profile,
        });
        Ok(self)
    }

    /// Adds `fault` (the one plain-data fault: race, position in degrees, profile).
    ///
    /// # Errors
    /// As [`Scenario::with_defect`].
    pub fn with_fault(self, fault: &Fault) -> Result<Self, Error> {
        self.with_shared_defect(fault.race(), fault.position_deg(), fault.profile().shared())
    }

    /// Adds the paper's Table I spall ([`bearing_model::presets::paper_spall`]) on the outer
    /// race at `position_deg`.
    ///
    /// # Errors
    /// As [`Scenario::with_defect`].
    pub fn with_paper_defect_deg(self, position_deg: f64) -> Result<Self, Error> {
        let spall = bearing_model::presets::paper_spall()?;
        self.with_defect(Race::Outer, position_deg, spall)
    }

    /// Moves every defect to `position_deg` (what a defect-angle sweep varies).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a non-finite position.
    pub fn with_defects_at_deg(mut self, position_deg: f64) -> Result<Self, Error> {
        let p = check::finite("position_deg", position_deg)?;
        for d in &mut self.defects {
            d.position_deg = p;
        }
        Ok(self)
    }

    /// Removes every defect (a healthy bearing).
    pub fn without_defects(mut self) -> Self {
        self.defects.clear();
        self
    }

    /// The run's settings ([`RunSettings`]: duration, settling time, output rate,
    /// oversampling, integrator, rolling elements), replacing every one of them.
    pub fn with_run<J: Integrator>(self, run: RunSettings<J>) -> Scenario<J> {
        self.map_run(|_| run)
    }

    /// This scenario with its run settings mapped by `f`.
    fn map_run<J: Integrator>(
        self,
        f: impl FnOnce(RunSettings<I>) -> RunSettings<J>,
    ) -> Scenario<J> {
        Scenario {
            bearing: self.bearing,
            shaft_rpm: self.shaft_rpm,
            speed_profile: self.speed_profile,
            slip_percent: self.slip_percent,
            ball_axis_wander_deg: self.ball_axis_wander_deg,
            roughness_um: self.roughness_um,
            diametral_clearance_um: self.diametral_clearance_um,
            rotor: self.rotor,
            seed: self.seed,
            load_n: self.load_n,
            defects: self.defects,
            run: f(self.run),
            analysis: self.analysis,
            housing: self.housing,
            sensor_direction_deg: self.sensor_direction_deg,
        }
    }

    /// Sets the simulated duration (s, > 0; it includes the settling time;
    /// [`RunSettings::with_duration_s`]).
    ///
    /// # Errors
    /// [`Error::Parameter`] if not finite and positive.
    pub fn with_duration_s(mut self, duration_s: f64) -> Result<Self, Error> {
        self.run = self.run.with_duration_s(duration_s)?;
        Ok(self)
    }

    /// Sets the settling time discarded before the analysis (s, ≥ 0).
    ///
    /// # Errors
    /// [`Error::Parameter`] if negative or not finite.
    pub fn with_settle_s(mut self, settle_s: f64) -> Result<Self, Error> {
        self.run = self.run.with_settle_s(settle_s)?;
        Ok(self)
    }

    /// Sets the output sample rate (Hz, > 0).
    ///
    /// # Errors
    /// [`Error::Parameter`] if not finite and positive.
    pub fn with_sample_rate_hz(mut self, sample_rate_hz: f64) -> Result<Self, Error> {
        self.run = self.run.with_sample_rate_hz(sample_rate_hz)?;
        Ok(self)
    }

    /// Sets the oversampling factor `q ≥ 1`: the model is sampled at `q · fs` and
    /// decimated to `fs` through a zero-phase anti-alias low-pass (module docs).
    /// `q = 1` is point sampling at `fs`, which aliases content above `fs/2`.
    ///
    /// # Errors
    /// [`Error::Parameter`] for `factor = 0`.
    pub fn with_oversampling(mut self, factor: usize) -> Result<Self, Error> {
        self.run = self.run.with_oversampling(factor)?;
        Ok(self)
    }

    /// Uses the automatic oversampling factor (the default; see
    /// [`Scenario::oversampling_factor`]).
    pub fn with_auto_oversampling(mut self) -> Self {
        self.run = self.run.with_auto_oversampling();
        self
    }

    /// Sets the integrator: any [`ode::Integrator`], e.g. `ode::Rk4::new(1e-6)?` or
    /// `ode::AdaptiveRk::new(&MY_TABLEAU)?.with_rtol(1e-6)?` for a tableau of one's own.
    pub fn with_integrator<J: Integrator>(self, integrator: J) -> Scenario<J> {
        self.map_run(|run| run.with_integrator(integrator))
    }

    /// Puts the outer race in a moving housing ([`bearing_model::housing`]: mass,
    /// support stiffness and damping, its resonance chain and the sensor on the chain's
    /// last body); the run then also gives the sensor channel [`Signal::sensor`].
    /// Replaces the bearing preset's housing. The direction set by
    /// [`Scenario::with_sensor_direction_deg`], if any, overrides the housing's own.
    ///
    /// # Errors
    /// None (a [`Housing`] is validated when made); the `Result` keeps every setter
    /// alike.
    pub fn with_housing(mut self, housing: Housing) -> Result<Self, Error> {
        self.housing = Some(housing);
        Ok(self)
    }

    /// Appends a resonance to the housing's chain (the sensor moves onto it).
    ///
    /// # Errors
    /// [`Error::ResonanceWithoutHousing`] if the housing is rigid (set one with
    /// [`Scenario::with_housing`] first).
    pub fn with_resonance(mut self, resonance: Resonance) -> Result<Self, Error> {
        let housing = self.housing.take().ok_or(Error::ResonanceWithoutHousing)?;
        self.housing = Some(housing.with_resonance(resonance)?);
        Ok(self)
    }

    /// How the balls are modelled ([`RollingElements`], `bearing_model::quasi_static`):
    /// inertial (the default, a radial degree of freedom and the mass of each ball) or
    /// quasi-static (massless balls, each its two contacts in series: no ball mode, ≈ 7×
    /// fewer steps; `docs/model.md` §15 for what it leaves out).
    ///
    /// # Errors
    /// None (every variant is valid); the `Result` keeps every setter alike.
    pub fn with_rolling_elements(mut self, rolling: RollingElements) -> Result<Self, Error> {
        self.run = self.run.with_rolling_elements(rolling);
        Ok(self)
    }

    /// How the balls are modelled.
    pub fn rolling_elements(&self) -> RollingElements {
        self.run.rolling_elements()
    }

    /// A rigid housing (outer race fixed, no sensor channel): the presets' default.
    pub fn with_rigid_housing(mut self) -> Self {
        self.housing = None;
        self
    }

    /// The sensor's measuring direction, degrees in the model's convention (0° = +x,
    /// 90° = top, 270° = bottom); converted to radians once, when the model is built.
    /// Without a moving housing it is kept and takes effect once one is set.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`sensor_direction_deg`) unless finite.
    pub fn with_sensor_direction_deg(mut self, direction_deg: f64) -> Result<Self, Error> {
        self.sensor_direction_deg = Some(check::finite("sensor_direction_deg", direction_deg)?);
        Ok(self)
    }

    /// The housing as the model gets it (the sensor direction applied), `None` if rigid.
    pub fn housing(&self) -> Option<Housing> {
        let h = self.housing.clone()?;
        Some(match self.sensor_direction_deg {
            // a finite angle: the setter cannot fail
            Some(deg) => h
                .clone()
                .with_sensor_direction_rad(deg.to_radians())
                .unwrap_or(h),
            None => h,
        })
    }

    /// The sensor's direction in degrees, `None` for a rigid housing.
    pub fn sensor_direction_deg(&self) -> Option<f64> {
        self.housing().map(|h| {
            self.sensor_direction_deg
                .unwrap_or(h.sensor_direction_rad().to_degrees())
        })
    }

    /// Sets the envelope analysis.
    pub fn with_analysis(mut self, analysis: EnvelopeAnalysis) -> Self {
        self.analysis = analysis;
        self
    }

    /// The bearing.
    pub fn bearing(&self) -> &Bearing {
        &self.bearing
    }
    /// Shaft speed, rpm: the constant speed, or the speed profile's mean over the run
    /// (trapezoidal rule over 1024 intervals of the duration), the reference of the
    /// kinematic frequencies.
    pub fn shaft_rpm(&self) -> f64 {
        let Some(p) = &self.speed_profile else {
            return self.shaft_rpm;
        };
        let n = 1024;
        let dt = self.run.duration_s() / n as f64;
        let sum: f64 = (0..=n)
            .map(|k| {
                let w = p.speed_rad_s(k as f64 * dt);
                if k == 0 || k == n {
                    0.5 * w
                } else {
                    w
                }
            })
            .sum();
        units::rad_per_s_to_rpm(sum / n as f64)
    }
    /// The speed profile (`None`: constant speed).
    pub fn speed_profile(&self) -> Option<&Arc<dyn SpeedProfile>> {
        self.speed_profile.as_ref()
    }
    /// Slip of the rolling elements, rms percent of the cage speed.
    pub fn slip_percent(&self) -> f64 {
        self.slip_percent
    }
    /// The rms latitude of a ball defect against the rolling track, degrees (`0`: a
    /// fixed spin axis).
    pub fn ball_axis_wander_deg(&self) -> f64 {
        self.ball_axis_wander_deg
    }
    /// The rms roughness of the races and the balls, µm (`0`: smooth).
    pub fn roughness_um(&self) -> f64 {
        self.roughness_um
    }
    /// The operating diametral clearance set, µm (`None`: the geometry's).
    pub fn diametral_clearance_um(&self) -> Option<f64> {
        self.diametral_clearance_um
    }
    /// The rotor's forces (none unless set).
    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }
    /// Seed of the slip.
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// Radial load, N.
    pub fn load_n(&self) -> f64 {
        self.load_n
    }
    /// The defects (empty = healthy).
    pub fn defects(&self) -> &[DefectPlacement] {
        &self.defects
    }
    /// The run's settings.
    pub fn run_settings(&self) -> &RunSettings<I> {
        &self.run
    }
    /// Simulated duration, s.
    pub fn duration_s(&self) -> f64 {
        self.run.duration_s()
    }
    /// Output sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.run.sample_rate_hz()
    }
    /// Settling time discarded before the analysis, s.
    pub fn settle_s(&self) -> f64 {
        self.run.settle_s()
    }
    /// The oversampling setting.
    pub fn oversampling(&self) -> Oversampling {
        self.run.oversampling()
    }
    /// The integrator.
    pub fn integrator(&self) -> &I {
        self.run.integrator()
    }
    /// The envelope analysis settings.
    pub fn analysis(&self) -> &EnvelopeAnalysis {
        &self.analysis
    }

    /// Everything that defines a run of this scenario, as JSON: the crate and its
    /// version, the bearing, speed (reference rpm and the profile, if any), load, slip and
    /// seed, every defect (race, ball, position in degrees, profile) with the fault labels,
    /// duration, sample rate, oversampling, settling time and the integrator (its `Debug`
    /// form, with its tolerances). What `simulate --out x.npz` stores as `meta`.
    pub fn metadata(&self) -> serde_json::Value
    where
        I: std::fmt::Debug,
    {
        let defects: Vec<serde_json::Value> = self
            .defects
            .iter()
            .map(|d| {
                let ball = match d.race {
                    Race::Ball { ball } => Some(ball),
                    _ => None,
                };
                serde_json::json!({
                    "race": d.race.label(),
                    "ball": ball,
                    "position_deg": d.position_deg,
                    "profile": format!("{:?}", d.profile),
                })
            })
            .collect();
        let mut meta = serde_json::json!({
            "crate": env!("CARGO_PKG_NAME"),
            "version": env!("CARGO_PKG_VERSION"),
            "bearing": self.bearing.name(),
            "shaft_rpm": self.shaft_rpm(),
            "speed_profile_rad_s": self.speed_profile.as_ref().map(|p| format!("{p:?}")),
            "load_n": self.load_n,
            "slip_percent": self.slip_percent,
            "ball_axis_wander_deg": self.ball_axis_wander_deg,
            "roughness_um": self.roughness_um,
            "seed": self.seed,
            "faults": self.defects.iter().map(|d| d.race.label()).collect::<Vec<_>>(),
            "defects": defects,
            "duration_s": self.duration_s(),
            "sample_rate_hz": self.sample_rate_hz(),
            "oversampling": self.oversampling_factor(),
            "settle_s": self.settle_s(),
            "integrator": format!("{:?}", self.integrator()),
        });
        // set only (the default's metadata stays what it always was)
        if let (Some(um), serde_json::Value::Object(map)) = (self.diametral_clearance_um, &mut meta)
        {
            map.insert("diametral_clearance_um".into(), um.into());
        }
        // massless balls only (the default's metadata stays what it always was)
        if let (RollingElements::QuasiStatic, serde_json::Value::Object(map)) =
            (self.rolling_elements(), &mut meta)
        {
            map.insert(
                "rolling_elements".into(),
                self.rolling_elements().name().into(),
            );
        }
        RotorForces::add_to_metadata(&self.rotor, &mut meta);
        // a moving housing only (a rigid housing's metadata stays what it always was)
        if let (Some(h), serde_json::Value::Object(map)) = (self.housing(), &mut meta) {
            let resonances: Vec<serde_json::Value> = h
                .resonances()
                .iter()
                .map(|r| {
                    serde_json::json!({
                        "mass_kg": r.mass_kg(),
                        "natural_frequency_hz": r.natural_frequency_hz(),
                        "damping_ratio": r.damping_ratio(),
                    })
                })
                .collect();
            map.insert(
                "housing".into(),
                serde_json::json!({
                    "mass_kg": h.mass_kg(),
                    "stiffness_n_per_m": h.stiffness_n_per_m(),
                    "damping_n_s_per_m": h.damping_n_s_per_m(),
                    "resonances": resonances,
                    "sensor_direction_deg": h.sensor_direction_rad().to_degrees(),
                }),
            );
        }
        meta
    }

    /// The oversampling factor a run uses: the one set, or the smallest integer `q`
    /// with `q · fs ≥` [`AUTO_INTERNAL_RATE_HZ`].
    pub fn oversampling_factor(&self) -> usize {
        self.run.oversampling_factor()
    }

    /// Builds the bearing model for this scenario: the bearing's builder at the scenario's
    /// speed (rpm → rad/s, once, or the speed profile) and load, with its defects (degrees
    /// → radians, once) and the slip (percent → fraction, with the seed).
    ///
    /// # Errors
    /// [`Error::Model`] for invalid model parameters or defects.
    pub fn model(&self) -> Result<BearingModel, Error> {
        let mut b = self
            .bearing
            .builder()?
            .without_defects()
            .with_shaft_speed_rad_s(units::rpm_to_rad_per_s(self.shaft_rpm))?
            .with_load_n(self.load_n)?;
        if let Some(um) = self.diametral_clearance_um {
            b = b.with_diametral_clearance_m(um / 1e6)?;
        }
        if let Some(p) = &self.speed_profile {
            b = b.with_shared_speed_profile(Arc::clone(p))?;
        }
        if self.slip_percent > 0.0 {
            b = b.with_slip(Slip::new(self.slip_percent / 100.0, self.seed)?)?;
        }
        if self.ball_axis_wander_deg > 0.0 {
            b = b.with_ball_axis_wander(BallAxisWander::new(
                self.ball_axis_wander_deg,
                self.seed,
            )?)?;
        }
        if self.roughness_um > 0.0 {
            let r = Roughness::new(self.roughness_um * 1e-6)?;
            // what the record cannot see, below its anti-alias filter, is left out
            let surfaces = Surfaces::new()
                .with_all(r)
                .with_seed(self.seed)
                .with_bandwidth_hz(0.5 * self.run.sample_rate_hz())?;
            b = b.with_surfaces(surfaces)?;
        }
        if !self.rotor.is_none() {
            b = b.with_rotor(self.rotor.with_phases_from_seed(self.seed))?;
        }
        for d in &self.defects {
            b = b.with_defect(d.to_defect()?)?;
        }
        b = match self.housing() {
            Some(h) => b.with_housing(h)?,
            None => b.with_rigid_housing(),
        };
        Ok(b.with_rolling_elements(self.run.rolling_elements())?
            .build()?)
    }

    /// Kinematic fault frequencies (Hz) of the bearing at the scenario's speed
    /// ([`Scenario::shaft_rpm`]).
    ///
    /// # Errors
    /// [`Error::Model`] if the bearing's model cannot be built.
    pub fn frequencies(&self) -> Result<FaultFrequencies, Error> {
        self.frequencies_of(&self.bearing.builder()?.build()?)
    }

    fn frequencies_of(&self, model: &BearingModel) -> Result<FaultFrequencies, Error> {
        Ok(model
            .geometry()
            .fault_frequencies_hz(units::rpm_to_hz(self.shaft_rpm()))?)
    }

    /// Simulates the scenario (no analysis): integrates, samples at
    /// `q · fs` ([`Scenario::oversampling_factor`]) and decimates to `fs` with
    /// [`diagnostics::resample::decimate`] (module docs). Time `t_k = k / fs`.
    ///
    /// # Errors
    /// [`Error::Model`] for invalid parameters or a failed integration, and
    /// [`Error::Diagnostics`] if the run is too short for the anti-alias filter (fewer
    /// than 52 internal samples).
    pub fn simulate(&self) -> Result<Signal, Error> {
        self.simulate_model(&self.model()?)
    }

    fn simulate_model(&self, model: &BearingModel) -> Result<Signal, Error> {
        let q = self.oversampling_factor();
        let fs = self.run.sample_rate_hz();
        let sim = |duration_s: f64, rate_hz: f64| {
            bearing_model::simulate_with(model, self.run.integrator(), duration_s, rate_hz, false)
        };
        // Output grid t_k = k / fs <= duration (the integrator's own grid rule).
        let n_out = (self.run.duration_s() * fs + 1e-9).floor() as usize + 1;
        let (ax, ay, sensor, shaft_angle, stats) = if q == 1 {
            let r = sim(self.run.duration_s(), fs)?;
            (r.ax, r.ay, r.sensor, r.shaft_angle, r.stats)
        } else {
            // A zero-phase filter cannot remove what lies at the very end of a record
            // (the odd extension reflects the last sample), so integrate
            // END_MARGIN_SAMPLES output periods further and drop them.
            let end = self.run.duration_s() + END_MARGIN_SAMPLES as f64 / fs;
            let r = sim(end, fs * q as f64)?;
            let mut ax = diagnostics::resample::decimate(&r.ax, q)?;
            let mut ay = diagnostics::resample::decimate(&r.ay, q)?;
            ax.truncate(n_out);
            ay.truncate(n_out);
            let sensor = match &r.sensor {
                Some(v) => {
                    let mut v = diagnostics::resample::decimate(v, q)?;
                    v.truncate(n_out);
                    Some(v)
                }
                None => None,
            };
            // the angle is smooth: every q-th internal sample is its value at t_k
            let shaft_angle = r
                .shaft_angle
                .iter()
                .step_by(q)
                .take(ay.len())
                .copied()
                .collect();
            (ax, ay, sensor, shaft_angle, r.stats)
        };
        let t = (0..ay.len())
            .map(|k| (k as f64 / fs).min(self.run.duration_s()))
            .collect();
        Ok(Signal {
            t,
            ax,
            ay,
            sensor,
            shaft_angle,
            sample_rate_hz: fs,
            oversampling: q,
            stats,
        })
    }

    /// Simulates, then analyses the vertical acceleration after the settling time. The
    /// model is built once.
    ///
    /// # Errors
    /// As [`Scenario::simulate`], plus [`Error::Parameter`] if the settling time
    /// leaves too little signal, and [`Error::Diagnostics`] from the analysis.
    pub fn run(&self) -> Result<ScenarioResult, Error> {
        let model = self.model()?;
        let signal = self.simulate_model(&model)?;
        let frequencies = self.frequencies_of(&model)?;
        let from = self.run.first_sample();
        if from + 64 > signal.ay.len() {
            return Err(ParameterError::new(
                "settle_s",
                self.run.settle_s(),
                "must leave at least 64 samples of the run (duration_s) to analyse",
            )
            .into());
        }
        let analysis =
            self.analysis
                .run(&signal.ay[from..], self.run.sample_rate_hz(), &frequencies)?;
        Ok(ScenarioResult {
            bearing: self.bearing.name(),
            shaft_rpm: self.shaft_rpm(),
            load_n: self.load_n,
            defect_deg: self.defects.iter().map(|d| d.position_deg).collect(),
            frequencies,
            signal,
            analysed_from: from,
            analysis,
        })
    }
}
