//! # diagnostics — envelope analysis and graded fault diagnosis of rolling-element bearings
//!
//! The analysis half of the workflow of the source paper (section VI: band-pass
//! Butterworth filter, Hilbert envelope, envelope spectrum showing the ball-pass
//! frequency of the outer race and its harmonics), made usable on measured signals.
//! Numbers agree with SciPy (golden vectors in `tests/`), and no function panics on
//! bad input: every fallible call returns a [`DiagnosticsError`] naming the parameter.
//!
//! ## Entry points
//!
//! | step | module | main items |
//! |---|---|---|
//! | Butterworth design, zero-phase filtering | [`filter`] | [`filter::butter`], [`filter::BandType`], [`filter::Sos`], [`filter::sosfilt`], [`filter::sosfilt_zi`], [`filter::sosfiltfilt`], [`filter::sosfreqz`] |
//! | analytic signal, envelope | [`envelope`] | [`envelope::EnvelopePlanner`] (`analytic_signal_into`, `envelope_into`, `squared_envelope_into` and allocating wrappers) |
//! | anti-alias decimation | [`resample`] | [`resample::decimate`], [`resample::decimation_filter`] |
//! | occupied bandwidth of a record | [`occupied`] | [`occupied::occupied_bandwidth`], [`occupied::OccupiedBand`] |
//! | spectra | [`spectrum`] | [`spectrum::SpectrumPlanner`] (`amplitude_spectrum`, `envelope_spectrum`, `squared_envelope_spectrum`, `welch`), [`spectrum::Window`], [`spectrum::Spectrum`] |
//! | fault lines | [`frequencies`] | [`frequencies::Line`], [`frequencies::LineKey`], [`frequencies::FaultKind`], [`frequencies::FaultBand`], [`frequencies::BandMetrics`]; re-exports [`frequencies::Geometry`], [`frequencies::FaultFrequencies`] of `bearing-kinematics` |
//! | spectral kurtosis | [`kurtogram`] | [`kurtogram::fast_kurtogram`], [`kurtogram::Kurtogram`] |
//! | band selection | [`band`] | [`band::select_band`], [`band::BandSelection`], [`band::KurtogramRule`], [`band::SelectedBand`] |
//! | band-pass + envelope spectrum | [`demodulation`] | [`demodulation::Demodulation`], [`demodulation::EnvelopeKind`] |
//! | line evidence | [`lines`], [`background`] | [`lines::line_evidence`], [`lines::LineEvidence`], [`lines::PeakSearch`], [`lines::comb_fundamental`], [`lines::comb_fundamental_masked`], [`background::local_median`], [`background::BackgroundWindow`] |
//! | significance against Gaussian noise | [`significance`] | [`significance::line_tail`], [`significance::ratio_sq_for_tail`], [`significance::FamilySearch`], [`significance::KurtosisTest`], [`significance::normal_tail`] |
//! | the mains frequency of a record | [`mains`] | [`mains::detect_mains`], [`mains::MainsDetection`] |
//! | lines that are not bearing faults | [`discount`] | [`discount::DeterministicLines`] (shaft harmonics, mains multiples), [`discount::Discount`] |
//! | time-domain indicators | [`indicators`] | [`indicators::Indicators`] and one function per indicator |
//! | diagnosis | [`diagnosis`] | [`diagnosis::diagnose`], [`diagnosis::DiagnosisConfig`], [`diagnosis::Diagnosis`] (findings, coexistence, [`diagnosis::Diagnosis::explanation`]), [`diagnosis::Verdict`], [`diagnosis::Grade`], [`diagnosis::Support`] |
//! | sub-bin line frequency and amplitude | [`peak`] | [`peak::LineEstimator`] (`line_at`, `strongest_line`, `amplitude_at`), [`peak::LineEstimate`] |
//! | harmonic comb fit | [`comb`] | [`comb::fit_comb`], [`comb::CombConfig`], [`comb::CombFit`] |
//! | speed from the signal | [`speed`] | [`speed::shaft_speed_from_signal`], [`speed::shaft_speed_from_spectrum`], [`speed::SpeedEstimate`] |
//! | cepstrum pre-whitening | [`whiten`] | [`whiten::WhitenPlanner`] (`whiten_into`, `lifter_into` and allocating wrappers) |
//! | discrete/random separation | [`drs`] | [`drs::DrsPlanner`] (`separate_into`, `random_part_into`, `filter` and allocating wrappers), [`drs::DrsConfig`] |
//! | order tracking | [`order`] | [`order::ShaftAngle`], [`order::OrderPlanner`] (`resample_into`, `order_spectrum`, `envelope_order_spectrum`, `squared_envelope_order_spectrum`), [`order::OrderSpectrum`], [`order::samples_per_rev_for`] |
//! | diagnosis over shaft orders | [`diagnosis`] | [`diagnosis::diagnose_in_orders`], [`diagnosis::Domain`] |
//!
//! The conventions (scaling, padding, windows, the grading rule) are collected in
//! `docs/diagnostics.md` of the repository and repeated in each module's docs.
//!
//! With the optional cargo feature `serde`, the configuration and result types
//! derive `serde::Serialize` and `serde::Deserialize`.
//!
//! ## Example: band-pass → envelope → envelope spectrum → fault-line amplitudes
//!
//! ```
//! use bearing_kinematics::catalogue;
//! use diagnostics::filter::{butter, sosfiltfilt, BandType};
//! use diagnostics::frequencies::FaultKind;
//! use diagnostics::spectrum::{SpectrumPlanner, Window};
//!
//! # fn main() -> Result<(), diagnostics::DiagnosticsError> {
//! let fs = 12_000.0;
//! let shaft_hz = 29.95;
//! let geometry = catalogue::lookup("6205-2RS JEM").expect("in the catalogue");
//! let lines = geometry.fault_frequencies_hz(shaft_hz)?; // Hz
//!
//! // A synthetic outer-race signal: a 3 kHz resonance rung at every BPFO period.
//! let n = 24_000;
//! let x: Vec<f64> = (0..n)
//!     .map(|i| {
//!         let t = i as f64 / fs;
//!         let tau = t % (1.0 / lines.bpfo);
//!         (-800.0 * tau).exp() * (2.0 * std::f64::consts::PI * 3000.0 * tau).sin()
//!     })
//!     .collect();
//!
//! let sos = butter(4, BandType::Bandpass(2000.0, 4000.0), fs)?;
//! let filtered = sosfiltfilt(&sos, &x)?;
//! let mut planner = SpectrumPlanner::new();
//! let spectrum = planner.envelope_spectrum(&filtered, fs, Window::Rectangular)?;
//!
//! // Amplitude of the envelope spectrum near BPFO and its first harmonics.
//! for band in FaultKind::Outer.bands(&lines, 3, 0, 0.02)? {
//!     let m = band.metrics(&spectrum)?;
//!     println!("{}x BPFO: {:.4} at {:.2} Hz", band.harmonic, m.peak_amplitude, m.peak_frequency_hz);
//!     assert!((m.peak_frequency_hz - band.harmonic as f64 * lines.bpfo).abs() < 1.0);
//! }
//! # Ok(())
//! # }
//! ```
//!
//! The same with typed lines and a local background per line is
//! [`lines::line_evidence`]; the whole chain with automatic band selection and a
//! verdict is [`diagnosis::diagnose`].
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod background;
pub mod band;
pub mod comb;
pub mod demodulation;
pub mod diagnosis;
pub mod discount;
pub mod drs;
pub mod envelope;
mod error;
mod fft;
pub mod filter;
pub mod frequencies;
pub mod indicators;
pub mod kurtogram;
pub mod lines;
pub mod mains;
pub mod occupied;
pub mod order;
pub mod peak;
pub mod resample;
pub mod significance;
pub mod spectrum;
pub mod speed;
pub mod tonal;
pub mod whiten;

#[cfg(test)]
mod test_signals;

pub use error::{DiagnosticsError, ParameterError, Result};
