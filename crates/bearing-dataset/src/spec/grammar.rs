//! The spec file's tables and names, with their serde form (unknown fields are errors).
//!
//! * [`Spec`]: name, master seed, records per shard, `[signal]`, `[[group]]`;
//! * [`SignalSpec`]: the settings shared by every record: duration and settling time
//!   (s), sample rate (Hz), channels, element type, oversampling;
//! * [`Group`]: label, fault, preset, repeats, and every numeric field as a [`Param`];
//! * the names a file uses: [`Channel`], [`Dtype`], and the fault's race and shape
//!   (`bearing_model::Race`, [`Shape`]).
//!
//! What a field may hold is checked in `validate`.

use serde::{Deserialize, Serialize};

use super::param::Param;
use bearing_model::RollingElements;
use bearing_model::{Race, Shape};
use bearing_rig::fan_end::RigEnd;
use bearing_rig::is_cwru_rig;
#[cfg(doc)]
use bearing_rig::CwruRig;
use bearing_simulation::RunSettings;

/// A channel written for every record.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    /// Horizontal acceleration of the inner race, m/s².
    Ax,
    /// Vertical acceleration of the inner race, m/s² (positive up).
    Ay,
    /// `cwru_rig` only: the measured sensor channel, g (noise and background included;
    /// what a CWRU file's `DE` holds).
    #[serde(rename = "DE")]
    De,
    /// `cwru_rig_fe` only: the measured sensor channel of the fan end, g (what a CWRU
    /// file's `FE` holds).
    #[serde(rename = "FE")]
    Fe,
    /// `cwru_rig`, `cwru_rig_fe`: the simulated sensor signal, m/s² (before the
    /// measurement chain).
    Sensor,
}

impl Channel {
    /// The array name in the shard files (`ax`, `ay`, `DE`, `FE`, `sensor`).
    pub fn name(self) -> &'static str {
        match self {
            Channel::Ax => "ax",
            Channel::Ay => "ay",
            Channel::De => "DE",
            Channel::Fe => "FE",
            Channel::Sensor => "sensor",
        }
    }

    /// Whether the channel needs the sensor of a rig preset (`cwru_rig`, `cwru_rig_fe`).
    pub fn needs_sensor(self) -> bool {
        matches!(self, Channel::De | Channel::Fe | Channel::Sensor)
    }

    /// The rig end whose measured channel this is: `DE` the drive end's, `FE` the fan
    /// end's (`None` for the others, which any rig, or any preset, has).
    pub fn rig_end(self) -> Option<RigEnd> {
        RigEnd::ALL.into_iter().find(|e| e.channel() == self.name())
    }
}

/// The element type of the signal arrays.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Dtype {
    /// 32-bit floats (half the size; the integration tolerance is far coarser).
    #[default]
    Float32,
    /// 64-bit floats, the simulation's own values.
    Float64,
}

/// The signal settings shared by every record.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignalSpec {
    /// Length of each record, s (after the settling time; required).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) record_s: Option<f64>,
    /// The key of 0.1 for the record's length, now `record_s` (`duration_s` is the
    /// simulated time, the settling included, everywhere else): an error naming the new
    /// key when given.
    #[serde(default, skip_serializing)]
    pub(super) duration_s: Option<f64>,
    /// Output sample rate, Hz.
    pub(super) sample_rate_hz: f64,
    /// Simulated first and dropped (start-up transient from the static state), s.
    #[serde(default = "default_settle_s")]
    pub(super) settle_s: f64,
    /// The channels written.
    #[serde(default = "default_channels")]
    pub(super) channels: Vec<Channel>,
    /// Element type of the signal arrays.
    #[serde(default)]
    pub(super) dtype: Dtype,
    /// Oversampling factor of the simulation (absent: automatic, see `Scenario`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) oversampling: Option<usize>,
}

fn default_settle_s() -> f64 {
    0.1
}
fn default_channels() -> Vec<Channel> {
    vec![Channel::Ay]
}
fn default_records_per_shard() -> u64 {
    32
}
fn default_preset() -> String {
    "cwru_6205".into()
}
fn one() -> u64 {
    1
}

