//! Real measured signals: the CWRU Bearing Data Center records in
//! `../shared/data/cwru` (or `$CWRU_DATA_DIR`) and the harder ones in
//! `../shared/data/cwru-extra` (or `$CWRU_EXTRA_DIR`). The reference is CWRU's
//! labelling of each record (fault type), and its published BPFO multiple 3.5848 for
//! the 6205 (the catalogue's SKF 6205-2RS JEM). Fan-end records (`*_FE`) are analysed
//! on their `FE` channel with the 6203-2RS JEM geometry, the others on `DE` with the
//! 6205-2RS JEM. Every diagnosis is also checked against the documented rule
//! (`common::rule`). Skipped with a message when a folder is absent, except with
//! `CI=true`.

mod common;

use std::path::Path;

use common::records::{label, record_inputs, records, SHAFT_HZ};
use common::rule::assert_verdict_follows_from_evidence;
use common::{cwru_dir, cwru_extra_dir, read_npz};
use diagnostics::diagnosis::{diagnose, Diagnosis, DiagnosisConfig, Grade, Verdict};
use diagnostics::filter::{butter, sosfiltfilt, BandType};
use diagnostics::frequencies::FaultKind;
use diagnostics::spectrum::{SpectrumPlanner, Window};

/// Diagnoses `file` of `dir` with the default settings (channel, bearing and rate
/// from its name), prints the explanation and checks it against the rule.
fn diagnose_record(dir: &Path, file: &str) -> Diagnosis {
    diagnose_with(dir, file, &DiagnosisConfig::default())
}

/// As [`diagnose_record`] with `config`.
fn diagnose_with(dir: &Path, file: &str, config: &DiagnosisConfig) -> Diagnosis {
    let (x, fs, geometry) = record_inputs(dir, file);
    let d = diagnose(&x, fs, SHAFT_HZ, &geometry, config).unwrap();
    println!(
        "== {file}: {} / {} — band {:.0}–{:.0} Hz ({:?}); {}\n{}",
        d.verdict,
        d.grade,
        d.band.low_hz,
        d.band.high_hz,
        d.band.source,
        d.summary,
        d.explanation()
    );
    assert_verdict_follows_from_evidence(file, &d);
    d
}

fn run(file: &str) -> Option<Diagnosis> {
    Some(diagnose_record(&cwru_dir()?, file))
}

fn run_extra(file: &str) -> Option<Diagnosis> {
    Some(diagnose_record(&cwru_extra_dir()?, file))
}

fn expect(d: Option<Diagnosis>, file: &str, verdict: Verdict) {
    if let Some(d) = d {
        assert_eq!(d.verdict, verdict, "{file}: {}", d.summary);
        assert_ne!(d.grade, Grade::NotDiagnosable, "{file}");
    }
}

/// A ball record may be called a race fault only if the returned evidence shows that
/// race's comb at the clear level.
fn assert_no_race_fault_without_a_clear_comb(file: &str, d: &Diagnosis) {
    let race = match d.verdict {
        Verdict::Outer => FaultKind::Outer,
        Verdict::Inner => FaultKind::Inner,
        Verdict::Ball | Verdict::None => return,
    };
    let grade = d.evidence_for(race).map(|e| e.grade);
    assert_eq!(
        grade,
        Some(Grade::Clear),
        "{file}: a ball record called {} without a clear comb",
        d.verdict
    );
}

#[test]
fn outer_race_records_are_outer() {
    for f in [
        "1797_OR_at6_7_DE12.npz",
        "1797_OR_at6_21_DE12.npz",
        "1797_OR_at3_7_DE12.npz",
        "1797_OR_at12_7_DE12.npz",
    ] {
        expect(run(f), f, Verdict::Outer);
    }
}

#[test]
fn inner_race_records_are_inner() {
    for f in ["1797_IR_7_DE12.npz", "1797_IR_21_DE12.npz"] {
        expect(run(f), f, Verdict::Inner);
    }
}

#[test]
fn healthy_record_is_none() {
    if let Some(d) = run("1797_Normal.npz") {
        assert_eq!(d.verdict, Verdict::None, "{}", d.summary);
    }
}

/// Ball faults are hard on these data (Smith & Randall found most not clearly
/// diagnosable): the result is printed, and only a false *race* verdict fails.
#[test]
fn ball_records_reported() {
    for f in ["1797_B_7_DE12.npz", "1797_B_21_DE12.npz"] {
        if let Some(d) = run(f) {
            println!("{f}: reported {:?} / {:?}", d.verdict, d.grade);
            assert!(
                matches!(d.verdict, Verdict::Ball | Verdict::None),
                "{f}: a ball record diagnosed as {:?}",
                d.verdict
            );
        }
    }
}

