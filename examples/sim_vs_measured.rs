//! Simulated `cwru_rig` records against the measured CWRU records of the same faults,
//! with the same analysis on both (`docs/validation.md`, "Simulated against measured").
//!
//! ```text
//! cargo run --release --example sim_vs_measured
//! cargo run --release --example sim_vs_measured -- --duration 2.1 --figures docs/figures --json
//! cargo run --release --example sim_vs_measured -- --fan-end      # cwru_rig_fe, the FE records
//! ```
//!
//! `--fan-end` compares the fan-end preset (`CwruRig::fan_end()`, the 6203) with the five
//! `*_FE` records of `cwru-extra` and `1797_Normal`'s `FE` channel, channel `FE`, the
//! 6203's fault frequencies; it prints the table only (the criteria below are the drive
//! end's).
//!
//! Each measured record (drive-end channel, g; `1797_Normal` decimated from 48 to 12 kHz)
//! is cut to the simulated record's length, so both are analysed over the same number of
//! samples (the same spectral resolution). Prints the comparison table in Markdown with
//! the issue's criteria, and writes side-by-side figures (time signal, PSD, squared
//! envelope spectrum) when `--figures DIR` is given.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use bearing_vibration::bearing_kinematics::ParameterError;
use bearing_vibration::bearing_model::{Fault, Race};
use bearing_vibration::diagnostics::diagnosis::DiagnosisConfig;
use bearing_vibration::diagnostics::frequencies::FaultKind;
use bearing_vibration::plot::{self, Panel, SpectrumScale};
use bearing_vibration::rig::compare::{bands_overlap, expected_kind, RecordMetrics};
use bearing_vibration::rig::identify;
use bearing_vibration::rig::{
    edm_fault, ChannelOptions, CwruRig, RigEnd, RIG_RPM, RIG_SAMPLE_RATE_HZ,
};
use bearing_vibration::study::{self, CwruRecord};
use bearing_vibration::sweep::par_map;
use bearing_vibration::{io, Error};
use clap::Parser;

#[path = "common/cli.rs"]
mod cli;
#[path = "common/cwru_dir.rs"]
mod cwru_dir;

/// Simulated cwru_rig against measured CWRU records, same analysis on both.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    #[command(flatten)]
    cwru: cwru_dir::CwruDir,
    /// Simulated duration, s (the first 0.1 s is discarded)
    #[arg(long, default_value_t = 2.1)]
    duration: f64,
    /// Seed of the simulated noise
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Write side-by-side SVG figures into DIR
    #[arg(long, value_name = "DIR")]
    figures: Option<PathBuf>,
    /// Print every figure as JSON too
    #[arg(long)]
    json: bool,
    /// The fan end: cwru_rig_fe against the *_FE records (module docs)
    #[arg(long)]
    fan_end: bool,
    /// Rough surfaces of this rms, µm (docs/model.md §18; default 0, smooth, as the
    /// presets)
    #[arg(long = "roughness-um", default_value_t = 0.0)]
    roughness_um: f64,
    /// The sensor's white noise density, (m/s²)/√Hz (default: the preset's)
    #[arg(long = "noise-density")]
    noise_density: Option<f64>,
}

/// The rig of `end` with the flags' duration, seeds, roughness and noise.
fn rig_of(a: &Args, end: RigEnd) -> Result<CwruRig, Error> {
    let rig = CwruRig::for_end(end)
        .with_duration_s(a.duration)?
        .with_slip_seed(a.seed)
        .with_seed(a.seed)
        .with_roughness_um(a.roughness_um)?;
    Ok(match a.noise_density {
        None => rig,
        Some(d) => {
            let chain = ChannelOptions::new()
                .with_noise_density(Some(d))
                .chain(end.preset(), a.seed, RIG_SAMPLE_RATE_HZ)?
                .ok_or_else(|| {
                    ParameterError::new("--noise-density", d, "needs a sensor preset")
                })?;
            rig.with_chain(chain)
        }
    })
}

