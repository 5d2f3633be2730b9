//! The high-level path: bearing + operating point + defects + run settings → simulated
//! signal → envelope analysis, in a few lines.
//!
//! A [`Scenario`] holds plain values (so that a sweep can vary one of them): the bearing
//! ([`Bearing`] preset or a custom [`bearing_model::ModelBuilder`]), shaft speed in rpm,
//! radial load in N (acting towards 270°, i.e. downwards), a list of outer-race
//! [`DefectSpec`]s (angle in degrees in the paper's convention: 0° = +x, 90° top, 180°,
//! 270° bottom = centre of the load zone), the duration and output sample rate, the
//! integrator ([`Solver`]) and the [`EnvelopeAnalysis`] settings.
//!
//! [`Scenario::simulate`] builds the model, starts it at rest in static equilibrium and
//! integrates ([`bearing_model::simulate_with`]), returning the time and the inner race's
//! acceleration `(ẍ, ÿ)` in m/s². [`Scenario::run`] also analyses the vertical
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
//! use bearing_vibration::prelude::*;
//! # fn main() -> Result<(), bearing_vibration::Error> {
//! let result = Scenario::new(Bearing::Cwru6205)?
//!     .with_shaft_rpm(1797.0)?
//!     .with_load_n(1000.0)?
//!     .with_defect(DefectSpec::paper(270.0))
//!     .with_duration_s(0.12)?
//!     .with_sample_rate_hz(20_000.0)?
//!     .run()?;
//! let bpfo = result.analysis.line("BPFO").unwrap();
//! println!("BPFO {:.2} Hz (expected {:.2} Hz), amplitude {:.3e} m/s²",
//!          bpfo.detected_hz, bpfo.expected_hz, bpfo.amplitude);
//! assert!(result.signal.ay.iter().all(|a| a.is_finite()));
//! # Ok(())
//! # }
//! ```

use bearing_model::{BearingModel, Defect, EdgeRadius, HalfSine, ModelBuilder, Rectangular};
use diagnostics::frequencies::{BearingGeometry, FaultFrequencies};

use crate::analysis::{EnvelopeAnalysis, EnvelopeResult};
use crate::Error;

/// Lowest internal sample rate (Hz) of the automatic oversampling factor: the default
/// factor is the smallest integer `q` with `q · fs ≥ AUTO_INTERNAL_RATE_HZ` (see the
/// module docs). 160 kHz resolves the `cwru_6205` contact modes (≈ 45 kHz) with a
/// Nyquist frequency of 80 kHz.
pub const AUTO_INTERNAL_RATE_HZ: f64 = 160_000.0;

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
    /// Any model: geometry, masses, stiffnesses, damping. Its speed, load and defects are
    /// overridden by the scenario's.
    Custom(Box<ModelBuilder>),
}

impl Bearing {
    /// Preset by name: `paper_table_i` or `cwru_6205` (also accepts `-` for `_`).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for an unknown name.
    pub fn from_name(name: &str) -> Result<Self, Error> {
        match name.replace('-', "_").to_ascii_lowercase().as_str() {
            "paper_table_i" | "paper" => Ok(Bearing::PaperTableI),
            "cwru_6205" => Ok(Bearing::Cwru6205),
            _ => Err(Error::InvalidParameter {
                name: "bearing",
                value: name.to_owned(),
                reason: "known presets: paper_table_i, cwru_6205".into(),
            }),
        }
    }

    /// Name used in tables and JSON (`paper_table_i`, `cwru_6205`, `custom`).
    pub fn name(&self) -> &'static str {
        match self {
            Bearing::PaperTableI => "paper_table_i",
            Bearing::Cwru6205 => "cwru_6205",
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
            Bearing::Custom(b) => (**b).clone(),
        })
    }
}

