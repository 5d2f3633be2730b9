//! The `cwru_rig` preset: the CWRU drive-end bearing (SKF 6205-2RS JEM) at 0 HP,
//! 1797 rpm, recorded at 12 kHz by the accelerometer on the motor housing; and
//! `cwru_rig_fe`, the rig's fan end ([`CwruRig::fan_end`]: the SKF 6203-2RS JEM in the
//! fan-end housing, its values in [`crate::fan_end`]).
//!
//! Every value, with where it comes from (`docs/identification.md` has the procedure and
//! the numbers; `cargo run --release --example identify_rig` recomputes them):
//!
//! * **Radial load** [`RIG_LOAD_N`]. At 0 HP the dynamometer transmits no torque and the
//!   self-aligning coupling no significant radial force, so the drive-end bearing carries
//!   its share of the rotor's weight. CWRU's motor is a 2 HP Reliance Electric induction
//!   motor; 2 HP four-pole motors of NEMA frame 145T weigh about 25 kg (manufacturers'
//!   catalogues), of which the rotor (shaft, core, cage) is roughly a quarter, ≈ 6–7 kg.
//!   Half of it on the drive end is 30–35 N; the coupling half and the shaft extension
//!   overhanging the drive end add roughly 5–15 N. Estimate: 45 N, uncertain by ±15 N.
//!   This is an estimate, not a measured value.
//! * **Defects** [`edm_pit`]: CWRU's faults are single EDM pits 0.007, 0.014 and 0.021 in
//!   wide ([`CWRU_SIZES_IN`]) and 0.011 in deep ([`CWRU_DEPTH_M`]); modelled as the
//!   [`EdgeRadius`] profile with sharp edges (`r_d = 0`), so the ball centre follows its
//!   chord over the opening, `h = R_b − √(R_b² − (w/2)²)` (≈ 1.0, 4.0 and 9.0 µm for
//!   the three widths with `R_b` = 3.97 mm) and never reaches the bottom.
//! * **Housing and transmission path** [`cwru_housing`]: the outer race sits in the
//!   motor's drive-end housing, a mass [`HOUSING_MASS_KG`] on a support of stiffness and
//!   damping set by its mode [`HOUSING_FREQUENCY_HZ`], [`HOUSING_DAMPING_RATIO`]; on it
//!   a chain of three lightly damped resonances, the structural resonances that the
//!   faults excite in the measured records ([`RESONANCES`]: natural frequencies from
//!   the peaks of the faulty record's PSD over the healthy one's, damping ratios from
//!   the decay of the impacts' ringing, identified from `1797_OR_at6_7_DE12` against
//!   `1797_Normal` by [`crate::rig::identify`]); the accelerometer on the last body
//!   reads the vertical (90°) acceleration — CWRU's drive-end sensor sits at 12:00 on
//!   the motor housing.
//! * **Noise**: white Gaussian noise with the RMS of `1797_Normal`
//!   ([`CwruRig::NOISE_DENSITY_M_S2`]).
//! * **Slip** [`CwruRig::SLIP_PERCENT`]: the random cage-speed fluctuation of
//!   `bearing_model::slip`, rms 0.05 %, the best match of the BPFO harmonics' widths in
//!   the squared envelope spectrum of `1797_OR_at6_7_DE12` among simulations at 0–2 %
//!   ([`crate::rig::identify::line_widths`], `identify_rig --slip-widths`). The record's
//!   lines are as sharp as the window allows up to the 10th harmonic: slips of 0.2 % and
//!   more widen them several times beyond the measured, so the 1–2 % of the literature
//!   does not hold for this rig.

use std::sync::Arc;

use bearing_model::{
    ContactPatch, DefectProfile, EdgeRadius, Fault, Housing, Race, RollingElements,
};

use crate::fan_end::RigEnd;
use crate::RigDynamics;

