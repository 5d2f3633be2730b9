//! The paper's study end to end: both presets at 1797 rpm, the Table I defect at 0°, 90°,
//! 180° and 270° plus a sweep over 0-350° in 10° steps; prints a table per preset and
//! writes signals, envelope spectra, tables and SVG figures (counterparts of the paper's
//! Fig. 4 and Fig. 5, and the amplitude-versus-angle sweep).
//! Signals are simulated at `N x fs` and anti-alias decimated to `fs` (`--oversample N`,
//! default automatic, 8 at 20 kHz; `--oversample 1` = point sampling, which aliases).
//!
//! ```text
//! cargo run --release --example paper_reproduction
//! cargo run --release --example paper_reproduction -- --json --duration 0.35 --out /tmp/pr
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::bearing_kinematics::ParameterError;
use bearing_vibration::study::{self, DataFormat, PaperStudyConfig};
use bearing_vibration::{Bearing, RunSettings};
use clap::{Parser, ValueEnum};

#[path = "common/cli.rs"]
mod cli;

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Format {
    /// CSV with a header line (time_s,accel_x,accel_y / frequency_hz,amplitude)
    Csv,
    /// NumPy .npy, one column per quantity in the same order as the CSV header
    Npy,
}

/// Reproduce the paper's outer-race defect-position study (Fig. 4, Fig. 5, angle sweep).
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// Output folder for signals, spectra, tables and SVG figures (created if missing)
    #[arg(long, default_value = "target/paper-reproduction")]
    out: PathBuf,
    /// Print the table (defect angles 0/90/180/270 of every preset) as JSON on stdout
    #[arg(long)]
    json: bool,
    /// Simulated time per run in seconds, including the settling time (longer = finer
    /// envelope-spectrum resolution: 1/(duration - settle) Hz)
    #[arg(long, default_value_t = 1.1)]
    duration: f64,
    /// Initial time discarded before the analysis, s
    #[arg(long, default_value_t = 0.1)]
    settle: f64,
    /// Output sample rate of the simulated signals, Hz
    #[arg(long, default_value_t = 20_000.0)]
    fs: f64,
    /// Oversampling factor: simulate at N x fs, then anti-alias decimate to fs (default:
    /// automatic, the smallest N with N x fs >= 160 kHz; 1 = point sampling, aliases)
    #[arg(long = "oversample")]
    oversample: Option<usize>,
    /// Shaft speed, rpm
    #[arg(long, default_value_t = 1797.0)]
    rpm: f64,
    /// Radial load in N applied to every preset (default: each preset's own, 60 N for
    /// paper_table_i and 1000 N for cwru_6205)
    #[arg(long)]
    load: Option<f64>,
    /// Presets to study (comma separated): paper_table_i, cwru_6205
    #[arg(long, value_delimiter = ',', default_value = "paper_table_i,cwru_6205")]
    presets: Vec<String>,
    /// Step of the angle sweep in degrees (0 disables the sweep beyond the four angles)
    #[arg(long, default_value_t = 10.0)]
    sweep_step: f64,
    /// File format of the signals and spectra
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    format: Format,
    /// Number of worker threads (default: all cores)
    #[arg(long)]
    threads: Option<usize>,
}

/// The runs' settings of the flags: `--duration`, `--settle`, `--fs`, `--oversample`.
fn run_settings(args: &Args) -> Result<RunSettings, bearing_vibration::Error> {
    let run = RunSettings::new()
        .with_duration_s(args.duration)?
        .with_settle_s(args.settle)?
        .with_sample_rate_hz(args.fs)?;
    Ok(match args.oversample {
        Some(q) => run.with_oversampling(q)?,
        None => run,
    })
}

fn run(args: Args) -> Result<(), bearing_vibration::Error> {
    let presets = args
        .presets
        .iter()
        .map(|p| Bearing::from_name(p))
        .collect::<Result<Vec<_>, _>>()?;
    if !(args.sweep_step >= 0.0 && args.sweep_step < 360.0) {
        return Err(
            ParameterError::new("--sweep-step", args.sweep_step, "must be in [0, 360)").into(),
        );
    }
    let sweep_deg = if args.sweep_step > 0.0 {
        let n = (360.0 / args.sweep_step).ceil() as usize;
        (0..n)
            .map(|k| k as f64 * args.sweep_step)
            .filter(|d| *d < 360.0)
            .collect()
    } else {
        vec![]
    };
    let cfg = PaperStudyConfig {
        presets,
        shaft_rpm: args.rpm,
        load_n: args.load,
        run: run_settings(&args)?,
        sweep_deg,
        ..PaperStudyConfig::default()
    };
    let t0 = std::time::Instant::now();
    let progress = |msg: &str| eprintln!("{msg}");
    let studies = match args.threads {
        Some(n) => rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|_| {
                ParameterError::new(
                    "--threads",
                    n as f64,
                    "must be a number of threads the system can start",
                )
            })?
            .install(|| study::paper_study(&cfg, &progress))?,
        None => study::paper_study(&cfg, &progress)?,
    };
    let format = match args.format {
        Format::Csv => DataFormat::Csv,
        Format::Npy => DataFormat::Npy,
    };
    let written = study::write_paper_outputs(&studies, &args.out, format)?;
    eprintln!(
        "{} runs in {:.1} s; wrote {} files to {}",
        studies
            .iter()
            .map(|s| s.sweep.len().max(s.table.len()))
            .sum::<usize>(),
        t0.elapsed().as_secs_f64(),
        written.len(),
        args.out.display()
    );
    if args.json {
        let rows: Vec<_> = studies.iter().flat_map(|s| s.table.iter()).collect();
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        for s in &studies {
            println!("{}", study::format_table(s));
        }
        println!(
            "figures: {}",
            args.out.join("fig4_time_<preset>.svg").display()
        );
    }
    Ok(())
}

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