/// Shape of an outer-race defect.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum DefectShape {
    /// The paper's spall with rounded trailing edge (eqs. 6-8): length, depth and edge
    /// radius in m.
    EdgeRadius {
        /// Circumferential length `a_d`, m.
        length: f64,
        /// Depth `h_d`, m.
        depth: f64,
        /// Edge radius `r_d`, m.
        edge_radius: f64,
    },
    /// Flat-bottomed rectangular pit: length and depth in m.
    Rectangular {
        /// Circumferential length, m.
        length: f64,
        /// Depth, m.
        depth: f64,
    },
    /// Half-sine depth profile: length and maximum depth in m.
    HalfSine {
        /// Circumferential length, m.
        length: f64,
        /// Maximum depth, m.
        depth: f64,
    },
}

/// An outer-race defect: angular position (degrees, paper convention) and shape.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct DefectSpec {
    /// Position on the outer race in degrees: 0° = +x (3:00 seen from the front),
    /// 90° = top (12:00), 270° = bottom (6:00, load zone).
    pub angle_deg: f64,
    /// Shape.
    pub shape: DefectShape,
}

impl DefectSpec {
    /// The paper's Table I defect (a_d = 4 mm, h_d = 0.4 mm, r_d = 0.5 mm) at `angle_deg`.
    pub fn paper(angle_deg: f64) -> Self {
        Self {
            angle_deg,
            shape: DefectShape::EdgeRadius {
                length: 4e-3,
                depth: 0.4e-3,
                edge_radius: 0.5e-3,
            },
        }
    }

    fn to_defect(self, ball_radius: f64) -> Result<Defect, Error> {
        let pos = self.angle_deg.to_radians();
        Ok(match self.shape {
            DefectShape::EdgeRadius {
                length,
                depth,
                edge_radius,
            } => Defect::outer(
                pos,
                EdgeRadius::new(length, depth, edge_radius, ball_radius)?,
            )?,
            DefectShape::Rectangular { length, depth } => {
                Defect::outer(pos, Rectangular::new(length, depth)?)?
            }
            DefectShape::HalfSine { length, depth } => {
                Defect::outer(pos, HalfSine::new(length, depth)?)?
            }
        })
    }
}

/// The integrator and its settings (construct the `ode` method with its validated
/// `with_*` setters and wrap it).
#[derive(Debug, Clone)]
pub enum Solver {
    /// Dormand-Prince 5(4), adaptive (MATLAB `ode45`, SciPy `RK45`).
    DormandPrince54(ode::DormandPrince54),
    /// Cash-Karp 5(4), adaptive.
    CashKarp54(ode::CashKarp54),
    /// Bogacki-Shampine 3(2), adaptive.
    BogackiShampine32(ode::BogackiShampine32),
    /// Classic RK4 with adaptive step by step doubling.
    Rk4StepDoubling(ode::Rk4StepDoubling),
    /// Classic RK4, fixed step.
    Rk4(ode::Rk4),
}

impl Solver {
    /// Dormand-Prince 5(4) with the given tolerances (state in m, m/s, rad).
    ///
    /// # Errors
    /// [`Error::Ode`] for non-positive or non-finite tolerances.
    pub fn dormand_prince(rtol: f64, atol: f64) -> Result<Self, Error> {
        Ok(Solver::DormandPrince54(
            ode::DormandPrince54::new()
                .with_rtol(rtol)?
                .with_atol(atol)?,
        ))
    }

    /// Fixed-step RK4 with step `h` (s).
    ///
    /// # Errors
    /// [`Error::Ode`] for a non-positive step.
    pub fn rk4(h: f64) -> Result<Self, Error> {
        Ok(Solver::Rk4(ode::Rk4::new(h)?))
    }