use crate::measurement::{Background, MeasurementChain, NoiseLevel};
use crate::Error;
use bearing_kinematics::units::STANDARD_GRAVITY_M_S2;
use bearing_simulation::{RunSettings, Scenario, Signal};

/// One inch, m.
pub const INCH_M: f64 = 0.0254;

/// CWRU's fault widths (diameters of the EDM pits), inches.
pub const CWRU_SIZES_IN: [f64; 3] = [0.007, 0.014, 0.021];

/// Depth of CWRU's 0.007–0.021 in EDM pits, 0.011 in, m.
pub const CWRU_DEPTH_M: f64 = 0.011 * INCH_M;

/// Shaft speed of the 0 HP records, rpm.
pub const RIG_RPM: f64 = 1797.0;

/// Sample rate of the drive-end records, Hz.
pub const RIG_SAMPLE_RATE_HZ: f64 = 12_000.0;

/// Radial load on the drive-end bearing at 0 HP, N (module docs: estimate).
pub const RIG_LOAD_N: f64 = 45.0;

/// Effective mass of the drive-end housing with the outer race, kg: identified from
/// the level of `1797_OR_at6_7_DE12` (`docs/identification.md`, step 4: with the first
/// estimate, 9 kg — the drive-end half of the stator frame and end shield — the
/// simulated sensor RMS without noise was 0.199 g against the record's 0.673 g, and the
/// level scales as `1/m_h` at a fixed housing mode, so `m_h = 9 kg × 0.199/0.673`).
pub const HOUSING_MASS_KG: f64 = 2.66;

/// Natural frequency of the housing on its support, Hz (the lowest peak the faults
/// excite in the records, 1.27–1.31 kHz in `1797_OR_at6_21_DE12` and `1797_IR_7_DE12`).
pub const HOUSING_FREQUENCY_HZ: f64 = 1290.0;

/// Damping ratio of the housing mode (the decay figure of that peak in the same
/// records, 0.035–0.07; the lower end taken).
pub const HOUSING_DAMPING_RATIO: f64 = 0.035;

/// The resonance chain `(mass kg, f_n Hz, ζ)` from the housing outwards: natural
/// frequencies and damping ratios identified from `1797_OR_at6_7_DE12` against
/// `1797_Normal` (`identify_rig`: 2590 Hz ζ 0.032, 2895 Hz ζ 0.024, 3434 Hz ζ 0.029);
/// masses chosen small and decreasing along the chain (each a tenth of the body it sits
/// on, so that the coupled modes stay near the fixed-base frequencies).
pub const RESONANCES: [(f64, f64, f64); 3] = [
    (0.266, 2590.0, 0.032),
    (0.0266, 2895.0, 0.024),
    (0.00266, 3434.0, 0.029),
];

/// Ratio of the resonance links' natural frequencies across and along their principal
/// axis (`RigDynamics::with_resonance_frequency_ratio`): identified, with
/// [`RESONANCE_AXIS_DEG`], from the 3:00 record's BPFO line against the 6:00 record's
/// and the 6:00 record's RMS (`docs/identification.md`, step 8; `identify_rig
/// --coupling`; `crate::positions`).
pub const RESONANCE_FREQUENCY_RATIO: f64 = 1.1;

/// Direction of the resonance links' principal axis, degrees from +x (3:00)
/// counter-clockwise (`docs/identification.md`, step 8).
pub const RESONANCE_AXIS_DEG: f64 = 55.0;

/// Operating diametral clearance of the drive-end bearing as mounted, µm (negative: a
/// slight preload): identified from the 12:00 record's BPFO line against the 6:00
/// record's, which the housing's coupling does not change (`docs/identification.md`,
/// step 8; `identify_rig --clearance`).
pub const DIAMETRAL_CLEARANCE_UM: f64 = -2.174;

/// The housing of the rig (module docs), sensor vertical (90°).
///
/// # Errors
/// Never in practice (the values are valid).
pub fn cwru_housing() -> Result<Housing, Error> {
    RigDynamics::drive_end().housing()
}

