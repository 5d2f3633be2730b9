//! A simulated and a measured outer-race fault side by side, with the same axes, in one
//! self-contained HTML report.
//!
//! The `cwru_6205` preset (SKF 6205 under 1 kN) with the paper's Table I spall at 270°
//! (6:00, the load zone) at 1797 rpm, sampled at 12 kHz like CWRU's drive-end records and
//! converted from m/s² to g, beside the measured `1797_OR_at6_7_DE12` record (a 0.007 in
//! outer-race fault at 6:00). Both are diagnosed by the same rule and drawn by the same
//! figure code; the frequency, time and dB axes are shared.
//!
//! ```text
//! cargo run --release --example compare_report
//! cargo run --release --example compare_report -- --cwru-dir ../shared/data/cwru --duration 2.1 --out target/compare_report.html
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::diagnostics::diagnosis::DiagnosisConfig;
use bearing_vibration::report::{DiagnosedRecord, Recording, Report, STANDARD_GRAVITY_M_S2};
use bearing_vibration::study::{self, CwruRecord};
use bearing_vibration::{Bearing, Error, Scenario};
use clap::Parser;

#[path = "common/cli.rs"]
mod cli;
#[path = "common/cwru_dir.rs"]
mod cwru_dir;

/// Simulated vs measured outer-race fault, side by side in one HTML report.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    #[command(flatten)]
    cwru: cwru_dir::CwruDir,
    /// Simulated duration in s, the first 0.1 s discarded as settling
    #[arg(long, default_value_t = 1.1)]
    duration: f64,
    /// The report
    #[arg(long, default_value = "target/compare_report.html")]
    out: PathBuf,
}

fn run(args: Args) -> Result<(), Error> {
    let geometry = study::cwru_drive_end()?;
    let config = DiagnosisConfig::default();
    let dir = args.cwru.path();
    let measured = Recording::from_cwru(&CwruRecord::parse(&dir.join("1797_OR_at6_7_DE12.npz"))?)?;
    eprintln!("simulating {} s ...", args.duration);
    let result = Scenario::new(Bearing::Cwru6205)?
        .with_shaft_rpm(measured.rpm())?
        .with_paper_defect_deg(270.0)?
        .with_duration_s(args.duration)?
        .with_sample_rate_hz(measured.sample_rate_hz())?
        .run()?;
    let simulated =
        Recording::from_scenario(&result)?.with_scale(1.0 / STANDARD_GRAVITY_M_S2, "g")?;
    let records = vec![
        DiagnosedRecord::new(simulated, &geometry, &config)?,
        DiagnosedRecord::new(measured, &geometry, &config)?,
    ];
    for r in &records {
        let d = r.diagnosis();
        println!(
            "{}: verdict {} ({}), band {:.0}-{:.0} Hz",
            r.recording().name(),
            d.verdict.name(),
            d.grade.name(),
            d.band.low_hz,
            d.band.high_hz
        );
    }
    if let Some(parent) = args.out.parent() {
        std::fs::create_dir_all(parent)?;
    }
    Report::new("Simulated and measured outer-race fault at 6:00, 1797 rpm")
        .with_side_by_side(records)?
        .write(&args.out)?;
    eprintln!("report written to {}", args.out.display());
    Ok(())
}

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
