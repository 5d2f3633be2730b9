//! One configurable simulation written to a file for Python, MATLAB or an audio tool.
//!
//! ```text
//! cargo run --release --example simulate -- --preset cwru_6205 --defect-deg 270 --out sim.npy
//! cargo run --release --example simulate -- --defect-deg 270 --defect-deg 90 --out sim.csv
//! cargo run --release --example simulate -- --duration 2 --fs 44100 --out sim.wav
//! cargo run --release --example simulate -- --fault inner --defect-deg 270 \
//!     --fault ball --defect-deg 0 --rpm 1500 --rpm-end 1800 --slip 1 --seed 7 --out sim.npz
//! cargo run --release --example simulate -- --preset cwru_rig --defect-deg 270 --out sim.npz
//! cargo run --release --example simulate -- --preset cwru_rig --defect-deg 270 --quasi-static --out sim.npz
//! cargo run --release --example simulate -- --preset cwru_rig_fe --defect-deg 270 --out fe.npz
//! cargo run --release --example diagnose -- sim.npz --key DE --fs 12000 --rpm 1797
//! cargo run --release --example simulate -- --preset cwru_rig --defect-deg 270 --cwru-size 0.021 \
//!     --noise-snr-db -5 --background ../shared/data/cwru/1797_Normal.npz:DE --out sim.npz
//! ```
//!
//! `--preset cwru_rig` is the CWRU drive end at 0 HP with its housing, resonance chain and
//! accelerometer (`bearing_vibration::rig`, `docs/identification.md`): by default 12 kHz,
//! its estimated 45 N load, EDM pits `--cwru-size` inches wide (default 0.007) unless
//! `--shape` is given, and the measured channel with white noise of `1797_Normal`'s RMS.
//! `--noise-snr-db DB` (relative to the simulated sensor signal's RMS) or
//! `--noise-density RHO` ((m/s²)/√Hz) replace that noise, `--no-noise` removes it;
//! `--background FILE.npz[:KEY]` adds the response to a healthy recording in g (key `DE`
//! by default; its rate from a CWRU-style name, e.g. `1797_Normal`: 48 kHz, decimated to
//! the output rate); `--seed` seeds the noise too. Its default `--slip` is the rig's
//! identified slip (`CwruRig::SLIP_PERCENT`); `--slip 0` gives a strictly periodic fault.
//!
//! `--preset cwru_rig_fe` is the rig's fan end, the same way (`rig::fan_end`,
//! `docs/identification.md`, "The fan end"): the 6203, its estimated 35 N load, the
//! fan-end housing, resonances and accelerometer, and white noise of `1797_Normal` FE's
//! RMS; its measured channel is `FE` (a background's key is still `DE` unless given:
//! `../shared/data/cwru/1797_Normal.npz:FE`).
//!
//! Defects: each `--fault outer|inner|ball` pairs with the `--defect-deg` at the same place
//! (without `--fault`, every `--defect-deg` is an outer-race defect). `--defect-deg` is,
//! from +x counter-clockwise (90 = top, 270 = bottom, the load zone): the fixed position
//! on the outer race; the position at t = 0 on the inner race (which turns with the
//! shaft); for a ball defect (on ball 0, at 0° at t = 0), the direction the defect faces
//! on the ball at t = 0 (0 = towards the outer race, 180 = towards the inner race).
//! `--rpm-end` ramps the speed linearly from `--rpm` at t = 0 to `--rpm-end` at the end of
//! the run; `--slip` is the rms random slip of the rolling elements in percent of the cage
//! speed, generated from `--seed` (same seed, same file).
//!
//! `.npy`: 2-D float64 `(n, 3)` with columns time_s, accel_x, accel_y (m/s²);
//! `.csv`: header `time_s,accel_x,accel_y`; `.npz`: the arrays `t` (s), `ax`, `ay` (m/s²),
//! `shaft_angle` (rad, unwrapped) and `meta`, a JSON text with every parameter, the fault
//! labels and the crate version (`json.loads(str(numpy.load(f)["meta"]))`). With a sensor
//! (`cwru_rig`, `cwru_rig_fe`) the `.npz` also holds `DE` (`FE` for `cwru_rig_fe`), the
//! measured sensor channel in g, shape
//! `(n, 1)` like a CWRU file (the whole record, from t = 0), and `.npy`/`.csv` a fourth
//! column `sensor_g`; `.wav`:
//! 32-bit float, two channels (x, y), normalised so that the largest |sample| is 1 (the
//! factor is printed, multiply by it to get m/s²) unless `--wav-raw`.
//!
//! The model is sampled at `N x fs` and anti-alias decimated to `fs` (`--oversample N`,
//! default automatic: the smallest N with `N x fs >= 160 kHz`); `--oversample 1` is plain
//! point sampling, which folds the contact resonances into the band (aliasing).