/// The EDM pit of width `size_in` inches (e.g. 0.007): [`EdgeRadius`] of length
/// `size_in · 25.4 mm`, depth [`CWRU_DEPTH_M`], sharp edges.
///
/// # Errors
/// [`Error::Parameter`] (`size_in`) unless finite and positive.
pub fn edm_pit(size_in: f64) -> Result<EdgeRadius, Error> {
    let w = bearing_kinematics::check::positive("size_in", size_in)? * INCH_M;
    Ok(EdgeRadius::new(w, CWRU_DEPTH_M, 0.0)?)
}

/// Where the rig's pits sit by default, degrees (the [`Fault`] conventions): the outer
/// race's at 6:00 (270°, the load zone's centre), the inner race's at the bottom at
/// `t = 0` (270°), the ball's facing the outer race at `t = 0` (0°).
pub fn pit_position_deg(race: Race) -> f64 {
    match race {
        Race::Outer | Race::Inner => 270.0,
        _ => 0.0,
    }
}

/// A CWRU fault as the one [`Fault`]: the EDM pit of width `size_in` inches
/// ([`edm_pit`]) on `race` at `position_deg` (degrees, [`Fault`]'s conventions; the rig's
/// own: [`pit_position_deg`]).
///
/// # Errors
/// [`Error::Parameter`] (`size_in`) unless finite and positive, (`defect_deg`) for a
/// position that is not finite.
pub fn edm_fault(race: Race, position_deg: f64, size_in: f64) -> Result<Fault, Error> {
    Ok(Fault::new(race, position_deg, edm_pit(size_in)?)?)
}

/// A simulated record of the CWRU rig (module docs), built with validated `with_*`
/// settings.
#[derive(Debug, Clone)]
pub struct CwruRig {
    end: RigEnd,
    fault: Option<Fault>,
    run: RunSettings,
    shaft_rpm: f64,
    load_n: f64,
    slip_percent: f64,
    slip_seed: u64,
    ball_axis_wander_deg: f64,
    roughness_um: f64,
    diametral_clearance_um: Option<f64>,
    rotor: bearing_model::Rotor,
    contact_patch: bool,
    dynamics: RigDynamics,
    chain: MeasurementChain,
}

/// A simulated CWRU record: the simulation and the measured sensor channel.
#[derive(Debug, Clone)]
pub struct RigRecord {
    /// The whole simulated signal, including the settling part.
    pub signal: Signal,
    /// Index of the first sample of `signal` the record starts at (after settling).
    pub from: usize,
    /// The measured sensor channel after settling, in g (what a CWRU file's `DE` holds).
    pub sensor_g: Vec<f64>,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Standard deviation of the added noise, m/s².
    pub noise_sigma_m_s2: f64,
}

impl Default for CwruRig {
    fn default() -> Self {
        Self::new()
    }
}

impl CwruRig {
    /// Default random slip of the rolling elements, rms percent of the cage speed
    /// (module docs; `docs/identification.md`, step 5: the widths of the BPFO harmonics
    /// in the squared envelope spectrum of `1797_OR_at6_7_DE12` against simulations at
    /// 0, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 1.5 and 2 %: 0.05 % matches best).
    pub const SLIP_PERCENT: f64 = 0.05;

    /// Noise density of the default chain, (m/s²)/√Hz: white noise up to 6 kHz with the
    /// RMS of `1797_Normal` decimated to 12 kHz, 0.070 727 g: `ρ = RMS/√(fs/2)` =
    /// 9.1309e-4 g/√Hz ([`crate::identify::noise_density`], `identify_rig`).
    pub const NOISE_DENSITY_M_S2: f64 = 8.954e-3;

    /// Measuring direction of the accelerometer, degrees (0° = +x = 3:00, 90° = 12:00):
    /// CWRU's drive-end sensor sits at 12:00 on the motor housing and reads vertically.
    pub const SENSOR_DIRECTION_DEG: f64 = 90.0;

