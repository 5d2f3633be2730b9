//! The facade's error type: every crate's error nested, with `From` for each, so that `?`
//! works on any call of the workspace. The integrator's, the model's and the signal
//! processing's errors are nested inside the simulation's ([`Error::Simulation`]), as
//! the scenario returns them; the operating system's and the file formats' errors inside
//! the file formats' ([`Error::Io`]).

pub use bearing_io::FormatError;

/// Any error of the workspace: each crate's error as it was returned, or a bad parameter
/// given to the facade's studies.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read or written: the operating system's error
    /// (`Io(bearing_io::Error::Io(..))`: not found, permission denied, disk full, ...) or
    /// its content (`Io(bearing_io::Error::Format(..))`: malformed or unsupported).
    #[error(transparent)]
    Io(#[from] bearing_io::Error),
    /// A parameter is out of range (the message names it and its value).
    #[error(transparent)]
    Parameter(#[from] bearing_kinematics::ParameterError),
    /// A bearing designation the catalogue does not know.
    #[error(transparent)]
    UnknownBearing(#[from] bearing_kinematics::catalogue::UnknownBearing),
    /// JSON serialisation failed.
    #[error("JSON error: {0}")]
    Json(#[from] serde_json::Error),
    /// A scenario could not be built, run or analysed ([`bearing_simulation`]); also the
    /// integrator's, the model's and the signal processing's errors, nested in the
    /// simulation's (`Simulation(bearing_simulation::Error::Model(..))`).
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
    /// An argument of a front end (an example's flag, a Python argument) that is none of
    /// the names it accepts (`rolling_elements` = `massless`, `--out` = `run.txt`).
    #[error("`{name}` = {value} is unknown: expected one of {}", expected.join(", "))]
    UnknownName {
        /// The parameter, as the front end spells it (`rolling_elements`, `--out`).
        name: &'static str,
        /// The value given.
        value: String,
        /// The values it accepts.
        expected: &'static [&'static str],
    },
    /// Two arguments of a front end (an example's flags, Python arguments) that do not go
    /// together (`bearing` = 6203 with `preset` = cwru_rig, one `--fault` per
    /// `--defect-deg`).
    #[error("`{name}` = {value} with `{other}` = {other_value}: {expected}")]
    Combination {
        /// The rejected parameter, as the front end spells it.
        name: &'static str,
        /// Its value.
        value: String,
        /// The parameter it conflicts with (or depends on).
        other: &'static str,
        /// That parameter's value.
        other_value: String,
        /// What is required of the two, in words.
        expected: &'static str,
    },
}

bearing_simulation::nest_errors!(
    Error::Simulation(bearing_simulation::Error): ode::OdeError,
    bearing_model::ModelError,
    diagnostics::DiagnosticsError,
);

bearing_simulation::nest_errors!(Error::Io(bearing_io::Error): std::io::Error, FormatError);

#[cfg(test)]
mod tests {
    use super::Error;

    #[test]
    fn unknown_name_names_the_parameter_the_value_and_the_accepted_names() {
        let e = Error::UnknownName {
            name: "rolling_elements",
            value: "massless".into(),
            expected: &["inertial", "quasi_static"],
        };
        assert_eq!(
            e.to_string(),
            "`rolling_elements` = massless is unknown: expected one of inertial, quasi_static"
        );
    }

    #[test]
    fn combination_names_both_parameters_and_their_values() {
        let e = Error::Combination {
            name: "bearing",
            value: "6203".into(),
            other: "preset",
            other_value: "cwru_rig".into(),
            expected: "preset cwru_rig is the 6205 of the CWRU drive end",
        };
        assert_eq!(
            e.to_string(),
            "`bearing` = 6203 with `preset` = cwru_rig: preset cwru_rig is the 6205 of the \
             CWRU drive end"
        );
    }

    #[test]
    fn a_parameter_error_stays_transparent() {
        let e: Error =
            bearing_kinematics::ParameterError::new("--sweep-step", 400.0, "must be in [0, 360)")
                .into();
        assert_eq!(
            e.to_string(),
            "`--sweep-step` = 400 is invalid: must be in [0, 360)"
        );
    }
}