impl SignalSpec {
    /// Record length after the settling time, s.
    pub fn record_s(&self) -> f64 {
        self.record_s.unwrap_or(f64::NAN)
    }
    /// Simulated duration, s: the settling time plus the record's length.
    pub fn duration_s(&self) -> f64 {
        self.settle_s + self.record_s()
    }
    /// The records' run settings ([`RunSettings`]): the spec's duration (settling plus
    /// record), settling time, sample rate and oversampling, the default integrator, and
    /// the rolling elements `rolling`.
    ///
    /// # Errors
    /// The setters' [`bearing_simulation::Error::Parameter`] (validated specs pass).
    pub fn run_settings(
        &self,
        rolling: RollingElements,
    ) -> Result<RunSettings, bearing_simulation::Error> {
        let run = RunSettings::new()
            .with_settle_s(self.settle_s)?
            .with_duration_s(self.duration_s())?
            .with_sample_rate_hz(self.sample_rate_hz)?
            .with_rolling_elements(rolling);
        match self.oversampling {
            Some(q) => run.with_oversampling(q),
            None => Ok(run),
        }
    }
    /// Sample rate, Hz.
    pub fn sample_rate_hz(&self) -> f64 {
        self.sample_rate_hz
    }
    /// Settling time simulated and dropped, s.
    pub fn settle_s(&self) -> f64 {
        self.settle_s
    }
    /// The channels written.
    pub fn channels(&self) -> &[Channel] {
        &self.channels
    }
    /// Element type.
    pub fn dtype(&self) -> Dtype {
        self.dtype
    }
    /// Oversampling factor (`None`: automatic).
    pub fn oversampling(&self) -> Option<usize> {
        self.oversampling
    }
    /// Samples per record: `round(record_s · fs)`.
    pub fn samples(&self) -> usize {
        (self.record_s() * self.sample_rate_hz).round() as usize
    }
    /// Index of the first kept sample: `round(settle_s · fs)`.
    pub fn first_sample(&self) -> usize {
        (self.settle_s * self.sample_rate_hz).round() as usize
    }
}

/// A group's `fault` field: `none` (a healthy bearing) or a race's label
/// ([`Race::LABELS`]; `ball` is ball 0).
mod race_or_none {
    use bearing_model::Race;
    use serde::{de::Error as _, Deserialize, Deserializer, Serializer};

    const NAMES: [&str; 4] = ["none", Race::LABELS[0], Race::LABELS[1], Race::LABELS[2]];

    pub(super) fn serialize<S: Serializer>(race: &Option<Race>, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(race.map_or(NAMES[0], Race::label))
    }

    pub(super) fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<Race>, D::Error> {
        let name = String::deserialize(d)?;
        match Race::from_label(&name) {
            Some(race) => Ok(Some(race)),
            None if name == NAMES[0] => Ok(None),
            None => Err(D::Error::unknown_variant(&name, &NAMES)),
        }
    }
}