    /// A healthy bearing, 1.1 s simulated of which the first 0.1 s is discarded
    /// (start-up from the static equilibrium), the default slip
    /// ([`CwruRig::SLIP_PERCENT`], slip seed 0), the default noise, seed 0.
    pub fn new() -> Self {
        Self {
            end: RigEnd::DriveEnd,
            fault: None,
            run: Self::default_run(),
            shaft_rpm: RIG_RPM,
            load_n: RIG_LOAD_N,
            slip_percent: Self::SLIP_PERCENT,
            slip_seed: 0,
            ball_axis_wander_deg: 0.0,
            roughness_um: 0.0,
            diametral_clearance_um: Some(DIAMETRAL_CLEARANCE_UM),
            rotor: bearing_model::Rotor::default(),
            contact_patch: false,
            dynamics: RigDynamics::drive_end(),
            chain: Self::default_chain(),
        }
    }

    /// The rig's run: 1.1 s at [`RIG_SAMPLE_RATE_HZ`] of which the first 0.1 s settles,
    /// the default integrator, oversampling and rolling elements ([`RunSettings::new`]).
    fn default_run() -> RunSettings {
        // valid constants: the fallback is never taken (`tests::the_default_run`)
        RunSettings::new()
            .with_sample_rate_hz(RIG_SAMPLE_RATE_HZ)
            .and_then(|r| r.with_duration_s(1.1))
            .unwrap_or_default()
    }

    /// The fan end (`cwru_rig_fe`): as [`CwruRig::new`], with the 6203, the fan end's
    /// estimated load ([`crate::fan_end::FE_LOAD_N`]), its transmission path
    /// ([`RigDynamics::fan_end`]) and its noise ([`RigEnd::default_chain`]); the
    /// measured channel is what a CWRU file's `FE` holds.
    pub fn fan_end() -> Self {
        Self::for_end(RigEnd::FanEnd)
    }

    /// The rig of `end`: [`CwruRig::new`] for the drive end, [`CwruRig::fan_end`] for the
    /// fan end.
    pub fn for_end(end: RigEnd) -> Self {
        match end {
            RigEnd::DriveEnd => Self::new(),
            RigEnd::FanEnd => Self {
                end,
                load_n: end.load_n(),
                dynamics: RigDynamics::fan_end(),
                diametral_clearance_um: None,
                chain: end.default_chain(),
                ..Self::new()
            },
        }
    }

    /// Which end of the rig: its bearing, channel and preset name ([`RigEnd`]).
    pub fn end(&self) -> RigEnd {
        self.end
    }

    /// The default measurement chain: white noise of the density identified from
    /// `1797_Normal` ([`CwruRig::NOISE_DENSITY_M_S2`]), no band limit (the 12 kHz
    /// records show no sensor roll-off below 6 kHz), no background.
    pub fn default_chain() -> MeasurementChain {
        MeasurementChain::new().with_noise(NoiseLevel::Density(Self::NOISE_DENSITY_M_S2))
    }

    /// Sets the fault (`None`: a healthy bearing, the default); a CWRU pit is
    /// [`edm_fault`].
    pub fn with_fault(mut self, fault: impl Into<Option<Fault>>) -> Self {
        self.fault = fault.into();
        self
    }

    /// Sets the simulated duration, s (it includes the settling time).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`duration_s`) unless finite and positive;
    /// [`Error::DurationTooShort`] if it does not exceed the settling time
    /// by at least 0.1 s.
    pub fn with_duration_s(mut self, duration_s: f64) -> Result<Self, Error> {
        let d = bearing_kinematics::check::positive("duration_s", duration_s)?;
        if d < self.run.settle_s() + 0.1 {
            return Err(Error::DurationTooShort {
                duration_s: d,
                settle_s: self.run.settle_s(),
            });
        }
        self.run = self.run.with_duration_s(d)?;
        Ok(self)
    }