/// One comparison: a simulated fault and the measured file of the same fault.
struct Case {
    label: &'static str,
    /// The rig's EDM pit: race, position (degrees, the rig's: [`pit_position_deg`]) and
    /// width (inches); `None`: healthy.
    pit: Option<(Race, f64, f64)>,
    file: &'static str,
}

impl Case {
    /// The simulated fault.
    fn fault(&self) -> Result<Option<Fault>, bearing_vibration::rig::Error> {
        self.pit
            .map(|(race, deg, size_in)| edm_fault(race, deg, size_in))
            .transpose()
    }
}

const CASES: [Case; 7] = [
    Case {
        label: "outer 0.007 in, 6:00",
        pit: Some((Race::Outer, 270.0, 0.007)),
        file: "1797_OR_at6_7_DE12",
    },
    Case {
        label: "outer 0.007 in, 3:00",
        pit: Some((Race::Outer, 0.0, 0.007)),
        file: "1797_OR_at3_7_DE12",
    },
    Case {
        label: "outer 0.007 in, 12:00",
        pit: Some((Race::Outer, 90.0, 0.007)),
        file: "1797_OR_at12_7_DE12",
    },
    Case {
        label: "outer 0.021 in, 6:00",
        pit: Some((Race::Outer, 270.0, 0.021)),
        file: "1797_OR_at6_21_DE12",
    },
    Case {
        label: "inner 0.007 in",
        pit: Some((Race::Inner, 270.0, 0.007)),
        file: "1797_IR_7_DE12",
    },
    Case {
        label: "ball 0.007 in",
        pit: Some((Race::Ball { ball: 0 }, 0.0, 0.007)),
        file: "1797_B_7_DE12",
    },
    Case {
        label: "healthy",
        pit: None,
        file: "1797_Normal",
    },
];

/// The fan end's cases: the five `*_FE` records (in `cwru-extra`) and `1797_Normal`'s
/// `FE` channel.
const FE_CASES: [Case; 6] = [
    Case {
        label: "FE outer 0.007 in, 6:00",
        pit: Some((Race::Outer, 270.0, 0.007)),
        file: "1797_OR_at6_7_FE",
    },
    Case {
        label: "FE outer 0.007 in, 3:00",
        pit: Some((Race::Outer, 0.0, 0.007)),
        file: "1797_OR_at3_7_FE",
    },
    Case {
        label: "FE outer 0.007 in, 12:00",
        pit: Some((Race::Outer, 90.0, 0.007)),
        file: "1797_OR_at12_7_FE",
    },
    Case {
        label: "FE inner 0.007 in",
        pit: Some((Race::Inner, 270.0, 0.007)),
        file: "1797_IR_7_FE",
    },
    Case {
        label: "FE ball 0.007 in",
        pit: Some((Race::Ball { ball: 0 }, 0.0, 0.007)),
        file: "1797_B_7_FE",
    },
    Case {
        label: "FE healthy",
        pit: None,
        file: "1797_Normal",
    },
];

/// The fan end's table (`--fan-end`): `cwru_rig_fe` against the `FE` records.
fn run_fan_end(a: &Args, dir: &Path) -> Result<(), Error> {
    let extra = dir.with_file_name("cwru-extra");
    let rig = rig_of(a, RigEnd::FanEnd)?;
    eprintln!(
        "simulating {} fan-end records of {} s ...",
        FE_CASES.len(),
        a.duration
    );
    let sims = par_map(&FE_CASES, |c| rig.clone().with_fault(c.fault()?).simulate())
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    let n = sims[0].sensor_g.len();
    let geometry = bearing_vibration::prelude::catalogue::lookup(study::FAN_END)?;
    let key = RigEnd::FanEnd.channel();
    println!("| case | record | RMS g sim / meas | kurtosis sim / meas | 2-5 kHz power % sim / meas | kurtogram band Hz sim / meas | verdict sim / meas | BPFO A/B sim / meas |");
    println!("|---|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for (c, s) in FE_CASES.iter().zip(&sims) {
        let folder = if c.file.ends_with("_FE") { &extra } else { dir };
        let meas = measured_key(folder, c.file, n, key)?;
        let of = |name: &str, x: &[f64]| {
            RecordMetrics::of_bearing(name, x, RIG_SAMPLE_RATE_HZ, RIG_RPM, &geometry)
        };
        let (ms, mm) = (
            of(&format!("sim {}", c.label), &s.sensor_g)?,
            of(c.file, &meas)?,
        );
        println!(
            "| {} | {} | {:.3} / {:.3} | {:.1} / {:.1} | {:.0} / {:.0} | {:.0}-{:.0} / {:.0}-{:.0} | {} {} / {} {} | {:.1} / {:.1} |",
            c.label,
            c.file,
            ms.rms_g,
            mm.rms_g,
            ms.kurtosis,
            mm.kurtosis,
            100.0 * ms.power_fraction_2_5_khz,
            100.0 * mm.power_fraction_2_5_khz,
            ms.kurtogram_band_hz.0,
            ms.kurtogram_band_hz.1,
            mm.kurtogram_band_hz.0,
            mm.kurtogram_band_hz.1,
            ms.verdict,
            ms.grade,
            mm.verdict,
            mm.grade,
            ms.bpfo_over_background,
            mm.bpfo_over_background,
        );
        rows.push(serde_json::json!({"case": c.label, "simulated": ms, "measured": mm}));
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    }
    Ok(())
}

