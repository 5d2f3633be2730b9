//! Ball faults whose cage-rate sidebands fall in the race families' search bands
//! (`docs/diagnostics.md`, "Ball faults and the race combs"), on synthetic signals
//! built here from a stated recipe and a seed (`common::synth`), 1 s at 12 kHz (1 Hz
//! bins, the simulated rig's records): a ball-fault-like signal must be diagnosed
//! `ball`, a true outer-race and a true inner-race fault must stay outer and inner.
//! Each result is also checked against the documented rule (`common::rule`).
//!
//! Kinematics of the 6205 (Harris, *Rolling Bearing Analysis*, ch. 23; the crate's
//! `frequencies`): `FTF = f_r (1 − d/D)/2`, `BPFO = z FTF` exactly, `BPFI = z (f_r −
//! FTF)`, `BSF = (D/2d) f_r (1 − (d/D)²)`. At `f_r` = 29.95 Hz: FTF 11.93, BSF 70.58,
//! BPFO 107.36, BPFI 162.19 Hz, so the ball's sidebands `2 BSF + 2 FTF` = 165.03 Hz
//! (+1.75 % of BPFI) and `BSF + 3 FTF` = 106.37 Hz (−0.93 % of BPFO) lie inside the race
//! families' ±2 % search bands, and `h (2 BSF + 2 FTF)` is an exact comb.

mod common;

use std::f64::consts::PI;

use bearing_kinematics::catalogue;
use common::rule::assert_verdict_follows_from_evidence;
use common::synth::{add_impulses, resonance, SplitMix64};
use diagnostics::diagnosis::{diagnose, Diagnosis, DiagnosisConfig, Verdict};
use diagnostics::frequencies::FaultKind;

const FS: f64 = 12_000.0;
/// 1 s: 1 Hz bins.
const N: usize = 12_000;
const SHAFT_HZ: f64 = 29.95;
const RESONANCE_HZ: f64 = 3000.0;
const ZETA: f64 = 0.03;

fn run(case: &str, x: &[f64]) -> Diagnosis {
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let d = diagnose(x, FS, SHAFT_HZ, &g, &DiagnosisConfig::default()).unwrap();
    println!("--- {case}\n{}", d.explanation());
    assert_verdict_follows_from_evidence(case, &d);
    d
}

/// Recipe: seed 7, Gaussian noise of σ 0.05 added to impulses, through the 3 kHz
/// resonance. The ball defect strikes a race at every half turn of the ball's spin,
/// at the times `t_n` where the spin phase `φ(t) = 2π 2BSF t + β sin(2π FTF t)`
/// reaches `2π n`: the spin speeds up and slows down once per cage turn (β = 1.2 rad,
/// the load-dependent rolling radius), and each strike's height follows the load
/// zone the ball crosses once per cage turn, `((1 + cos(2π FTF t))/2)²`. Amplitude
/// and phase modulation together make the cage-rate sidebands `2 BSF + k FTF`
/// asymmetric, the carrier weaker than some of them.
fn ball_record() -> Vec<f64> {
    let f = catalogue::lookup("6205-2RS JEM")
        .unwrap()
        .fault_frequencies_hz(SHAFT_HZ)
        .unwrap();
    let mut e = SplitMix64::new(7).gaussian(N);
    e.iter_mut().for_each(|v| *v *= 0.05);
    let (beta, w_c) = (1.2, 2.0 * PI * f.ftf);
    let phase = |t: f64| 2.0 * PI * 2.0 * f.bsf * t + beta * (w_c * t).sin();
    let mut turns = 0.0;
    for (i, v) in e.iter_mut().enumerate() {
        let t = i as f64 / FS;
        let k = (phase(t) / (2.0 * PI)).floor();
        if k > turns {
            turns = k;
            *v += ((1.0 + (w_c * t).cos()) / 2.0).powi(2);
        }
    }
    resonance(&e, FS, RESONANCE_HZ, ZETA)
}

#[test]
fn a_ball_fault_with_cage_rate_sidebands_is_ball_not_a_race() {
    let d = run("ball", &ball_record());
    assert_eq!(d.verdict, Verdict::Ball, "{}", d.summary);
    // The race lines the spectrum holds are the ball's, and the report says so.
    for kind in [FaultKind::Outer, FaultKind::Inner] {
        let e = d.evidence_for(kind).unwrap();
        assert!(
            e.harmonics
                .iter()
                .filter(|h| h.line.stands())
                .all(|h| h.shared_with == Some(FaultKind::Ball)),
            "{kind:?}: {:?}",
            e.harmonics
        );
    }
}

/// Recipe: seed 11, σ 0.05 noise, impulses of height 1 at BPFO (outer race, fixed
/// load zone: no modulation), or at BPFI with heights following the shaft-rate load
/// zone `(1 + 0.8 cos 2π f_r t)/1.8` (inner race), through the resonance.
fn race_record(kind: FaultKind) -> Vec<f64> {
    let f = catalogue::lookup("6205-2RS JEM")
        .unwrap()
        .fault_frequencies_hz(SHAFT_HZ)
        .unwrap();
    let mut e = SplitMix64::new(11).gaussian(N);
    e.iter_mut().for_each(|v| *v *= 0.05);
    match kind {
        FaultKind::Outer => add_impulses(&mut e, FS, f.bpfo, 1.0, |_| 1.0),
        _ => add_impulses(&mut e, FS, f.bpfi, 1.0, |t| {
            (1.0 + 0.8 * (2.0 * PI * SHAFT_HZ * t).cos()) / 1.8
        }),
    }
    resonance(&e, FS, RESONANCE_HZ, ZETA)
}

#[test]
fn true_race_faults_stay_race_faults() {
    let d = run("outer", &race_record(FaultKind::Outer));
    assert_eq!(d.verdict, Verdict::Outer, "{}", d.summary);
    let d = run("inner", &race_record(FaultKind::Inner));
    assert_eq!(d.verdict, Verdict::Inner, "{}", d.summary);
}