use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::bearing_model::presets::{
    PAPER_SPALL_DEPTH_M, PAPER_SPALL_EDGE_RADIUS_M, PAPER_SPALL_LENGTH_M,
};
use bearing_vibration::bearing_model::{Fault, Profile, Race, RollingElements, Shape};
use bearing_vibration::io::{self, NpzArray, WavNormalization};
use bearing_vibration::ode::{BogackiShampine32, CashKarp54, DormandPrince54, Rk4};
use bearing_vibration::report::STANDARD_GRAVITY_M_S2;
use bearing_vibration::rig::{
    edm_pit, measure_g, preset_slip_percent, with_resonance_axes, with_sensor_direction,
    ChannelOptions, CwruRig, RigEnd, RIG_SAMPLE_RATE_HZ,
};
use bearing_vibration::{Bearing, Error, Scenario, Signal};
use clap::builder::{PossibleValuesParser, TypedValueParser};
use clap::{Parser, ValueEnum};

#[path = "common/cli.rs"]
mod cli;

#[derive(Clone, Copy, Debug, ValueEnum)]
enum Method {
    /// Dormand-Prince 5(4), adaptive (uses --rtol, --atol)
    Dp54,
    /// Cash-Karp 5(4), adaptive (uses --rtol, --atol)
    Ck54,
    /// Bogacki-Shampine 3(2), adaptive (uses --rtol, --atol)
    Bs32,
    /// Classic RK4, fixed step (uses --step)
    Rk4,
}

/// `--fault`: a race by its label (`ball`: ball 0).
fn race_flag() -> impl TypedValueParser<Value = Race> {
    PossibleValuesParser::new(Race::LABELS)
        .map(|l| Race::from_label(&l).expect("clap passes only the listed labels"))
}

/// `--shape`: a built-in profile by its name, spelt with `-` as flags are
/// ([`Shape::NAMES`] with `_` → `-`: `edge-radius`, `rectangular`, `half-sine`).
fn shape_flag() -> impl TypedValueParser<Value = Shape> {
    PossibleValuesParser::new(["edge-radius", "rectangular", "half-sine"])
        .map(|n| Shape::from_name(&n.replace('-', "_")).expect("clap passes only the listed names"))
}