fn measured(dir: &Path, file: &str, n: usize) -> Result<Vec<f64>, Error> {
    measured_key(dir, file, n, "DE")
}

/// Channel `key` of `dir/file.npz` at the rig's rate, its first `n` samples.
fn measured_key(dir: &Path, file: &str, n: usize, key: &str) -> Result<Vec<f64>, Error> {
    let path = dir.join(format!("{file}.npz"));
    let rec = CwruRecord::parse(&path)?;
    let x = io::read_npz(&path, key)?;
    let q = (rec.sample_rate_hz / RIG_SAMPLE_RATE_HZ).round() as usize;
    let mut y = bearing_vibration::diagnostics::resample::decimate(&x, q)?;
    if y.len() < n {
        return Err(Error::Combination {
            name: "--duration",
            value: format!("{n} samples at 12 kHz"),
            other: "measured record",
            other_value: format!("{file}, {} samples at 12 kHz", y.len()),
            expected: "the simulated record must not be longer than the measured one",
        });
    }
    y.truncate(n);
    Ok(y)
}

fn figures(
    dir: &Path,
    stem: &str,
    sim: &[f64],
    meas: &[f64],
    family: FaultKind,
) -> Result<(), Error> {
    let fs = RIG_SAMPLE_RATE_HZ;
    std::fs::create_dir_all(dir)?;
    let geometry = study::cwru_drive_end()?;
    let m = (0.1 * fs) as usize;
    let t: Vec<f64> = (0..m).map(|k| k as f64 / fs).collect();
    let svg = plot::time_panels(
        &format!("{stem}: sensor signal, first 0.1 s"),
        "acceleration (g)",
        &[
            Panel {
                title: "simulated (cwru_rig)".into(),
                x: &t,
                y: &sim[..m],
                markers: vec![],
            },
            Panel {
                title: "measured".into(),
                x: &t,
                y: &meas[..m],
                markers: vec![],
            },
        ],
    )?;
    plot::save_svg(dir.join(format!("sim_vs_measured_{stem}_time.svg")), &svg)?;
    let ps = identify::psd(sim, fs)?;
    let pm = identify::psd(meas, fs)?;
    let f = ps.frequencies();
    let svg = plot::spectrum_panels(
        &format!("{stem}: power spectral density (Welch, 1024-sample Hann)"),
        "PSD",
        "g²/Hz",
        &SpectrumScale::Decibel { reference: 1.0 },
        &[
            Panel {
                title: "simulated (cwru_rig)".into(),
                x: &f,
                y: &ps.values,
                markers: vec![],
            },
            Panel {
                title: "measured".into(),
                x: &f,
                y: &pm.values,
                markers: vec![],
            },
        ],
    )?;
    plot::save_svg(dir.join(format!("sim_vs_measured_{stem}_psd.svg")), &svg)?;
    let cfg = DiagnosisConfig::default();
    let ds = study::diagnose_signal(sim, fs, RIG_RPM, &geometry, &cfg)?;
    let dm = study::diagnose_signal(meas, fs, RIG_RPM, &geometry, &cfg)?;
    let top = 600.0;
    let cut = |s: &bearing_vibration::diagnostics::spectrum::Spectrum| {
        let r = s.bin_range(0.0, top);
        (s.frequencies()[r.clone()].to_vec(), s.values[r].to_vec())
    };
    let (fs_, vs) = cut(&ds.spectrum);
    let (fm, vm) = cut(&dm.spectrum);
    let markers = plot::fault_markers(&ds.fault_frequencies, family, 3);
    let svg = plot::spectrum_panels(
        &format!("{stem}: squared envelope spectrum (diagnosis band of each)"),
        "SES",
        "g²",
        &SpectrumScale::Linear,
        &[
            Panel {
                title: format!(
                    "simulated: band {:.0}-{:.0} Hz, verdict {}",
                    ds.band.low_hz,
                    ds.band.high_hz,
                    ds.verdict.name()
                ),
                x: &fs_,
                y: &vs,
                markers: markers.clone(),
            },
            Panel {
                title: format!(
                    "measured: band {:.0}-{:.0} Hz, verdict {}",
                    dm.band.low_hz,
                    dm.band.high_hz,
                    dm.verdict.name()
                ),
                x: &fm,
                y: &vm,
                markers,
            },
        ],
    )?;
    plot::save_svg(dir.join(format!("sim_vs_measured_{stem}_ses.svg")), &svg)?;
    Ok(())
}