/// The harder records: the inner-race and fan-end (6203, `FE` channel) outer-race
/// records that the rule finds. `1797_IR_28_DE12` and `1797_OR_at12_7_FE` show their
/// fault only outside the kurtogram's band, where the ball records `1797_B_7_DE12` and
/// `1797_B_21_DE12` show race-fault combs as clear (docs/diagnostics.md, "Result on
/// the CWRU records"): they must not be called another fault.
#[test]
fn extra_race_records() {
    for (f, verdict) in [
        ("1797_IR_14_DE12.npz", Verdict::Inner),
        ("1797_IR_7_FE.npz", Verdict::Inner),
        ("1797_OR_at6_7_FE.npz", Verdict::Outer),
        ("1797_OR_at3_7_FE.npz", Verdict::Outer),
    ] {
        expect(run_extra(f), f, verdict);
    }
    for (f, verdict) in [
        ("1797_IR_28_DE12.npz", Verdict::Inner),
        ("1797_OR_at12_7_FE.npz", Verdict::Outer),
        // Known to show little or no outer-race signature (its README).
        ("1797_OR_at6_14_DE12.npz", Verdict::Outer),
    ] {
        if let Some(d) = run_extra(f) {
            assert!(
                d.verdict == verdict || d.verdict == Verdict::None,
                "{f}: called {}, another fault",
                d.verdict
            );
        }
    }
}

/// No ball record is called a race fault unless that race's comb is clear.
#[test]
fn extra_ball_records() {
    for f in [
        "1797_B_14_DE12.npz",
        "1797_B_28_DE12.npz",
        "1797_B_7_FE.npz",
    ] {
        if let Some(d) = run_extra(f) {
            assert_no_race_fault_without_a_clear_comb(f, &d);
        }
    }
    for f in ["1797_B_7_DE12.npz", "1797_B_21_DE12.npz"] {
        if let Some(d) = run(f) {
            assert_no_race_fault_without_a_clear_comb(f, &d);
        }
    }
}

/// The paper's pipeline on the 6:00 outer-race record: order-4 Butterworth
/// band-pass 2–4 kHz, zero phase, Hilbert envelope, envelope spectrum. Its largest
/// line between 50 and 500 Hz is BPFO = 3.5848 × 29.95 Hz (CWRU), within 1 %.
#[test]
fn envelope_spectrum_peaks_at_bpfo() {
    let Some(dir) = cwru_dir() else { return };
    let x = read_npz(&dir.join("1797_OR_at6_7_DE12.npz"), "DE");
    let fs = 12_000.0;
    let sos = butter(4, BandType::Bandpass(2000.0, 4000.0), fs).unwrap();
    let y = sosfiltfilt(&sos, &x).unwrap();
    let s = SpectrumPlanner::new()
        .envelope_spectrum(&y, fs, Window::Rectangular)
        .unwrap();
    let r = s.bin_range(50.0, 500.0);
    let k = r
        .clone()
        .max_by(|&a, &b| s.values[a].total_cmp(&s.values[b]))
        .unwrap();
    let bpfo = 3.5848 * 29.95;
    let f = s.frequency(k);
    println!("envelope spectrum peak {f:.3} Hz, BPFO {bpfo:.3} Hz");
    assert!((f - bpfo).abs() <= 0.01 * bpfo, "peak at {f} Hz");
}

/// The speed the diagnosis estimates from the shaft harmonics of the envelope
/// spectrum lies within 0.2 % of the rpm in every record's name (1797 rpm; the data's
/// README: the speed drifts by a few rpm), and it is the speed the diagnosis used.
#[test]
fn speed_estimates_match_the_names() {
    let folders = [cwru_dir(), cwru_extra_dir()];
    for dir in folders.iter().flatten() {
        for f in records(dir) {
            let d = diagnose_record(dir, &f);
            let rpm: f64 = f.split('_').next().unwrap().parse().unwrap();
            let e = d.speed.estimate.as_ref().unwrap_or_else(|| {
                panic!("{f}: no speed estimate ({:?})", d.speed);
            });
            let est = e.shaft_rpm();
            println!(
                "{f}: estimated {est:.2} rpm from {} harmonics of the {:?} spectrum (name {rpm})",
                e.comb.harmonics_used,
                d.speed.spectrum.unwrap()
            );
            assert!((est - rpm).abs() <= 0.002 * rpm, "{f}: estimated {est} rpm");
            assert_eq!(d.speed.shaft_hz, e.shaft_hz);
            assert_eq!(d.fault_frequencies.shaft, e.shaft_hz, "{f}");
        }
    }
}

