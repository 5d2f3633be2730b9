//! The false-alarm rate of the diagnosis on stationary Gaussian noise (issue 23): a
//! statistical property of the significance test of `diagnostics::significance`,
//! measured by Monte Carlo over seeded records built here from a stated recipe
//! (`common::synth`).
//!
//! Recipe: `T` seconds at `fs` Hz of unit Gaussian noise (SplitMix64, Box–Muller,
//! seed `1 000 003 · i + salt` for record `i`) through a 3 kHz resonance of damping
//! ratio 3 % (`synth::resonance`), optionally plus mains harmonics
//! `Σ_{m=1}^{M} a cos(2π m f_mains t + φ_m)`, `m f_mains ≤ 4 kHz`, `a` = 0.3 × the
//! resonance output's standard deviation, `φ_m` uniform (the same generator). The
//! bearing is the 6205-2RS JEM at 29.95 Hz. A **false alarm** of a family is its grade
//! at probable or better; of the record, a verdict other than `none`.
//!
//! Binomial bounds: with `k` alarms in `N` records, the exact (Clopper–Pearson)
//! one-sided 99 % upper bound on the rate must not be below the observed rate's
//! expectation under the claim, i.e. the test fails when `P(K ≥ k | N, α) < 0.01`
//! (the claim "rate ≤ α" is rejected at 1 %).

mod common;

use bearing_kinematics::catalogue;
use common::synth::{resonance, SplitMix64};
use diagnostics::diagnosis::{diagnose, DiagnosisConfig, Grade, Verdict};
use diagnostics::frequencies::FaultKind;
use rayon::prelude::*;

const SHAFT_HZ: f64 = 29.95;
const RESONANCE_HZ: f64 = 3000.0;
const ZETA: f64 = 0.03;

/// Record `i` of the recipe (module docs).
fn record(fs: f64, seconds: f64, mains_hz: Option<f64>, i: u64, salt: u64) -> Vec<f64> {
    let n = (fs * seconds).round() as usize;
    let mut rng = SplitMix64::new(1_000_003 * i + salt);
    let e = rng.gaussian(n);
    let mut x = resonance(&e, fs, RESONANCE_HZ, ZETA);
    if let Some(f) = mains_hz {
        let mean = x.iter().sum::<f64>() / n as f64;
        let sd = (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n as f64).sqrt();
        let a = 0.3 * sd;
        let harmonics = (4000.0 / f).floor() as usize;
        let phases: Vec<f64> = (0..harmonics)
            .map(|_| 2.0 * std::f64::consts::PI * rng.uniform())
            .collect();
        for (k, v) in x.iter_mut().enumerate() {
            let t = k as f64 / fs;
            *v += phases
                .iter()
                .enumerate()
                .map(|(m, p)| a * (2.0 * std::f64::consts::PI * (m + 1) as f64 * f * t + p).cos())
                .sum::<f64>();
        }
    }
    x
}

/// Alarms per family (outer, inner, ball), fault verdicts, and records whose mains
/// was detected as `mains_hz`, over `records` records.
struct Count {
    families: [usize; 3],
    verdicts: usize,
    mains_found: usize,
    records: usize,
}

fn count(
    fs: f64,
    seconds: f64,
    mains_hz: Option<f64>,
    records: usize,
    salt: u64,
    config: &DiagnosisConfig,
) -> Count {
    count_at(fs, seconds, SHAFT_HZ, mains_hz, records, salt, config)
}

