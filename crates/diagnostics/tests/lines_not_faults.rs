//! Lines that are not bearing faults (issue 13), on synthetic signals built here from a
//! stated recipe and a seed (`common::synth`): a mains line next to BPFI, strong shaft
//! harmonics next to BPFO, and a weak genuine fault that must still be found. Each
//! result is also checked against the documented rule (`common::rule`).

mod common;

use bearing_kinematics::catalogue;
use common::rule::assert_verdict_follows_from_evidence;
use common::synth::{add_impulses, modulate_squared_envelope, resonance, SplitMix64};
use diagnostics::diagnosis::{
    diagnose, Diagnosis, DiagnosisConfig, Discount, Grade, Support, Verdict,
};
use diagnostics::frequencies::{FaultKind, Geometry};

const FS: f64 = 12_000.0;
/// 4 s: 0.25 Hz bins.
const N: usize = 48_000;
/// The structural resonance every signal rings: 3 kHz, damping ratio 3 %.
const RESONANCE_HZ: f64 = 3000.0;
const ZETA: f64 = 0.03;

fn run(case: &str, x: &[f64], shaft_hz: f64, g: &Geometry, config: &DiagnosisConfig) -> Diagnosis {
    let d = diagnose(x, FS, shaft_hz, g, config).unwrap();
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

/// Recipe (a): seed 13; unit Gaussian noise through the resonance; optionally an
/// inner-race impulse train at BPFI of height 12 whose heights follow the load zone,
/// `(1 + 0.8 cos 2π f_r t)/1.8`, added to the noise before the resonance; then the
/// squared envelope modulated at 120 Hz = 2 × 60 Hz with depth 0.2 (module
/// `synth::modulate_squared_envelope`). The shaft speed puts BPFI 1 % below 120 Hz.
fn mains_record(with_inner_fault: bool) -> (Vec<f64>, f64) {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let shaft_hz = 120.0 / 1.01 / g.fault_multiples().bpfi;
    let mut e = SplitMix64::new(13).gaussian(N);
    if with_inner_fault {
        let bpfi = g.fault_frequencies_hz(shaft_hz).unwrap().bpfi;
        add_impulses(&mut e, FS, bpfi, 12.0, |t| {
            (1.0 + 0.8 * (2.0 * std::f64::consts::PI * shaft_hz * t).cos()) / 1.8
        });
    }
    let mut x = resonance(&e, FS, RESONANCE_HZ, ZETA);
    modulate_squared_envelope(&mut x, FS, &[(120.0, 0.2, 0.0)]);
    (x, shaft_hz)
}

#[test]
fn a_mains_line_next_to_bpfi_is_not_an_inner_fault() {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let (x, shaft_hz) = mains_record(false);
    let mains = DiagnosisConfig::default()
        .with_mains_hz(Some(60.0))
        .unwrap();

    // Mains stated: the 120 Hz line is discounted with its reason.
    let d = run("healthy, mains stated", &x, shaft_hz, &g, &mains);
    assert_eq!(d.verdict, Verdict::None);
    let bpfi = &d.evidence_for(FaultKind::Inner).unwrap().harmonics[0];
    assert!(bpfi.line.detected, "the 120 Hz line is strong: {bpfi:?}");
    assert!((bpfi.line.frequency_hz - 120.0).abs() <= 0.25, "{bpfi:?}");
    assert_eq!(bpfi.line.discounted, Some(Discount::Mains));
    assert!(d.explanation().contains("discounted: mains"));

    // Mains not stated: the line is counted, but a lone line gives no verdict.
    let d = run(
        "healthy, mains not stated",
        &x,
        shaft_hz,
        &g,
        &DiagnosisConfig::default(),
    );
    assert_eq!(d.verdict, Verdict::None);
    let inner = d.evidence_for(FaultKind::Inner).unwrap();
    assert!(inner.harmonics[0].counted(), "{:?}", inner.harmonics[0]);
    assert_eq!(inner.support, Support::LoneLine);
    assert_eq!(inner.grade, Grade::NotDiagnosable);
}

#[test]
fn a_real_inner_fault_next_to_the_mains_line_is_inner() {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let (x, shaft_hz) = mains_record(true);
    for (case, config) in [
        (
            "inner fault, mains stated",
            DiagnosisConfig::default()
                .with_mains_hz(Some(60.0))
                .unwrap(),
        ),
        ("inner fault, mains not stated", DiagnosisConfig::default()),
    ] {
        let d = run(case, &x, shaft_hz, &g, &config);
        assert_eq!(d.verdict, Verdict::Inner, "{case}: {}", d.summary);
        let inner = d.evidence_for(FaultKind::Inner).unwrap();
        let bpfi = inner.nominal_hz;
        assert!(
            (inner.estimated_hz - bpfi).abs() <= 0.25,
            "{case}: the comb follows BPFI {bpfi}, not the 120 Hz line: {}",
            inner.estimated_hz
        );
    }
}

/// Recipe (b): seed 7; unit Gaussian noise through the resonance, its squared envelope
/// modulated by shaft harmonics `k f_r`, `k = 1..=10`, depth 0.2 each, Schroeder
/// phases `−π k(k−1)/10` (which keep the modulation positive); 6203 geometry at 1797 rpm, whose BPFO = 3.053 f_r lies 1.8 % above `3 f_r`
/// (and BSF = 1.994 f_r 0.3 % below `2 f_r`, BPFI = 4.947 f_r 1.1 % below `5 f_r`).
/// Optionally an outer-race impulse train at BPFO of height `fault` is added to the
/// noise before the resonance.
fn shaft_record(fault: f64) -> (Vec<f64>, f64) {
    let g = catalogue::lookup("6203-2RS JEM").unwrap();
    let shaft_hz = 1797.0 / 60.0;
    let mut e = SplitMix64::new(7).gaussian(N);
    if fault > 0.0 {
        let bpfo = g.fault_frequencies_hz(shaft_hz).unwrap().bpfo;
        add_impulses(&mut e, FS, bpfo, fault, |_| 1.0);
    }
    let mut x = resonance(&e, FS, RESONANCE_HZ, ZETA);
    let shaft: Vec<(f64, f64, f64)> = (1..=10)
        .map(|k| {
            let phase = -std::f64::consts::PI * (k * (k - 1)) as f64 / 10.0;
            (k as f64 * shaft_hz, 0.2, phase)
        })
        .collect();
    modulate_squared_envelope(&mut x, FS, &shaft);
    (x, shaft_hz)
}

#[test]
fn b_shaft_harmonics_next_to_bpfo_are_not_a_fault() {
    let g = catalogue::lookup("6203-2RS JEM").unwrap();
    let (x, shaft_hz) = shaft_record(0.0);
    let d = run(
        "shaft harmonics, 6203",
        &x,
        shaft_hz,
        &g,
        &DiagnosisConfig::default(),
    );
    assert_eq!(d.verdict, Verdict::None, "{}", d.summary);
    // The shaft harmonics next to BSF (2, 4 f_r), BPFO (3 f_r) and BPFI (5 f_r) are
    // found, and the fault lines there are reported as discounted.
    let shaft: Vec<usize> = d
        .deterministic_lines
        .lines
        .iter()
        .filter(|l| l.discount == Discount::Shaft)
        .map(|l| l.harmonic)
        .collect();
    for k in 2..=5 {
        assert!(shaft.contains(&k), "{k}×f_r not found: {shaft:?}");
    }
    let bpfo = &d.evidence_for(FaultKind::Outer).unwrap().harmonics[0];
    assert_eq!(bpfo.line.discounted, Some(Discount::Shaft), "{bpfo:?}");
    assert!(d.explanation().contains("discounted: shaft (3×f_r"));
    for e in &d.evidence {
        assert_eq!(
            e.grade,
            Grade::NotDiagnosable,
            "{:?}: {:?}",
            e.kind,
            e.harmonics
        );
    }
}

#[test]
fn b_a_6203_outer_fault_among_the_shaft_harmonics_is_outer() {
    let g = catalogue::lookup("6203-2RS JEM").unwrap();
    let (x, shaft_hz) = shaft_record(10.0);
    let d = run(
        "6203 outer fault and shaft harmonics",
        &x,
        shaft_hz,
        &g,
        &DiagnosisConfig::default(),
    );
    assert_eq!(d.verdict, Verdict::Outer, "{}", d.summary);
    let outer = d.evidence_for(FaultKind::Outer).unwrap();
    assert!(
        (outer.estimated_hz - outer.nominal_hz).abs() <= 0.25,
        "{}",
        outer.estimated_hz
    );
}

/// Recipe (c): seed 21; unit Gaussian noise through the resonance plus an outer-race
/// impulse train at BPFO (6205 at 1797 rpm) of height 2.6, added before the
/// resonance: its fundamental and second harmonic stand 10–12 dB above the local
/// median of the squared envelope spectrum (checked below).
#[test]
fn c_a_weak_genuine_outer_fault_is_still_outer() {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let shaft_hz = 1797.0 / 60.0;
    let bpfo = g.fault_frequencies_hz(shaft_hz).unwrap().bpfo;
    let mut e = SplitMix64::new(21).gaussian(N);
    add_impulses(&mut e, FS, bpfo, 2.6, |_| 1.0);
    let x = resonance(&e, FS, RESONANCE_HZ, ZETA);
    let d = run(
        "weak outer fault",
        &x,
        shaft_hz,
        &g,
        &DiagnosisConfig::default(),
    );
    let outer = d.evidence_for(FaultKind::Outer).unwrap();
    for h in &outer.harmonics[..2] {
        assert!(
            (10.0..=12.0).contains(&h.line.level_db),
            "recipe: harmonic {} should stand 10-12 dB above the background, not {:.2} dB",
            h.order,
            h.line.level_db
        );
    }
    assert_eq!(
        (d.verdict, d.grade),
        (Verdict::Outer, Grade::Probable),
        "{}",
        d.summary
    );
}
