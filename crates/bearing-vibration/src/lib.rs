#![forbid(unsafe_code)]
#![deny(missing_docs)]
//! # bearing-vibration — simulate and diagnose rolling-element bearing vibration
//!
//! One crate to depend on: it re-exports the workspace's crates, each named for what it
//! holds, and adds the studies and the prelude. Every module path of 0.1 still works.
//!
//! | module | what it holds | crate |
//! |---|---|---|
//! | [`scenario`] | the high-level path: [`Scenario`] (bearing, speed, load, defects, duration, sample rate, integrator) → [`Signal`] → [`ScenarioResult`] with the envelope analysis | [`bearing_simulation`] |
//! | [`analysis`] | band-pass → envelope → envelope spectrum → fault-line amplitudes with a local background ([`EnvelopeAnalysis`]) | [`bearing_simulation`] |
//! | [`sweep`] | parallel, deterministic sweeps of defect angle, speed or load | [`bearing_simulation`] |
//! | [`io`] | read `.npy`/`.npz`/`.wav`/`.csv`/`.mat` (one [`io::read_signal`] by extension), write `.npy`/`.csv`/`.wav` | [`bearing_io`] |
//! | [`plot`] | SVG figures (time panels, spectra linear or in dB with named fault-line markers, curves), plain tick labels | [`bearing_report`] |
//! | [`batch`] | one table of a batch of diagnosed records (CSV, JSON) and the confusion table of the labelled ones | [`bearing_report`] (`table`) |
//! | [`report`] | pictures of every diagnosis (annotated envelope spectrum, kurtogram map, time signal) and a self-contained HTML report of a batch | [`bearing_report`] |
//! | [`measurement`] | the measurement chain: sensor band limit, a healthy background recording, seeded noise at an SNR or density | [`bearing_rig`] |
//! | [`rig`] | test rigs: the `cwru_rig` preset (CWRU drive end at 0 HP with its identified transmission path and noise) and the identification procedure | [`bearing_rig`] |
//! | [`dataset`] | labelled datasets from a spec file: drawing, the sharded engine, `.npz` shards, the Parquet table | [`bearing_dataset`] |
//! | [`study`] | the paper's study (`paper_reproduction`) and the CWRU validation as functions returning result structs | this crate |
//! | [`error`] | [`Error`], nesting every crate's error | this crate |
//!
//! The layers (`docs/architecture.md`): [`bearing_kinematics`] → [`ode`], [`diagnostics`]
//! → [`bearing_model`] → [`bearing_io`], [`bearing_simulation`] → [`bearing_report`] →
//! [`bearing_rig`] → [`bearing_dataset`] → this facade; no crate depends on one above it.
//!
//! ## Simulate, then analyse, in a few lines
//!
//! ```
//! use bearing_vibration::prelude::*;
//! # fn main() -> Result<(), bearing_vibration::Error> {
//! let result = Scenario::new(Bearing::Cwru6205)?      // preset (or Bearing::Custom)
//!     .with_shaft_rpm(1797.0)?                        // rpm
//!     .with_load_n(1000.0)?                           // N, towards 270° (down)
//!     .with_paper_defect_deg(270.0)?                  // outer-race spall at 6:00 (Table I)
//!     .with_duration_s(1.1)?                          // s (first 0.1 s discarded: 1 s analysed, 1 Hz bins)
//!     .with_sample_rate_hz(20_000.0)?                 // Hz, output rate
//!     .with_integrator(ode::DormandPrince54::new().with_rtol(1e-6)?.with_atol(1e-12)?)
//!     .run()?;
//! let (t, ax, ay) = (&result.signal.t, &result.signal.ax, &result.signal.ay);
//! assert_eq!(t.len(), ax.len());
//! assert_eq!(t.len(), ay.len());
//! let bpfo = result.analysis.line(Line::Bpfo).unwrap();
//! println!(                                           // line_hz: between the bins
//!     "band {:?} Hz, BPFO expected {:.2} Hz, detected {:.2} Hz, amplitude {:.3e} m/s²",
//!     result.analysis.band_hz, bpfo.expected_hz, bpfo.line_hz, bpfo.amplitude
//! );
//! assert!((bpfo.line_hz - bpfo.expected_hz).abs() < 0.01 * bpfo.expected_hz);
//! # Ok(())
//! # }
//! ```
//!
//! ## Diagnose a measured record
//!
//! ```no_run
//! use bearing_vibration::prelude::*;
//! use bearing_vibration::diagnostics;
//! # fn main() -> Result<(), bearing_vibration::Error> {
//! let x = io::read_npz("../shared/data/cwru/1797_OR_at6_7_DE12.npz", "DE")?;
//! let config = diagnostics::diagnosis::DiagnosisConfig::default();
//! let d = study::diagnose_signal(&x, 12_000.0, 1797.0, &catalogue::lookup("6205")?, &config)?;
//! println!("{:?} ({:?}): {}", d.verdict, d.grade, d.summary);
//! # Ok(())
//! # }
//! ```
//!
//! Units are SI (m, kg, s, N, rad) except where a name says otherwise (`_deg`, `_rpm`,
//! `_hz`). Angles of defects follow the paper: 0° = +x, 90° = top, 270° = bottom (load
//! zone).