fn count_at(
    fs: f64,
    seconds: f64,
    shaft_hz: f64,
    mains_hz: Option<f64>,
    records: usize,
    salt: u64,
    config: &DiagnosisConfig,
) -> Count {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let per: Vec<([bool; 3], bool, bool)> = (0..records as u64)
        .into_par_iter()
        .map(|i| {
            let x = record(fs, seconds, mains_hz, i, salt);
            let d = diagnose(&x, fs, shaft_hz, &g, config).unwrap();
            let alarm = |k: FaultKind| d.evidence_for(k).unwrap().grade >= Grade::Probable;
            (
                [
                    alarm(FaultKind::Outer),
                    alarm(FaultKind::Inner),
                    alarm(FaultKind::Ball),
                ],
                d.verdict != Verdict::None,
                mains_hz.is_some() && d.interference.mains_hz == mains_hz,
            )
        })
        .collect();
    let mut c = Count {
        families: [0; 3],
        verdicts: 0,
        mains_found: 0,
        records,
    };
    for (f, v, m) in per {
        for (n, a) in c.families.iter_mut().zip(f) {
            *n += usize::from(a);
        }
        c.verdicts += usize::from(v);
        c.mains_found += usize::from(m);
    }
    c
}

/// `P(K ≥ k)` for `K ~ Binomial(n, p)` (by the complement of the lower sum, terms by
/// the recurrence of the probability mass function in logs).
fn binomial_upper_tail(k: usize, n: usize, p: f64) -> f64 {
    if k == 0 {
        return 1.0;
    }
    let ln_q = (1.0 - p).ln();
    let mut ln_pmf = n as f64 * ln_q; // P(K = 0)
    let mut below = 0.0;
    for j in 0..k {
        below += ln_pmf.exp();
        ln_pmf += ((n - j) as f64).ln() - ((j + 1) as f64).ln() + p.ln() - ln_q;
    }
    (1.0 - below).max(0.0)
}

/// Panics if `k` alarms in `n` records reject "rate ≤ `alpha`" at 1 % (module docs).
fn assert_rate_at_most(case: &str, k: usize, n: usize, alpha: f64) {
    let p = binomial_upper_tail(k, n, alpha);
    println!(
        "{case}: {k} of {n} = {:.2e} (alpha {alpha:.0e}); P(K >= {k} | alpha) = {p:.3}",
        k as f64 / n as f64
    );
    assert!(p >= 0.01, "{case}: {k} of {n} alarms at alpha = {alpha}");
}

fn report(case: &str, c: &Count, alpha: f64) {
    for (kind, &k) in FaultKind::ALL.iter().zip(&c.families) {
        assert_rate_at_most(&format!("{case}, {kind}"), k, c.records, alpha);
    }
    // the record's verdict: at most the union of the three families
    assert_rate_at_most(
        &format!("{case}, verdict"),
        c.verdicts,
        c.records,
        3.0 * alpha,
    );
}

/// The binomial tail against a direct sum (n = 10, p = 0.3: P(K ≥ 3) = 0.6172172...,
/// the complement of 0.0282475 + 0.1210608 + 0.2334744; tables of the binomial law).
#[test]
fn binomial_tail_is_right() {
    assert!((binomial_upper_tail(3, 10, 0.3) - 0.617_217_2).abs() < 1e-6);
    assert_eq!(binomial_upper_tail(0, 10, 0.3), 1.0);
}

/// The key property: at 12 kHz, 1 s records, each family's false-alarm rate on
/// Gaussian noise is at most `alpha`, at the default `1e-3` (2 000 records) and at
/// `1e-2` (2 000 records), where the rate is large enough to be measured.
#[test]
fn gaussian_noise_false_alarm_rate_at_12_khz() {
    for (alpha, records, salt) in [(1e-3, 2000, 1), (1e-2, 2000, 2)] {
        let config = DiagnosisConfig::default().with_alpha(alpha).unwrap();
        let c = count(12_000.0, 1.0, None, records, salt, &config);
        report(&format!("12 kHz, alpha {alpha}"), &c, alpha);
    }
}

/// With strong mains harmonics (60 Hz, then 50 Hz; every multiple up to 4 kHz), 12 kHz,
/// 1 s, the shaft at 27.3 Hz (at 29.95 Hz the mains multiples are the even shaft
/// harmonics, `60 m ≈ 2m f_r`: also run): each family's rate at most `alpha` = 1e-3
/// over 2 000 records, and the mains found in nearly every record where it can be.
#[test]
fn gaussian_noise_with_mains_false_alarm_rate_at_12_khz() {
    let config = DiagnosisConfig::default();
    for (mains, shaft, salt) in [(60.0, 27.3, 3), (50.0, 27.3, 4), (60.0, SHAFT_HZ, 5)] {
        let c = count_at(12_000.0, 1.0, shaft, Some(mains), 2000, salt, &config);
        let case = format!("12 kHz, {mains} Hz mains, shaft {shaft} Hz");
        println!("{case}: mains found in {} of {}", c.mains_found, c.records);
        report(&case, &c, 1e-3);
        if shaft != SHAFT_HZ {
            assert!(c.mains_found >= c.records * 99 / 100, "{case}");
        }
    }
}