    /// Name for reports.
    pub fn name(&self) -> &'static str {
        match self {
            Solver::DormandPrince54(_) => "dormand_prince54",
            Solver::CashKarp54(_) => "cash_karp54",
            Solver::BogackiShampine32(_) => "bogacki_shampine32",
            Solver::Rk4StepDoubling(_) => "rk4_step_doubling",
            Solver::Rk4(_) => "rk4",
        }
    }

    fn simulate(
        &self,
        model: &BearingModel,
        duration: f64,
        fs: f64,
    ) -> Result<bearing_model::Response, Error> {
        use bearing_model::simulate_with as sim;
        Ok(match self {
            Solver::DormandPrince54(i) => sim(model, i, duration, fs, false)?,
            Solver::CashKarp54(i) => sim(model, i, duration, fs, false)?,
            Solver::BogackiShampine32(i) => sim(model, i, duration, fs, false)?,
            Solver::Rk4StepDoubling(i) => sim(model, i, duration, fs, false)?,
            Solver::Rk4(i) => sim(model, i, duration, fs, false)?,
        })
    }
}

/// A complete simulate-then-analyse description (see the module docs).
#[derive(Debug, Clone)]
pub struct Scenario {
    /// The bearing.
    pub bearing: Bearing,
    /// Shaft speed, rpm.
    pub shaft_rpm: f64,
    /// Radial load, N, acting towards 270°.
    pub load_n: f64,
    /// Outer-race defects (empty = healthy bearing).
    pub defects: Vec<DefectSpec>,
    /// Simulated duration, s (including the settling time).
    pub duration_s: f64,
    /// Output sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Oversampling factor `q` of the integration (internal rate `q · fs`, then
    /// anti-alias decimation to `fs`); `None` (the default) = automatic, the smallest
    /// integer with `q · fs ≥` [`AUTO_INTERNAL_RATE_HZ`]. Set with
    /// [`Scenario::with_oversampling`]; `Some(1)` = point sampling (aliases).
    pub oversampling: Option<usize>,
    /// Initial part discarded before the analysis, s.
    pub settle_s: f64,
    /// Integrator.
    pub solver: Solver,
    /// Envelope analysis settings.
    pub analysis: EnvelopeAnalysis,
}

/// A simulated signal: time and inner-race acceleration.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Signal {
    /// Sample times, s (uniform, from 0).
    pub t: Vec<f64>,
    /// Horizontal acceleration `ẍ` of the inner race, m/s².
    pub ax: Vec<f64>,
    /// Vertical acceleration `ÿ` of the inner race, m/s² (positive up).
    pub ay: Vec<f64>,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Oversampling factor used: simulated at `oversampling · sample_rate_hz`, then
    /// anti-alias decimated (1 = point-sampled).
    pub oversampling: usize,
    /// Integrator statistics (accepted/rejected steps, evaluations).
    #[serde(skip)]
    pub stats: ode::Stats,
}

