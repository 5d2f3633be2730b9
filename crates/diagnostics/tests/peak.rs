//! Sub-bin line estimation ([`diagnostics::peak`]) on 1 s records (1 Hz bins):
//! tones placed between bins, fractional offsets 0.1 ..= 0.9, with and without
//! seeded noise, for the rectangular and Hann windows (and, noise-free, Hamming and
//! Blackman). The requirement: detected lines within 0.1 % of the truth.

mod common;

use std::f64::consts::PI;

use common::synth::{noise, SplitMix64};
use diagnostics::peak::LineEstimator;
use diagnostics::spectrum::{SpectrumPlanner, Window};

const FS: f64 = 12_000.0;
const N: usize = 12_000; // 1 s

fn tone(f: f64, amplitude: f64, phase: f64) -> Vec<f64> {
    (0..N)
        .map(|i| amplitude * (2.0 * PI * f * i as f64 / FS + phase).cos())
        .collect()
}

/// Noise-free: every offset, four windows, lines from 37 to 2 000 Hz. The
/// frequency lies within 0.01 bin and the amplitude within 0.5 % (the tone's
/// negative-frequency image leaks about 1/(2π·2f/Δf) ≤ 0.2 % into its bins for the
/// rectangular window at 37 Hz, far less for the others).
#[test]
fn clean_lines_between_bins() {
    let mut planner = SpectrumPlanner::new();
    let mut rng = SplitMix64::new(4);
    for window in [
        Window::Rectangular,
        Window::Hann,
        Window::Hamming,
        Window::Blackman,
    ] {
        let est = LineEstimator::new(window);
        for base in [37.0, 250.0, 1999.0] {
            for tenth in 1..=9 {
                let f = base + tenth as f64 / 10.0;
                let x = tone(f, 1.7, 2.0 * PI * rng.uniform());
                let s = planner.amplitude_spectrum(&x, FS, window).unwrap();
                let line = est.strongest_line(&s, f - 3.0, f + 3.0).unwrap().unwrap();
                let err_bins = line.frequency_hz - f; // 1 Hz bins
                assert!(err_bins.abs() < 0.01, "{window:?} {f}: {line:?}");
                assert!(
                    (line.amplitude - 1.7).abs() < 0.005 * 1.7,
                    "{window:?} {f}: {line:?}"
                );
                assert!((f - line.frequency_hz).abs() / f < 1e-3);
            }
        }
    }
}

/// With Gaussian noise σ = 0.3 (the unit tone about 45 dB above the noise per bin),
/// three seeds: within 0.1 % in frequency, and within 3 % in amplitude (3.5 times
/// the RMS amplitude error at the worst offset, 2σ/√N / K(1/2)).
#[test]
fn noisy_lines_between_bins() {
    let mut planner = SpectrumPlanner::new();
    let mut worst = [0.0f64; 2];
    for (w, window) in [Window::Rectangular, Window::Hann].into_iter().enumerate() {
        let est = LineEstimator::new(window);
        for seed in 0..3u64 {
            for base in [37.0, 101.0, 743.0] {
                for tenth in 1..=9 {
                    let f = base + tenth as f64 / 10.0;
                    let v = noise(N, 0.3, 100 * seed + tenth);
                    let x: Vec<f64> = tone(f, 1.0, 0.3 * seed as f64)
                        .iter()
                        .zip(&v)
                        .map(|(a, b)| a + b)
                        .collect();
                    let s = planner.amplitude_spectrum(&x, FS, window).unwrap();
                    let line = est.strongest_line(&s, f - 3.0, f + 3.0).unwrap().unwrap();
                    let rel = (line.frequency_hz - f).abs() / f;
                    worst[w] = worst[w].max(rel);
                    assert!(rel < 1e-3, "{window:?} {f}: {line:?}");
                    assert!(
                        (line.amplitude - 1.0).abs() < 0.03,
                        "{window:?} {f}: {line:?}"
                    );
                }
            }
        }
    }
    println!(
        "worst relative frequency error: rectangular {:.1e}, Hann {:.1e}",
        worst[0], worst[1]
    );
}

/// The plain bin maximum misses by up to half a bin: 0.1 % of 101.5 Hz is 0.1 bin,
/// so without the sub-bin step the requirement fails (the test can fail).
#[test]
fn bin_maximum_alone_misses_the_requirement() {
    let f = 101.5;
    let s = SpectrumPlanner::new()
        .amplitude_spectrum(&tone(f, 1.0, 0.0), FS, Window::Hann)
        .unwrap();
    let line = LineEstimator::new(Window::Hann)
        .strongest_line(&s, 95.0, 105.0)
        .unwrap()
        .unwrap();
    assert!((line.bin as f64 - f).abs() / f > 1e-3);
    assert!((line.frequency_hz - f).abs() / f < 1e-4);
}

