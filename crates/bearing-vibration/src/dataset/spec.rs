//! The dataset spec: what every record is, as a pure function of (spec, record id).
//!
//! A spec (TOML, or the same structure in JSON) holds a master seed, the signal
//! settings shared by every record, and one or more groups. A group fixes the fault type
//! and the bearing preset, and gives each numeric parameter as
//!
//! * a number (`rpm = 1797`): every record of the group;
//! * an array (`rpm = [1797, 1772, 1750, 1730]`): a grid axis; the group holds the
//!   Cartesian product of its axes (the last listed axis varies fastest, in the order
//!   `rpm`, `load_n`, `defect_deg`, `defect_length_m`, `defect_depth_m`, `edge_radius_m`),
//!   each grid point `repeats` times;
//! * a distribution, drawn per record from the record's own stream
//!   ([`super::seed`]): `{ uniform = [low, high] }`, `{ log_uniform = [low, high] }`,
//!   `{ normal = [mean, std] }`, `{ choice = [a, b, ...] }`.
//!
//! Records are numbered group after group: the records of group 0, then group 1, ...;
//! within a group, record `j` is grid point `j / repeats`, repetition `j % repeats`.

use std::path::Path;

use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::ser::SerializeMap;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

use bearing_kinematics::check;

use super::fault::{Fault, Race, Shape};
use super::seed::{record_seed, Draws};
use super::DatasetError;
use crate::{Bearing, Scenario};

/// One numeric parameter of a group (module docs).
#[derive(Debug, Clone, PartialEq)]
pub enum Param {
    /// The same value for every record.
    Fixed(f64),
    /// A grid axis.
    Grid(Vec<f64>),
    /// Uniform in `[low, high)`.
    Uniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Log-uniform in `[low, high)`, `0 < low < high`.
    LogUniform {
        /// Lower bound.
        low: f64,
        /// Upper bound.
        high: f64,
    },
    /// Normal with `mean` and standard deviation `std`.
    Normal {
        /// Mean.
        mean: f64,
        /// Standard deviation (≥ 0).
        std: f64,
    },
    /// One of the values, each with the same probability.
    Choice(Vec<f64>),
}

impl Param {
    /// Number of grid points (1 unless a grid).
    fn grid_len(&self) -> u64 {
        match self {
            Param::Grid(v) => v.len() as u64,
            _ => 1,
        }
    }

    /// The value at grid index `index` for a record with seed `seed`.
    fn value(&self, index: u64, seed: u64, name: &str) -> f64 {
        match self {
            Param::Fixed(v) => *v,
            Param::Grid(v) => v[index as usize],
            Param::Uniform { low, high } => low + (high - low) * Draws::new(seed, name).uniform(),
            Param::LogUniform { low, high } => {
                (low.ln() + (high.ln() - low.ln()) * Draws::new(seed, name).uniform()).exp()
            }
            Param::Normal { mean, std } => mean + std * Draws::new(seed, name).normal(),
            Param::Choice(v) => {
                let u = Draws::new(seed, name).uniform();
                v[((u * v.len() as f64) as usize).min(v.len() - 1)]
            }
        }
    }

    fn validate(&self, name: &str) -> Result<(), DatasetError> {
        let bad = |reason: &str| Err(DatasetError::invalid(name, format!("{self:?}"), reason));
        let all_finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Param::Fixed(v) if !v.is_finite() => bad("must be finite"),
            Param::Grid(v) | Param::Choice(v) if v.is_empty() => bad("needs at least one value"),
            Param::Grid(v) | Param::Choice(v) if !all_finite(v) => bad("values must be finite"),
            Param::Uniform { low, high } if !(all_finite(&[*low, *high]) && low < high) => {
                bad("needs finite bounds with low < high")
            }
            Param::LogUniform { low, high }
                if !(all_finite(&[*low, *high]) && *low > 0.0 && low < high) =>
            {
                bad("needs finite bounds with 0 < low < high")
            }
            Param::Normal { mean, std } if !(all_finite(&[*mean, *std]) && *std >= 0.0) => {
                bad("needs a finite mean and a finite std >= 0")
            }
            _ => Ok(()),
        }
    }
}

