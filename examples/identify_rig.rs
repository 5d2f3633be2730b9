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
//!
//! `--channel FE` reads the fan-end channel of every record (default faulty records: the
//! five `*_FE` records of `cwru-extra`; the healthy one `1797_Normal`'s `FE`), for the
//! `cwru_rig_fe` preset. `--housing-level` adds step 4: the noise-free simulated record of
//! the 0.007 in pit at 6:00 (the drive end's preset, or for `FE` the fan end at
//! `--housing-mass`, default the 9 kg first estimate) against the first faulty record's
//! RMS with the healthy level removed, and the housing mass `m_0 · RMS_sim / RMS_meas`:
//!
//! ```text
//! cargo run --release --example identify_rig -- --channel FE --housing-level --housing-mass 2.765
//! ```
//!
//! `--slip-widths` adds step 5 of `docs/identification.md`: the equivalent widths of the
//! first `--harmonics` BPFO harmonics in the squared envelope spectrum (2–5 kHz band) of
//! the first faulty record (default `1797_OR_at6_7_DE12`) against `cwru_rig` simulations
//! of the same fault (0.007 in at 6:00, or `--slip-fault-size`), the same length, at each
//! slip of `--slips` (rms percent of the cage speed), and the slip whose widths match
//! best (least mean square of `log10(w_sim / w_meas)` over the harmonics):
//!
//! ```text
//! cargo run --release --example identify_rig -- --slip-widths
//! cargo run --release --example identify_rig -- --slip-widths --slips 0,0.05,0.1,0.5,1,1.5,2
//! ```

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::bearing_model::Race;
use bearing_vibration::rig::identify::{self, LineWidth, ResonanceSearch};
use bearing_vibration::rig::{edm_fault, fan_end, CwruRig};
use bearing_vibration::study::{self, CwruRecord};
use bearing_vibration::sweep::par_map;
use bearing_vibration::{io, Error};
use clap::Parser;

#[path = "common/cli.rs"]
mod cli;
#[path = "identify_rig/positions.rs"]
mod positions;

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
    /// Step 5: BPFO line widths of the first faulty record against simulations at --slips
    #[arg(long)]
    slip_widths: bool,
    /// Slips simulated for --slip-widths, rms percent of the cage speed
    #[arg(long, value_delimiter = ',', default_values_t = [0.0, 0.5, 1.0, 1.5, 2.0])]
    slips: Vec<f64>,
    /// Harmonics of BPFO measured for --slip-widths
    #[arg(long, default_value_t = 10)]
    harmonics: usize,
    /// Seed of the simulations' slip and noise for --slip-widths
    #[arg(long, default_value_t = 0)]
    slip_seed: u64,
    /// Channel read from every record: `DE` (drive end) or `FE` (fan end; the default
    /// faulty records are then the `*_FE` records of `cwru-extra`)
    #[arg(long, default_value = "DE")]
    channel: String,
    /// Step 4: the housing mass from the level of the first faulty record (an outer-race
    /// pit of 0.007 in at 6:00) against the noise-free simulated record at --housing-mass
    #[arg(long)]
    housing_level: bool,
    /// Housing mass simulated for --housing-level, kg (default: the first estimate,
    /// 9 kg, for FE; the preset's for DE)
    #[arg(long)]
    housing_mass: Option<f64>,
    /// Step 8a: the operating clearance from the 12:00/6:00 BPFO line ratio (drive end)
    #[arg(long)]
    clearance: bool,
    /// Clearances scanned by --clearance, µm, loosest first
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true,
          default_values_t = [-1.5, -1.75, -2.0, -2.25, -2.5, -2.75, -3.0])]
    clearances: Vec<f64>,
    /// Frequency ratio of the links of the --clearance rigs (default: the preset's; 1 for
    /// the first pass, with isotropic links)
    #[arg(long)]
    clearance_links_ratio: Option<f64>,
    /// Step 8b: the housing's coupling (principal axes of the resonance links) from the
    /// 3:00 record against the 6:00 one (drive end)
    #[arg(long)]
    coupling: bool,
    /// Frequency ratios across/along the principal axis tried by --coupling (≥ 1: the
    /// records have no power below 2.4 kHz, `docs/identification.md` step 8)
    #[arg(long, value_delimiter = ',', default_values_t = [1.0, 1.05, 1.1, 1.15, 1.2, 1.3, 1.4])]
    ratios: Vec<f64>,
    /// Principal-axis directions tried by --coupling, degrees from +x
    #[arg(long, value_delimiter = ',', default_values_t = [30.0, 35.0, 40.0, 45.0, 50.0, 55.0, 60.0, 65.0, 70.0])]
    axes: Vec<f64>,
    /// Clearance of the --coupling rigs, µm (default: the preset's)
    #[arg(long, allow_hyphen_values = true)]
    coupling_clearance: Option<f64>,
    /// Duration of the position records compared by --clearance and --coupling, s (the
    /// simulations add the rig's 0.1 s settling)
    #[arg(long, default_value_t = 2.0)]
    position_duration: f64,
}

