//! Shaft speed from the signal ([`diagnostics::speed`]): synthetic signals of known
//! speed, and the CWRU records, whose names give the nominal 1797 rpm.

mod common;

use std::f64::consts::PI;

use common::synth::{noise, ring_at, SplitMix64};
use diagnostics::comb::CombConfig;
use diagnostics::filter::{butter, sosfiltfilt, BandType};
use diagnostics::spectrum::{SpectrumPlanner, Window};
use diagnostics::speed::{shaft_speed_from_signal, shaft_speed_from_spectrum, SpeedEvidence};

const FS: f64 = 12_000.0;
const NOMINAL_HZ: f64 = 1797.0 / 60.0;
/// CWRU's BPFO multiple of the 6205.
const BPFO_MULTIPLE: f64 = 3.5848;

/// Shaft harmonics 1..=10 at 29.93 Hz (0.07 % below the nominal) with random phases,
/// plus mains lines at 60, 120, …, 300 Hz of similar size (2 f_r and 4 f_r lie 0.23 %
/// from 60 and 120 Hz, under two bins) and Gaussian noise (σ = 1, about 30 dB below the
/// lines per bin), 10 s at 12 kHz. The estimate lies within 0.02 % (the comb grid alone
/// is 0.017 %).
#[test]
fn shaft_harmonics_in_noise_beside_mains_lines() {
    let true_hz = 29.93;
    let n = 120_000;
    let mut rng = SplitMix64::new(7);
    let shaft_phases: Vec<f64> = (0..10).map(|_| 2.0 * PI * rng.uniform()).collect();
    let mains_phases: Vec<f64> = (0..5).map(|_| 2.0 * PI * rng.uniform()).collect();
    let mut x = noise(n, 1.0, 11);
    for (i, v) in x.iter_mut().enumerate() {
        let t = i as f64 / FS;
        for (k, phase) in (1..=10).zip(&shaft_phases) {
            let a = 0.4 / (k as f64).sqrt();
            *v += a * (2.0 * PI * k as f64 * true_hz * t + phase).cos();
        }
        for (m, phase) in (1..=5).zip(&mains_phases) {
            *v += 0.2 * (2.0 * PI * 60.0 * m as f64 * t + phase).cos();
        }
    }
    let mut planner = SpectrumPlanner::new();
    let config = CombConfig::default();
    for nominal in [NOMINAL_HZ, 29.63, 30.2] {
        let s = shaft_speed_from_signal(&mut planner, &x, FS, nominal, &config).unwrap();
        let err = (s.shaft_hz - true_hz).abs() / true_hz;
        println!(
            "nominal {nominal:.2} Hz: {:.5} Hz ({} lines, se {:?}), error {:.2e}",
            s.shaft_hz, s.comb.harmonics_used, s.standard_error_hz, err
        );
        assert!(err < 2e-4, "{s:?}");
        assert!(s.comb.harmonics_used >= 8, "{s:?}");
        assert_eq!(s.evidence, SpeedEvidence::ShaftHarmonics);
    }
}

