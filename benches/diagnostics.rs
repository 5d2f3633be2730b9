//! Criterion benches of the `diagnostics` crate on a CWRU record.
//!
//! `cargo bench -p diagnostics --bench diagnostics`; compare with
//! `python3 benches/scipy_pipeline.py` (same record, same steps).
//!
//! Signal: the first 121 991 samples of the DE channel of `1797_OR_at6_7_DE12.npz`
//! from `../shared/data/cwru` (or `$CWRU_DATA_DIR`); a synthetic signal of the same
//! length (the formula of the Python script) when the folder is absent.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};

#[path = "../crates/diagnostics/tests/common/data_dir.rs"]
mod data_dir;
use bearing_kinematics::catalogue;
use diagnostics::diagnosis::{diagnose, diagnose_in_orders, DiagnosisConfig, Prewhitening};
use diagnostics::filter::{butter, sosfiltfilt, BandType};
use diagnostics::kurtogram::fast_kurtogram;
use diagnostics::order::ShaftAngle;
use diagnostics::spectrum::{SpectrumPlanner, Window};

const N: usize = 121_991;
const FS: f64 = 12_000.0;

fn signal() -> Vec<f64> {
    let dir = data_dir::cwru_data_dir();
    let path = dir.join("1797_OR_at6_7_DE12.npz");
    let read = || -> Option<Vec<f64>> {
        let file = std::fs::File::open(&path).ok()?;
        let mut npz = npyz::npz::NpzArchive::new(std::io::BufReader::new(file)).ok()?;
        let v: Vec<f64> = npz.by_name("DE").ok()??.into_vec().ok()?;
        Some(v[..N.min(v.len())].to_vec())
    };
    match read() {
        Some(v) => {
            eprintln!("bench signal: {} ({} samples)", path.display(), v.len());
            v
        }
        None => {
            eprintln!("bench signal: synthetic ({} not found)", path.display());
            (0..N)
                .map(|i| {
                    let t = i as f64 / FS;
                    let tau = t % (1.0 / 107.36);
                    (-800.0 * tau).exp() * (2.0 * std::f64::consts::PI * 3000.0 * tau).sin()
                        + 0.1 * (0.37 * i as f64).sin()
                })
                .collect()
        }
    }
}

fn benches(c: &mut Criterion) {
    let x = signal();
    let mut g = c.benchmark_group("cwru_121991");
    g.sample_size(10).measurement_time(Duration::from_secs(3));

    // The paper's pipeline, as in benches/scipy_pipeline.py.
    let mut planner = SpectrumPlanner::new();
    g.bench_function("paper_pipeline", |b| {
        b.iter(|| {
            let sos = butter(4, BandType::Bandpass(2000.0, 4000.0), FS).unwrap();
            let y = sosfiltfilt(&sos, black_box(&x)).unwrap();
            planner
                .envelope_spectrum(&y, FS, Window::Rectangular)
                .unwrap()
        })
    });
    let sos = butter(4, BandType::Bandpass(2000.0, 4000.0), FS).unwrap();
    g.bench_function("sosfiltfilt_order4", |b| {
        b.iter(|| sosfiltfilt(&sos, black_box(&x)).unwrap())
    });
    let mut env = vec![0.0; x.len()];
    g.bench_function("hilbert_envelope", |b| {
        b.iter(|| {
            planner
                .envelope_planner()
                .envelope_into(black_box(&x), &mut env)
                .unwrap()
        })
    });
    // Anti-alias decimation by 8 (order-16 Butterworth, zero phase), as the facade does
    // per channel for a simulation at 8 x the output rate.
    g.bench_function("decimate_q8", |b| {
        b.iter(|| diagnostics::resample::decimate(black_box(&x), 8).unwrap())
    });
    g.bench_function("fast_kurtogram_nlevel6", |b| {
        b.iter(|| fast_kurtogram(black_box(&x), FS, 6).unwrap())
    });
    let geometry = catalogue::lookup("6205-2RS JEM").unwrap();
    let run = || {
        diagnose(
            black_box(&x),
            FS,
            29.95,
            &geometry,
            &DiagnosisConfig::default(),
        )
        .unwrap()
    };
    g.bench_function("diagnose_default", |b| b.iter(run));
    // The same on one thread (the kurtogram's bands otherwise run in parallel).
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    g.bench_function("diagnose_default_1thread", |b| one.install(|| b.iter(run)));
    // With the discrete/random separation before the band selection (`Prewhitening::Drs`).
    let drs = DiagnosisConfig::default()
        .with_prewhitening(Prewhitening::Drs)
        .unwrap();
    g.bench_function("diagnose_drs", |b| {
        b.iter(|| diagnose(black_box(&x), FS, 29.95, &geometry, &drs).unwrap())
    });
    // Over shaft orders (`diagnose_in_orders`), the angle of a constant 29.95 Hz: the
    // cost of resampling the envelope to the shaft angle.
    let t_end = (x.len() - 1) as f64 / FS;
    let angle =
        ShaftAngle::from_speed_profile(&[0.0, t_end], &[60.0 * 29.95, 60.0 * 29.95], FS).unwrap();
    g.bench_function("diagnose_in_orders", |b| {
        b.iter(|| {
            diagnose_in_orders(
                black_box(&x),
                &angle,
                &geometry,
                &DiagnosisConfig::default(),
            )
            .unwrap()
        })
    });
    g.finish();
}

/// A 6-s record at 97.656 kHz (issue 23's budget, 150 ms): Gaussian noise band-passed to
/// 2.5–3.5 kHz (a resonance excited by noise), unit RMS, and with `tones` sinusoids of
/// 0.1 RMS each between 1 and 3 kHz (seeded; the tonal-band path of the diagnosis).
fn fast_record(tones: usize) -> Vec<f64> {
    let fs = 97_656.25;
    let n = (6.0 * fs) as usize;
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut uniform = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let noise: Vec<f64> = (0..n)
        .map(|_| {
            let (u, v) = (uniform().max(1e-300), uniform());
            (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
        })
        .collect();
    let sos = butter(4, BandType::Bandpass(2500.0, 3500.0), fs).unwrap();
    let mut x = sosfiltfilt(&sos, &noise).unwrap();
    let rms = (x.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt();
    let freqs: Vec<(f64, f64)> = (0..tones)
        .map(|_| {
            (
                1000.0 + 2000.0 * uniform(),
                2.0 * std::f64::consts::PI * uniform(),
            )
        })
        .collect();
    for (i, v) in x.iter_mut().enumerate() {
        let t = i as f64 / fs;
        *v /= rms;
        for &(f, p) in &freqs {
            *v += 0.1 * std::f64::consts::SQRT_2 * (2.0 * std::f64::consts::PI * f * t + p).sin();
        }
    }
    x
}

fn fast_benches(c: &mut Criterion) {
    let geometry = catalogue::lookup("6205-2RS JEM").unwrap();
    let mut g = c.benchmark_group("fast_97656_6s");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for tones in [0usize, 48] {
        let x = fast_record(tones);
        g.bench_function(format!("diagnose_{tones}_tones"), |b| {
            b.iter(|| {
                diagnose(
                    black_box(&x),
                    97_656.25,
                    29.95,
                    &geometry,
                    &DiagnosisConfig::default(),
                )
                .unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(diag, benches, fast_benches);
criterion_main!(diag);