fn check(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "**no**"
    }
}

fn run(a: Args) -> Result<(), Error> {
    let dir = a.cwru.path();
    if a.fan_end {
        return run_fan_end(&a, &dir);
    }
    let rig = rig_of(&a, RigEnd::DriveEnd)?;
    eprintln!("simulating {} records of {} s ...", CASES.len(), a.duration);
    let t0 = std::time::Instant::now();
    let sims = par_map(&CASES, |c| rig.clone().with_fault(c.fault()?).simulate())
        .into_iter()
        .collect::<Result<Vec<_>, _>>()?;
    eprintln!("simulated in {:.1} s", t0.elapsed().as_secs_f64());
    let n = sims[0].sensor_g.len();
    let mut rows = Vec::new();
    for (c, s) in CASES.iter().zip(&sims) {
        let meas = measured(&dir, c.file, n)?;
        let ms = RecordMetrics::of(
            &format!("sim {}", c.label),
            &s.sensor_g,
            RIG_SAMPLE_RATE_HZ,
            RIG_RPM,
        )?;
        let mm = RecordMetrics::of(c.file, &meas, RIG_SAMPLE_RATE_HZ, RIG_RPM)?;
        if let Some(fig) = &a.figures {
            // the 6:00 0.007 in pit, the inner and ball pits, and the healthy record with
            // the outer race's lines
            let family = match c.pit {
                Some((Race::Outer, deg, size_in)) if deg != 270.0 || size_in != 0.007 => None,
                Some((race, ..)) => Some(expected_kind(race)),
                None => Some(FaultKind::Outer),
            };
            if let Some(family) = family {
                figures(fig, c.file, &s.sensor_g, &meas, family)?;
            }
        }
        rows.push((c, ms, mm));
    }
    println!("| case | record | RMS g sim / meas | kurtosis sim / meas | 2-5 kHz power % sim / meas | kurtogram band Hz sim / meas | verdict sim / meas | BPFO A/B sim / meas | BPFI ± f_r sim / meas |");
    println!("|---|---|---|---|---|---|---|---|---|");
    for (c, s, m) in &rows {
        println!(
            "| {} | {} | {:.3} / {:.3} | {:.1} / {:.1} | {:.0} / {:.0} | {:.0}-{:.0} / {:.0}-{:.0} | {} {} / {} {} | {:.1} / {:.1} | {} / {} |",
            c.label,
            c.file,
            s.rms_g,
            m.rms_g,
            s.kurtosis,
            m.kurtosis,
            100.0 * s.power_fraction_2_5_khz,
            100.0 * m.power_fraction_2_5_khz,
            s.kurtogram_band_hz.0,
            s.kurtogram_band_hz.1,
            m.kurtogram_band_hz.0,
            m.kurtogram_band_hz.1,
            s.verdict,
            s.grade,
            m.verdict,
            m.grade,
            s.bpfo_over_background,
            m.bpfo_over_background,
            s.bpfi_with_sidebands,
            m.bpfi_with_sidebands
        );
    }
    // the issue's criteria
    let (_, s6, m6) = &rows[0];
    let (_, s3, m3) = &rows[1];
    let (_, s12, m12) = &rows[2];
    let (_, si, mi) = &rows[4];
    let (_, sh, mh) = &rows[6];
    let ratio = s6.bpfo_over_background / m6.bpfo_over_background;
    println!("\n| criterion | simulated | measured | met |");
    println!("|---|---|---|---|");
    println!(
        "| 6:00 0.007 in: RMS within 2x of measured | {:.3} g | {:.3} g | {} |",
        s6.rms_g,
        m6.rms_g,
        check((0.5..=2.0).contains(&(s6.rms_g / m6.rms_g)))
    );
    println!(
        "| 6:00: kurtosis in 4-15 | {:.2} | {:.2} | {} |",
        s6.kurtosis,
        m6.kurtosis,
        check((4.0..=15.0).contains(&s6.kurtosis))
    );
    println!(
        "| 6:00: > 70 % of the power in 2-5 kHz | {:.1} % | {:.1} % | {} |",
        100.0 * s6.power_fraction_2_5_khz,
        100.0 * m6.power_fraction_2_5_khz,
        check(s6.power_fraction_2_5_khz > 0.7)
    );
    println!(
        "| 6:00: kurtogram bands overlap | {:.0}-{:.0} Hz | {:.0}-{:.0} Hz | {} |",
        s6.kurtogram_band_hz.0,
        s6.kurtogram_band_hz.1,
        m6.kurtogram_band_hz.0,
        m6.kurtogram_band_hz.1,
        check(bands_overlap(s6.kurtogram_band_hz, m6.kurtogram_band_hz))
    );
    println!(
        "| 6:00: BPFO over background within 3x (ratio {ratio:.2}) | {:.1} | {:.1} | {} |",
        s6.bpfo_over_background,
        m6.bpfo_over_background,
        check((1.0 / 3.0..=3.0).contains(&ratio))
    );
    for (pos, s, m) in [("3:00", s3, m3), ("12:00", s12, m12)] {
        println!(
            "| {pos}/6:00 BPFO ratio (position study) | {:.2} | {:.2} | (compared, see text) |",
            s.position_bpfo_g / s6.position_bpfo_g,
            m.position_bpfo_g / m6.position_bpfo_g
        );
    }
    println!(
        "| inner 0.007 in: BPFI with ± f_r sidebands | {} ({:.1} dB; {:.1} / {:.1} dB) | {} ({:.1} dB; {:.1} / {:.1} dB) | {} |",
        si.bpfi_with_sidebands,
        si.bpfi_level_db,
        si.bpfi_sideband_db.0,
        si.bpfi_sideband_db.1,
        mi.bpfi_with_sidebands,
        mi.bpfi_level_db,
        mi.bpfi_sideband_db.0,
        mi.bpfi_sideband_db.1,
        check(si.bpfi_with_sidebands && mi.bpfi_with_sidebands)
    );
    println!(
        "| healthy: diagnosed none | {} | {} | {} |",
        sh.verdict,
        mh.verdict,
        check(sh.verdict == "none" && mh.verdict == "none")
    );
    println!(
        "| healthy: RMS within 2x of measured | {:.3} g | {:.3} g | {} |",
        sh.rms_g,
        mh.rms_g,
        check((0.5..=2.0).contains(&(sh.rms_g / mh.rms_g)))
    );
    if a.json {
        let v: Vec<_> = rows
            .iter()
            .map(|(c, s, m)| serde_json::json!({"case": c.label, "simulated": s, "measured": m}))
            .collect();
        println!("{}", serde_json::to_string_pretty(&v)?);
    }
    Ok(())
}

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
