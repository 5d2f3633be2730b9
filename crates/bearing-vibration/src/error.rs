//! The facade's error type: every crate's error nested, with `From` for each, so that `?`
//! works on any call of the workspace.

pub use bearing_io::FormatError;

/// Any error of the workspace: each crate's error as it was returned, or a bad parameter
/// given to the facade's studies.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Operating-system I/O error (file not found, permission denied, disk full, ...).
    #[error("I/O error: {0}")]
    Io(#[from] std::io::Error),
    /// The content of a file is malformed or unsupported.
    #[error(transparent)]
    Format(#[from] FormatError),
    /// The integrator rejected its settings or failed.
    #[error("integrator error: {0}")]
    Ode(#[from] ode::OdeError),
    /// The bearing model rejected its parameters or its run failed.
    #[error("model error: {0}")]
    Model(#[from] bearing_model::ModelError),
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
    /// A scenario could not be built, run or analysed ([`bearing_simulation`]).
    #[error(transparent)]
    Simulation(#[from] bearing_simulation::Error),
    /// A figure, table or report could not be made ([`bearing_report`]).
    #[error(transparent)]
    Report(#[from] bearing_report::Error),
    /// A rig, its measurement chain, identification or comparison failed ([`bearing_rig`]).
    #[error(transparent)]
    Rig(#[from] bearing_rig::Error),
    /// The dataset engine failed ([`bearing_dataset`]).
    #[error(transparent)]
    Dataset(#[from] bearing_dataset::DatasetError),
    /// An analysis without a line that a study's table needs.
    #[error("`analysis`: the study needs the {line} line (outer family, >= 3 harmonics), the analysis has {present:?}")]
    MissingLine {
        /// The line needed (`BPFO`, `2×BPFO`, `FTF`, ...).
        line: String,
        /// The lines the analysis has.
        present: Vec<String>,
    },
    /// A paper-table row asked of a run without a defect.
    #[error("`defects` = none: the paper table needs a run with a defect")]
    NoDefect,
    /// The positions figure without the 6:00 record and the model's row at 270°.
    #[error("`measured` ({records} records): needs the 6:00 record and a model row at 270°")]
    NoReferencePosition {
        /// How many measured records were given.
        records: usize,
    },
    /// A folder without CWRU records.
    #[error("`dir` = {}: holds no CWRU .npz record (e.g. 1797_OR_at6_7_DE12.npz)", dir.display())]
    NoCwruRecords {
        /// The folder.
        dir: std::path::PathBuf,
    },
    /// A clock position that is not `h:00`.
    #[error("`position` = {position}: not a clock position h:00")]
    ClockPosition {
        /// The position read from the file name.
        position: String,
    },
    /// An argument of a front end (an example's flags, a Python argument) that its own
    /// rules reject; the library's functions return the typed errors above.
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: &'static str,
        /// Offending value, formatted.
        value: String,
        /// What is required.
        reason: String,
    },
}

impl From<bearing_io::Error> for Error {
    fn from(e: bearing_io::Error) -> Self {
        match e {
            bearing_io::Error::Io(e) => Error::Io(e),
            bearing_io::Error::Format(e) => Error::Format(e),
        }
    }
}