/// At 97.7 kHz (1 s records, 1 000 each), without and with the 60 Hz series: each
/// family's rate at most `alpha` = 1e-3.
#[test]
fn gaussian_noise_false_alarm_rate_at_97_7_khz() {
    let config = DiagnosisConfig::default();
    for (mains, salt) in [(None, 6), (Some(60.0), 7)] {
        let c = count_at(97_700.0, 1.0, 27.3, mains, 1000, salt, &config);
        let case = format!("97.7 kHz, mains {mains:?}");
        println!("{case}: mains found in {} of {}", c.mains_found, c.records);
        report(&case, &c, 1e-3);
    }
}

/// `P(K ≤ k)` for `K ~ Binomial(n, p)`.
fn binomial_lower_tail(k: usize, n: usize, p: f64) -> f64 {
    1.0 - binomial_upper_tail(k + 1, n, p)
}

/// The per-line law the thresholds rest on (`significance::line_tail`), on the
/// diagnosis's own spectrum: the squared envelope spectrum (order-4 Butterworth band
/// `[fs/8, 3fs/8]`, rectangular window) of the noise of the recipe, at the bins
/// nearest `h × BPFO` (`h` = 1, 2, 3; 1 s records at 12 kHz, 1 Hz bins), each line's
/// tail `P(A > r B)` against the median `B` of its background window. Under the model
/// the tails are uniform: the fraction at most `a` lies in the two-sided 99 % binomial
/// interval of `a` (both directions can fail: a heavier tail than the model's, or a
/// conservative one).
#[test]
fn line_tails_are_uniform_on_gaussian_noise() {
    use diagnostics::background::{local_median, BackgroundWindow};
    use diagnostics::band::{BandSource, SelectedBand};
    use diagnostics::demodulation::Demodulation;
    use diagnostics::significance::line_tail;
    use diagnostics::spectrum::SpectrumPlanner;

    let fs = 12_000.0;
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let bpfo = g.fault_frequencies_hz(SHAFT_HZ).unwrap().bpfo;
    let band = SelectedBand {
        low_hz: fs / 8.0,
        high_hz: 3.0 * fs / 8.0,
        source: BandSource::Fixed,
    };
    let records = 2000u64;
    let tails: Vec<f64> = (0..records)
        .into_par_iter()
        .flat_map_iter(|i| {
            let x = record(fs, 1.0, None, i, 7);
            let s = Demodulation::default()
                .apply(&mut SpectrumPlanner::new(), &x, fs, &band)
                .unwrap()
                .spectrum;
            let half = BackgroundWindow::default().half_width_hz(bpfo, s.frequency_step_hz);
            (1..=3)
                .map(|h| {
                    let f = h as f64 * bpfo;
                    let k = s.nearest_bin(f);
                    let n = s.bin_range(f - half, f + half).len();
                    let r = s.values[k] / local_median(&s, f, half);
                    line_tail(r * r, n)
                })
                .collect::<Vec<_>>()
        })
        .collect();
    let n = tails.len();
    for a in [0.01, 0.05] {
        let k = tails.iter().filter(|&&t| t <= a).count();
        let (up, low) = (binomial_upper_tail(k, n, a), binomial_lower_tail(k, n, a));
        println!(
            "line tails <= {a}: {k} of {n} = {:.4} (P(K >= k) = {up:.3}, P(K <= k) = {low:.3})",
            k as f64 / n as f64
        );
        assert!(up >= 0.005 && low >= 0.005, "{k} of {n} at {a}");
    }
}