impl Serialize for Param {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let pair = |s: S, key: &str, a: f64, b: f64| {
            let mut m = s.serialize_map(Some(1))?;
            m.serialize_entry(key, &[a, b])?;
            m.end()
        };
        match self {
            Param::Fixed(v) => s.serialize_f64(*v),
            Param::Grid(v) => v.serialize(s),
            Param::Uniform { low, high } => pair(s, "uniform", *low, *high),
            Param::LogUniform { low, high } => pair(s, "log_uniform", *low, *high),
            Param::Normal { mean, std } => pair(s, "normal", *mean, *std),
            Param::Choice(v) => {
                let mut m = s.serialize_map(Some(1))?;
                m.serialize_entry("choice", v)?;
                m.end()
            }
        }
    }
}

impl<'de> Deserialize<'de> for Param {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ParamVisitor)
    }
}

struct ParamVisitor;

impl<'de> Visitor<'de> for ParamVisitor {
    type Value = Param;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(
            "a number, an array of numbers (a grid axis), or a table with one of \
             `uniform = [low, high]`, `log_uniform = [low, high]`, `normal = [mean, std]`, \
             `choice = [values]`",
        )
    }

    fn visit_f64<E: de::Error>(self, v: f64) -> Result<Param, E> {
        Ok(Param::Fixed(v))
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<Param, E> {
        Ok(Param::Fixed(v as f64))
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<Param, E> {
        Ok(Param::Fixed(v as f64))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Param, A::Error> {
        let mut v = Vec::new();
        while let Some(x) = seq.next_element::<f64>()? {
            v.push(x);
        }
        Ok(Param::Grid(v))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Param, A::Error> {
        const KINDS: &[&str] = &["uniform", "log_uniform", "normal", "choice"];
        let key: String = map
            .next_key()?
            .ok_or_else(|| de::Error::invalid_length(0, &self))?;
        let values: Vec<f64> = map.next_value()?;
        if map.next_key::<String>()?.is_some() {
            return Err(de::Error::custom(
                "a distribution table has exactly one key (uniform, log_uniform, normal or choice)",
            ));
        }
        let two = |values: &[f64]| match values {
            [a, b] => Ok((*a, *b)),
            _ => Err(de::Error::invalid_length(values.len(), &"two numbers")),
        };
        match key.as_str() {
            "uniform" => two(&values).map(|(low, high)| Param::Uniform { low, high }),
            "log_uniform" => two(&values).map(|(low, high)| Param::LogUniform { low, high }),
            "normal" => two(&values).map(|(mean, std)| Param::Normal { mean, std }),
            "choice" => Ok(Param::Choice(values)),
            other => Err(de::Error::unknown_variant(other, KINDS)),
        }
    }
}

/// A channel written for every record.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    /// Horizontal acceleration of the inner race, m/s².
    Ax,
    /// Vertical acceleration of the inner race, m/s² (positive up).
    Ay,
}

impl Channel {
    /// The array name in the shard files (`ax`, `ay`).
    pub fn name(self) -> &'static str {
        match self {
            Channel::Ax => "ax",
            Channel::Ay => "ay",
        }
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
    /// Length of each record, s (after the settling time).
    duration_s: f64,
    /// Output sample rate, Hz.
    sample_rate_hz: f64,
    /// Simulated first and dropped (start-up transient from the static state), s.
    #[serde(default = "default_settle_s")]
    settle_s: f64,
    /// The channels written.
    #[serde(default = "default_channels")]
    channels: Vec<Channel>,
    /// Element type of the signal arrays.
    #[serde(default)]
    dtype: Dtype,
    /// Oversampling factor of the simulation (absent: automatic, see `Scenario`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    oversampling: Option<usize>,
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
    /// Record length, s.
    pub fn duration_s(&self) -> f64 {
        self.duration_s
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
    /// Samples per record: `round(duration_s · fs)`.
    pub fn samples(&self) -> usize {
        (self.duration_s * self.sample_rate_hz).round() as usize
    }
    /// Index of the first kept sample: `round(settle_s · fs)`.
    pub fn first_sample(&self) -> usize {
        (self.settle_s * self.sample_rate_hz).round() as usize
    }

    fn validate(&self) -> Result<(), DatasetError> {
        check::positive("signal.duration_s", self.duration_s)?;
        check::positive("signal.sample_rate_hz", self.sample_rate_hz)?;
        check::non_negative("signal.settle_s", self.settle_s)?;
        if self.samples() == 0 {
            return Err(DatasetError::invalid(
                "signal.duration_s",
                self.duration_s,
                "gives no sample at this sample rate",
            ));
        }
        if self.channels.is_empty() {
            return Err(DatasetError::invalid(
                "signal.channels",
                "[]",
                "name at least one channel",
            ));
        }
        if self.oversampling == Some(0) {
            return Err(DatasetError::invalid(
                "signal.oversampling",
                0,
                "must be >= 1 (1 = point sampling)",
            ));
        }
        Ok(())
    }
}

/// The fault of a group's records.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FaultType {
    /// A healthy bearing.
    #[default]
    None,
    /// An outer-race defect.
    Outer,
    /// An inner-race defect (turning with the shaft).
    Inner,
    /// A defect on ball 0.
    Ball,
}

impl FaultType {
    /// The label written to the metadata table (`none`, `outer`, `inner`, `ball`).
    pub fn name(self) -> &'static str {
        match self.race() {
            None => "none",
            Some(r) => r.name(),
        }
    }

    /// The race of the defect (`None` for a healthy bearing).
    pub fn race(self) -> Option<Race> {
        match self {
            FaultType::None => None,
            FaultType::Outer => Some(Race::Outer),
            FaultType::Inner => Some(Race::Inner),
            FaultType::Ball => Some(Race::Ball),
        }
    }
}

/// The grid axes of a group, in their fixed order (the last varies fastest).
const AXES: [&str; 6] = [
    "rpm",
    "load_n",
    "defect_deg",
    "defect_length_m",
    "defect_depth_m",
    "edge_radius_m",
];

/// A group of records with one fault type and one bearing preset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Group {
    /// Class label written to the metadata table.
    label: String,
    /// Fault type.
    #[serde(default)]
    fault: FaultType,
    /// Bearing preset (`cwru_6205`, `paper_table_i`).
    #[serde(default = "default_preset")]
    preset: String,
    /// Records per grid point.
    #[serde(default = "one")]
    repeats: u64,
    /// Shaft speed, rpm (absent: the preset's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    rpm: Option<Param>,
    /// Radial load, N (absent: the preset's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    load_n: Option<Param>,
    /// Defect position, degrees (required for a defect).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    defect_deg: Option<Param>,
    /// Defect length, m (absent: the paper's 4 mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    defect_length_m: Option<Param>,
    /// Defect depth, m (absent: the paper's 0.4 mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    defect_depth_m: Option<Param>,
    /// Edge radius of the `edge_radius` shape, m (absent: the paper's 0.5 mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    edge_radius_m: Option<Param>,
    /// Defect shape.
    #[serde(default)]
    shape: Shape,
}

