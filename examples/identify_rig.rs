//! Identification of the CWRU rig's transmission path from the shared records (the
//! numbers behind the `cwru_rig` preset; procedure in `docs/identification.md`).
//!
//! ```text
//! cargo run --release --example identify_rig
//! cargo run --release --example identify_rig -- --healthy ../shared/data/cwru/1797_Normal.npz \
//!     --faulty ../shared/data/cwru/1797_OR_at6_7_DE12.npz
//! ```
//!
//! Prints, for the healthy record (decimated to 12 kHz with the project's resampler) and
//! each faulty record: RMS and kurtosis (g), the fraction of power in 2–5 kHz, the
//! kurtogram's best band, and the resonances the fault excites (natural frequency,
//! half-power damping ratio, excess over the healthy PSD), then the healthy record's
//! noise density and RMS.

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::rig::identify::{self, ResonanceSearch};
use bearing_vibration::study::{self, CwruRecord};
use bearing_vibration::{io, Error};
use clap::Parser;

#[path = "common/cli.rs"]
mod cli;

/// Identify resonances, levels and noise from a healthy and faulty records.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// Healthy record (CWRU-style name: its rate comes from the name)
    #[arg(long)]
    healthy: Option<PathBuf>,
    /// Faulty records (default: the drive-end records of the CWRU folders)
    #[arg(long)]
    faulty: Vec<PathBuf>,
    /// Output rate, Hz (the healthy record is decimated to it)
    #[arg(long, default_value_t = 12_000.0)]
    fs: f64,
    /// Print JSON
    #[arg(long)]
    json: bool,
}

fn load(path: &std::path::Path, fs: f64) -> Result<Vec<f64>, Error> {
    let r = CwruRecord::parse(path)?;
    let x = io::read_npz(path, "DE")?;
    let q = (r.sample_rate_hz / fs).round() as usize;
    Ok(bearing_vibration::diagnostics::resample::decimate(&x, q)?)
}

fn run(a: Args) -> Result<(), Error> {
    let dir = study::default_cwru_dir();
    let extra = dir.with_file_name("cwru-extra");
    let healthy_path = a.healthy.unwrap_or_else(|| dir.join("1797_Normal.npz"));
    let faulty = if a.faulty.is_empty() {
        let mut v: Vec<PathBuf> = [
            "1797_OR_at6_7_DE12",
            "1797_OR_at3_7_DE12",
            "1797_OR_at12_7_DE12",
            "1797_OR_at6_21_DE12",
            "1797_IR_7_DE12",
            "1797_IR_21_DE12",
            "1797_B_7_DE12",
            "1797_B_21_DE12",
        ]
        .iter()
        .map(|n| dir.join(format!("{n}.npz")))
        .collect();
        v.extend(
            ["1797_OR_at6_14_DE12", "1797_IR_14_DE12", "1797_B_14_DE12"]
                .iter()
                .map(|n| extra.join(format!("{n}.npz")))
                .filter(|p| p.exists()),
        );
        v
    } else {
        a.faulty
    };
    let fs = a.fs;
    let healthy = load(&healthy_path, fs)?;
    let (lo, hi) = (2000.0, 5000.0);
    let mut rows = Vec::new();
    let h = identify::summarize(&healthy, fs, lo, hi)?;
    let rho = identify::noise_density(&healthy, fs)?;
    println!(
        "healthy {}: rms {:.4} g, kurtosis {:.2}, 2-5 kHz power {:.1} %, kurtogram best {:.0}-{:.0} Hz (kurtosis {:.2})",
        healthy_path.display(),
        h.rms,
        h.kurtosis,
        100.0 * h.band_power_fraction,
        h.kurtogram_best.low_hz,
        h.kurtogram_best.high_hz,
        h.kurtogram_best.kurtosis
    );
    println!(
        "healthy: rms {:.6} g; white noise of that rms up to fs/2: density {rho:.6e} g/sqrt(Hz) = {:.6e} (m/s^2)/sqrt(Hz)",
        h.rms,
        rho * bearing_vibration::report::STANDARD_GRAVITY_M_S2
    );
    println!(
        "\n{:<22} {:>7} {:>6} {:>6} {:>12}   resonances: f_n Hz (zeta decay / half-power, excess dB)",
        "record", "rms g", "kurt", "2-5k%", "kurtogram"
    );
    for p in &faulty {
        let x = load(p, fs)?;
        let s = identify::summarize(&x, fs, lo, hi)?;
        let r = identify::resonances(&x, &healthy, fs, &ResonanceSearch::default())?;
        let name = p.file_stem().and_then(|n| n.to_str()).unwrap_or_default();
        let res: Vec<String> = r
            .iter()
            .map(|r| {
                format!(
                    "{:.0} ({:.4} / {:.3}, {:.1})",
                    r.frequency_hz, r.damping_ratio, r.half_power_damping_ratio, r.excess_db
                )
            })
            .collect();
        println!(
            "{:<22} {:>7.3} {:>6.2} {:>6.1} {:>5.0}-{:<6.0}   {}",
            name,
            s.rms,
            s.kurtosis,
            100.0 * s.band_power_fraction,
            s.kurtogram_best.low_hz,
            s.kurtogram_best.high_hz,
            res.join(", ")
        );
        rows.push(serde_json::json!({"record": name, "summary": s, "resonances": r}));
    }
    if a.json {
        let out = serde_json::json!({
            "healthy": {"summary": h, "noise_density_g_per_sqrt_hz": rho},
            "faulty": rows,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    Ok(())
}

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