#[test]
fn bad_inputs_give_typed_errors_or_none() {
    let est = LineEstimator::new(Window::Hann);
    let s = SpectrumPlanner::new()
        .amplitude_spectrum(&tone(100.3, 1.0, 0.0), FS, Window::Hann)
        .unwrap();
    assert!(est.line_at(&s, 0).is_err());
    assert!(est.line_at(&s, s.len() - 1).is_err());
    assert!(est.line_at(&s, 50).is_err()); // not a local maximum
    assert!(est.strongest_line(&s, 110.0, 100.0).is_err());
    assert!(est.strongest_line(&s, f64::NAN, 100.0).is_err());
    assert!(est.amplitude_at(&s, -1.0).is_err());
    assert!(est.amplitude_at(&s, 1e9).is_err());
    let mut zero = s.clone();
    zero.values.iter_mut().for_each(|v| *v = 0.0);
    assert_eq!(est.strongest_line(&zero, 90.0, 110.0).unwrap(), None);
    let mut bad = s.clone();
    bad.values[100] = f64::NAN;
    assert!(est.strongest_line(&bad, 90.0, 110.0).is_err());
    assert!(est.amplitude_at(&bad, 100.2).is_err());
}

/// The diagnosis places its detected lines between the bins: a 1 s record (1 Hz
/// bins) of 3 kHz rings at BPFO, BPFI or BSF, each placed at a fractional bin offset
/// 0.2 ..= 0.5 (shaft speeds chosen for it), in seeded noise. Every counted harmonic
/// of the family lies within 0.1 % of `h f0`, where the bin alone is off by up to
/// `0.5 Δf / (h f0)` (0.47 % for BPFO, 0.71 % for BSF).
#[test]
fn diagnosis_lines_lie_within_a_tenth_of_a_percent() {
    use bearing_kinematics::catalogue;
    use common::synth::ring_at;
    use diagnostics::diagnosis::{diagnose, DiagnosisConfig};
    use diagnostics::frequencies::FaultKind;

    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let mut worst_bin: f64 = 0.0;
    for (kind, offset) in [
        (FaultKind::Outer, 0.5),
        (FaultKind::Outer, 0.3),
        (FaultKind::Inner, 0.45),
        (FaultKind::Ball, 0.2),
    ] {
        // The shaft speed near 29.9 Hz that puts the fundamental `offset` above a bin.
        let c = kind.fundamental(&g.fault_frequencies_hz(1.0).unwrap());
        let f0 = (29.9 * c).floor() + offset;
        let shaft = f0 / c;
        let period = 1.0 / f0;
        let impacts: Vec<f64> = (0..)
            .map(|i| i as f64 * period)
            .take_while(|&t| t < 1.0)
            .collect();
        let x: Vec<f64> = ring_at(&impacts, FS, N, 3000.0, 800.0)
            .iter()
            .zip(noise(N, 0.05, 11))
            .map(|(a, b)| a + b)
            .collect();
        let d = diagnose(&x, FS, shaft, &g, &DiagnosisConfig::default()).unwrap();
        let e = d.evidence_for(kind).unwrap();
        // The lines the diagnosis counts as the family's (detected, not attributed to
        // another family or to a shaft or mains line, whose frequency they then carry).
        let counted: Vec<_> = e.harmonics.iter().filter(|h| h.counted()).collect();
        assert!(counted.len() >= 2, "{kind:?}: {e:?}");
        for h in counted {
            let truth = h.order as f64 * f0;
            let rel = (h.line.frequency_hz - truth).abs() / truth;
            let bin = (truth.round() - truth).abs() / truth;
            worst_bin = worst_bin.max(bin);
            println!(
                "{kind:?} {}x: {:.4} Hz, truth {truth:.4} Hz: {:.4} % (the bin alone {:.3} %)",
                h.order,
                h.line.frequency_hz,
                100.0 * rel,
                100.0 * bin
            );
            assert!(
                rel <= 1e-3,
                "{kind:?} {}x at {} Hz, truth {truth}",
                h.order,
                h.line.frequency_hz
            );
        }
    }
    assert!(
        worst_bin > 1e-3,
        "the test must place lines where the bin alone fails"
    );
}