impl Group {
    /// The parameters in [`AXES`] order.
    fn params(&self) -> [&Option<Param>; 6] {
        [
            &self.rpm,
            &self.load_n,
            &self.defect_deg,
            &self.defect_length_m,
            &self.defect_depth_m,
            &self.edge_radius_m,
        ]
    }

    fn records(&self) -> Option<u64> {
        self.params()
            .iter()
            .flat_map(|p| p.as_ref())
            .try_fold(self.repeats, |n, p| n.checked_mul(p.grid_len()))
    }
}

/// A parsed and validated spec (module docs; the format is in `docs/dataset.md`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Free text, recorded in the manifest.
    #[serde(default)]
    name: String,
    /// The master seed (0 ..= 2⁶³ − 1 in TOML).
    master_seed: u64,
    /// Records per shard file.
    #[serde(default = "default_records_per_shard")]
    records_per_shard: u64,
    /// Signal settings.
    signal: SignalSpec,
    /// The groups.
    #[serde(rename = "group")]
    groups: Vec<Group>,
    /// First record id of each group, then the total.
    #[serde(skip)]
    starts: Vec<u64>,
    /// Each group's preset speed (rpm) and load (N), used where the group gives none.
    #[serde(skip)]
    preset_defaults: Vec<(f64, f64)>,
}

