//! A demodulation band full of discrete tones (`diagnostics::tonal`, step 2 of the
//! diagnosis): the beats of the tones put lines at their differences into the squared
//! envelope spectrum, which the Gaussian threshold does not expect. A tonal band that
//! is not impulsive has its lines removed before the demodulation, so that the tones'
//! differences on a fault family give `none`, and a bearing fault — random in its
//! carrier, Antoni 2007 — is still found. The healthy CWRU record `1797_Normal`, cut to
//! 2 s at 12 kHz, is the real case (`docs/diagnostics.md`, "Tonal bands").

mod common;

use bearing_kinematics::catalogue;
use common::cwru_dir;
use common::synth::{noise, resonance, SplitMix64};
use diagnostics::diagnosis::{diagnose, Diagnosis, DiagnosisConfig, Verdict};
use diagnostics::resample::decimate;
use std::f64::consts::PI;

const FS: f64 = 12_000.0;
const SHAFT_HZ: f64 = 1797.0 / 60.0;

fn describe(case: &str, d: &Diagnosis) {
    println!(
        "== {case}: {} / {} — band {:.0}–{:.0} Hz, kurtosis {:.2} (p = {:.2e}); {}\n   {}\n   {}",
        d.verdict,
        d.grade,
        d.band.low_hz,
        d.band.high_hz,
        d.filtered_kurtosis,
        d.cyclostationarity.kurtosis.p_value,
        d.interference.tonal_band,
        d.summary,
        d.evidence
            .iter()
            .map(|e| format!("{:?} p = {:.2e}", e.kind, e.p_value))
            .collect::<Vec<_>>()
            .join(", ")
    );
}

