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

criterion_group!(diag, benches);
criterion_main!(diag);