/// Everything the spec says about one record.
#[derive(Debug, Clone, PartialEq)]
pub struct Record {
    /// Record id, `0 .. n_records`.
    pub id: u64,
    /// The record's seed ([`super::seed::record_seed`]).
    pub seed: u64,
    /// Index of its group.
    pub group: usize,
    /// Class label (the group's).
    pub label: String,
    /// Fault type.
    pub fault_type: FaultType,
    /// Bearing preset.
    pub preset: String,
    /// Shaft speed, rpm.
    pub rpm: f64,
    /// Radial load, N.
    pub load_n: f64,
    /// The defect, if any.
    pub fault: Option<Fault>,
}

impl Spec {
    /// Parses and validates a TOML spec.
    ///
    /// # Errors
    /// [`DatasetError::Toml`] with line and column for a syntax error, an unknown field or
    /// a wrong type; [`DatasetError::Invalid`] for a value out of range.
    pub fn from_toml_str(text: &str) -> Result<Self, DatasetError> {
        toml::from_str::<Spec>(text)?.validated()
    }

    /// Parses and validates a JSON spec (same structure as the TOML one).
    ///
    /// # Errors
    /// As [`Spec::from_toml_str`], with [`DatasetError::Json`].
    pub fn from_json_str(text: &str) -> Result<Self, DatasetError> {
        serde_json::from_str::<Spec>(text)?.validated()
    }

    /// Reads a spec file: JSON if its extension is `.json`, TOML otherwise.
    ///
    /// # Errors
    /// [`DatasetError::Io`] if it cannot be read, otherwise as [`Spec::from_toml_str`].
    pub fn from_path(path: impl AsRef<Path>) -> Result<Self, DatasetError> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(DatasetError::io(path))?;
        if path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"))
        {
            Self::from_json_str(&text)
        } else {
            Self::from_toml_str(&text)
        }
    }

    fn validated(mut self) -> Result<Self, DatasetError> {
        self.signal.validate()?;
        if self.records_per_shard == 0 {
            return Err(DatasetError::invalid(
                "records_per_shard",
                0,
                "must be >= 1",
            ));
        }
        if self.groups.is_empty() {
            return Err(DatasetError::invalid(
                "group",
                "[]",
                "the spec needs at least one [[group]]",
            ));
        }
        let mut starts = vec![0u64];
        for (gi, g) in self.groups.iter().enumerate() {
            let field = |f: &str| format!("group[{gi}].{f}");
            if g.repeats == 0 {
                return Err(DatasetError::invalid(field("repeats"), 0, "must be >= 1"));
            }
            for (name, p) in AXES.iter().zip(g.params()) {
                if let Some(p) = p {
                    p.validate(&field(name))?;
                }
            }
            match g.fault.race() {
                None => {
                    if let Some(name) = AXES[2..]
                        .iter()
                        .zip(&g.params()[2..])
                        .find_map(|(n, p)| p.as_ref().map(|_| n))
                    {
                        return Err(DatasetError::invalid(
                            field(name),
                            "given",
                            "a group with fault = \"none\" has no defect",
                        ));
                    }
                }
                Some(_) => {
                    if g.defect_deg.is_none() {
                        return Err(DatasetError::invalid(
                            field("defect_deg"),
                            "missing",
                            "a defect needs its position",
                        ));
                    }
                }
            }
            let n = g.records().ok_or_else(|| {
                DatasetError::invalid(
                    field("repeats"),
                    g.repeats,
                    "the group's record count overflows 64 bits",
                )
            })?;
            let last = *starts.last().unwrap_or(&0);
            starts.push(last.checked_add(n).ok_or_else(|| {
                DatasetError::invalid("group", gi, "the record count overflows 64 bits")
            })?);
            let s =
                Scenario::new(Bearing::from_name(&g.preset).map_err(|e| {
                    DatasetError::invalid(field("preset"), &g.preset, e.to_string())
                })?)?;
            self.preset_defaults.push((s.shaft_rpm(), s.load_n()));
        }
        self.starts = starts;
        Ok(self)
    }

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

    /// Number of records.
    pub fn n_records(&self) -> u64 {
        *self.starts.last().unwrap_or(&0)
    }

    /// Records per shard file.
    pub fn records_per_shard(&self) -> u64 {
        self.records_per_shard
    }

    /// Number of shard files: `ceil(n_records / records_per_shard)`.
    pub fn n_shards(&self) -> u64 {
        self.n_records().div_ceil(self.records_per_shard)
    }

    /// The record ids of shard file `shard`.
    pub fn shard_ids(&self, shard: u64) -> std::ops::Range<u64> {
        let start = (shard * self.records_per_shard).min(self.n_records());
        start..(start + self.records_per_shard).min(self.n_records())
    }

    /// Record `id` (a pure function of the spec and `id`; module docs).
    ///
    /// # Errors
    /// [`DatasetError::Invalid`] if `id >= n_records`.
    pub fn record(&self, id: u64) -> Result<Record, DatasetError> {
        if id >= self.n_records() {
            return Err(DatasetError::invalid(
                "id",
                id,
                format!("the spec has {} records", self.n_records()),
            ));
        }
        let gi = self.starts.partition_point(|&s| s <= id) - 1;
        let g = &self.groups[gi];
        let seed = record_seed(self.master_seed, id);
        // Grid indices, the last axis fastest.
        let mut point = (id - self.starts[gi]) / g.repeats;
        let mut index = [0u64; 6];
        for (i, p) in g.params().iter().enumerate().rev() {
            let len = p.as_ref().map_or(1, Param::grid_len);
            index[i] = point % len;
            point /= len;
        }
        let value = |i: usize, default: f64| {
            g.params()[i]
                .as_ref()
                .map_or(default, |p| p.value(index[i], seed, AXES[i]))
        };
        let (rpm0, load0) = self.preset_defaults[gi];
        let fault = g.fault.race().map(|race| {
            let paper = Fault::paper(race, 0.0);
            Fault::new(
                race,
                value(2, f64::NAN),
                g.shape,
                value(3, paper.defect_length_m()),
                value(4, paper.defect_depth_m()),
                value(5, paper.edge_radius_m().unwrap_or(f64::NAN)),
            )
        });
        Ok(Record {
            id,
            seed,
            group: gi,
            label: g.label.clone(),
            fault_type: g.fault,
            preset: g.preset.clone(),
            rpm: value(0, rpm0),
            load_n: value(1, load0),
            fault,
        })
    }
}

