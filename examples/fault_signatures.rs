//! Each fault type against its known envelope signature: the `cwru_6205` preset at
//! 1797 rpm with an outer-race spall, an inner-race spall, a pit on one ball, and two
//! outer-race spalls at 90° and 270°. Prints a table of the expected lines (from the
//! literature), the strongest envelope line found near each and its level over the local
//! background, and writes one SVG per fault (time signal above the envelope spectrum, the
//! expected lines marked) into `--out` (default `docs/figures`).
//!
//! ```text
//! cargo run --release --example fault_signatures
//! cargo run --release --example fault_signatures -- --out /tmp/sig --duration 1.1
//! ```
//!
//! Expected signatures (Randall & Antoni 2011, MSSP 25:485, §2 and Fig. 3):
//! * outer race: BPFO and its harmonics, unmodulated (the defect is fixed in the load zone);
//! * inner race: BPFI with sidebands at ± f_r, and lines at f_r (the defect turns through
//!   the load zone once per shaft revolution: shaft-rate amplitude modulation);
//! * ball: 2×BSF (the defect strikes both races once per spin revolution) with
//!   sidebands at ± FTF (the ball is carried through the load zone by the cage);
//! * two outer spalls 180° apart: each gives BPFO; with z = 9 balls 180° is 4.5 ball
//!   pitches, so the two impact trains are half a ball-pass period apart and 2×BPFO gains
//!   on the odd harmonics.
//!
//! Signals are simulated at 192 kHz and anti-alias decimated to 48 kHz; the envelope is
//! taken in the fixed band 5–20 kHz (that of `crates/bearing-model/tests/faults.rs`), the
//! lines are measured with `diagnostics::lines::line_evidence_at` (the peak within
//! `f (1 ± 1 %)`, the median over `f ± max(f₀/4, 10 bins)` as the background). The faults
//! run in parallel (rayon); each run is deterministic.

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::bearing_model::{presets, EdgeRadius, Race};
use bearing_vibration::diagnostics::background::BackgroundWindow;
use bearing_vibration::diagnostics::frequencies::{FaultFrequencies, FaultKind};
use bearing_vibration::diagnostics::lines::{line_evidence_at, LineEvidence, PeakSearch};
use bearing_vibration::plot::{self, Panel, SpectrumScale};
use bearing_vibration::sweep::par_map;
use bearing_vibration::{Bearing, EnvelopeAnalysis, Error, Scenario, ScenarioResult};
use clap::Parser;

/// Simulate every fault type and compare its envelope spectrum with the expected lines.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// Folder of the SVG figures (created if missing)
    #[arg(long, default_value = "docs/figures")]
    out: PathBuf,
    /// Simulated duration per fault, s (the first 0.1 s, the start-up, is not analysed)
    #[arg(long, default_value_t = 0.6)]
    duration: f64,
    /// Shaft speed, rpm
    #[arg(long, default_value_t = 1797.0)]
    rpm: f64,
}

/// Output sample rate, Hz (the CWRU drive-end rate).
const FS_HZ: f64 = 48_000.0;
/// Envelope band, Hz (the contact resonances of `cwru_6205`; as in the model's tests).
const BAND_HZ: (f64, f64) = (5_000.0, 20_000.0);
/// Time shown in the upper panel after the settling time, s (about one cage revolution).
const TIME_WINDOW_S: f64 = 0.1;

/// One fault case.
struct Case {
    /// File stem and table name.
    name: &'static str,
    /// The family whose lines are expected.
    family: FaultKind,
    /// The expected signature, in words.
    expected: &'static str,
    /// The defects: race, position in degrees, profile.
    defects: Vec<(Race, f64, EdgeRadius)>,
}

/// The lines of a case: label, frequency (Hz), fundamental of its family (Hz).
fn expected_lines(name: &str, family: FaultKind, f: &FaultFrequencies) -> Vec<(String, f64, f64)> {
    match family {
        FaultKind::Outer if name.starts_with("two") => vec![
            ("BPFO".into(), f.bpfo, f.bpfo),
            ("2×BPFO".into(), 2.0 * f.bpfo, f.bpfo),
            ("3×BPFO".into(), 3.0 * f.bpfo, f.bpfo),
        ],
        FaultKind::Outer => vec![
            ("BPFO".into(), f.bpfo, f.bpfo),
            ("2×BPFO".into(), 2.0 * f.bpfo, f.bpfo),
        ],
        FaultKind::Inner => vec![
            ("f_r".into(), f.shaft, f.shaft),
            ("BPFI−f_r".into(), f.bpfi - f.shaft, f.bpfi),
            ("BPFI".into(), f.bpfi, f.bpfi),
            ("BPFI+f_r".into(), f.bpfi + f.shaft, f.bpfi),
        ],
        FaultKind::Ball => vec![
            ("FTF".into(), f.ftf, f.ftf),
            ("2×BSF−FTF".into(), f.two_bsf - f.ftf, f.bsf),
            ("2×BSF".into(), f.two_bsf, f.bsf),
            ("2×BSF+FTF".into(), f.two_bsf + f.ftf, f.bsf),
        ],
    }
}

