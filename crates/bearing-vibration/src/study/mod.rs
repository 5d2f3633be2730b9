//! The paper's study and the validation on the CWRU records, as functions returning result
//! structs (the examples `paper_reproduction` and `cwru_validation` are thin CLIs over
//! them, and the tests call them directly).
//!
//! | file | what it holds |
//! |---|---|
//! | `study/paper.rs` | the paper study: [`PaperStudyConfig`], [`paper_scenario`], [`paper_study`], its rows [`AngleRow`] |
//! | `study/cwru.rs` | the CWRU study: [`cwru_validation`], [`cwru_positions`], [`model_positions`] (record names, [`CwruRecord`], and [`diagnose_signal`] are re-exported from `bearing-report`'s `labels`) |
//! | `study/report.rs` | report writing: text tables, CSV/NPY data, SVG figures, verdict and grade names for text and JSON |
//!
//! # Paper study ([`paper_study`])
//!
//! For each preset (`paper_table_i`, `cwru_6205`) at 1797 rpm, the paper's Table I defect
//! is placed at every angle of [`PaperStudyConfig::sweep_deg`] (default 0°, 10°, …, 350°,
//! which contains the paper's 0°, 90°, 180° and 270°); every run is simulated and the
//! vertical acceleration `ÿ` after the settling time of [`PaperStudyConfig::run`] is analysed. To make
//! amplitudes comparable across angles, every run of a preset is demodulated in the
//! **same** band, `[4·BPFO, 0.45·f_s]`: its lower edge lies above the third BPFO harmonic
//! (so the band holds the impact response, not the fault lines themselves) and its upper
//! edge below Nyquist. The row of each angle holds peak and RMS of `ÿ` (m/s²), kurtosis
//! (non-excess, 3 for a Gaussian), the kinematic and detected BPFO, and the envelope
//! amplitudes and local signal-to-background ratios of BPFO, 2×BPFO, 3×BPFO, FTF and the
//! shaft line ([`crate::analysis`]).
//!
//! # CWRU validation ([`cwru_validation`])
//!
//! Every `.npz` record of a folder is diagnosed with [`diagnostics::diagnosis::diagnose`]
//! (default settings: kurtogram band, squared envelope spectrum, graded evidence). The
//! fault label, sample rate and speed come from the file name (see [`CwruRecord::parse`]).
//! The result holds one row per record and the confusion table (expected × verdict).
//! [`cwru_positions`] measures the outer-race records at 6:00, 3:00 and 12:00 with the same
//! fixed-band envelope analysis as the paper study, for comparison with the model.

mod cwru;
mod paper;
mod report;

pub use self::cwru::{
    clock_to_paper_deg, cwru_positions, cwru_validation, default_cwru_dir, model_positions,
    CwruRow, CwruValidation, PositionRow, VERDICTS,
};
pub use self::paper::{paper_scenario, paper_study, AngleRow, PaperStudyConfig, PresetStudy};
pub use self::report::{
    format_table, paper_figures, positions_figure, write_paper_outputs, DataFormat,
};
pub use crate::analysis::position_analysis;
pub use crate::report::labels::{
    cwru_drive_end, cwru_records, diagnose_signal, CwruRecord, DRIVE_END, FAN_END,
};
