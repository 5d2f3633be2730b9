//! The simulated signal is band-limited before it is sampled, as an accelerometer and DAQ
//! record it (`Scenario::with_oversampling`, default automatic).
//!
//! Reference: the sampling theorem. Point-sampling the `cwru_6205` acceleration (most of
//! its power lies above 10 kHz, contact modes near 45 kHz) at fs = 20 kHz folds that
//! content into the band; its envelope then shows a line at `fs mod BPFO` (= 30.24 Hz at
//! 1797 rpm), a frequency set by the sample rate alone, which no physical mechanism of the
//! model produces (the response is periodic at 1/BPFO). A run by hand (1 s analysed)
//! measured that line at 19 % of the BPFO line with point sampling and 0.05 % after
//! sampling at 200 kHz and decimating with an FIR anti-alias filter. The threshold 1 %
//! lies a factor ~20 from both, so the test separates the two cases without tuning.

use bearing_vibration::diagnostics::frequencies::Line;
use bearing_vibration::study::{self, PaperStudyConfig};
use bearing_vibration::{Bearing, RunSettings, Scenario};

/// Largest envelope-spectrum amplitude within ±1 bin of `f_hz`.
fn amplitude_near(spec: &bearing_vibration::diagnostics::spectrum::Spectrum, f_hz: f64) -> f64 {
    let df = spec.frequency_step_hz;
    spec.bin_range(f_hz - 1.01 * df, f_hz + 1.01 * df)
        .map(|k| spec.values[k])
        .fold(0.0, f64::max)
}

/// Envelope line at (fs mod BPFO) relative to the BPFO line, `cwru_6205`, defect at 0°.
fn alias_line_ratio(oversampling: Option<usize>) -> f64 {
    // 0.1 s settling + 0.5 s analysed: 2 Hz bins
    let run = RunSettings::new().with_duration_s(0.6).unwrap();
    let run = match oversampling {
        Some(q) => run.with_oversampling(q).unwrap(),
        None => run,
    };
    let cfg = PaperStudyConfig {
        run,
        ..PaperStudyConfig::default()
    };
    let s = study::paper_scenario(&Bearing::Cwru6205, &cfg, 0.0).unwrap();
    let r = s.run().unwrap();
    let bpfo = r.frequencies.bpfo;
    let f_alias = cfg.run.sample_rate_hz() % bpfo;
    assert!((f_alias - 30.24).abs() < 0.05, "fs mod BPFO = {f_alias}");
    let a_bpfo = r.analysis.line(Line::Bpfo).unwrap().amplitude;
    amplitude_near(&r.analysis.spectrum, f_alias) / a_bpfo
}

#[test]
fn anti_aliased_signal_has_no_sample_rate_line() {
    let point = alias_line_ratio(Some(1));
    let anti_aliased = alias_line_ratio(None);
    eprintln!(
        "line at fs mod BPFO / BPFO: point-sampled {point:.4}, anti-aliased {anti_aliased:.6}"
    );
    // The test can fail: point sampling does produce the spurious line.
    assert!(point > 0.01, "point-sampled ratio {point}");
    assert!(anti_aliased < 0.01, "anti-aliased ratio {anti_aliased}");
}

#[test]
fn oversampling_setting_is_validated_and_resolved() {
    let s = Scenario::new(Bearing::Cwru6205).unwrap();
    assert!(s.clone().with_oversampling(0).is_err());
    // Automatic: the smallest q with q * fs >= 160 kHz.
    for (fs, q) in [
        (20_000.0, 8),
        (12_000.0, 14),
        (48_000.0, 4),
        (25_600.0, 7),
        (200_000.0, 1),
    ] {
        let s = s.clone().with_sample_rate_hz(fs).unwrap();
        assert_eq!(s.oversampling_factor(), q, "fs {fs}");
    }
    assert_eq!(s.with_oversampling(3).unwrap().oversampling_factor(), 3);
}

/// The output grid is the same with and without oversampling: `t_k = k / fs`, and the
/// signal has as many samples as the point-sampled one.
#[test]
fn output_grid_is_independent_of_oversampling() {
    let base = Scenario::new(Bearing::PaperTableI)
        .unwrap()
        .with_duration_s(0.05)
        .unwrap();
    let a = base
        .clone()
        .with_oversampling(1)
        .unwrap()
        .simulate()
        .unwrap();
    let b = base.with_oversampling(5).unwrap().simulate().unwrap();
    assert_eq!(a.t.len(), 1001);
    assert_eq!(a.t, b.t);
    assert_eq!(b.ay.len(), a.ay.len());
    assert_eq!((a.oversampling, b.oversampling), (1, 5));
    for (k, t) in b.t.iter().enumerate() {
        assert_eq!(*t, k as f64 / 20_000.0);
    }
}

/// Where the record ends does not change the samples before it: runs of `cwru_6205`
/// (defect at 0°) ending at five different instants agree with a longer run on their
/// common times, including their last samples. Reference for the tolerance: the adaptive
/// step sequence does not depend on the end time (up to the last, clamped step), so the
/// only difference is the decimation filter's backward pass starting from another end;
/// its transient decays as e^(−t/τ) with τ ≤ 5.4 output periods (slowest pole of the
/// order-16 Butterworth at 0.4 fs, computed with SciPy), i.e. by e^-30 ≈ 1e-13 over the
/// 160 periods integrated past the end. Without that margin the last samples differ by 1e-3 of the
/// peak and more (a zero-phase filter keeps about the point-sampled value at a record's
/// last sample).
#[test]
fn record_end_is_free_of_filter_end_effects() {
    let cfg = PaperStudyConfig::default();
    let s = study::paper_scenario(&Bearing::Cwru6205, &cfg, 0.0).unwrap();
    let long = s.clone().with_duration_s(0.3).unwrap().simulate().unwrap();
    let peak = long.ay.iter().fold(0.0, |m: f64, v| m.max(v.abs()));
    for k in 0..5 {
        let d = 0.2 + 0.00115 * k as f64;
        let short = s.clone().with_duration_s(d).unwrap().simulate().unwrap();
        let worst = short
            .ay
            .iter()
            .zip(&long.ay)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-9 * peak,
            "end {d} s: max difference {worst:e} vs peak {peak:e}"
        );
    }
}
