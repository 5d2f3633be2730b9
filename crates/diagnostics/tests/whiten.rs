//! Cepstrum pre-whitening ([`diagnostics::whiten`]): golden vectors from the NumPy
//! reference `tests/data/make_whiten_golden.py`, and the flattening of a signal with
//! known harmonics.

mod common;

use std::f64::consts::PI;

use common::synth::{golden_input, noise, ring_at, shaft_harmonics, SplitMix64};
use common::{assert_relative, golden_vectors};
use diagnostics::spectrum::{SpectrumPlanner, WelchConfig};
use diagnostics::whiten::WhitenPlanner;

/// Every output sample within 1e-12 of NumPy's, relative to the largest.
#[test]
fn whitening_matches_numpy() {
    let g = golden_vectors(include_str!("data/whiten_golden.txt"));
    let mut planner = WhitenPlanner::new();
    let mut cases = 0;
    for (key, want) in &g {
        let mut parts = key.split('/');
        let kind = parts.next().unwrap();
        let mut it = parts.next().unwrap().split('_');
        let n: usize = it.next().unwrap()[1..].parse().unwrap();
        let seed: u64 = it.next().unwrap()[1..].parse().unwrap();
        let x = golden_input(n, seed);
        let got = match kind {
            "cpw" => planner.whiten(&x).unwrap(),
            "lifter" => planner.lifter(&x, 1000.0, 0.0105).unwrap(),
            other => panic!("unknown case {other}"),
        };
        let worst = assert_relative(key, &got, want, 1e-12);
        println!("{key}: worst difference {worst:.1e} of the largest sample");
        cases += 1;
    }
    assert_eq!(cases, 5);
}

/// Ten shaft harmonics (29.93 Hz, amplitude 3, random phases) over unit Gaussian
/// noise and a weak train of 3 kHz rings, 2 s at 12 kHz. In the Welch PSD (2048-point
/// Hann segments) each harmonic stands at least 30 dB above the median before
/// whitening; after it, no harmonic and no bin of the PSD is more than 3 dB above
/// the median: the spectrum is flat.
#[test]
fn whitening_flattens_known_harmonics() {
    let (fs, n, fr) = (12_000.0, 24_000, 29.93);
    let bpfo = 3.5848 * fr;
    let impacts: Vec<f64> = (0..)
        .map(|i| i as f64 / bpfo)
        .take_while(|&t| t < 2.0)
        .collect();
    let ring = ring_at(&impacts, fs, n, 3000.0, 800.0);
    let mut rng = SplitMix64::new(1);
    let phases: Vec<f64> = (0..10).map(|_| 2.0 * PI * rng.uniform()).collect();
    let w = noise(n, 1.0, 2);
    let lines = shaft_harmonics(n, fs, fr, 3.0, &phases);
    let x: Vec<f64> = (0..n).map(|i| lines[i] + 4.0 * ring[i] + w[i]).collect();
    let xw = WhitenPlanner::new().whiten(&x).unwrap();
    let mut planner = SpectrumPlanner::new();
    let config = WelchConfig::default().with_segment_len(2048);
    let mut levels = |y: &[f64]| {
        let p = planner.welch(y, fs, &config).unwrap();
        let mut sorted = p.values.clone();
        sorted.sort_by(f64::total_cmp);
        let median = sorted[sorted.len() / 2];
        let db = |v: f64| 10.0 * (v / median).log10();
        let harmonics: Vec<f64> = (1..=10)
            .map(|k| {
                let c = p.nearest_bin(k as f64 * fr);
                db(p.values[c - 1].max(p.values[c]).max(p.values[c + 1]))
            })
            .collect();
        (harmonics, db(sorted[sorted.len() - 1]))
    };
    let (before, _) = levels(&x);
    let (after, top_after) = levels(&xw);
    println!("harmonics over the median, dB: before {before:.1?}, after {after:.1?}; top bin after {top_after:.1} dB");
    assert!(before.iter().all(|&l| l >= 30.0));
    assert!(after.iter().all(|&l| l <= 3.0));
    assert!(top_after <= 3.0);
}

/// The diagnosis's cepstrum step tapers the record first
/// ([`diagnostics::diagnosis::CEPSTRUM_TAPER_ALPHA`]). Ten shaft harmonics that are
/// not periodic in the record (59.86 periods of 29.93 Hz in 2 s) over white noise:
/// whitened as they are, the leakage of the jump between the record's last and first
/// samples becomes a burst at both ends, larger than any interior sample; tapered,
/// the first and last 1 % stay below the largest sample of the middle half.
#[test]
fn the_diagnosis_tapers_before_whitening_so_the_ends_do_not_burst() {
    use diagnostics::diagnosis::Prewhitening;
    let (fs, n, fr) = (12_000.0, 24_000, 29.93);
    let mut rng = SplitMix64::new(7);
    let phases: Vec<f64> = (0..10).map(|_| 2.0 * PI * rng.uniform()).collect();
    let w = noise(n, 1.0, 3);
    let lines = shaft_harmonics(n, fs, fr, 30.0, &phases);
    let x: Vec<f64> = (0..n).map(|i| lines[i] + w[i]).collect();
    let ends_over_interior = |y: &[f64]| {
        let edge = n / 100;
        let peak = |s: &[f64]| s.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        peak(&y[..edge]).max(peak(&y[n - edge..])) / peak(&y[n / 4..3 * n / 4])
    };
    let plain = ends_over_interior(&WhitenPlanner::new().whiten(&x).unwrap());
    let tapered = ends_over_interior(&Prewhitening::Cepstrum.apply(&x, fs).unwrap().unwrap());
    println!(
        "largest end sample / largest interior sample: plain {plain:.2}, tapered {tapered:.2}"
    );
    assert!(
        plain > 2.0,
        "the untapered record should burst at its ends ({plain})"
    );
    assert!(tapered < 1.0, "{tapered}");
    assert_eq!(Prewhitening::None.apply(&x, fs).unwrap(), None);
}