    /// Sets the shaft speed, rpm (default [`RIG_RPM`], the 0 HP records'; CWRU's 1, 2,
    /// 3 HP records run at 1772, 1750, 1730 rpm). The transmission path and the noise
    /// were identified at 0 HP.
    ///
    /// # Errors
    /// [`Error::Parameter`] (`shaft_rpm`) unless finite and positive.
    pub fn with_shaft_rpm(mut self, rpm: f64) -> Result<Self, Error> {
        self.shaft_rpm = bearing_kinematics::check::positive("shaft_rpm", rpm)?;
        Ok(self)
    }

    /// Sets the radial load, N (default [`RIG_LOAD_N`], the 0 HP estimate).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`load_n`) unless finite and ≥ 0.
    pub fn with_load_n(mut self, load_n: f64) -> Result<Self, Error> {
        self.load_n = bearing_kinematics::check::non_negative("load_n", load_n)?;
        Ok(self)
    }

    /// Sets the random slip of the rolling elements, rms percent of the cage speed
    /// (default [`CwruRig::SLIP_PERCENT`]; `0`: none, a strictly periodic fault).
    ///
    /// # Errors
    /// [`Error::Parameter`] (`slip_percent`) unless finite and in `[0, 10]`.
    pub fn with_slip_percent(mut self, percent: f64) -> Result<Self, Error> {
        self.slip_percent = bearing_simulation::scenario::check_slip_percent(percent)?;
        Ok(self)
    }

    /// Sets the accelerometer's measuring direction, degrees in the model's convention
    /// (default [`CwruRig::SENSOR_DIRECTION_DEG`], vertical; 0° reads the horizontal
    /// 3:00–9:00 axis). The rig's housing and resonances are isotropic and their x and y
    /// motions uncoupled, so a sensor sees the part of each impact along its direction
    /// only (`docs/validation.md`, "Angular position").
    ///
    /// # Errors
    /// [`Error::Parameter`] (`sensor_direction_deg`) unless finite.
    pub fn with_sensor_direction_deg(mut self, direction_deg: f64) -> Result<Self, Error> {
        self.dynamics = self.dynamics.with_sensor_direction_deg(direction_deg)?;
        Ok(self)
    }

    /// The accelerometer's measuring direction, degrees.
    pub fn sensor_direction_deg(&self) -> f64 {
        self.dynamics.sensor_direction_deg()
    }

    /// Sets the transmission path: housing, resonance chain, sensor direction and gain
    /// (default [`RigDynamics::drive_end`], the identified one).
    pub fn with_dynamics(mut self, dynamics: RigDynamics) -> Self {
        self.dynamics = dynamics;
        self
    }

    /// The transmission path.
    pub fn dynamics(&self) -> &RigDynamics {
        &self.dynamics
    }

    /// Sets the rms latitude of a ball pit against the rolling track, degrees: the balls'
    /// wandering spin axis (`bearing_model::axis_wander`; default `0`, a fixed axis: the
    /// pit strikes at every turn, as the rig was identified). It acts on ball faults
    /// only.
    ///
    /// # Errors
    /// [`Error::Simulation`] (the model's error) naming `ball_axis_wander_deg` unless finite and in
    /// `[0, 180]`.
    pub fn with_ball_axis_wander_deg(mut self, rms_deg: f64) -> Result<Self, Error> {
        bearing_model::BallAxisWander::new(rms_deg, 0)?;
        self.ball_axis_wander_deg = rms_deg;
        Ok(self)
    }

    /// The rms latitude of a ball pit against the rolling track, degrees.
    pub fn ball_axis_wander_deg(&self) -> f64 {
        self.ball_axis_wander_deg
    }

