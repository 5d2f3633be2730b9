//! The paper's qualitative findings, asserted on the study at reduced duration, and the
//! validation on the real CWRU records.
//!
//! References: the paper (section VI and Fig. 4/5: BPFO ≈ 107 Hz with its 2× and 3×
//! harmonics distinguishable from the noise floor at every angle, 270° the strongest); the
//! kinematic BPFO `z/2 (1 − d/D cos α) f_r` (Harris, *Rolling Bearing Analysis*), which for
//! the 6205 at 1797 rpm is 107.4 Hz by CWRU's own figure (BPFO = 3.5848 × shaft); the CWRU
//! file labels.

mod common;
use bearing_vibration::diagnostics::diagnosis::Verdict;
use bearing_vibration::study::{self, PaperStudyConfig};
use bearing_vibration::sweep::{sweep, Axis};
use bearing_vibration::{Bearing, RunSettings, Scenario};
use common::cwru_dir;

/// 10 dB: the detection threshold of `diagnostics::diagnosis` (false-alarm rate 0.1 % per
/// bin for Rayleigh-distributed noise), used here as "above the local background".
const ABOVE_BACKGROUND: f64 = 3.162_277_660_168_379_5;

fn short_config() -> PaperStudyConfig {
    PaperStudyConfig {
        // 0.1 s settling + 0.5 s analysed: 2 Hz bins, ≤ 0.93 % of BPFO
        run: RunSettings::new().with_duration_s(0.6).unwrap(),
        sweep_deg: vec![],
        ..PaperStudyConfig::default()
    }
}

#[test]
fn paper_findings_hold_for_both_presets() {
    let studies = study::paper_study(&short_config(), &|_| {}).unwrap();
    assert_eq!(studies.len(), 2);
    for st in &studies {
        // CWRU's figure for the 6205: BPFO = 3.5848 × 1797/60 Hz.
        assert!((st.frequencies.bpfo - 3.5848 * 1797.0 / 60.0).abs() < 0.05);
        assert_eq!(st.table.len(), 4);
        for r in &st.table {
            let rel = (r.bpfo_detected_hz - r.bpfo_expected_hz).abs() / r.bpfo_expected_hz;
            assert!(
                rel < 0.01,
                "{} {}°: BPFO off by {:.2} %",
                r.preset,
                r.defect_deg,
                100.0 * rel
            );
            assert!(
                r.bpfo_snr > ABOVE_BACKGROUND,
                "{} {}° BPFO {:?}",
                r.preset,
                r.defect_deg,
                r
            );
            assert!(
                r.bpfo2_snr > ABOVE_BACKGROUND,
                "{} {}° 2xBPFO {:?}",
                r.preset,
                r.defect_deg,
                r
            );
            assert!(
                r.bpfo3_snr > ABOVE_BACKGROUND,
                "{} {}° 3xBPFO {:?}",
                r.preset,
                r.defect_deg,
                r
            );
        }
        let at = |d: f64| st.row(d).unwrap();
        assert!(at(270.0).rms > at(90.0).rms);
        for d in [0.0, 90.0, 180.0] {
            assert!(
                at(270.0).peak_accel > at(d).peak_accel,
                "{}: peak at 270° {} not above {}° {}",
                st.preset,
                at(270.0).peak_accel,
                d,
                at(d).peak_accel
            );
            assert!(
                at(270.0).bpfo_amplitude > at(d).bpfo_amplitude,
                "{}: BPFO at 270° {} not above {}° {}",
                st.preset,
                at(270.0).bpfo_amplitude,
                d,
                at(d).bpfo_amplitude
            );
        }
    }
    // The outputs the example writes: files, CSV headers, JSON keys of the issue.
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("paper-outputs");
    let written = study::write_paper_outputs(&studies, &dir, study::DataFormat::Csv).unwrap();
    for name in [
        "fig4_time_cwru_6205.svg",
        "fig5_envelope_paper_table_i.svg",
        "signal_cwru_6205_270.csv",
        "envelope_spectrum_paper_table_i_090.csv",
        "table_cwru_6205.csv",
    ] {
        assert!(written.contains(&dir.join(name)), "{name} not written");
    }
    let sig = std::fs::read_to_string(dir.join("signal_cwru_6205_270.csv")).unwrap();
    assert!(sig.starts_with("time_s,accel_x,accel_y\n"));
    let spec = std::fs::read_to_string(dir.join("envelope_spectrum_cwru_6205_000.csv")).unwrap();
    assert!(spec.starts_with("frequency_hz,amplitude\n"));
    let json = serde_json::to_value(&studies[0].table).unwrap();
    for key in [
        "preset",
        "defect_deg",
        "peak_accel",
        "rms",
        "bpfo_expected_hz",
        "bpfo_detected_hz",
        "bpfo_amplitude",
    ] {
        assert!(json[0].get(key).is_some(), "JSON key {key} missing");
    }
}

