//! The envelope analysis through the facade against closed forms.
//!
//! Reference: for `x(t) = (1 + m cos 2π f_m t) sin 2π f_c t` with `f_c` well inside the
//! band-pass and `f_m` much lower, the Hilbert envelope is `1 + m cos 2π f_m t`, so its
//! mean-removed amplitude spectrum has a single line of height `m` at `f_m` (exact when
//! `f_m` falls on a bin and the window is amplitude-normalised) and nothing at `2 f_m`.

use bearing_vibration::bearing_kinematics::ParameterError;
use bearing_vibration::diagnostics::frequencies::{FaultFrequencies, Line, LineKey};
use bearing_vibration::diagnostics::DiagnosticsError;
use bearing_vibration::{bearing_simulation::Error, EnvelopeAnalysis};
use proptest::prelude::*;
use std::f64::consts::PI;

fn am(fs: f64, n: usize, fc: f64, fm: f64, m: f64) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let t = i as f64 / fs;
            (1.0 + m * (2.0 * PI * fm * t).cos()) * (2.0 * PI * fc * t).sin()
        })
        .collect()
}

fn lines(bpfo: f64) -> FaultFrequencies {
    FaultFrequencies {
        shaft: bpfo / 3.5848,
        ftf: bpfo / 9.0,
        bpfo,
        bpfi: bpfo * 1.51,
        bsf: bpfo * 0.66,
        two_bsf: bpfo * 1.31,
    }
}

#[test]
fn am_signal_gives_modulation_depth_at_bpfo() {
    let (fs, n) = (20_000.0, 20_000); // 1 Hz bins
    let x = am(fs, n, 3000.0, 100.0, 0.3);
    let r = EnvelopeAnalysis::new()
        .with_band(2000.0, 4000.0)
        .unwrap()
        .run(&x, fs, &lines(100.0))
        .unwrap();
    let b = r.line(Line::Bpfo).unwrap();
    assert_eq!(b.detected_hz, 100.0);
    assert!(
        (b.amplitude - 0.3).abs() < 0.3 * 0.02,
        "amplitude {}",
        b.amplitude
    );
    let b2 = r.line(LineKey::new(Line::Bpfo, 2).unwrap()).unwrap();
    assert!(b2.amplitude < 0.01 * b.amplitude, "2x: {}", b2.amplitude);
    assert!(b.snr() > 100.0);
    assert_eq!(r.band_hz, (2000.0, 4000.0));
    // raw-signal RMS of the AM signal: sqrt((1 + m²/2)/2)
    let rms = ((1.0 + 0.3f64 * 0.3 / 2.0) / 2.0).sqrt();
    assert!((r.indicators.rms - rms).abs() < 1e-3);
}

#[test]
fn invalid_settings_are_typed_errors() {
    // the band edges are checked by diagnostics, which names the edge
    assert!(matches!(
        EnvelopeAnalysis::new().with_band(500.0, 100.0),
        Err(Error::Diagnostics(DiagnosticsError::Parameter(
            ParameterError {
                name: "high_hz",
                ..
            }
        )))
    ));
    assert!(EnvelopeAnalysis::new().with_slip(0.5).is_err());
    assert!(EnvelopeAnalysis::new().with_harmonics(0).is_err());
    assert!(EnvelopeAnalysis::new().with_filter_order(0).is_err());
    // band above Nyquist: the diagnostics error is passed through
    let x = am(1000.0, 2000, 200.0, 10.0, 0.5);
    let r = EnvelopeAnalysis::new()
        .with_band(100.0, 900.0)
        .unwrap()
        .run(&x, 1000.0, &lines(10.0));
    assert!(matches!(r, Err(Error::Diagnostics(_))), "{r:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    /// Any modulation frequency on a bin and any depth: the BPFO line sits on f_m with
    /// height m (2 %).
    #[test]
    fn am_line_tracks_frequency_and_depth(fm in 60u32..160, m in 0.05f64..0.8) {
        let (fs, n) = (10_000.0, 10_000);
        let x = am(fs, n, 2500.0, f64::from(fm), m);
        let r = EnvelopeAnalysis::new().with_band(1500.0, 3500.0).unwrap()
            .run(&x, fs, &lines(f64::from(fm))).unwrap();
        let b = r.line(Line::Bpfo).unwrap();
        prop_assert_eq!(b.detected_hz, f64::from(fm));
        prop_assert!((b.amplitude - m).abs() < 0.02 * m, "{} vs {}", b.amplitude, m);
    }
}