    /// Sets the rms roughness of the races and the balls, µm (`bearing_model::surface`;
    /// default `0`, smooth surfaces, as the rig was identified), seeded with the slip's
    /// seed.
    ///
    /// # Errors
    /// The scenario's error naming `roughness_um` unless finite and in `[0, 10]`.
    pub fn with_roughness_um(mut self, rms_um: f64) -> Result<Self, Error> {
        self.roughness_um = bearing_simulation::scenario::check_roughness_um(rms_um)?;
        Ok(self)
    }

    /// The rms roughness of the races and the balls, µm.
    pub fn roughness_um(&self) -> f64 {
        self.roughness_um
    }

    /// Sets the bearing's operating diametral clearance, µm (negative: preloaded; the
    /// drive end's default is the identified [`DIAMETRAL_CLEARANCE_UM`], the fan end keeps
    /// its geometry's; `bearing_simulation::Scenario::with_diametral_clearance_um`).
    ///
    /// # Errors
    /// The scenario's error naming `diametral_clearance_um` unless finite and above the
    /// geometry's preload limit.
    pub fn with_diametral_clearance_um(mut self, clearance_um: f64) -> Result<Self, Error> {
        self.diametral_clearance_um = Some(bearing_simulation::scenario::check_clearance_um(
            &self.end.bearing(),
            clearance_um,
        )?);
        Ok(self)
    }

    /// The operating diametral clearance set, µm (`None`: the bearing's geometry's).
    pub fn diametral_clearance_um(&self) -> Option<f64> {
        self.diametral_clearance_um
    }

    /// Sets the rotor's forces on the shaft (unbalance, misalignment, the motor's
    /// magnetic pull; `bearing_model::rotor`, in user units by
    /// [`bearing_simulation::scenario::RotorForces`]; default none, as the rig was
    /// identified); their phases are drawn from the slip's seed.
    ///
    /// # Errors
    /// None; the `Result` keeps every setter alike.
    pub fn with_rotor(mut self, rotor: bearing_model::Rotor) -> Result<Self, Error> {
        self.rotor = rotor;
        Ok(self)
    }

    /// The rotor's forces on the shaft.
    pub fn rotor(&self) -> &bearing_model::Rotor {
        &self.rotor
    }

    /// `true`: every pit is seen through the finite Hertz contact
    /// (`bearing_model::contact_patch`): a pit narrower than the contact is bridged and
    /// the ball enters it gradually (default `false`, the point contact the rig was
    /// identified with).
    pub fn with_contact_patch(mut self, on: bool) -> Self {
        self.contact_patch = on;
        self
    }

    /// Whether the pits are seen through the finite contact.
    pub fn contact_patch(&self) -> bool {
        self.contact_patch
    }

    /// Sets the seed of the slip (the noise has its own, [`CwruRig::with_seed`]; the
    /// `simulate` tools and the dataset engine give both the record's seed).
    pub fn with_slip_seed(mut self, seed: u64) -> Self {
        self.slip_seed = seed;
        self
    }

    /// How the balls are modelled (default [`RollingElements::Inertial`], with which the
    /// rig was identified): [`RollingElements::QuasiStatic`] makes them massless, each
    /// its two contacts in series, for ≈ 7× fewer integration steps
    /// (`docs/model.md` §15: no ball mode, no centrifugal force; the transmission path
    /// was not re-identified for it).
    ///
    /// # Errors
    /// None (every variant is valid); the `Result` keeps every setter alike.
    pub fn with_rolling_elements(mut self, rolling: RollingElements) -> Result<Self, Error> {
        self.run = self.run.with_rolling_elements(rolling);
        Ok(self)
    }

    /// Sets the measurement chain (noise, band limit, background, seed).
    pub fn with_chain(mut self, chain: MeasurementChain) -> Self {
        self.chain = chain;
        self
    }

    /// Replaces the noise level of the chain (`None`: no noise).
    pub fn with_noise(mut self, level: Option<NoiseLevel>) -> Self {
        self.chain = match level {
            Some(l) => self.chain.with_noise(l),
            None => self.chain.without_noise(),
        };
        self
    }

