//! Runs the diagnosis over every CWRU record of a folder and prints the confusion table
//! and the grades: a thin use of the batch table of `diagnose --table`
//! (`bearing_vibration::batch`, through `study::cwru_validation`). Labels, sample rates
//! and speeds come from the file names (`1797_OR_at6_7_DE12.npz`: outer race, 12 kHz,
//! 1797 rpm; `1797_Normal.npz`: healthy, 48 kHz). The drive-end channel `DE` and the SKF
//! 6205 geometry are used, and for fan-end records (`*_FE`) the `FE` channel and the
//! SKF 6203.
//!
//! ```text
//! cargo run --release --example cwru_validation              # ../shared/data/cwru
//! cargo run --release --example cwru_validation -- /data/cwru --json
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::study;
use clap::Parser;

/// Diagnose every CWRU record in a folder and compare with the labels in the file names.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// Folder holding the CWRU .npz records
    #[arg(default_value = "../shared/data/cwru")]
    dir: PathBuf,
    /// Print the batch table as JSON (rows with file, expected, verdict, grade, correct,
    /// band_hz, rpm_estimated, ...; the confusion table), as `diagnose --table-json` writes it
    #[arg(long)]
    json: bool,
    /// Also print the outer-race records at 6:00, 3:00 and 12:00 analysed like the paper
    /// study (fixed band 4·BPFO .. 0.45·fs)
    #[arg(long)]
    positions: bool,
    /// With --positions: also simulate the cwru_6205 model at the same positions and write
    /// the comparison figure positions.svg (and positions.json) into this folder
    #[arg(long, requires = "positions")]
    out: Option<PathBuf>,
    /// With --out: simulated time per model run, s
    #[arg(long, default_value_t = 1.1)]
    duration: f64,
    /// With --out: radial load of the model in N (default: the cwru_6205 preset's 1000 N)
    #[arg(long)]
    load: Option<f64>,
}

fn compare(
    measured: &[study::PositionRow],
    out: &std::path::Path,
    duration: f64,
    load_n: Option<f64>,
) -> Result<Vec<study::AngleRow>, bearing_vibration::Error> {
    let cfg = study::PaperStudyConfig {
        run: bearing_vibration::RunSettings::new().with_duration_s(duration)?,
        load_n,
        ..Default::default()
    };
    let angles: Vec<f64> = measured.iter().map(|m| m.angle_deg).collect();
    eprintln!("simulating cwru_6205 at {angles:?} deg ...");
    let model = study::model_positions(&cfg, &angles)?;
    std::fs::create_dir_all(out)?;
    let svg = study::positions_figure(measured, &model)?;
    bearing_vibration::plot::save_svg(out.join("positions.svg"), &svg)?;
    std::fs::write(
        out.join("positions.json"),
        serde_json::to_string_pretty(&serde_json::json!({"measured": measured, "model": model}))?,
    )?;
    eprintln!("wrote {}", out.join("positions.svg").display());
    Ok(model)
}

fn main() -> ExitCode {
    let args = Args::parse();
    if !args.dir.is_dir() {
        eprintln!(
            "error: CWRU data folder {} not found. Give the folder holding the .npz records \
             (see ../shared/data/cwru/README.md), e.g. `cargo run --release --example \
             cwru_validation -- /path/to/cwru`.",
            args.dir.display()
        );
        return ExitCode::FAILURE;
    }
    let progress = |m: &str| eprintln!("{m}");
    let v = match study::cwru_validation(&args.dir, &progress) {
        Ok(v) => v,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let positions = if args.positions {
        match study::cwru_positions(&args.dir) {
            Ok(p) => Some(p),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        }
    } else {
        None
    };
    let model = match (&positions, &args.out) {
        (Some(p), Some(out)) => match compare(p, out, args.duration, args.load) {
            Ok(m) => Some(m),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        },
        _ => None,
    };
    if args.json {
        // The batch table of `diagnose --table-json`, with the position study.
        let mut out = v.table.to_json();
        out["positions"] = serde_json::json!(positions);
        out["model_positions"] = serde_json::json!(model);
        match serde_json::to_string_pretty(&out) {
            Ok(s) => println!("{s}"),
            Err(e) => {
                eprintln!("error: {e}");
                return ExitCode::FAILURE;
            }
        }
    } else {
        print!("{}", v.format());
        if let Some(p) = positions {
            println!("\nouter-race 0.007 in records by position (fixed band 4·BPFO..0.45·fs)");
            println!("position  paper°   peak g    rms g   kurt   A(BPFO) g  SNR");
            for r in p {
                println!(
                    "{:<8} {:>6.0} {:>8.3} {:>8.4} {:>6.2} {:>10.4e} {:>5.1}",
                    r.position,
                    r.angle_deg,
                    r.peak_g,
                    r.rms_g,
                    r.kurtosis,
                    r.bpfo_amplitude_g,
                    r.bpfo_snr
                );
            }
        }
        if let Some(m) = model {
            println!("\nmodel cwru_6205, Table I defect, same band rule");
            println!("paper°  peak m/s²   rms m/s²   kurt   A(BPFO) m/s²  SNR");
            for r in m {
                println!(
                    "{:>6.0} {:>10.3e} {:>10.3e} {:>6.2} {:>12.4e} {:>5.1}",
                    r.defect_deg, r.peak_accel, r.rms, r.kurtosis, r.bpfo_amplitude, r.bpfo_snr
                );
            }
        }
    }
    ExitCode::SUCCESS
}