/// Result of [`Scenario::run`].
#[derive(Debug, Clone)]
pub struct ScenarioResult {
    /// Preset name (`paper_table_i`, `cwru_6205`, `custom`).
    pub bearing: &'static str,
    /// Shaft speed, rpm.
    pub shaft_rpm: f64,
    /// Radial load, N.
    pub load_n: f64,
    /// Defect angles, degrees.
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

fn check_oversampling(q: usize) -> Result<usize, Error> {
    if q >= 1 {
        Ok(q)
    } else {
        Err(Error::InvalidParameter {
            name: "oversampling",
            value: q.to_string(),
            reason: "must be an integer >= 1 (1 = point sampling)".into(),
        })
    }
}

fn positive(name: &'static str, v: f64) -> Result<f64, Error> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::InvalidParameter {
            name,
            value: v.to_string(),
            reason: "must be finite and > 0".into(),
        })
    }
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
            shaft_rpm: m.shaft_speed() * 60.0 / (2.0 * std::f64::consts::PI),
            load_n: m.load(),
            bearing,
            defects: Vec::new(),
            duration_s: 1.0,
            sample_rate_hz: 20_000.0,
            oversampling: None,
            settle_s: 0.1,
            solver: Solver::dormand_prince(1e-6, 1e-12)?,
            analysis: EnvelopeAnalysis::default(),
        })
    }

    /// Sets the shaft speed (rpm, > 0).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if not finite and positive.
    pub fn with_shaft_rpm(mut self, rpm: f64) -> Result<Self, Error> {
        self.shaft_rpm = positive("shaft_rpm", rpm)?;
        Ok(self)
    }

    /// Sets the radial load (N, ≥ 0).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if negative or not finite.
    pub fn with_load_n(mut self, load: f64) -> Result<Self, Error> {
        if !(load.is_finite() && load >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "load_n",
                value: load.to_string(),
                reason: "must be finite and >= 0".into(),
            });
        }
        self.load_n = load;
        Ok(self)
    }

    /// Adds an outer-race defect.
    pub fn with_defect(mut self, d: DefectSpec) -> Self {
        self.defects.push(d);
        self
    }

    /// Sets the simulated duration (s, > settling time).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if not finite and positive.
    pub fn with_duration_s(mut self, d: f64) -> Result<Self, Error> {
        self.duration_s = positive("duration_s", d)?;
        Ok(self)
    }

    /// Sets the settling time discarded before the analysis (s, ≥ 0).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if negative or not finite.
    pub fn with_settle_s(mut self, s: f64) -> Result<Self, Error> {
        if !(s.is_finite() && s >= 0.0) {
            return Err(Error::InvalidParameter {
                name: "settle_s",
                value: s.to_string(),
                reason: "must be finite and >= 0".into(),
            });
        }
        self.settle_s = s;
        Ok(self)
    }

    /// Sets the output sample rate (Hz, > 0).
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if not finite and positive.
    pub fn with_sample_rate_hz(mut self, fs: f64) -> Result<Self, Error> {
        self.sample_rate_hz = positive("sample_rate_hz", fs)?;
        Ok(self)
    }

    /// Sets the oversampling factor `q ≥ 1`: the model is sampled at `q · fs` and
    /// decimated to `fs` through a zero-phase anti-alias low-pass (module docs).
    /// `q = 1` is point sampling at `fs`, which aliases content above `fs/2`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for `factor = 0`.
    pub fn with_oversampling(mut self, factor: usize) -> Result<Self, Error> {
        self.oversampling = Some(check_oversampling(factor)?);
        Ok(self)
    }

    /// Uses the automatic oversampling factor (the default; see
    /// [`Scenario::oversampling_factor`]).
    pub fn with_auto_oversampling(mut self) -> Self {
        self.oversampling = None;
        self
    }

    /// The oversampling factor a run uses: the one set, or the smallest integer `q`
    /// with `q · fs ≥` [`AUTO_INTERNAL_RATE_HZ`].
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] if the field was set to `Some(0)` directly.
    pub fn oversampling_factor(&self) -> Result<usize, Error> {
        match self.oversampling {
            Some(q) => check_oversampling(q),
            None => Ok(((AUTO_INTERNAL_RATE_HZ / self.sample_rate_hz).ceil() as usize).max(1)),
        }
    }

    /// Sets the integrator.
    pub fn with_solver(mut self, solver: Solver) -> Self {
        self.solver = solver;
        self
    }

    /// Sets the envelope analysis.
    pub fn with_analysis(mut self, analysis: EnvelopeAnalysis) -> Self {
        self.analysis = analysis;
        self
    }

    /// Builds the bearing model for this scenario.
    ///
    /// # Errors
    /// [`Error::Model`] for invalid model parameters or defects.
    pub fn model(&self) -> Result<BearingModel, Error> {
        let builder = self.bearing.builder()?;
        let ball_radius = builder.clone().build()?.geometry().ball_diameter() / 2.0;
        let mut b = builder
            .clear_defects()
            .shaft_speed_rpm(self.shaft_rpm)
            .load(self.load_n);
        for d in &self.defects {
            b = b.defect(d.to_defect(ball_radius)?);
        }
        Ok(b.build()?)
    }

    /// Kinematic fault frequencies (Hz) of the bearing at the scenario's speed.
    ///
    /// # Errors
    /// [`Error::Model`] / [`Error::Diagnostics`] for an invalid geometry.
    pub fn frequencies(&self) -> Result<FaultFrequencies, Error> {
        let m = self.bearing.builder()?.build()?;
        let g = m.geometry();
        let bg = BearingGeometry::new(
            g.n_balls(),
            g.ball_diameter(),
            g.pitch_diameter(),
            g.contact_angle(),
        )?;
        Ok(bg.fault_frequencies(self.shaft_rpm / 60.0)?)
    }

    /// Simulates the scenario (no analysis): integrates, samples at
    /// `q · fs` ([`Scenario::oversampling_factor`]) and decimates to `fs` with
    /// [`diagnostics::resample::decimate`] (module docs). Time `t_k = k / fs`.
    ///
    /// # Errors
    /// [`Error::Model`] for invalid parameters or a failed integration,
    /// [`Error::InvalidParameter`] for an oversampling factor of 0, and
    /// [`Error::Diagnostics`] if the run is too short for the anti-alias filter (fewer
    /// than 52 internal samples).
    pub fn simulate(&self) -> Result<Signal, Error> {
        let model = self.model()?;
        let q = self.oversampling_factor()?;
        let fs = self.sample_rate_hz;
        // Output grid t_k = k / fs <= duration (the integrator's own grid rule).
        let n_out = (self.duration_s * fs + 1e-9).floor() as usize + 1;
        let (ax, ay, stats) = if q == 1 {
            let r = self.solver.simulate(&model, self.duration_s, fs)?;
            (r.ax, r.ay, r.stats)
        } else {
            // A zero-phase filter cannot remove what lies at the very end of a record
            // (the odd extension reflects the last sample), so integrate
            // END_MARGIN_SAMPLES output periods further and drop them.
            let end = self.duration_s + END_MARGIN_SAMPLES as f64 / fs;
            let r = self.solver.simulate(&model, end, fs * q as f64)?;
            let mut ax = diagnostics::resample::decimate(&r.ax, q)?;
            let mut ay = diagnostics::resample::decimate(&r.ay, q)?;
            ax.truncate(n_out);
            ay.truncate(n_out);
            (ax, ay, r.stats)
        };
        let t = (0..ay.len())
            .map(|k| (k as f64 / fs).min(self.duration_s))
            .collect();
        Ok(Signal {
            t,
            ax,
            ay,
            sample_rate_hz: fs,
            oversampling: q,
            stats,
        })
    }

    /// Simulates, then analyses the vertical acceleration after the settling time.
    ///
    /// # Errors
    /// As [`Scenario::simulate`], plus [`Error::InvalidParameter`] if the settling time
    /// leaves too little signal, and [`Error::Diagnostics`] from the analysis.
    pub fn run(&self) -> Result<ScenarioResult, Error> {
        let signal = self.simulate()?;
        let frequencies = self.frequencies()?;
        let from = (self.settle_s * self.sample_rate_hz).round() as usize;
        if from + 64 > signal.ay.len() {
            return Err(Error::InvalidParameter {
                name: "settle_s",
                value: self.settle_s.to_string(),
                reason: format!(
                    "leaves fewer than 64 samples of the {} s run to analyse",
                    self.duration_s
                ),
            });
        }
        let analysis = self
            .analysis
            .run(&signal.ay[from..], self.sample_rate_hz, &frequencies)?;
        Ok(ScenarioResult {
            bearing: self.bearing.name(),
            shaft_rpm: self.shaft_rpm,
            load_n: self.load_n,
            defect_deg: self.defects.iter().map(|d| d.angle_deg).collect(),
            frequencies,
            signal,
            analysed_from: from,
            analysis,
        })
    }
}