/// An outer-race impulse train: a 3 kHz resonance rung at every BPFO period
/// (BPFO = 3.5848 f_r, f_r = 29.93 Hz, no slip), amplitude-modulated by the shaft,
/// `1 + 0.5 cos 2π f_r t`, in noise. From the squared envelope spectrum of the
/// 2–4 kHz band: the fault comb gives f_r within 0.02 %, and so does the shaft line
/// that the modulation puts in the envelope.
#[test]
fn bpfo_impulse_train_with_shaft_modulation() {
    let true_hz = 29.93;
    let bpfo = BPFO_MULTIPLE * true_hz;
    let n = 120_000;
    let impacts: Vec<f64> = (0..)
        .map(|i| i as f64 / bpfo)
        .take_while(|&t| t < 10.0)
        .collect();
    let ring = ring_at(&impacts, FS, n, 3000.0, 800.0);
    let w = noise(n, 0.1, 5);
    let x: Vec<f64> = ring
        .iter()
        .zip(&w)
        .enumerate()
        .map(|(i, (r, w))| {
            let t = i as f64 / FS;
            (1.0 + 0.5 * (2.0 * PI * true_hz * t).cos()) * r + w
        })
        .collect();
    let sos = butter(4, BandType::Bandpass(2000.0, 4000.0), FS).unwrap();
    let y = sosfiltfilt(&sos, &x).unwrap();
    let ses = SpectrumPlanner::new()
        .squared_envelope_spectrum(&y, FS, Window::Hann)
        .unwrap();
    let config = CombConfig::default().with_harmonics(5).unwrap();
    let evidence = SpeedEvidence::FaultComb {
        multiple: BPFO_MULTIPLE,
    };
    let s = shaft_speed_from_spectrum(&ses, Window::Hann, NOMINAL_HZ, evidence, &config).unwrap();
    let err = (s.shaft_hz - true_hz).abs() / true_hz;
    println!(
        "fault comb: {:.5} Hz, {} lines, error {err:.2e}",
        s.shaft_hz, s.comb.harmonics_used
    );
    assert!(err < 2e-4, "{s:?}");
    assert!(s.comb.harmonics_used >= 4);
    let config = CombConfig::default().with_harmonics(1).unwrap();
    let shaft = shaft_speed_from_spectrum(
        &ses,
        Window::Hann,
        NOMINAL_HZ,
        SpeedEvidence::ShaftHarmonics,
        &config,
    )
    .unwrap();
    let err = (shaft.shaft_hz - true_hz).abs() / true_hz;
    println!(
        "shaft line in the envelope: {:.5} Hz, error {err:.2e}",
        shaft.shaft_hz
    );
    assert!(err < 2e-4, "{shaft:?}");
}

/// Pure noise has no comb: a typed error, not a made-up speed.
#[test]
fn noise_gives_no_estimate() {
    let x = noise(120_000, 1.0, 3);
    let r = shaft_speed_from_signal(
        &mut SpectrumPlanner::new(),
        &x,
        FS,
        NOMINAL_HZ,
        &CombConfig::default().with_detection_db(20.0).unwrap(),
    );
    assert!(
        matches!(r, Err(diagnostics::DiagnosticsError::Degenerate { .. })),
        "{r:?}"
    );
}

/// The CWRU records (0 HP): the shaft-harmonic estimate lies within 0.2 % of the
/// 1797 rpm of their names. Printed per record, with the extra records if present.
#[test]
fn cwru_speed_within_0_2_percent_of_the_names() {
    let Some(dir) = common::cwru_dir() else {
        return;
    };
    let mut planner = SpectrumPlanner::new();
    let config = CombConfig::default();
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "npz"))
        .collect();
    files.sort();
    assert_eq!(files.len(), 9, "the nine shared records");
    let extra = dir.join("../cwru-extra");
    let mut extra_files: Vec<_> = std::fs::read_dir(&extra)
        .map(|d| {
            d.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|e| e == "npz"))
                .collect()
        })
        .unwrap_or_default();
    extra_files.sort();
    for (path, checked) in files
        .iter()
        .map(|p| (p, true))
        .chain(extra_files.iter().map(|p| (p, false)))
    {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let fs = if name.contains("Normal") {
            48_000.0
        } else {
            12_000.0
        };
        let x = common::read_npz(path, "DE");
        let s = shaft_speed_from_signal(&mut planner, &x, fs, NOMINAL_HZ, &config).unwrap();
        let rel = (s.shaft_rpm() - 1797.0) / 1797.0;
        let lines: Vec<String> = s
            .comb
            .harmonics
            .iter()
            .map(|h| format!("{}{}", h.order, if h.used { "" } else { "-" }))
            .collect();
        println!(
            "{name:28} {:8.2} rpm ({:+.3} % vs 1797), se {:.2} rpm, lines [{}]{}",
            s.shaft_rpm(),
            100.0 * rel,
            60.0 * s.standard_error_hz.unwrap_or(f64::NAN),
            lines.join(" "),
            if checked {
                ""
            } else {
                "  (cwru-extra, not asserted)"
            }
        );
        if checked {
            assert!(rel.abs() <= 2e-3, "{name}: {} rpm", s.shaft_rpm());
        }
    }
}