/// Gaussian noise through a broad 1.5 kHz resonance with white noise, 2 s at 12 kHz,
/// and `groups` groups of four tones `c_j + m BPFO` (`m = 0..3`), random phases, so
/// that their differences fall on BPFO, 2×BPFO and 3×BPFO.
fn tonal_record(seed: u64, tone_amplitude: f64) -> Vec<f64> {
    let n = (2.0 * FS) as usize;
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let bpfo = g.fault_frequencies_hz(SHAFT_HZ).unwrap().bpfo;
    let coloured = resonance(&noise(n, 1.0, seed), FS, 1500.0, 0.3);
    let white = noise(n, 1.0, seed + 1);
    let scale = (coloured.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
    let mut rng = SplitMix64::new(seed + 2);
    let mut x: Vec<f64> = (0..n)
        .map(|i| coloured[i] / scale + 0.3 * white[i])
        .collect();
    for j in 0..12 {
        let c = 230.0 + 173.3 * j as f64 + 40.0 * rng.uniform();
        for m in 0..4 {
            let f = c + m as f64 * bpfo;
            let phase = 2.0 * PI * rng.uniform();
            for (i, v) in x.iter_mut().enumerate() {
                *v += tone_amplitude * (2.0 * PI * f * i as f64 / FS + phase).sin();
            }
        }
    }
    x
}

/// Outer-race impacts at BPFO with a 1 % random jitter of each interval (the rolling
/// elements' slip), ringing a 3 kHz resonance.
fn outer_impacts(n: usize, amplitude: f64, seed: u64) -> Vec<f64> {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let bpfo = g.fault_frequencies_hz(SHAFT_HZ).unwrap().bpfo;
    let mut rng = SplitMix64::new(seed);
    let mut input = vec![0.0; n];
    let mut t = 0.01;
    while ((t * FS) as usize) < n {
        input[(t * FS) as usize] += amplitude;
        t += (1.0 + 0.01 * rng.standard_normal()) / bpfo;
    }
    resonance(&input, FS, 3000.0, 0.02)
}

fn run(case: &str, x: &[f64]) -> Diagnosis {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let d = diagnose(x, FS, SHAFT_HZ, &g, &DiagnosisConfig::default()).unwrap();
    describe(case, &d);
    d
}

/// Gaussian bands carrying 48 tones whose differences fall on BPFO, 2×BPFO and
/// 3×BPFO: without the removal each of these four records was called `outer`
/// (probable or clear); the kurtogram's band (60–3000 Hz) holds 47–48 lines, tonal
/// and not impulsive, its lines are removed, and the verdict is `none`. (Seed 3 is
/// left out: its kurtogram band, 2250–3000 Hz, holds a single group of four tones —
/// one carrier with sidebands at BPFO, not many tones — and stays `outer`, the limit
/// in `docs/diagnostics.md`, "Tonal bands".)
#[test]
fn tones_beating_on_the_outer_family_are_not_a_fault() {
    for amplitude in [0.2, 0.4] {
        for seed in 1..=2 {
            let d = run(
                &format!("tones {amplitude}, seed {seed}"),
                &tonal_record(seed, amplitude),
            );
            assert!(d.interference.tonal_band.removed, "{amplitude} {seed}");
            assert_eq!(
                d.verdict,
                Verdict::None,
                "{amplitude} {seed}: {}",
                d.summary
            );
        }
    }
}

/// The same records plus a slipping outer-race impulse train: it makes its band
/// impulsive, and is found there.
#[test]
fn a_fault_among_the_tones_is_still_found() {
    for amplitude in [0.2, 0.4] {
        for seed in 1..=3 {
            let x = tonal_record(seed, amplitude);
            let impacts = outer_impacts(x.len(), 3.0, seed + 10);
            let y: Vec<f64> = x.iter().zip(&impacts).map(|(a, b)| a + b).collect();
            let d = run(&format!("tones {amplitude}, seed {seed}, impacts"), &y);
            assert_eq!(
                d.verdict,
                Verdict::Outer,
                "{amplitude} {seed}: {}",
                d.summary
            );
        }
    }
}

/// The healthy CWRU record (48 kHz, decimated by 4 to 12 kHz), its first 2 s: the
/// kurtogram's band 60–2000 Hz holds about a hundred machine tones, whose beats made
/// an outer-race comb at p = 5.8·10⁻⁴ before the removal.
#[test]
fn healthy_cwru_record_cut_to_two_seconds_is_none() {
    let Some(dir) = cwru_dir() else { return };
    let x = common::read_npz(&dir.join("1797_Normal.npz"), "DE");
    let x = decimate(&x, 4).unwrap();
    let cut = &x[..(2.0 * FS) as usize];
    let d = run("1797_Normal DE, 12 kHz, first 2 s", cut);
    assert!(d.interference.tonal_band.removed);
    assert_eq!(d.verdict, Verdict::None, "{}", d.summary);
}

/// A long, fast record: 6 s at 97.656 kHz of Gaussian noise in a 3 kHz resonance with
/// 48 tones in 1–3 kHz (the band is not impulsive, so its lines are sought). Prints
/// the time of one diagnosis (the budget is 150 ms); the verdict is `none`.
#[test]
fn a_long_fast_tonal_record() {
    let fs = 97_656.25;
    let n = (6.0 * fs) as usize;
    let mut x = resonance(&noise(n, 1.0, 5), fs, 3000.0, 0.05);
    let scale = (x.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
    let mut rng = SplitMix64::new(6);
    for v in x.iter_mut() {
        *v /= scale;
    }
    for j in 0..48 {
        let f = 1000.0 + 41.7 * j as f64 + 10.0 * rng.uniform();
        let phase = 2.0 * PI * rng.uniform();
        for (i, v) in x.iter_mut().enumerate() {
            *v += 0.05 * (2.0 * PI * f * i as f64 / fs + phase).sin();
        }
    }
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let config = DiagnosisConfig::default();
    let start = std::time::Instant::now();
    let d = diagnose(&x, fs, SHAFT_HZ, &g, &config).unwrap();
    let elapsed = start.elapsed();
    describe("6 s at 97.656 kHz with 48 tones", &d);
    println!("one diagnosis: {:.0} ms", elapsed.as_secs_f64() * 1e3);
    assert_eq!(d.verdict, Verdict::None, "{}", d.summary);
}