    /// Adds the response to a healthy recording (the chain's background).
    pub fn with_background(mut self, background: Background) -> Self {
        self.chain = self.chain.with_background(background);
        self
    }

    /// Sets the seed of the noise (the slip has its own, [`CwruRig::with_slip_seed`]).
    pub fn with_seed(mut self, seed: u64) -> Self {
        self.chain = self.chain.with_seed(seed);
        self
    }

    /// The fault (`None`: healthy).
    pub fn fault(&self) -> Option<Fault> {
        self.fault
    }
    /// The measurement chain.
    pub fn chain(&self) -> &MeasurementChain {
        &self.chain
    }
    /// The run's settings (duration, settling time, the rig's rate, integrator, rolling
    /// elements).
    pub fn run_settings(&self) -> &RunSettings {
        &self.run
    }
    /// Simulated duration, s.
    pub fn duration_s(&self) -> f64 {
        self.run.duration_s()
    }
    /// Settling time discarded, s.
    pub fn settle_s(&self) -> f64 {
        self.run.settle_s()
    }
    /// Shaft speed, rpm.
    pub fn shaft_rpm(&self) -> f64 {
        self.shaft_rpm
    }
    /// Radial load, N.
    pub fn load_n(&self) -> f64 {
        self.load_n
    }
    /// Random slip, rms percent of the cage speed.
    pub fn slip_percent(&self) -> f64 {
        self.slip_percent
    }
    /// Seed of the slip.
    pub fn slip_seed(&self) -> u64 {
        self.slip_seed
    }
    /// How the balls are modelled.
    pub fn rolling_elements(&self) -> RollingElements {
        self.run.rolling_elements()
    }

    /// The deterministic part: the scenario of this rig and fault (noise-free).
    ///
    /// # Errors
    /// [`Error::Simulation`] (the model's error) if the model cannot be built.
    pub fn scenario(&self) -> Result<Scenario, Error> {
        let s = Scenario::new(self.end.bearing())?
            .with_housing(self.dynamics.housing()?)?
            .with_sensor_direction_deg(self.dynamics.sensor_direction_deg())?
            .with_shaft_rpm(self.shaft_rpm)?
            .with_load_n(self.load_n)?
            .with_slip_percent(self.slip_percent)?
            .with_seed(self.slip_seed)?
            .with_ball_axis_wander_deg(self.ball_axis_wander_deg)?
            .with_roughness_um(self.roughness_um)?
            .with_rotor(self.rotor)?
            .with_run(self.run.clone());
        let s = match self.diametral_clearance_um {
            Some(um) => s.with_diametral_clearance_um(um)?,
            None => s,
        };
        Ok(match &self.fault {
            None => s,
            Some(f) => s.with_shared_defect(f.race(), f.position_deg(), self.seen_profile(f)?)?,
        })
    }

    /// The depth profile of `fault`, seen through the contact when
    /// [`CwruRig::with_contact_patch`] is on (else the fault's own): the Hertz ellipse's semi-axis along the
    /// rolling direction at Stribeck's most loaded ball (`Q = 5 F_r / z`) of that race's
    /// contact (a ball pit meets both: the mean of the two), of the rig end's bearing.
    ///
    /// # Errors
    /// The model's errors.
    pub fn seen_profile(&self, fault: &Fault) -> Result<Arc<dyn DefectProfile>, Error> {
        let pit = fault.profile().shared();
        if !self.contact_patch {
            return Ok(pit);
        }
        let model = self
            .end
            .bearing()
            .builder()?
            .with_load_n(self.load_n)?
            .build()?;
        let q = 5.0 * self.load_n / model.n_balls() as f64;
        let [(_, b_out), (_, b_in)] = model.contact_semi_axes_m(q)?;
        let b = match fault.race() {
            Race::Outer => b_out,
            Race::Inner => b_in,
            _ => 0.5 * (b_out + b_in),
        };
        Ok(Arc::new(ContactPatch::new(pit, b)?))
    }