/// A group of records with one fault type and one bearing preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Group {
    /// Class label written to the metadata table.
    pub(super) label: String,
    /// The race of the group's defect (`fault = "none"`, the default: healthy).
    #[serde(default, with = "race_or_none")]
    pub(super) fault: Option<Race>,
    /// Bearing preset (`cwru_6205`, `paper_table_i`).
    #[serde(default = "default_preset")]
    pub(super) preset: String,
    /// Records per grid point.
    #[serde(default = "one")]
    pub(super) repeats: u64,
    /// Shaft speed, rpm (absent: the preset's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) rpm: Option<Param>,
    /// Radial load, N (absent: the preset's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) load_n: Option<Param>,
    /// Defect position, degrees (required for a defect).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) defect_deg: Option<Param>,
    /// Defect length, m (absent: the paper's 4 mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) defect_length_m: Option<Param>,
    /// Defect depth, m (absent: the paper's 0.4 mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) defect_depth_m: Option<Param>,
    /// Edge radius of the `edge_radius` shape, m (absent: the paper's 0.5 mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) edge_radius_m: Option<Param>,
    /// Defect shape.
    #[serde(default)]
    pub(super) shape: Shape,
    /// Random slip, rms percent of the cage speed (absent: the preset's, 0; `cwru_rig`:
    /// [`CwruRig::SLIP_PERCENT`]); drawn from the record's seed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) slip_percent: Option<Param>,
    /// `cwru_rig`: width of the EDM pits, inches (absent: 0.007).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) cwru_size_in: Option<Param>,
    /// `cwru_rig`: sensor noise at this SNR, dB relative to the simulated sensor
    /// signal's RMS (absent: the preset's noise).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) noise_snr_db: Option<Param>,
    /// `cwru_rig`: white sensor noise of this density, (m/s²)/√Hz (absent: the preset's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) noise_density: Option<Param>,
    /// `cwru_rig`: no noise on the sensor channel.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub(super) no_noise: bool,
    /// `cwru_rig`: every pit seen through the finite Hertz contact
    /// ([`CwruRig::with_contact_patch`]).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub(super) contact_patch: bool,
    /// `cwru_rig`: a healthy recording `FILE.npz[:KEY]` in g added to the sensor channel.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) background: Option<String>,
    /// The rms latitude of a ball pit against the rolling track, degrees: the balls'
    /// wandering spin axis (absent: 0, a fixed axis); seeded with the record's seed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) ball_axis_wander_deg: Option<Param>,
    /// `cwru_rig`: healthy recordings `FILE.npz[:KEY]` in g, one drawn per record (each
    /// with the same probability) and added to the sensor channel; excludes
    /// `background`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) backgrounds: Option<Vec<String>>,
    /// `cwru_rig`: where the background starts, a fraction in `[0, 1]` of the room the
    /// recording leaves (absent: its start).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) background_offset: Option<Param>,
    /// The rms roughness of both races and every ball, µm (absent: 0, smooth surfaces;
    /// `bearing_model::surface`); seeded with the record's seed.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) roughness_um: Option<Param>,
    /// The bearing's operating diametral clearance, µm (negative: preloaded; absent: the
    /// preset's, on `cwru_rig` the identified [`bearing_rig::DIAMETRAL_CLEARANCE_UM`],
    /// otherwise the geometry's; `Scenario::with_diametral_clearance_um`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) diametral_clearance_um: Option<Param>,
    /// The rotor's unbalance, g·mm (absent: 0; `bearing_model::rotor`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) unbalance_g_mm: Option<Param>,
    /// The misalignment's 2× force, N (absent: 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) misalignment_n: Option<Param>,
    /// The misalignment's 4× force, N (absent: 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) misalignment_4x_n: Option<Param>,
    /// The motor's magnetic pull at twice the mains frequency, N (absent: 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) mains_pull_n: Option<Param>,
    /// The mains frequency, Hz (absent: 60).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) mains_hz: Option<Param>,
    /// `cwru_rig`: the housing's effective mass, kg (absent: the identified one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) housing_mass_kg: Option<Param>,
    /// `cwru_rig`: the housing mode's natural frequency, Hz (absent: the identified one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) housing_frequency_hz: Option<Param>,
    /// `cwru_rig`: the housing mode's damping ratio (absent: the identified one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) housing_damping_ratio: Option<Param>,
    /// `cwru_rig`: the scale of the resonance chain's natural frequencies (absent: 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) resonance_frequency_scale: Option<Param>,
    /// `cwru_rig`: the scale of the resonance chain's damping ratios (absent: 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) resonance_damping_scale: Option<Param>,
    /// `cwru_rig`: the ratio of the resonance links' natural frequencies across and along
    /// their principal axis, in `[0.2, 5]` (absent: the preset's,
    /// [`bearing_rig::RESONANCE_FREQUENCY_RATIO`] at the drive end, 1 at the fan end).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) resonance_frequency_ratio: Option<Param>,
    /// `cwru_rig`: the direction of the resonance links' principal axis, degrees from +x
    /// (absent: the preset's, [`bearing_rig::RESONANCE_AXIS_DEG`] at the drive end, 0 at
    /// the fan end).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) resonance_axis_deg: Option<Param>,
    /// `cwru_rig`: the accelerometer's direction, degrees (absent: 90, vertical).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) sensor_direction_deg: Option<Param>,
    /// `cwru_rig`: the sensor's gain over its calibrated sensitivity (absent: 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) sensor_gain: Option<Param>,
    /// How the balls are modelled: `inertial` (absent: the default, one radial degree of
    /// freedom each) or `quasi_static` (massless balls, `docs/model.md` §15: several
    /// times faster).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub(super) rolling_elements: Option<String>,
}

impl Group {
    /// Whether the group's preset is the sensor preset `cwru_rig`.
    pub(super) fn is_rig(&self) -> bool {
        is_cwru_rig(&self.preset)
    }

    /// The rig end of a rig group (`None` for a model preset).
    pub(super) fn rig_end(&self) -> Option<RigEnd> {
        RigEnd::from_preset(&self.preset)
    }

    /// The rolling-element model (validated by [`Spec::validate`]).
    pub(super) fn rolling_elements(&self) -> RollingElements {
        self.rolling_elements
            .as_deref()
            .and_then(RollingElements::from_name)
            .unwrap_or_default()
    }
}

/// A parsed and validated spec (module docs; the format is in `docs/dataset.md`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Free text, recorded in the manifest.
    #[serde(default)]
    pub(super) name: String,
    /// The master seed (0 ..= 2⁶³ − 1 in TOML).
    pub(super) master_seed: u64,
    /// Records per shard file.
    #[serde(default = "default_records_per_shard")]
    pub(super) records_per_shard: u64,
    /// Signal settings.
    pub(super) signal: SignalSpec,
    /// The groups.
    #[serde(rename = "group")]
    pub(super) groups: Vec<Group>,
    /// First record id of each group, then the total.
    #[serde(skip)]
    pub(super) starts: Vec<u64>,
    /// Each group's preset speed (rpm) and load (N), used where the group gives none.
    #[serde(skip)]
    pub(super) preset_defaults: Vec<(f64, f64)>,
}

impl Spec {
    /// The spec's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The master seed.
    pub fn master_seed(&self) -> u64 {
        self.master_seed
    }

    /// The signal settings.
    pub fn signal(&self) -> &SignalSpec {
        &self.signal
    }

    /// Records per shard file.
    pub fn records_per_shard(&self) -> u64 {
        self.records_per_shard
    }
}
