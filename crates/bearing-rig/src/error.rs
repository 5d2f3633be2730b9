//! The rigs' error type: the lower crates' errors nested, plus the rigs' own. The model's
//! and the signal processing's errors are nested inside the simulation's
//! ([`Error::Simulation`], `bearing_simulation::nest_errors!`).

/// An error of building a rig, measuring a simulated record, identifying or comparing.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A record file could not be read (I/O or a malformed file).
    #[error(transparent)]
    Read(#[from] bearing_io::Error),
    /// A parameter is out of range (the message names it and its value).
    #[error(transparent)]
    Parameter(#[from] bearing_kinematics::ParameterError),
    /// Building or running the simulation failed, or the model or the signal processing
    /// rejected its input (`Simulation(bearing_simulation::Error::Model(..))`, `..::Diagnostics(..)`).
    #[error(transparent)]
    Simulation(#[from] bearing_simulation::Error),
    /// Reading a record's name or diagnosing it failed.
    #[error(transparent)]
    Report(#[from] bearing_report::Error),
    /// An option that needs a sensor channel, given for a preset without one.
    #[error("`{option}`: needs a sensor channel (preset cwru_rig or cwru_rig_fe), not preset `{preset}`")]
    NeedsSensor {
        /// The option (`sensor_direction_deg`, `noise_snr_db`, `noise_density`, `background`).
        option: &'static str,
        /// The preset given.
        preset: String,
    },
    /// Two options that exclude each other.
    #[error("`{option}` conflicts with `{other}`: give one of them")]
    ConflictingOptions {
        /// The option rejected.
        option: &'static str,
        /// The option it conflicts with.
        other: &'static str,
    },
    /// A signal to measure that is empty or holds NaN or ±∞.
    #[error("`signal` ({samples} samples): must be non-empty and finite")]
    BadSignal {
        /// Its length.
        samples: usize,
    },
    /// The diagnosis of a record lacks a line the comparison needs.
    #[error("`record` = {record}: the diagnosis has no {line} line")]
    MissingLine {
        /// The record's name.
        record: String,
        /// The line (`BPFO`, `BPFI`).
        line: &'static str,
    },
    /// Zero harmonics, or a harmonic's window beyond `fs/2`.
    #[error(
        "`harmonics` = {harmonics}: needs 1 ..= n with the windows below fs/2 = {nyquist_hz} Hz"
    )]
    Harmonics {
        /// The number asked for.
        harmonics: usize,
        /// `fs/2`, Hz.
        nyquist_hz: f64,
    },
    /// No line above the background at a harmonic of the squared envelope spectrum.
    #[error("`x`: no line above the background at harmonic {harmonic} of {f0_hz} Hz in the squared envelope spectrum")]
    NoLine {
        /// The harmonic.
        harmonic: usize,
        /// The fundamental, Hz.
        f0_hz: f64,
    },
    /// A record that does not outlast the settling time by 0.1 s.
    #[error(
        "`duration_s` = {duration_s}: must exceed the settling time {settle_s} s by at least 0.1 s"
    )]
    DurationTooShort {
        /// The duration asked for, s.
        duration_s: f64,
        /// The settling time, s.
        settle_s: f64,
    },
    /// A sensor band whose high edge is not above its low edge.
    #[error("`sensor_high_hz` = {high_hz}: must exceed sensor_low_hz = {low_hz} Hz")]
    SensorBandOrder {
        /// The low edge, Hz.
        low_hz: f64,
        /// The high edge, Hz.
        high_hz: f64,
    },
    /// A sensor filter order outside `1..=max`.
    #[error("`sensor_order` = {order}: must be in 1..={max}")]
    SensorOrder {
        /// The order given.
        order: usize,
        /// The largest order.
        max: usize,
    },
    /// A sensor edge at or above the Nyquist frequency of the record.
    #[error("`{name}` = {frequency_hz}: must lie below the Nyquist frequency {nyquist_hz} Hz")]
    AboveNyquist {
        /// The edge (`sensor_low_hz`, `sensor_high_hz`).
        name: &'static str,
        /// Its frequency, Hz.
        frequency_hz: f64,
        /// `fs/2`, Hz.
        nyquist_hz: f64,
    },
    /// A background recording that is empty or holds NaN or ±∞.
    #[error("`background` = {recording}: the recording must be non-empty and finite")]
    BadBackground {
        /// Where the recording came from.
        recording: String,
    },
    /// A background recording whose rate is not an integer multiple of the output rate.
    #[error("`background` = {recording}: its rate {rate_hz} Hz is not an integer multiple of the output rate {fs_hz} Hz (the project's resampler decimates by integer factors)")]
    BackgroundRate {
        /// Where the recording came from.
        recording: String,
        /// Its rate, Hz.
        rate_hz: f64,
        /// The output rate, Hz.
        fs_hz: f64,
    },
    /// A background recording shorter than the record.
    #[error("`background` = {recording}: holds {available} samples at {fs_hz} Hz, the record needs {needed}")]
    BackgroundTooShort {
        /// Where the recording came from.
        recording: String,
        /// Samples available at the output rate.
        available: usize,
        /// Samples the record needs.
        needed: usize,
        /// The output rate, Hz.
        fs_hz: f64,
    },
    /// A noise level by SNR for a signal whose RMS is zero (the ratio has no reference).
    #[error("`noise_snr_db` = {snr_db}: the signal's RMS is zero, so an SNR has no reference; state a noise density instead")]
    SnrOfSilence {
        /// The SNR asked for, dB.
        snr_db: f64,
    },
}

bearing_simulation::nest_errors!(
    Error::Simulation(bearing_simulation::Error): bearing_model::ModelError,
    diagnostics::DiagnosticsError,
);

impl Error {
    /// The parameter or option the error is about, when it is about one (the name the
    /// message shows in backticks).
    pub fn parameter_name(&self) -> Option<&'static str> {
        Some(match self {
            Error::Parameter(p) => p.name,
            Error::Simulation(bearing_simulation::Error::Model(
                bearing_model::ModelError::Parameter(p),
            )) => p.name,
            Error::Simulation(bearing_simulation::Error::Parameter(p)) => p.name,
            Error::NeedsSensor { option, .. } | Error::ConflictingOptions { option, .. } => option,
            Error::BadSignal { .. } => "signal",
            Error::MissingLine { .. } => "record",
            Error::Harmonics { .. } => "harmonics",
            Error::NoLine { .. } => "x",
            Error::DurationTooShort { .. } => "duration_s",
            Error::SensorBandOrder { .. } => "sensor_high_hz",
            Error::SensorOrder { .. } => "sensor_order",
            Error::AboveNyquist { name, .. } => name,
            Error::BadBackground { .. }
            | Error::BackgroundRate { .. }
            | Error::BackgroundTooShort { .. } => "background",
            Error::SnrOfSilence { .. } => "noise_snr_db",
            _ => return None,
        })
    }
}
