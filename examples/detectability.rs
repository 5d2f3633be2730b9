//! Detection rates of the project's diagnosis on simulated `cwru_rig` records: for each
//! fault (outer race at 6:00, inner race, ball) and CWRU size, `--seeds` noise seeds at
//! each SNR from +10 dB to −15 dB in 5 dB steps (`docs/validation.md`, "Detectability").
//!
//! ```text
//! cargo run --release --example detectability
//! cargo run --release --example detectability -- --quick
//! cargo run --release --example detectability -- --figure docs/figures/detectability.svg --json
//! ```
//!
//! Each fault, size and seed is simulated once with the rig's random slip drawn from the
//! seed (`--slip 0`: once per fault and size, the model then being deterministic) and
//! measured at every SNR with noise from the same seed; the records are diagnosed in
//! parallel.
//! Prints the table in Markdown (fraction correct / fraction given a wrong fault).
//! `--quick`: the 0.007 in size only, 3 seeds, SNR +10, −5 dB (a smoke test).

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::bearing_model::Race;
use bearing_vibration::plot::{self, Curve};
use bearing_vibration::rig::{
    detection_rates, edm_fault, pit_position_deg, CwruRig, DetectionRow, CWRU_SIZES_IN,
};
use bearing_vibration::Error;
use clap::Parser;

#[path = "common/cli.rs"]
mod cli;

/// Detection rate against SNR for each fault type and CWRU size.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// Noise seeds per SNR
    #[arg(long, default_value_t = 20)]
    seeds: u64,
    /// Random slip, rms percent of the cage speed (default: the rig's,
    /// CwruRig::SLIP_PERCENT; 0: each fault simulated once, only the noise seeded)
    #[arg(long)]
    slip: Option<f64>,
    /// Simulated duration per record, s (the first 0.1 s is discarded)
    #[arg(long, default_value_t = 1.1)]
    duration: f64,
    /// Smoke test: 0.007 in only, 3 seeds, SNR +10 and -5 dB
    #[arg(long)]
    quick: bool,
    /// Write the figure (fraction correct and wrong against SNR) to this SVG file
    #[arg(long)]
    figure: Option<PathBuf>,
    /// Print the rows as JSON too
    #[arg(long)]
    json: bool,
}

fn run(a: Args) -> Result<(), Error> {
    let (sizes, snrs, seeds): (Vec<f64>, Vec<f64>, u64) = if a.quick {
        (vec![CWRU_SIZES_IN[0]], vec![10.0, -5.0], 3)
    } else {
        (
            CWRU_SIZES_IN.to_vec(),
            vec![10.0, 5.0, 0.0, -5.0, -10.0, -15.0],
            a.seeds,
        )
    };
    let mut faults = Vec::new();
    for &size_in in &sizes {
        for race in [Race::Outer, Race::Inner, Race::Ball { ball: 0 }] {
            faults.push((edm_fault(race, pit_position_deg(race), size_in)?, size_in));
        }
    }
    let mut rig = CwruRig::new().with_duration_s(a.duration)?;
    if let Some(slip) = a.slip {
        rig = rig.with_slip_percent(slip)?;
    }
    let t0 = std::time::Instant::now();
    let rows = detection_rates(&rig, &faults, &snrs, seeds)?;
    eprintln!(
        "{} faults x {} SNRs x {seeds} seeds diagnosed in {:.1} s on {} threads",
        faults.len(),
        snrs.len(),
        t0.elapsed().as_secs_f64(),
        rayon_threads()
    );
    print!("| fault | size (in) |");
    for s in &snrs {
        print!(" {s:+} dB |");
    }
    println!();
    print!("|---|---|");
    for _ in &snrs {
        print!("---|");
    }
    println!();
    for chunk in rows.chunks(snrs.len()) {
        print!("| {} | {} |", chunk[0].fault, chunk[0].size_in);
        for r in chunk {
            print!(" {:.2} / {:.2} |", r.correct, r.wrong_fault);
        }
        println!();
    }
    println!("\ncells: fraction correct / fraction given a wrong fault ({seeds} seeds each)");
    if let Some(path) = &a.figure {
        write_figure(path, &rows, &snrs)?;
        eprintln!("figure written to {}", path.display());
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    }
    Ok(())
}

fn rayon_threads() -> usize {
    bearing_vibration::sweep::par_map(&[()], |_| rayon::current_num_threads())[0]
}

/// One SVG with one chart per fault type stacked: fraction correct (and wrong) per size.
fn write_figure(path: &std::path::Path, rows: &[DetectionRow], snrs: &[f64]) -> Result<(), Error> {
    let mut svgs = Vec::new();
    for fault in ["outer", "inner", "ball"] {
        let mine: Vec<&DetectionRow> = rows.iter().filter(|r| r.fault == fault).collect();
        let mut sizes: Vec<f64> = mine.iter().map(|r| r.size_in).collect();
        sizes.dedup();
        let data: Vec<(String, Vec<f64>)> = sizes
            .iter()
            .flat_map(|&s| {
                let of = |w: bool| -> Vec<f64> {
                    mine.iter()
                        .filter(|r| r.size_in == s)
                        .map(|r| if w { r.wrong_fault } else { r.correct })
                        .collect()
                };
                [
                    (format!("{s} in: correct"), of(false)),
                    (format!("{s} in: wrong fault"), of(true)),
                ]
            })
            .collect();
        let curves: Vec<Curve<'_>> = data
            .iter()
            .map(|(label, y)| Curve {
                label: label.clone(),
                x: snrs,
                y,
            })
            .collect();
        svgs.push(plot::curves(
            &format!("{fault}-race fault (cwru_rig): diagnosis against SNR"),
            "SNR (dB re signal RMS)",
            "fraction of records",
            &curves,
        )?);
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    // three charts of 900 x 520 stacked in one SVG document
    let mut doc = String::from(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"1560\" viewBox=\"0 0 900 1560\">\n",
    );
    for (i, s) in svgs.iter().enumerate() {
        let body = s.split_once('>').map_or(s.as_str(), |(_, b)| b);
        let body = body.trim_end().trim_end_matches("</svg>");
        doc.push_str(&format!(
            "<g transform=\"translate(0,{})\">{body}</g>\n",
            520 * i
        ));
    }
    doc.push_str("</svg>\n");
    Ok(plot::save_svg(path, &doc)?)
}

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
