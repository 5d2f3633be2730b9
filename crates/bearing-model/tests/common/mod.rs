//! Shared helpers of the fault-signature tests: runs of the CWRU 6205 and envelope analysis
//! with the diagnostics crate (zero-phase Butterworth band-pass, Hilbert envelope,
//! Hann-windowed amplitude spectrum, local-median background).
#![allow(dead_code)] // each test file uses some of them

use bearing_model::{
    presets, simulate_with, velocity_tolerance_integrator, BearingModel, Defect, ModelBuilder,
    Response, DEFAULT_RTOL,
};
use diagnostics::background::BackgroundWindow;
use diagnostics::envelope::EnvelopePlanner;
use diagnostics::filter::{butter, sosfiltfilt, BandType};
use diagnostics::lines::{line_evidence_at, LineEvidence, PeakSearch};
pub use diagnostics::spectrum::Spectrum;
use diagnostics::spectrum::{SpectrumPlanner, Window};

/// The presets' shaft frequency, Hz (1797 rpm).
pub const SHAFT_HZ: f64 = 1797.0 / 60.0;

/// The CWRU 6205 preset with `defects`.
pub fn cwru_with(defects: &[Defect]) -> BearingModel {
    builder_with(defects).build().unwrap()
}

/// The CWRU 6205 preset's builder with `defects`.
pub fn builder_with(defects: &[Defect]) -> ModelBuilder {
    let mut b = presets::cwru_6205_builder().unwrap();
    for d in defects {
        b = b.with_defect(d.clone()).unwrap();
    }
    b
}

/// A run of `duration_s` at `fs` Hz (Dormand-Prince at the studies' per-component
/// tolerances, `velocity_tolerance_integrator`).
pub fn run(m: &BearingModel, duration_s: f64, fs: f64, contact_forces: bool) -> Response {
    let method = velocity_tolerance_integrator(m, DEFAULT_RTOL).unwrap();
    simulate_with(m, &method, duration_s, fs, contact_forces).unwrap()
}

/// The Hilbert envelope of `x` band-passed to `[lo, hi]` Hz (order-4 zero-phase Butterworth).
pub fn band_envelope(x: &[f64], fs: f64, lo: f64, hi: f64) -> Vec<f64> {
    let sos = butter(4, BandType::Bandpass(lo, hi), fs).unwrap();
    let y = sosfiltfilt(&sos, x).unwrap();
    EnvelopePlanner::new().envelope(&y).unwrap()
}

/// Hann-windowed amplitude spectrum of `x` (mean removed) sampled at `fs`.
pub fn spectrum(x: &[f64], fs: f64) -> Spectrum {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    let y: Vec<f64> = x.iter().map(|v| v - m).collect();
    SpectrumPlanner::new()
        .amplitude_spectrum(&y, fs, Window::Hann)
        .unwrap()
}

/// Envelope spectrum of `x` band-passed to `[lo, hi]` Hz.
pub fn envelope_spectrum(x: &[f64], fs: f64, lo: f64, hi: f64) -> Spectrum {
    spectrum(&band_envelope(x, fs, lo, hi), fs)
}

/// The line at `f` Hz (peak within ±2 bins) against the median over `f ± max(f₀/4, 10
/// bins)` for a family spaced `f0` Hz.
pub fn line(s: &Spectrum, f: f64, f0: f64) -> LineEvidence {
    line_evidence_at(s, f, f0, PeakSearch::Bins(2), &BackgroundWindow::default()).unwrap()
}

/// Frequency (Hz) and value of the largest bin of `s` in `[lo, hi]` Hz.
pub fn largest(s: &Spectrum, lo: f64, hi: f64) -> (f64, f64) {
    s.bin_range(lo, hi)
        .map(|k| (s.frequency(k), s.values[k]))
        .fold(
            (0.0, f64::NEG_INFINITY),
            |a, b| if b.1 > a.1 { b } else { a },
        )
}

/// Per-sample series of ball `i` from a sample-major force record of `z` balls.
pub fn ball_series(forces: &[f64], z: usize, i: usize) -> Vec<f64> {
    forces.iter().skip(i).step_by(z).copied().collect()
}

/// Times (s) at which `x` (sampled at `fs`, starting at `t0`) first exceeds `threshold`
/// after at least `gap_s` below it: the onsets of separate events.
pub fn onsets(x: &[f64], fs: f64, t0: f64, threshold: f64, gap_s: f64) -> Vec<f64> {
    let gap = (gap_s * fs) as usize;
    let mut out = Vec::new();
    let mut last: Option<usize> = None;
    for (k, v) in x.iter().enumerate() {
        if *v > threshold {
            if !matches!(last, Some(l) if k - l <= gap) {
                out.push(t0 + k as f64 / fs);
            }
            last = Some(k);
        }
    }
    out
}
