//! Interference told from modulation without being told (issue 23): mains harmonics
//! beating inside the demodulation band put lines at multiples of the mains into the
//! squared envelope spectrum; the diagnosis finds the mains in the raw spectrum by
//! itself and discounts them, while impulsive faults are still found. Synthetic
//! records from a stated recipe and a seed (`common::synth`), each also checked
//! against the documented rule (`common::rule`).
//!
//! Recipe: `T` s at `fs` Hz of unit Gaussian noise (SplitMix64 seed `seed`) through a
//! 3 kHz resonance of damping ratio 3 % (`synth::resonance`), optionally with a fault's
//! impulse train of height `h √(fs / 12 kHz)` added before the resonance
//! (`synth::add_impulses`; the factor keeps the impulses' energy over the noise's in
//! the resonance the same at every rate; heights following the load zone
//! `(1 + 0.8 cos 2π f_r t)/1.8` for the inner race);
//! then plus mains harmonics `Σ a cos(2π m f_mains t + φ_m)` for the multiples `m` of
//! the case, `a` = `level` (0.3, or as stated) × the standard deviation of the
//! resonance output, phases `φ_m` uniform on `[0, 2π)` (SplitMix64 seed `seed + 1`):
//! sums of a few such lines in a band have a kurtosis below 3, as the issue's records
//! had (band-passed 3.02; phases linear in `m` would instead sum to a 60 Hz pulse
//! train, and Schroeder's quadratic phases to one in every narrow band).

mod common;

use std::f64::consts::PI;

use bearing_kinematics::catalogue;
use common::rule::assert_verdict_follows_from_evidence;
use common::synth::{add_impulses, resonance, SplitMix64};
use diagnostics::diagnosis::{diagnose, Diagnosis, DiagnosisConfig, MainsSource, Verdict};
use diagnostics::frequencies::{FaultKind, Geometry};

const RESONANCE_HZ: f64 = 3000.0;
const ZETA: f64 = 0.03;

/// A fault's impulse train: its rate (Hz), height, and whether the heights follow the
/// inner race's load zone at the shaft rate.
struct Fault {
    rate_hz: f64,
    height: f64,
    load_zone: bool,
}

#[allow(clippy::too_many_arguments)]
fn record(
    fs: f64,
    seconds: f64,
    seed: u64,
    shaft_hz: f64,
    fault: Option<Fault>,
    mains: (f64, f64),
    multiples: impl Iterator<Item = usize>,
) -> Vec<f64> {
    let (mains_hz, level) = mains;
    let n = (fs * seconds).round() as usize;
    let mut e = SplitMix64::new(seed).gaussian(n);
    if let Some(f) = fault {
        let zone = f.load_zone;
        let height = f.height * (fs / 12_000.0).sqrt();
        add_impulses(&mut e, fs, f.rate_hz, height, |t| {
            if zone {
                (1.0 + 0.8 * (2.0 * PI * shaft_hz * t).cos()) / 1.8
            } else {
                1.0
            }
        });
    }
    let mut x = resonance(&e, fs, RESONANCE_HZ, ZETA);
    let mean = x.iter().sum::<f64>() / n as f64;
    let sd = (x.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n as f64).sqrt();
    let a = level * sd;
    let multiples: Vec<usize> = multiples.collect();
    let mut phases = SplitMix64::new(seed + 1);
    for &m in &multiples {
        let phase = 2.0 * PI * phases.uniform();
        let w = 2.0 * PI * m as f64 * mains_hz / fs;
        for (k, v) in x.iter_mut().enumerate() {
            *v += a * (w * k as f64 + phase).cos();
        }
    }
    x
}

fn run(case: &str, x: &[f64], fs: f64, shaft_hz: f64, g: &Geometry) -> Diagnosis {
    let d = diagnose(x, fs, shaft_hz, g, &DiagnosisConfig::default()).unwrap();
    println!(
        "--- {case}: band {:.0}-{:.0} Hz ({:?})\n{}",
        d.band.low_hz,
        d.band.high_hz,
        d.band.source,
        d.explanation()
    );
    assert_verdict_follows_from_evidence(case, &d);
    d
}