pub use bearing_dataset;
pub use bearing_io;
pub use bearing_kinematics;
pub use bearing_model;
pub use bearing_report;
pub use bearing_rig;
pub use bearing_simulation;
pub use diagnostics;
pub use nalgebra;
pub use num_complex;
pub use ode;

pub use bearing_dataset as dataset;
pub use bearing_io as io;
pub use bearing_report::plot;
pub use bearing_report::table as batch;
pub use bearing_rig::measurement;
pub use bearing_simulation::{analysis, run, scenario, sweep};

pub mod error;
pub mod study;

/// Pictures of every diagnosis and a self-contained HTML report of a batch: the
/// [`bearing_report`] crate, with [`STANDARD_GRAVITY_M_S2`](report::STANDARD_GRAVITY_M_S2)
/// where 0.1 had it.
pub mod report {
    pub use bearing_kinematics::units::STANDARD_GRAVITY_M_S2;
    pub use bearing_report::*;
}

/// Test rigs: the [`bearing_rig`] crate.
pub mod rig {
    pub use bearing_rig::*;
}

pub use analysis::{EnvelopeAnalysis, EnvelopeResult};
pub use error::Error;
pub use run::RunSettings;
pub use scenario::{
    Bearing, DefectPlacement, Oversampling, Scenario, ScenarioResult, Signal, AUTO_INTERNAL_RATE_HZ,
};

/// The names most programs need: `use bearing_vibration::prelude::*;`.
pub mod prelude {
    pub use crate::analysis::{EnvelopeAnalysis, EnvelopeResult};
    pub use crate::io;
    pub use crate::plot;
    pub use crate::scenario::{
        Bearing, DefectPlacement, Oversampling, Scenario, ScenarioResult, Signal,
    };
    pub use crate::study;
    pub use crate::sweep::{par_map, sweep, Axis};
    pub use crate::Error;
    pub use crate::RunSettings;
    pub use bearing_kinematics::{catalogue, Geometry};
    pub use bearing_model::{
        presets, DefectProfile, EdgeRadius, HalfSine, Housing, Race, Rectangular, Resonance,
        RollingElements,
    };
    pub use diagnostics::frequencies::{FaultFrequencies, FaultKind, Line, LineKey};
    pub use diagnostics::spectrum::Spectrum;
    pub use ode;
}

/// The README's code blocks, compiled and run as doc tests so that they stay true.
#[cfg(doctest)]
#[doc = include_str!("../../../README.md")]
pub struct ReadmeDoctests;
