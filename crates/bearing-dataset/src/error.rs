//! The dataset engine's error type: the lower errors are kept as sources.

use std::path::PathBuf;

/// Everything that can go wrong while reading a spec or writing a dataset.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum DatasetError {
    /// The TOML spec does not parse or does not match the format (the message gives the
    /// line, the column and the field).
    #[error("spec: {0}")]
    Toml(#[from] toml::de::Error),
    /// The JSON spec does not parse or does not match the format, or a JSON document
    /// could not be written.
    #[error("spec (JSON): {0}")]
    Json(#[from] serde_json::Error),
    /// A spec value or an argument is out of range.
    #[error("invalid `{name}` = {value}: {reason}")]
    Invalid {
        /// The field (`group[1].rpm`, `signal.duration_s`, `shard`, ...).
        name: String,
        /// The rejected value.
        value: String,
        /// What is required.
        reason: String,
    },
    /// A signal setting is out of range.
    #[error(transparent)]
    Parameter(#[from] bearing_kinematics::ParameterError),
    /// Record `id` cannot be built or simulated.
    #[error("record {id}: {source}")]
    Record {
        /// The record's id.
        id: u64,
        /// Why.
        #[source]
        source: RecordError,
    },
    /// A file of the dataset cannot be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// The output folder holds a dataset made from another spec (or another version).
    #[error(
        "{} describes another dataset than this spec (different spec or generator \
         version): write to a new folder, or delete the old dataset first",
        path.display()
    )]
    ManifestMismatch {
        /// The manifest file found.
        path: PathBuf,
    },
    /// The metadata table could not be encoded.
    #[error("metadata table: {0}")]
    Parquet(#[from] parquet::errors::ParquetError),
    /// A shard file could not be written.
    #[error(transparent)]
    Write(#[from] bearing_io::Error),
    /// A record's rig or measurement chain could not be built.
    #[error(transparent)]
    Rig(#[from] bearing_rig::Error),
    /// A record's scenario could not be built or run.
    #[error(transparent)]
    Simulation(#[from] bearing_simulation::Error),
}

/// Why one record cannot be built or simulated.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RecordError {
    /// Its rig or measurement chain rejected a value (a drawn width ≤ 0, ...).
    #[error(transparent)]
    Rig(#[from] bearing_rig::Error),
    /// Its scenario rejected a value (a drawn speed ≤ 0, ...) or its run failed.
    #[error(transparent)]
    Simulation(#[from] bearing_simulation::Error),
    /// A channel that needs a sensor (`DE`, `sensor`) asked of a preset without one.
    #[error("`channels`: `{channel}` needs a sensor channel, and preset `{preset}` has none")]
    NoSensor {
        /// The channel asked for.
        channel: &'static str,
        /// The record's preset.
        preset: String,
    },
    /// The run gave fewer samples than the record needs.
    #[error("`record_s` = {record_s}: the run gave {samples} samples, {needed} needed")]
    ShortRun {
        /// The spec's record length, s.
        record_s: f64,
        /// Samples the run gave.
        samples: usize,
        /// Samples needed.
        needed: usize,
    },
}

impl DatasetError {
    /// An invalid spec value or argument.
    pub(crate) fn invalid(
        name: impl Into<String>,
        value: impl std::fmt::Display,
        reason: impl Into<String>,
    ) -> Self {
        DatasetError::Invalid {
            name: name.into(),
            value: value.to_string(),
            reason: reason.into(),
        }
    }

    /// An I/O error on `path`.
    pub(crate) fn io(path: impl Into<PathBuf>) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| DatasetError::Io { path, source }
    }
}