/// Simulate one bearing run and write time, x and y inner-race acceleration to a file.
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// Output file; the extension chooses the format: .npy, .csv, .npz or .wav
    #[arg(long, default_value = "target/simulation.npy")]
    out: PathBuf,
    /// Bearing preset: paper_table_i, cwru_6205, cwru_6203, cwru_rig (CWRU drive end with
    /// housing, resonances, accelerometer and noise) or cwru_rig_fe (its fan end)
    #[arg(long, default_value = "cwru_6205")]
    preset: String,
    /// cwru_rig: width of the EDM pit in inches (CWRU: 0.007, 0.014, 0.021), used when
    /// --shape is not given
    #[arg(long, default_value_t = 0.007)]
    cwru_size: f64,
    /// Noise at this SNR in dB relative to the simulated sensor signal's RMS (needs a
    /// sensor: cwru_rig)
    #[arg(long, allow_negative_numbers = true, conflicts_with_all = ["noise_density", "no_noise"])]
    noise_snr_db: Option<f64>,
    /// White noise of this density in (m/s²)/√Hz up to fs/2 (needs a sensor: cwru_rig)
    #[arg(long, conflicts_with = "no_noise")]
    noise_density: Option<f64>,
    /// No noise on the sensor channel
    #[arg(long)]
    no_noise: bool,
    /// Add the sensor response to a healthy recording FILE.npz[:KEY] in g (key DE by
    /// default), resampled to the output rate (needs a sensor: cwru_rig)
    #[arg(long, value_name = "FILE.npz[:KEY]")]
    background: Option<String>,
    /// The accelerometer's measuring direction, degrees (0 = +x = 3:00, 90 = 12:00;
    /// default 90, vertical; needs a sensor: cwru_rig)
    #[arg(long, allow_negative_numbers = true)]
    sensor_direction_deg: Option<f64>,
    /// The ratio of the resonance links' natural frequencies across and along their
    /// principal axis, in [0.2, 5] (1: isotropic links; default: the preset's, identified
    /// at the drive end, 1 at the fan end; needs a housing: cwru_rig, cwru_rig_fe)
    #[arg(long = "resonance-frequency-ratio")]
    resonance_frequency_ratio: Option<f64>,
    /// The direction of the resonance links' principal axis, degrees from +x (3:00)
    /// counter-clockwise (default: the preset's, identified at the drive end, 0 at the
    /// fan end; needs a housing: cwru_rig, cwru_rig_fe)
    #[arg(long = "resonance-axis-deg", allow_negative_numbers = true)]
    resonance_axis_deg: Option<f64>,
    /// Shaft speed, rpm (default: the preset's, 1797); the start speed with --rpm-end
    #[arg(long)]
    rpm: Option<f64>,
    /// Speed at the end of the run, rpm: a linear ramp from --rpm
    #[arg(long = "rpm-end")]
    rpm_end: Option<f64>,
    /// Random slip of the rolling elements, rms percent of the cage speed (e.g. 1; default
    /// 0, cwru_rig: its identified slip, 0 for none)
    #[arg(long)]
    slip: Option<f64>,
    /// The rms latitude of a ball pit against the rolling track, degrees: the balls'
    /// wandering spin axis (default 0, a fixed axis)
    #[arg(long = "ball-axis-wander-deg")]
    ball_axis_wander_deg: Option<f64>,
    /// The rms roughness of both races and every ball, µm: seeded random surface
    /// profiles, so that a healthy bearing excites the structure (default 0, smooth)
    #[arg(long = "roughness-um")]
    roughness_um: Option<f64>,
    /// The bearing's operating diametral clearance, µm (negative: preloaded, above the
    /// geometry's limit -0.001 D; default: the preset's, cwru_rig its identified one,
    /// otherwise the geometry's)
    #[arg(long = "diametral-clearance-um", allow_negative_numbers = true)]
    diametral_clearance_um: Option<f64>,
    /// The rotor's unbalance, g·mm (ISO 21940-11): a force m·e·ω² turning with the shaft
    /// (default 0)
    #[arg(long = "unbalance-g-mm")]
    unbalance_g_mm: Option<f64>,
    /// The amplitude of the shaft misalignment's 2× force, N (default 0)
    #[arg(long = "misalignment-n")]
    misalignment_n: Option<f64>,
    /// The amplitude of the shaft misalignment's 4× force, N (default 0)
    #[arg(long = "misalignment-4x-n")]
    misalignment_4x_n: Option<f64>,
    /// The motor's magnetic pull at twice the mains frequency, amplitude in N (default 0)
    #[arg(long = "mains-pull-n")]
    mains_pull_n: Option<f64>,
    /// The mains frequency of --mains-pull-n, Hz
    #[arg(long = "mains-hz", default_value_t = 60.0)]
    mains_hz: f64,
    /// cwru_rig: see every pit through the finite Hertz contact (a pit narrower than the
    /// contact is bridged; default: the point contact)
    #[arg(long = "contact-patch")]
    contact_patch: bool,
    /// Seed of the slip (and of the noise of a sensor channel)
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Radial load in N, towards 270° (default: the preset's)
    #[arg(long)]
    load: Option<f64>,
    /// Race of a defect, paired with the --defect-deg at the same place; repeat for
    /// several (default: every defect on the outer race; ball: ball 0)
    #[arg(long = "fault", value_parser = race_flag())]
    fault: Vec<Race>,
    /// Defect position in degrees (0 = +x, 90 = top, 270 = bottom/load zone): fixed on the
    /// outer race, at t = 0 on the inner race, the direction the defect faces at t = 0 on
    /// the ball (0 = outwards); repeat for several defects; omit for a healthy bearing
    #[arg(long = "defect-deg")]
    defect_deg: Vec<f64>,
    /// Defect shape (default: edge-radius; cwru_rig: the EDM pit of --cwru-size)
    #[arg(long, value_parser = shape_flag())]
    shape: Option<Shape>,
    /// Defect length along the race, m (paper: 4e-3)
    #[arg(long, default_value_t = PAPER_SPALL_LENGTH_M)]
    defect_length: f64,
    /// Defect depth, m (paper: 0.4e-3)
    #[arg(long, default_value_t = PAPER_SPALL_DEPTH_M)]
    defect_depth: f64,
    /// Edge radius of the edge-radius shape, m (paper: 0.5e-3)
    #[arg(long, default_value_t = PAPER_SPALL_EDGE_RADIUS_M)]
    edge_radius: f64,
    /// Simulated duration, s
    #[arg(long, default_value_t = 1.0)]
    duration: f64,
    /// Output sample rate, Hz (a positive integer for .wav; default 20000, cwru_rig 12000)
    #[arg(long)]
    fs: Option<f64>,
    /// Oversampling factor: simulate at N x fs, then anti-alias decimate to fs (default:
    /// automatic, the smallest N with N x fs >= 160 kHz; 1 = point sampling, aliases)
    #[arg(long = "oversample")]
    oversample: Option<usize>,
    /// Integration method
    #[arg(long, value_enum, default_value_t = Method::Dp54)]
    method: Method,
    /// Relative tolerance of the adaptive methods
    #[arg(long, default_value_t = 1e-6)]
    rtol: f64,
    /// Absolute tolerance of the adaptive methods (state in m, m/s, rad)
    #[arg(long, default_value_t = 1e-12)]
    atol: f64,
    /// Fixed step of rk4, s
    #[arg(long, default_value_t = 1e-6)]
    step: f64,
    /// Write .wav samples in m/s² without normalisation
    #[arg(long)]
    wav_raw: bool,
    /// Quasi-static (massless) balls instead of inertial ones (`docs/model.md` §15)
    #[arg(long)]
    quasi_static: bool,
}

