//! Facade benches: file I/O of a 1-million-sample signal, one simulate-and-analyse run,
//! the `cwru_rig` run against the same scenario in a rigid housing, and the figures and
//! HTML report of diagnosed CWRU records (skipped without the data).
//!
//! `cargo bench -p bearing-vibration --bench facade` (`-- report` for the report benches,
//! `-- cwru_rig_vs_rigid` for the housing's, the roughness' and the rotor's cost)

use bearing_vibration::bearing_model::Race;
use bearing_vibration::bearing_model::RollingElements;
use bearing_vibration::diagnostics::diagnosis::DiagnosisConfig;
use bearing_vibration::report::{DiagnosedRecord, FigureOptions, Recording, Report};
use bearing_vibration::rig::{edm_fault, CwruRig};
use bearing_vibration::study;
use bearing_vibration::sweep::par_map;
use bearing_vibration::{io, Bearing, EnvelopeAnalysis, Scenario};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn io_benches(c: &mut Criterion) {
    let x: Vec<f64> = (0..1_000_000).map(|i| (i as f64 * 1e-3).sin()).collect();
    let dir = std::env::temp_dir().join("bv-bench");
    std::fs::create_dir_all(&dir).unwrap();
    let npy = dir.join("x.npy");
    let csv = dir.join("x.csv");
    let wav = dir.join("x.wav");
    let mut g = c.benchmark_group("io_1M_samples");
    g.sample_size(10).measurement_time(Duration::from_secs(3));
    g.bench_function("write_npy", |b| b.iter(|| io::write_npy(&npy, &x).unwrap()));
    g.bench_function("read_npy", |b| b.iter(|| io::read_npy(&npy).unwrap()));
    g.bench_function("write_csv", |b| {
        b.iter(|| io::write_csv(&csv, &[("accel", &x)]).unwrap())
    });
    g.bench_function("read_csv", |b| {
        b.iter(|| io::read_csv(&csv, &"accel".into(), None).unwrap())
    });
    g.bench_function("write_wav", |b| {
        b.iter(|| io::write_wav(&wav, &[&x], 48_000.0, io::WavNormalization::Peak).unwrap())
    });
    g.bench_function("read_wav", |b| b.iter(|| io::read_wav(&wav, 0).unwrap()));
    g.finish();
}

fn scenario_bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("scenario_run");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    for bearing in [Bearing::PaperTableI, Bearing::Cwru6205] {
        let s = Scenario::new(bearing.clone())
            .unwrap()
            .with_paper_defect_deg(270.0)
            .unwrap()
            .with_duration_s(0.6)
            .unwrap()
            .with_analysis(EnvelopeAnalysis::new().with_band(430.0, 9000.0).unwrap());
        g.bench_function(format!("{}_0.6s_20kHz", bearing.name()), |b| {
            b.iter(|| s.run().unwrap())
        });
        // Point sampling (no oversampling, aliases): the cost of anti-aliasing is the
        // difference to the line above.
        let p = s.clone().with_oversampling(1).unwrap();
        g.bench_function(
            format!("{}_0.6s_20kHz_point_sampled", bearing.name()),
            |b| b.iter(|| p.run().unwrap()),
        );
    }
    g.finish();
}

/// The noise-free `cwru_rig` simulation (0.007 in outer-race pit at 6:00, 0.2 s at 12 kHz,
/// oversampled to 168 kHz: housing and three resonances) against the same scenario with a
/// rigid housing (`Scenario::with_rigid_housing`): the cost of the housing and sensor
/// DOFs (issue 10's goal: at most +30 % wall time).
fn rig_bench(c: &mut Criterion) {
    let rig = CwruRig::new()
        .with_fault(edm_fault(Race::Outer, 270.0, 0.007).unwrap())
        .with_duration_s(0.2)
        .and_then(|r| r.scenario())
        .unwrap();
    let rigid = rig.clone().with_rigid_housing();
    let mut g = c.benchmark_group("cwru_rig_vs_rigid");
    g.sample_size(10).measurement_time(Duration::from_secs(6));
    g.bench_function("cwru_rig_0.2s", |b| b.iter(|| rig.simulate().unwrap()));
    g.bench_function("rigid_housing_0.2s", |b| {
        b.iter(|| rigid.simulate().unwrap())
    });
    // the same rig with quasi-static (massless) balls (`docs/model.md` §15)
    let massless = rig
        .clone()
        .with_rolling_elements(RollingElements::QuasiStatic)
        .unwrap();
    g.bench_function("cwru_rig_quasi_static_0.2s", |b| {
        b.iter(|| massless.simulate().unwrap())
    });
    // the same two with rough surfaces at the drive end's identified 0.006 µm
    // (`docs/model.md` §18): the cost of the roughness
    let rough = rig.clone().with_roughness_um(0.006).unwrap();
    g.bench_function("cwru_rig_rough_0.2s", |b| {
        b.iter(|| rough.simulate().unwrap())
    });
    let rough_massless = massless.with_roughness_um(0.006).unwrap();
    g.bench_function("cwru_rig_rough_quasi_static_0.2s", |b| {
        b.iter(|| rough_massless.simulate().unwrap())
    });
    // the smooth rig with the rotor's forces at the centre of the training set's ranges
    // (`docs/model.md` §19): their cost
    let forces = bearing_vibration::scenario::RotorForces {
        unbalance_g_mm: 47.0,
        misalignment_n: 2.5,
        misalignment_4x_n: 1.25,
        mains_pull_n: 2.5,
        ..Default::default()
    };
    let driven = rig.clone().with_rotor(forces.rotor().unwrap()).unwrap();
    g.bench_function("cwru_rig_rotor_0.2s", |b| {
        b.iter(|| driven.simulate().unwrap())
    });
    g.finish();
}

/// Figures of one record (`1797_OR_at6_7_DE12`, 10 s at 12 kHz), and a 20-record
/// report from the samples (diagnosis, figures and HTML of the nine shared records,
/// cycled to 20).
fn report_benches(c: &mut Criterion) {
    let dir = study::default_cwru_dir();
    let Ok(records) = study::cwru_records(&dir) else {
        eprintln!("skipping report benches: no CWRU data at {}", dir.display());
        return;
    };
    if records.is_empty() {
        eprintln!("skipping report benches: no CWRU data at {}", dir.display());
        return;
    }
    let recordings: Vec<Recording> = records
        .iter()
        .map(|r| Recording::from_cwru(r).unwrap())
        .collect();
    let geometry = study::cwru_drive_end().unwrap();
    let config = DiagnosisConfig::default();
    let diagnose = |r: &Recording| DiagnosedRecord::new(r.clone(), &geometry, &config).unwrap();
    let outer = recordings
        .iter()
        .find(|r| r.name() == "1797_OR_at6_7_DE12")
        .map(diagnose)
        .unwrap();
    let mut g = c.benchmark_group("report");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.bench_function("figures_one_record", |b| {
        b.iter(|| outer.figures(&FigureOptions::default()).unwrap())
    });
    let twenty: Vec<&Recording> = recordings.iter().cycle().take(20).collect();
    g.bench_function("report_20_records", |b| {
        b.iter(|| {
            let diagnosed = par_map(&twenty, |r| diagnose(r));
            Report::new("bench")
                .with_records(diagnosed)
                .to_html()
                .unwrap()
        })
    });
    g.finish();
}

criterion_group!(
    benches,
    io_benches,
    scenario_bench,
    rig_bench,
    report_benches
);
criterion_main!(benches);
