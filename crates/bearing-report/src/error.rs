//! The report's error type: the lower crates' errors nested, plus the report's own.

/// An error of reading a record, diagnosing it, or drawing and writing its figures.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read or written: the operating system's error
    /// (`Io(bearing_io::Error::Io(..))`: not found, permission denied, disk full, ...) or
    /// a record's content (`Io(bearing_io::Error::Format(..))`: malformed or unsupported).
    #[error(transparent)]
    Io(#[from] bearing_io::Error),
    /// The signal processing rejected its input.
    #[error("diagnostics error: {0}")]
    Diagnostics(#[from] diagnostics::DiagnosticsError),
    /// A parameter is out of range (the message names it and its value).
    #[error(transparent)]
    Parameter(#[from] bearing_kinematics::ParameterError),
    /// A bearing designation the catalogue does not know.
    #[error(transparent)]
    UnknownBearing(#[from] bearing_kinematics::catalogue::UnknownBearing),
    /// JSON serialisation failed.
    #[error("JSON error: {0}")]
    Json(#[from] serde_json::Error),
    /// A figure could not be drawn: the plotting crate's error.
    #[error("plotting error: {0}")]
    Plot(#[from] PlotError),
    /// A dB range whose low end is not below its high end.
    #[error("`db_range` = ({low_db}, {high_db}): needs low_db < high_db")]
    DbRange {
        /// The low end, dB.
        low_db: f64,
        /// The high end, dB.
        high_db: f64,
    },
    /// A recording's sample is NaN or infinite.
    #[error("`samples[{index}]` = {value}: every sample must be finite")]
    NonFiniteSample {
        /// Its index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A recording without samples.
    #[error("`samples` = []: a recording needs samples")]
    NoSamples,
    /// A blank unit name.
    #[error("`unit` = {unit:?}: name the unit of the samples, e.g. g or m/s²")]
    BlankUnit {
        /// The unit given.
        unit: String,
    },
    /// A shaft angle sampled at another rate than the recording.
    #[error("`shaft_angle` sampled at {angle_hz} Hz: must be sampled at the recording's rate, {recording_hz} Hz")]
    ShaftAngleRate {
        /// The angle's sample rate, Hz.
        angle_hz: f64,
        /// The recording's sample rate, Hz.
        recording_hz: f64,
    },
    /// A figure panel whose `x` and `y` are empty or of different lengths.
    #[error("`panel`: x.len() = {x_len}, y.len() = {y_len}: x and y must be non-empty and of equal length")]
    PanelLengths {
        /// Length of `x`.
        x_len: usize,
        /// Length of `y`.
        y_len: usize,
    },
    /// Paths that hold no record file.
    #[error("`paths` = {paths:?}: hold no record file ({})", bearing_io::SIGNAL_EXTENSIONS.join(", "))]
    NoRecordFiles {
        /// The paths given.
        paths: Vec<std::path::PathBuf>,
    },
    /// A side-by-side report of fewer than two records.
    #[error("`records` = {records}: side by side needs at least two records")]
    TooFewRecords {
        /// How many were given.
        records: usize,
    },
    /// A file name that does not follow the CWRU pattern (`1797_OR_at6_7_DE12.npz`).
    #[error("`record` = {name}: {rule}")]
    RecordName {
        /// The file name.
        name: String,
        /// What the pattern requires.
        rule: &'static str,
    },
}

bearing_simulation::nest_errors!(Error::Io(bearing_io::Error): std::io::Error);

/// The error of drawing on an SVG canvas ([`plotters`]' drawing-area error over the SVG
/// backend's I/O error).
pub type PlotError = plotters::drawing::DrawingAreaErrorKind<std::io::Error>;