impl Method {
    /// Name for the progress line.
    fn name(self) -> &'static str {
        match self {
            Method::Dp54 => "dormand_prince54",
            Method::Ck54 => "cash_karp54",
            Method::Bs32 => "bogacki_shampine32",
            Method::Rk4 => "rk4",
        }
    }

    /// Simulates `s` with this method and its settings from the flags.
    fn simulate(self, s: Scenario, a: &Args) -> Result<Signal, Error> {
        Ok(match self {
            Method::Dp54 => s
                .with_integrator(
                    DormandPrince54::new()
                        .with_rtol(a.rtol)?
                        .with_atol(a.atol)?,
                )
                .simulate(),
            Method::Ck54 => s
                .with_integrator(CashKarp54::new().with_rtol(a.rtol)?.with_atol(a.atol)?)
                .simulate(),
            Method::Bs32 => s
                .with_integrator(
                    BogackiShampine32::new()
                        .with_rtol(a.rtol)?
                        .with_atol(a.atol)?,
                )
                .simulate(),
            Method::Rk4 => s.with_integrator(Rk4::new(a.step)?).simulate(),
        }?)
    }
}

/// The defects' profile: `--shape` with its sizes, else the rig's EDM pit of
/// `--cwru-size` or the paper's spall (the size flags' defaults).
fn profile(a: &Args, rig: bool) -> Result<Profile, Error> {
    Ok(match a.shape {
        None if rig => edm_pit(a.cwru_size)?.into(),
        shape => Profile::new(
            shape.unwrap_or_default(),
            a.defect_length,
            a.defect_depth,
            a.edge_radius,
        )?,
    })
}

/// The race of each `--defect-deg`: all outer without `--fault`, else paired one to one.
fn races(a: &Args) -> Result<Vec<Race>, Error> {
    if a.fault.is_empty() {
        return Ok(vec![Race::Outer; a.defect_deg.len()]);
    }
    if a.fault.len() != a.defect_deg.len() {
        return Err(Error::Combination {
            name: "--fault",
            value: format!("{} given", a.fault.len()),
            other: "--defect-deg",
            other_value: format!("{} given", a.defect_deg.len()),
            expected: "each --fault pairs with one --defect-deg",
        });
    }
    Ok(a.fault.clone())
}