/// Pre-whitening is an option, not the default, because it does not help on the
/// shared records: with cepstrum pre-whitening, or with the random part of the
/// discrete/random separation, the diagnosis gets no more records right, or calls
/// more records another fault (a race fault on a ball record, or a wrong race), than
/// without it. Prints the table of verdicts with and without (docs/diagnostics.md).
#[test]
fn prewhitening_is_not_the_default_because_it_does_not_help() {
    use diagnostics::diagnosis::Prewhitening;
    let configs = [
        Prewhitening::None,
        Prewhitening::Cepstrum,
        Prewhitening::Drs,
    ]
    .map(|p| DiagnosisConfig::default().with_prewhitening(p).unwrap());
    assert_eq!(
        DiagnosisConfig::default().prewhitening(),
        Prewhitening::None
    );
    let (mut right, mut wrong) = ([0usize; 3], [0usize; 3]);
    let folders = [cwru_dir(), cwru_extra_dir()];
    println!("| record | label | default | pre-whitened | DRS (band) |\n|---|---|---|---|---|");
    for dir in folders.iter().flatten() {
        for f in records(dir) {
            let want = label(&f);
            let mut cells = Vec::new();
            for (i, c) in configs.iter().enumerate() {
                let d = diagnose_with(dir, &f, c);
                right[i] += usize::from(d.verdict == want);
                wrong[i] += usize::from(d.verdict != want && d.verdict != Verdict::None);
                let band = if c.prewhitening() == Prewhitening::Drs {
                    format!(" {:.0}–{:.0} Hz", d.band.low_hz, d.band.high_hz)
                } else {
                    String::new()
                };
                cells.push(format!("{} ({}){band}", d.verdict, d.grade));
            }
            println!(
                "| {} | {want} | {} | {} | {} |",
                f.trim_end_matches(".npz"),
                cells[0],
                cells[1],
                cells[2]
            );
        }
    }
    println!(
        "right: default {}, pre-whitened {}, DRS {}; another fault: default {}, pre-whitened {}, DRS {}",
        right[0], right[1], right[2], wrong[0], wrong[1], wrong[2]
    );
    if folders.iter().all(Option::is_some) {
        for i in 1..3 {
            assert!(
                right[i] <= right[0] || wrong[i] > wrong[0],
                "{:?} helps ({right:?} right, {wrong:?} wrong): make it the default",
                configs[i].prewhitening()
            );
        }
    }
}

/// Over orders, a constant-speed record is diagnosed as over frequency. Every shared
/// record is tracked by a constant shaft speed at the speed its own diagnosis
/// estimated (`ShaftAngle::from_speed_profile`) and diagnosed by `diagnose_in_orders`:
/// each verdict graded clear over frequency is the same over orders, each `none` stays
/// `none`, and the named family's counted lines lie at the same multiples of the shaft
/// speed within one bin (`1/revolutions` orders; the two spectra are of the same
/// record, one over `1/T` Hz bins, the other over orders after resampling). A
/// *probable* verdict rests on lines near the 10 and 16 dB thresholds, where the
/// resampling's fraction of a dB can move it: those that change are printed with the
/// explanation over orders (docs/diagnostics.md, "Diagnosis over orders").
#[test]
fn constant_speed_records_get_the_same_verdict_over_orders() {
    use diagnostics::diagnosis::diagnose_in_orders;
    use diagnostics::order::ShaftAngle;
    let folders = [cwru_dir(), cwru_extra_dir()];
    let (mut same, mut all) = (0, 0);
    for dir in folders.iter().flatten() {
        for f in records(dir) {
            let over_time = diagnose_record(dir, &f);
            let (x, fs, geometry) = record_inputs(dir, &f);
            let rpm = over_time.speed.rpm();
            let t_end = (x.len() - 1) as f64 / fs;
            let angle = ShaftAngle::from_speed_profile(&[0.0, t_end], &[rpm, rpm], fs).unwrap();
            let config = DiagnosisConfig::default();
            let over_orders = diagnose_in_orders(&x, &angle, &geometry, &config).unwrap();
            println!(
                "{f}: over time {} ({}), over orders {} ({}); {}",
                over_time.verdict,
                over_time.grade,
                over_orders.verdict,
                over_orders.grade,
                over_orders.summary
            );
            assert_verdict_follows_from_evidence(&f, &over_orders);
            all += 1;
            if over_orders.verdict != over_time.verdict {
                println!("{}", over_orders.explanation());
                assert!(
                    over_time.grade == Grade::Probable,
                    "{f}: a {} verdict over time changed over orders",
                    over_time.grade
                );
                continue;
            }
            same += 1;
            let named = |d: &Diagnosis| {
                d.verdict
                    .fault_kind()
                    .and_then(|k| d.evidence_for(k).cloned())
            };
            if let (Some(a), Some(b)) = (named(&over_time), named(&over_orders)) {
                let bin = over_orders.spectrum.frequency_step_hz;
                for (ha, hb) in a.harmonics.iter().zip(&b.harmonics) {
                    if ha.counted() && hb.counted() {
                        let (fa, fb) = (
                            ha.line.frequency_hz / over_time.speed.shaft_hz,
                            hb.line.frequency_hz,
                        );
                        assert!(
                            (fa - fb).abs() <= bin,
                            "{f} {:?} {}: {fa} vs {fb} orders",
                            a.kind,
                            ha.order
                        );
                    }
                }
            }
        }
    }
    println!("same verdict over orders as over frequency: {same} of {all}");
}