#[test]
fn sweep_is_identical_on_one_and_three_threads() {
    let base = Scenario::new(Bearing::PaperTableI)
        .unwrap()
        .with_paper_defect_deg(0.0)
        .unwrap()
        .with_duration_s(0.2)
        .unwrap()
        .with_settle_s(0.05)
        .unwrap()
        .with_analysis(
            bearing_vibration::EnvelopeAnalysis::new()
                .with_band(430.0, 9000.0)
                .unwrap(),
        );
    let angles = [0.0, 45.0, 90.0, 200.0, 270.0];
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| sweep(&base, Axis::DefectAngleDeg, &angles).unwrap())
    };
    let (one, three) = (run(1), run(3));
    for (i, (a, b)) in one.iter().zip(&three).enumerate() {
        assert_eq!(a.defect_deg, vec![angles[i]], "order kept");
        assert_eq!(a.signal.ay, b.signal.ay, "bit-identical signals");
        assert_eq!(a.analysis.lines, b.analysis.lines);
    }
    // the speed and load axes change what they say
    let s = Axis::ShaftSpeedRpm.apply(&base, 1200.0).unwrap();
    assert_eq!(s.shaft_rpm(), 1200.0);
    let w = Axis::RadialLoadN.apply(&base, 10.0).unwrap();
    assert_eq!(w.load_n(), 10.0);
    // and go through the validated setters
    assert!(Axis::RadialLoadN.apply(&base, -1.0).is_err());
    assert!(Axis::DefectAngleDeg.apply(&base, f64::NAN).is_err());
}

#[test]
fn cwru_records_are_diagnosed_as_labelled() {
    let Some(dir) = cwru_dir() else { return };
    let v = study::cwru_validation(&dir, &|_| {}).unwrap();
    assert_eq!(v.rows.len(), 9);
    for r in &v.rows {
        match r.record.expected {
            // Outer- and inner-race records of the CWRU drive end are diagnosable in Smith
            // & Randall's benchmark (MSSP 2015) at 0 HP: required to be right.
            Verdict::Outer | Verdict::Inner | Verdict::None => assert!(
                r.correct,
                "{}: expected {:?}, got {:?} ({})",
                r.record.name, r.record.expected, r.diagnosis.verdict, r.diagnosis.summary
            ),
            // Ball faults are often not diagnosable in that benchmark: a miss (none) is
            // acceptable, calling them another fault is not.
            Verdict::Ball => assert!(
                matches!(r.diagnosis.verdict, Verdict::Ball | Verdict::None),
                "{}: ball record called {:?}",
                r.record.name,
                r.diagnosis.verdict
            ),
        }
    }
    let total: usize = v.confusion.iter().flatten().sum();
    assert_eq!(total, 9);
}

#[test]
fn cwru_outer_race_load_zone_record_is_strongest() {
    let Some(dir) = cwru_dir() else { return };
    let p = study::cwru_positions(&dir).unwrap();
    let pos: Vec<&str> = p.iter().map(|r| r.position.as_str()).collect();
    assert_eq!(pos, ["6:00", "3:00", "12:00"]);
    // The README: 6:00 is centred in the load zone; the paper's finding is that a defect
    // there gives the strongest BPFO line.
    assert!(p[0].bpfo_amplitude_g > p[1].bpfo_amplitude_g);
    assert!(p[0].bpfo_amplitude_g > p[2].bpfo_amplitude_g);
    assert_eq!(p[0].angle_deg, 270.0);
}

#[test]
fn missing_cwru_folder_is_a_clear_error() {
    let e = study::cwru_validation(std::path::Path::new("/nonexistent/cwru"), &|_| {}).unwrap_err();
    assert!(e.to_string().contains("/nonexistent/cwru"), "{e}");
}

/// The examples' binaries (built by `cargo test` next to the test executable), if present.
fn example(name: &str) -> Option<std::path::PathBuf> {
    let exe = std::env::current_exe().ok()?;
    let p = exe.parent()?.parent()?.join("examples").join(name);
    p.exists().then_some(p)
}

#[test]
fn examples_reject_bad_flags_with_exit_code_2() {
    for name in [
        "paper_reproduction",
        "diagnose",
        "simulate",
        "cwru_validation",
    ] {
        let Some(bin) = example(name) else {
            eprintln!("skipping: example {name} not built");
            continue;
        };
        let out = std::process::Command::new(&bin)
            .arg("--no-such-flag")
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{name}");
        let help = std::process::Command::new(&bin)
            .arg("--help")
            .output()
            .unwrap();
        assert!(help.status.success());
        assert!(String::from_utf8_lossy(&help.stdout).contains("Usage"));
    }
    if let Some(bin) = example("cwru_validation") {
        let out = std::process::Command::new(bin)
            .arg("/nonexistent/cwru")
            .output()
            .unwrap();
        assert!(!out.status.success());
        assert!(String::from_utf8_lossy(&out.stderr).contains("/nonexistent/cwru"));
    }
}

#[test]
fn simulated_outer_race_fault_is_diagnosed_as_outer() {
    // Model → diagnostics, end to end: the diagnosis knows nothing of the model, only the
    // signal, the sample rate, the speed and the CWRU 6205 geometry (same bearing).
    for deg in [270.0, 0.0] {
        let s = Scenario::new(Bearing::Cwru6205)
            .unwrap()
            .with_paper_defect_deg(deg)
            .unwrap()
            .with_duration_s(0.6)
            .unwrap();
        let sig = s.simulate().unwrap();
        let from = (0.1 * sig.sample_rate_hz) as usize;
        let d = study::diagnose_signal(
            &sig.ay[from..],
            sig.sample_rate_hz,
            s.shaft_rpm(),
            &study::cwru_drive_end().unwrap(),
            &Default::default(),
        )
        .unwrap();
        assert_eq!(d.verdict, Verdict::Outer, "{deg}°: {}", d.summary);
    }
}