/// The files `--out` writes, by extension.
const OUT_EXTENSIONS: &[&str] = &["*.npy", "*.csv", "*.npz", "*.wav"];

/// The error of an `--out` whose extension is none of [`OUT_EXTENSIONS`].
fn unknown_extension(out: &std::path::Path) -> Error {
    Error::UnknownName {
        name: "--out",
        value: out.display().to_string(),
        expected: OUT_EXTENSIONS,
    }
}

fn run(a: Args) -> Result<(), Error> {
    let ext = a
        .out
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or_default()
        .to_ascii_lowercase();
    if !OUT_EXTENSIONS.contains(&format!("*.{ext}").as_str()) {
        return Err(unknown_extension(&a.out));
    }
    let races = races(&a)?;
    let end = RigEnd::from_preset(&a.preset);
    let rig = end.is_some();
    let default_fs = if rig { RIG_SAMPLE_RATE_HZ } else { 20_000.0 };
    let fs = a.fs.unwrap_or(default_fs);
    let rolling = if a.quasi_static {
        RollingElements::QuasiStatic
    } else {
        RollingElements::Inertial
    };
    let base = if let Some(end) = end {
        CwruRig::for_end(end)
            .with_rolling_elements(rolling)?
            .scenario()?
    } else {
        Scenario::new(Bearing::from_name(&a.preset)?)?.with_rolling_elements(rolling)?
    };
    let mut s = base.with_duration_s(a.duration)?.with_sample_rate_hz(fs)?;
    let chain = ChannelOptions::new()
        .with_noise_snr_db(a.noise_snr_db)
        .with_noise_density(a.noise_density)
        .with_no_noise(a.no_noise)
        .with_background(a.background.clone())
        .chain(&a.preset, a.seed, fs)?;
    if let Some(q) = a.oversample {
        s = s.with_oversampling(q)?;
    }
    if let Some(r) = a.rpm {
        s = s.with_shaft_rpm(r)?;
    }
    let rpm_start = s.shaft_rpm();
    if let Some(end) = a.rpm_end {
        s = s.with_rpm_ramp(rpm_start, end, a.duration)?;
    }
    let slip = preset_slip_percent(&a.preset, a.slip);
    s = s.with_slip_percent(slip)?.with_seed(a.seed)?;
    if let Some(w) = a.ball_axis_wander_deg {
        s = s.with_ball_axis_wander_deg(w)?;
    }
    if let Some(r) = a.roughness_um {
        s = s.with_roughness_um(r)?;
    }
    if let Some(c) = a.diametral_clearance_um {
        s = s.with_diametral_clearance_um(c)?;
    }
    let forces = [
        a.unbalance_g_mm,
        a.misalignment_n,
        a.misalignment_4x_n,
        a.mains_pull_n,
    ];
    if forces.iter().any(Option::is_some) {
        let [u, m2, m4, p] = forces.map(|f| f.unwrap_or(0.0));
        let rotor = bearing_vibration::scenario::RotorForces {
            unbalance_g_mm: u,
            misalignment_n: m2,
            misalignment_4x_n: m4,
            mains_pull_n: p,
            mains_hz: a.mains_hz,
        };
        s = s.with_rotor(rotor.rotor()?)?;
    }
    if let Some(w) = a.load {
        s = s.with_load_n(w)?;
    }
    s = with_resonance_axes(
        s,
        &a.preset,
        a.resonance_frequency_ratio,
        a.resonance_axis_deg,
    )?;
    s = with_sensor_direction(s, &a.preset, a.sensor_direction_deg)?;
    let profile = profile(&a, rig)?;
    let rig_pits = CwruRig::for_end(end.unwrap_or_default())
        .with_load_n(s.load_n())?
        .with_contact_patch(a.contact_patch);
    for (&race, &d) in races.iter().zip(&a.defect_deg) {
        let fault = Fault::new(race, d, profile)?;
        s = if rig && a.shape.is_none() {
            // the rig's pit, seen through the contact with --contact-patch
            s.with_shared_defect(race, d, rig_pits.seen_profile(&fault)?)?
        } else {
            s.with_fault(&fault)?
        };
    }
    let labels: Vec<String> = races
        .iter()
        .zip(&a.defect_deg)
        .map(|(r, d)| format!("{} {d}°", r.label()))
        .collect();
    let speed = match a.rpm_end {
        Some(end) => format!("a ramp from {rpm_start} to {end} rpm"),
        None => format!("{} rpm", s.shaft_rpm()),
    };
    eprintln!(
        "simulating {} at {speed}, slip {} % (seed {}), load {} N, defects {labels:?}, {} s at \
         {} Hz (oversampling {}, 1 = point-sampled) with {}",
        s.bearing().name(),
        slip,
        a.seed,
        s.load_n(),
        a.duration,
        fs,
        s.oversampling_factor(),
        a.method.name()
    );
    let meta = serde_json::json!({
        "command": std::env::args().collect::<Vec<_>>(),
        "method": a.method.name(),
        "rtol": a.rtol,
        "atol": a.atol,
        "step_s": a.step,
        "shape": match (a.shape, rig) {
            (None, true) => format!("EdmPit({} in)", a.cwru_size),
            (shape, _) => format!("{:?}", shape.unwrap_or(Shape::EdgeRadius)),
        },
        "defect_length_m": a.defect_length,
        "defect_depth_m": a.defect_depth,
        "edge_radius_m": a.edge_radius,
        "rpm": rpm_start,
        "rpm_end": a.rpm_end,
        "scenario": s.metadata(),
    });
    let mut meta = meta;
    if let (Some(c), serde_json::Value::Object(m)) = (&chain, &mut meta) {
        m.insert("measurement".into(), c.metadata());
    }
    let t0 = std::time::Instant::now();
    let sig = a.method.simulate(s, &a)?;
    eprintln!(
        "{} samples in {:.2} s ({} steps accepted, {} rejected)",
        sig.t.len(),
        t0.elapsed().as_secs_f64(),
        sig.stats.accepted,
        sig.stats.rejected
    );
    if let Some(dir) = a.out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)?;
    }
    let sensor_g: Option<Vec<f64>> = match (&chain, &sig.sensor) {
        (Some(c), Some(sensor)) => {
            let (m, g) = measure_g(c, sensor, fs)?;
            eprintln!(
                "sensor: rms {:.4} g simulated, noise sigma {:.4} g",
                m.signal_rms / STANDARD_GRAVITY_M_S2,
                m.noise_sigma / STANDARD_GRAVITY_M_S2
            );
            Some(g)
        }
        _ => None,
    };
    let mut columns: Vec<&[f64]> = vec![&sig.t, &sig.ax, &sig.ay];
    let mut names = vec!["time_s", "accel_x", "accel_y"];
    if let Some(g) = &sensor_g {
        columns.push(g);
        names.push("sensor_g");
    }

    match ext.as_str() {
        "npy" => io::write_npy_columns(&a.out, &columns)?,
        "csv" => io::write_csv(
            &a.out,
            &names
                .iter()
                .copied()
                .zip(columns.iter().copied())
                .collect::<Vec<_>>(),
        )?,
        "npz" => {
            let meta = serde_json::to_string(&meta)?;
            let mut arrays = vec![
                ("t", NpzArray::F64(&sig.t)),
                ("ax", NpzArray::F64(&sig.ax)),
                ("ay", NpzArray::F64(&sig.ay)),
                ("shaft_angle", NpzArray::F64(&sig.shaft_angle)),
                (io::NPZ_META_KEY, NpzArray::Text(&meta)),
            ];
            if let (Some(g), Some(end)) = (&sensor_g, end) {
                arrays.push((end.channel(), NpzArray::F64Column(g)));
            }
            io::write_npz(&a.out, &arrays)?
        }
        "wav" => {
            let norm = if a.wav_raw {
                WavNormalization::None
            } else {
                WavNormalization::Peak
            };
            let factor = io::write_wav(&a.out, &[&sig.ax, &sig.ay], fs, norm)?;
            eprintln!("wav channels: x, y; multiply samples by {factor:.6e} for m/s²");
        }
        _ => return Err(unknown_extension(&a.out)),
    }
    println!("{}", a.out.display());
    Ok(())
}

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