/// Step 4: the housing mass `m_h` that gives the simulated noise-free record of the
/// 0.007 in outer-race pit at 6:00 the RMS of the first second of `record` with the
/// healthy noise removed, `√(RMS² − RMS_h²)`: the level scales as `1/m_h` at a fixed
/// housing mode, so `m_h = m_0 · RMS_sim / RMS_meas`.
fn housing_level(
    a: &Args,
    record: &std::path::Path,
    healthy_rms: f64,
) -> Result<serde_json::Value, Error> {
    let fs = a.fs;
    let rig = CwruRig::new().with_fault(edm_fault(Race::Outer, 270.0, 0.007)?);
    let (m0, sim) = if a.channel == "FE" {
        let m0 = a.housing_mass.unwrap_or(9.0);
        let s = bearing_vibration::Scenario::new(bearing_vibration::Bearing::Cwru6203)?
            .with_housing(fan_end::fan_end_housing_of_mass(m0)?)?
            .with_sensor_direction_deg(fan_end::FE_SENSOR_DIRECTION_DEG)?
            .with_shaft_rpm(rig.shaft_rpm())?
            .with_load_n(fan_end::FE_LOAD_N)?
            .with_duration_s(rig.duration_s())?
            .with_settle_s(rig.settle_s())?
            .with_sample_rate_hz(fs)?
            .with_slip_percent(CwruRig::SLIP_PERCENT)?
            .with_seed(0)?
            .with_defect(
                bearing_vibration::bearing_model::Race::Outer,
                270.0,
                bearing_vibration::rig::edm_pit(0.007)?,
            )?;
        let sig = s.simulate()?;
        let from = (rig.settle_s() * fs).round() as usize;
        let g: Vec<f64> = sig.sensor.as_deref().unwrap_or(&[])[from..]
            .iter()
            .map(|v| v / bearing_vibration::report::STANDARD_GRAVITY_M_S2)
            .collect();
        (m0, g)
    } else {
        let m0 = bearing_vibration::rig::HOUSING_MASS_KG;
        (m0, rig.with_noise(None).simulate()?.sensor_g)
    };
    let x = load(record, &a.channel, fs)?;
    let n = sim.len().min(x.len());
    let rms = |v: &[f64]| (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    let rms_sim = rms(&sim);
    let rms_rec = rms(&x[..n]);
    let rms_meas = (rms_rec * rms_rec - healthy_rms * healthy_rms)
        .max(0.0)
        .sqrt();
    let m_h = m0 * rms_sim / rms_meas;
    let sim_summary = identify::summarize(&sim, fs, 2000.0, 5000.0)?;
    let p = identify::psd(&sim, fs)?;
    let peak_hz = (0..p.values.len())
        .filter(|&k| p.frequency(k) >= 1000.0)
        .max_by(|&i, &j| p.values[i].total_cmp(&p.values[j]))
        .map_or(f64::NAN, |k| p.frequency(k));
    println!(
        "simulated record: kurtosis {:.2}, 2-5 kHz power {:.1} %, PSD peak above 1 kHz at {peak_hz:.0} Hz",
        sim_summary.kurtosis,
        100.0 * sim_summary.band_power_fraction
    );
    println!(
        "\nstep 4: housing level: simulated noise-free RMS {rms_sim:.4} g at m_h = {m0} kg; \
         record {rms_rec:.4} g over its first {n} samples, {rms_meas:.4} g with the healthy \
         {healthy_rms:.4} g removed; m_h = {m0} x {rms_sim:.4} / {rms_meas:.4} = {m_h:.3} kg"
    );
    Ok(serde_json::json!({
        "housing_mass_simulated_kg": m0, "rms_simulated_g": rms_sim, "rms_record_g": rms_rec,
        "rms_record_noise_removed_g": rms_meas, "housing_mass_kg": m_h,
        "simulated": sim_summary, "simulated_psd_peak_hz": peak_hz,
    }))
}

/// Demodulation band of the line widths, Hz (where the CWRU records hold their power).
const WIDTH_BAND_HZ: (f64, f64) = (2000.0, 5000.0);

/// Step 5: the widths of the BPFO harmonics of `record` (the 0.007 in outer-race pit at
/// 6:00) against `cwru_rig` simulations of the same length at each slip of `a.slips`.
fn slip_widths(a: &Args, record: &std::path::Path) -> Result<serde_json::Value, Error> {
    let fs = a.fs;
    let x = load(record, &a.channel, fs)?;
    let base = CwruRig::new();
    let bpfo = base.scenario()?.frequencies()?.bpfo;
    let widths = |x: &[f64]| -> Result<Vec<LineWidth>, Error> {
        Ok(identify::line_widths(
            x,
            fs,
            bpfo,
            a.harmonics,
            WIDTH_BAND_HZ.0,
            WIDTH_BAND_HZ.1,
        )?)
    };
    let measured = widths(&x)?;
    let duration = base.settle_s() + x.len() as f64 / fs;
    let fault = edm_fault(Race::Outer, 270.0, 0.007)?;
    eprintln!(
        "step 5: simulating {} records of {duration:.2} s (slips {:?} %) ...",
        a.slips.len(),
        a.slips
    );
    let simulated = par_map(&a.slips, |&slip| -> Result<Vec<LineWidth>, Error> {
        let rec = base
            .clone()
            .with_fault(fault)
            .with_duration_s(duration)?
            .with_slip_percent(slip)?
            .with_slip_seed(a.slip_seed)
            .with_seed(a.slip_seed)
            .simulate()?;
        widths(&rec.sensor_g)
    })
    .into_iter()
    .collect::<Result<Vec<_>, _>>()?;
    let name = record
        .file_stem()
        .and_then(|n| n.to_str())
        .unwrap_or_default();
    println!(
        "\nstep 5: equivalent widths (Hz) of the BPFO harmonics in the squared envelope \
         spectrum ({:.0}-{:.0} Hz band), bin {:.4} Hz (a sharp line: 1.5 bins = {:.4} Hz)",
        WIDTH_BAND_HZ.0,
        WIDTH_BAND_HZ.1,
        measured[0].bin_hz,
        1.5 * measured[0].bin_hz
    );
    print!("| h | {name} |");
    for s in &a.slips {
        print!(" sim {s} % |");
    }
    println!();
    println!("|---|---:|{}", "---:|".repeat(a.slips.len()));
    for (i, m) in measured.iter().enumerate() {
        print!("| {} | {:.3} |", m.harmonic, m.width_hz);
        for sim in &simulated {
            print!(" {:.3} |", sim[i].width_hz);
        }
        println!();
    }
    let misfit = |sim: &[LineWidth]| {
        sim.iter()
            .zip(&measured)
            .map(|(s, m)| (s.width_hz / m.width_hz).log10().powi(2))
            .sum::<f64>()
            / measured.len() as f64
    };
    print!("| mean square of log10(w_sim/w_meas) | |");
    let misfits: Vec<f64> = simulated.iter().map(|s| misfit(s)).collect();
    for m in &misfits {
        print!(" {m:.4} |");
    }
    println!();
    let best = misfits
        .iter()
        .enumerate()
        .min_by(|x, y| x.1.total_cmp(y.1))
        .map(|(i, _)| a.slips[i]);
    if let Some(b) = best {
        println!("best-matching slip: {b} % (rms of the cage speed)");
    }
    Ok(serde_json::json!({
        "record": name,
        "bpfo_nominal_hz": bpfo,
        "band_hz": WIDTH_BAND_HZ,
        "measured": measured,
        "simulated": a.slips.iter().zip(&simulated).zip(&misfits)
            .map(|((s, w), m)| serde_json::json!({"slip_percent": s, "widths": w, "misfit": m}))
            .collect::<Vec<_>>(),
        "best_slip_percent": best,
    }))
}

fn load(path: &std::path::Path, key: &str, fs: f64) -> Result<Vec<f64>, Error> {
    let r = CwruRecord::parse(path)?;
    let x = io::read_npz(path, key)?;
    let q = (r.sample_rate_hz / fs).round() as usize;
    Ok(bearing_vibration::diagnostics::resample::decimate(&x, q)?)
}

fn run(a: Args) -> Result<(), Error> {
    let dir = study::default_cwru_dir();
    let extra = dir.with_file_name("cwru-extra");
    let healthy_path = a
        .healthy
        .clone()
        .unwrap_or_else(|| dir.join("1797_Normal.npz"));
    let faulty = if !a.faulty.is_empty() {
        a.faulty.clone()
    } else if a.channel == "FE" {
        [
            "1797_OR_at6_7_FE",
            "1797_OR_at3_7_FE",
            "1797_OR_at12_7_FE",
            "1797_IR_7_FE",
            "1797_B_7_FE",
        ]
        .iter()
        .map(|n| extra.join(format!("{n}.npz")))
        .collect()
    } else {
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
    };
    let fs = a.fs;
    let healthy = load(&healthy_path, &a.channel, fs)?;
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
        let x = load(p, &a.channel, fs)?;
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
    let level = match (a.housing_level, faulty.first()) {
        (true, Some(p)) => Some(housing_level(&a, p, h.rms)?),
        _ => None,
    };
    let widths = match (a.slip_widths, faulty.first()) {
        (true, Some(p)) => Some(slip_widths(&a, p)?),
        _ => None,
    };
    let (clearance, coupling) = if a.clearance || a.coupling {
        let rec = |n: &str| load(&dir.join(format!("{n}.npz")), "DE", fs);
        let (six, three, twelve) = (
            rec("1797_OR_at6_7_DE12")?,
            rec("1797_OR_at3_7_DE12")?,
            rec("1797_OR_at12_7_DE12")?,
        );
        let samples = (a.position_duration * fs).round() as usize;
        let rpm = bearing_vibration::rig::RIG_RPM;
        let m = positions::measured([&six, &three, &twelve], samples, fs, rpm, h.rms)?;
        let duration = a.position_duration + CwruRig::new().settle_s();
        let c = if a.clearance {
            Some(positions::clearance(
                &m,
                &a.clearances,
                a.clearance_links_ratio,
                duration,
            )?)
        } else {
            None
        };
        let k = if a.coupling {
            let cl = a.coupling_clearance;
            Some(positions::coupling(&m, cl, &a.ratios, &a.axes, duration)?)
        } else {
            None
        };
        (c, k)
    } else {
        (None, None)
    };
    if a.json {
        let out = serde_json::json!({
            "healthy": {"summary": h, "noise_density_g_per_sqrt_hz": rho},
            "faulty": rows,
            "slip_widths": widths,
            "housing_level": level,
            "clearance": clearance,
            "coupling": coupling,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    Ok(())
}

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