    /// Simulates the noise-free sensor response after settling, m/s² (what
    /// [`CwruRig::measure`] turns into records; simulate once, measure many times).
    ///
    /// # Errors
    /// As [`Scenario::simulate`].
    pub fn response(&self) -> Result<(Signal, usize), Error> {
        let signal = self.scenario()?.simulate()?;
        let from = self.run.first_sample();
        Ok((signal, from))
    }

    /// Measures a noise-free response (m/s²) through the chain: the record in g and the
    /// noise's σ in m/s².
    ///
    /// # Errors
    /// As [`MeasurementChain::apply`].
    pub fn measure(&self, response_m_s2: &[f64]) -> Result<(Vec<f64>, f64), Error> {
        let gain = self.dynamics.sensor_gain();
        let m = if gain == 1.0 {
            self.chain.apply(response_m_s2, RIG_SAMPLE_RATE_HZ)?
        } else {
            let scaled: Vec<f64> = response_m_s2.iter().map(|v| gain * v).collect();
            self.chain.apply(&scaled, RIG_SAMPLE_RATE_HZ)?
        };
        let g = m
            .samples
            .iter()
            .map(|v| v / STANDARD_GRAVITY_M_S2)
            .collect();
        Ok((g, m.noise_sigma))
    }

    /// Simulates and measures one record.
    ///
    /// # Errors
    /// As [`CwruRig::response`] and [`CwruRig::measure`].
    pub fn simulate(&self) -> Result<RigRecord, Error> {
        let (signal, from) = self.response()?;
        let (sensor_g, noise_sigma_m_s2) = self.measure(sensor_channel(&signal, from))?;
        Ok(RigRecord {
            signal,
            from,
            sensor_g,
            sample_rate_hz: RIG_SAMPLE_RATE_HZ,
            noise_sigma_m_s2,
        })
    }

    /// Metadata of a record of this rig (fault, duration, chain).
    pub fn metadata(&self) -> serde_json::Value {
        let mut meta = serde_json::json!({
            "preset": self.end.preset(),
            "fault": self.fault,
            "duration_s": self.run.duration_s(),
            "settle_s": self.run.settle_s(),
            "slip_percent": self.slip_percent,
            "slip_seed": self.slip_seed,
            "ball_axis_wander_deg": self.ball_axis_wander_deg,
            "roughness_um": self.roughness_um,
            "diametral_clearance_um": self.diametral_clearance_um,
            "contact_patch": self.contact_patch,
            "load_n": self.load_n,
            "sensor_direction_deg": self.dynamics.sensor_direction_deg(),
            "dynamics": self.dynamics,
            "rolling_elements": self.run.rolling_elements().name(),
            "shaft_rpm": self.shaft_rpm,
            "sample_rate_hz": RIG_SAMPLE_RATE_HZ,
            "measurement": self.chain.metadata(),
        });
        bearing_simulation::scenario::RotorForces::add_to_metadata(&self.rotor, &mut meta);
        meta
    }
}

/// The sensor channel of a simulated signal from sample `from` on, m/s² (empty for a
/// rigid housing, which has none).
pub(crate) fn sensor_channel(signal: &Signal, from: usize) -> &[f64] {
    signal
        .sensor
        .as_deref()
        .map_or(&[], |s| &s[from.min(s.len())..])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_run() {
        let r = CwruRig::new();
        let run = r.run_settings();
        assert_eq!(
            (run.duration_s(), run.settle_s(), run.sample_rate_hz()),
            (1.1, 0.1, RIG_SAMPLE_RATE_HZ)
        );
        assert_eq!(run.rolling_elements(), RollingElements::Inertial);
        assert_eq!(run.integrator(), RunSettings::new().integrator());
    }
}