fn cases() -> Result<Vec<Case>, Error> {
    let spall = presets::paper_spall()?;
    Ok(vec![
        Case {
            name: "outer",
            family: FaultKind::Outer,
            expected: "BPFO and harmonics, unmodulated",
            defects: vec![(Race::Outer, 270.0, spall)],
        },
        Case {
            name: "inner",
            family: FaultKind::Inner,
            expected: "BPFI with ± f_r sidebands, f_r modulation",
            defects: vec![(Race::Inner, 270.0, EdgeRadius::new(2e-3, 0.1e-3, 0.2e-3)?)],
        },
        Case {
            name: "ball",
            family: FaultKind::Ball,
            expected: "2×BSF with ± FTF sidebands",
            defects: vec![(
                Race::Ball { ball: 0 },
                0.0,
                EdgeRadius::new(1e-3, 50e-6, 0.1e-3)?,
            )],
        },
        Case {
            name: "two_outer",
            family: FaultKind::Outer,
            expected: "BPFO harmonics, 2×BPFO raised",
            defects: vec![(Race::Outer, 90.0, spall), (Race::Outer, 270.0, spall)],
        },
    ])
}

/// The envelope analysis of `case`: the fixed band, the case's family.
fn analysis(case: &Case) -> Result<EnvelopeAnalysis, Error> {
    Ok(EnvelopeAnalysis::new()
        .with_band(BAND_HZ.0, BAND_HZ.1)?
        .with_family(case.family)?)
}

fn simulate(case: &Case, args: &Args) -> Result<ScenarioResult, Error> {
    let analysis = analysis(case)?;
    let mut s = Scenario::new(Bearing::Cwru6205)?
        .with_shaft_rpm(args.rpm)?
        .with_duration_s(args.duration)?
        .with_sample_rate_hz(FS_HZ)?
        .with_analysis(analysis);
    for &(race, deg, profile) in &case.defects {
        s = s.with_defect(race, deg, profile)?;
    }
    Ok(s.run()?)
}

/// The evidence of every expected line of `case` in `result`'s envelope spectrum.
fn evidence(case: &Case, result: &ScenarioResult) -> Result<Vec<(String, LineEvidence)>, Error> {
    let search = PeakSearch::Slip(analysis(case)?.slip());
    expected_lines(case.name, case.family, &result.frequencies)
        .into_iter()
        .map(|(label, f, f0)| {
            let e = line_evidence_at(
                &result.analysis.spectrum,
                f,
                f0,
                search,
                &BackgroundWindow::default(),
            )?;
            Ok((label, e))
        })
        .collect()
}

/// Writes the figure of `case` and returns its path.
fn figure(case: &Case, result: &ScenarioResult, out: &std::path::Path) -> Result<PathBuf, Error> {
    let sig = &result.signal;
    let from = result.analysed_from;
    let to = (from + (TIME_WINDOW_S * sig.sample_rate_hz) as usize).min(sig.t.len());
    let spectrum = &result.analysis.spectrum;
    let lines = expected_lines(case.name, case.family, &result.frequencies);
    let f_max = 1.6 * lines.iter().fold(0.0f64, |m, l| m.max(l.1));
    let n = spectrum
        .values
        .len()
        .min((f_max / spectrum.frequency_step_hz) as usize + 1);
    let hz: Vec<f64> = (0..n).map(|k| spectrum.frequency(k)).collect();
    let positions: Vec<String> = case
        .defects
        .iter()
        .map(|(race, deg, _)| format!("{} {deg}°", race.label()))
        .collect();
    let svg = plot::signal_and_spectrum(
        &format!(
            "cwru_6205, {} rpm, {}: {}",
            result.shaft_rpm,
            positions.join(" + "),
            case.expected
        ),
        "ÿ (m/s²)",
        &Panel {
            title: "vertical acceleration of the inner race".into(),
            x: &sig.t[from..to],
            y: &sig.ay[from..to],
            markers: vec![],
        },
        "envelope amplitude",
        "m/s²",
        &SpectrumScale::Linear,
        &Panel {
            title: format!(
                "envelope spectrum, band {}–{} kHz, expected lines marked",
                BAND_HZ.0 / 1e3,
                BAND_HZ.1 / 1e3
            ),
            x: &hz,
            y: &spectrum.values[..n],
            markers: lines.into_iter().map(|(l, f, _)| (f, l)).collect(),
        },
    )?;
    let path = out.join(format!("signature_{}.svg", case.name));
    plot::save_svg(&path, &svg)?;
    Ok(path)
}

fn run(args: &Args) -> Result<(), Error> {
    std::fs::create_dir_all(&args.out)?;
    let cases = cases()?;
    let results = par_map(&cases, |c| simulate(c, args));
    println!(
        "{:<10} {:<44} {:<10} {:>9} {:>9} {:>9}",
        "fault", "expected signature", "line", "expected", "found", "level"
    );
    println!(
        "{:<10} {:<44} {:<10} {:>9} {:>9} {:>9}",
        "", "", "", "(Hz)", "(Hz)", "(dB)"
    );
    for (case, result) in cases.iter().zip(results) {
        let result = result?;
        for (i, (label, e)) in evidence(case, &result)?.iter().enumerate() {
            let (name, expected) = if i == 0 {
                (case.name, case.expected)
            } else {
                ("", "")
            };
            println!(
                "{name:<10} {expected:<44} {label:<10} {:>9.2} {:>9.2} {:>9.1}",
                e.expected_hz, e.detected_hz, e.level_db
            );
        }
        let path = figure(case, &result, &args.out)?;
        println!("{:<10} figure {}", "", path.display());
    }
    Ok(())
}

fn main() -> ExitCode {
    match run(&Args::parse()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
