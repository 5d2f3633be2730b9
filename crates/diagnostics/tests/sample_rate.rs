//! Any sample rate (issue 23): the shared 12 kHz CWRU records (`../shared/data/cwru`),
//! band-limited interpolated by 2 and by 4 (24 and 48 kHz; zero-padding of the whole
//! record's DFT, exact for a periodic band-limited record), are diagnosed as at
//! 12 kHz. The verdicts at each rate are printed as a table. Skipped with a message
//! when the folder is absent, except with `CI=true`.

mod common;

use bearing_kinematics::catalogue;
use diagnostics::diagnosis::{diagnose, DiagnosisConfig, Verdict};
use realfft::RealFftPlanner;
use rustfft::num_complex::Complex64;

use common::{cwru_dir, read_npz};

const SHAFT_HZ: f64 = 1797.0 / 60.0;

/// `x` interpolated by `factor`: its DFT zero-padded to `factor · n` (the Nyquist bin
/// of an even `n` split between ±fs/2), scaled so that sample values are kept.
fn interpolate(x: &[f64], factor: usize) -> Vec<f64> {
    let n = x.len();
    let m = factor * n;
    let mut planner = RealFftPlanner::<f64>::new();
    let mut input = x.to_vec();
    let mut spectrum = planner.plan_fft_forward(n).make_output_vec();
    planner
        .plan_fft_forward(n)
        .process(&mut input, &mut spectrum)
        .unwrap();
    let mut padded = vec![Complex64::new(0.0, 0.0); m / 2 + 1];
    padded[..spectrum.len()].copy_from_slice(&spectrum);
    if n.is_multiple_of(2) {
        padded[n / 2] *= 0.5;
    }
    let mut out = vec![0.0; m];
    planner
        .plan_fft_inverse(m)
        .process(&mut padded, &mut out)
        .unwrap();
    out.iter().map(|v| v / n as f64).collect()
}

/// The drive-end records of the shared folder at 12 kHz, ×2 and ×4.
///
/// **Fails today** (issue 23, item 4, not done): 5 of the 8 records lose their verdict at
/// 24 and 48 kHz because the kurtogram chooses the band just above the old Nyquist
/// frequency, 6000–6750 Hz, which holds nothing but the interpolation's residue and the
/// record's end transients — a near-empty band of very high kurtosis. The kurtogram
/// needs a floor on a band's share of the record's power (or a working rate after
/// decimation) before this passes. Run with `--ignored` to print the table.
#[test]
#[ignore = "issue 23 item 4: the kurtogram picks the empty band above the old Nyquist"]
fn shared_records_keep_their_verdict_when_interpolated() {
    let Some(dir) = cwru_dir() else { return };
    let g = catalogue::lookup("6205-2RS JEM").unwrap();
    let files = [
        "1797_OR_at6_7_DE12.npz",
        "1797_OR_at6_21_DE12.npz",
        "1797_OR_at3_7_DE12.npz",
        "1797_OR_at12_7_DE12.npz",
        "1797_IR_7_DE12.npz",
        "1797_IR_21_DE12.npz",
        "1797_B_7_DE12.npz",
        "1797_B_21_DE12.npz",
    ];
    println!("| record | 12 kHz | 24 kHz | 48 kHz |\n|---|---|---|---|");
    let mut changed = Vec::new();
    for f in files {
        let x = read_npz(&dir.join(f), "DE");
        let verdicts: Vec<(Verdict, String)> = [1usize, 2, 4]
            .iter()
            .map(|&k| {
                let y = if k == 1 {
                    x.clone()
                } else {
                    interpolate(&x, k)
                };
                let d = diagnose(
                    &y,
                    12_000.0 * k as f64,
                    SHAFT_HZ,
                    &g,
                    &DiagnosisConfig::default(),
                )
                .unwrap();
                (
                    d.verdict,
                    format!(
                        "{} ({}), band {:.0}-{:.0} Hz",
                        d.verdict, d.grade, d.band.low_hz, d.band.high_hz
                    ),
                )
            })
            .collect();
        println!(
            "| {f} | {} | {} | {} |",
            verdicts[0].1, verdicts[1].1, verdicts[2].1
        );
        if verdicts.iter().any(|v| v.0 != verdicts[0].0) {
            changed.push(f);
        }
    }
    assert!(
        changed.is_empty(),
        "verdicts changed by the rate: {changed:?}"
    );
}