impl Record {
    /// The scenario of this record under the spec's signal settings: the settling time
    /// plus the record's duration, at the spec's sample rate.
    ///
    /// # Errors
    /// [`crate::Error`] for a value the scenario rejects (e.g. a drawn speed ≤ 0).
    pub fn scenario(&self, signal: &SignalSpec) -> Result<Scenario, crate::Error> {
        let mut s = Scenario::new(Bearing::from_name(&self.preset)?)?
            .with_shaft_rpm(self.rpm)?
            .with_load_n(self.load_n)?
            .with_duration_s(signal.settle_s + signal.duration_s)?
            .with_sample_rate_hz(signal.sample_rate_hz)?;
        if let Some(q) = signal.oversampling {
            s = s.with_oversampling(q)?;
        }
        match &self.fault {
            Some(f) => f.add_to(s),
            None => Ok(s),
        }
    }

    /// Simulates the record: one row of `signal.samples()` values per channel, after the
    /// settling time.
    ///
    /// # Errors
    /// As [`Record::scenario`] and [`Scenario::simulate`].
    pub fn simulate(&self, signal: &SignalSpec) -> Result<Vec<Vec<f64>>, crate::Error> {
        let sim = self.scenario(signal)?.simulate()?;
        let (from, n) = (signal.first_sample(), signal.samples());
        let cut = |v: &[f64]| -> Result<Vec<f64>, crate::Error> {
            v.get(from..from + n).map(<[f64]>::to_vec).ok_or_else(|| {
                crate::Error::InvalidParameter {
                    name: "duration_s",
                    value: signal.duration_s.to_string(),
                    reason: format!("the run gave {} samples, {} needed", v.len(), from + n),
                }
            })
        };
        signal
            .channels
            .iter()
            .map(|c| match c {
                Channel::Ax => cut(&sim.ax),
                Channel::Ay => cut(&sim.ay),
            })
            .collect()
    }
}