/// Gaussian noise plus the 60 Hz series (every multiple up to 4 kHz) at 12 kHz, 4 s,
/// 6205 at 27.3 Hz: `none`, the mains found as 60 Hz, its lines removed and the band
/// Gaussian again. The same with a 50 Hz series: found as 50 Hz. (At CWRU's 29.95 Hz
/// every mains multiple lies within the speed tolerance of an even shaft harmonic,
/// `60 m ≈ 2m f_r`, and cannot be told from it: the shaft harmonics are discounted
/// instead.)
#[test]
fn gaussian_noise_with_mains_is_none_and_the_mains_is_found() {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    for (mains, seed) in [(60.0, 31), (50.0, 32)] {
        let top = (4000.0 / mains) as usize;
        let x = record(12_000.0, 4.0, seed, 27.3, None, (mains, 0.3), 1..=top);
        let d = run(&format!("noise + {mains} Hz"), &x, 12_000.0, 27.3, &g);
        assert_eq!(d.verdict, Verdict::None, "{}", d.summary);
        assert_eq!(d.interference.mains_hz, Some(mains));
        assert_eq!(d.interference.source, MainsSource::Detected);
        assert!(
            d.interference.removed_mains_bins >= 2,
            "{:?}",
            d.interference
        );
        assert!(!d.cyclostationarity.impulsive(), "{}", d.cyclostationarity);
        assert!(d
            .explanation()
            .contains(&format!("mains {mains} Hz detected")));
    }
}

/// The case of issue 23: 97.7 kHz, an 8-roller bearing (d = 7.5 mm, D = 33.5 mm:
/// BPFI = 4 (1 + d/D) f_r = 4.8955 f_r), the shaft speed putting BPFI 1.3 % below
/// 120 Hz, odd mains multiples `60 (2j + 1)` Hz up to 0.45 fs at `level` 0.2 (their
/// spacings, 120 Hz and its multiples, beat in whatever band is chosen), 2 s.
/// Gaussian: `none`, the mains found as 60 Hz and its lines removed, the band Gaussian
/// (as the issue's were) and no inner comb left; the same record plus an inner-race
/// impulse train at BPFI of height 12: `inner`, the band impulsive.
#[test]
fn the_issue_case_at_97_7_khz() {
    let fs = 97_700.0;
    let g = Geometry::new(8, 0.0075, 0.0335).unwrap();
    let bpfi_multiple = g.fault_multiples().bpfi;
    let shaft_hz = 120.0 / 1.013 / bpfi_multiple;
    let bpfi = g.fault_frequencies_hz(shaft_hz).unwrap().bpfi;
    let odd = || {
        (0..)
            .map(|j| 2 * j + 1)
            .take_while(|&m| m as f64 * 60.0 <= 0.45 * fs)
    };
    let x = record(fs, 2.0, 41, shaft_hz, None, (60.0, 0.2), odd());
    let d = run("issue case, healthy", &x, fs, shaft_hz, &g);
    assert_eq!(d.verdict, Verdict::None, "{}", d.summary);
    assert_eq!(d.interference.mains_hz, Some(60.0));
    assert!(
        d.interference.removed_mains_bins > 0,
        "{:?}",
        d.interference
    );
    assert!(!d.cyclostationarity.impulsive(), "{}", d.cyclostationarity);
    let inner = d.evidence_for(FaultKind::Inner).unwrap();
    assert!(inner.p_value > d.config.alpha(), "{inner:?}");

    let fault = Fault {
        rate_hz: bpfi,
        height: 12.0,
        load_zone: true,
    };
    let x = record(fs, 2.0, 41, shaft_hz, Some(fault), (60.0, 0.2), odd());
    let d = run("issue case, inner fault", &x, fs, shaft_hz, &g);
    assert_eq!(d.verdict, Verdict::Inner, "{}", d.summary);
    assert_eq!(d.interference.mains_hz, Some(60.0));
    assert!(d.cyclostationarity.impulsive(), "{}", d.cyclostationarity);
}

/// Impulsive faults are still found at 12 kHz and 97.7 kHz (6205 at 29.95 Hz, 2 s,
/// no mains): outer (height 8, no load zone) and inner (height 12, load zone); the
/// family's p-value is then far below `alpha` and the band impulsive.
#[test]
fn impulsive_faults_are_found_at_any_rate() {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let f = g.fault_frequencies_hz(29.95).unwrap();
    for fs in [12_000.0, 97_700.0] {
        for (kind, rate, height, zone) in [
            (Verdict::Outer, f.bpfo, 8.0, false),
            (Verdict::Inner, f.bpfi, 12.0, true),
        ] {
            let fault = Fault {
                rate_hz: rate,
                height,
                load_zone: zone,
            };
            let x = record(fs, 2.0, 51, 29.95, Some(fault), (60.0, 0.0), 0..0);
            let d = run(&format!("{kind} at {fs} Hz"), &x, fs, 29.95, &g);
            assert_eq!(d.verdict, kind, "{fs}: {}", d.summary);
            let e = d.evidence_for(kind.fault_kind().unwrap()).unwrap();
            assert!(e.p_value < 1e-6, "{fs}: {}", e.p_value);
            assert_eq!(d.interference.mains_hz, None);
        }
    }
}
