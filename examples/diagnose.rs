//! Diagnose a measured vibration record: fault frequencies, the demodulation band
//! (kurtogram unless `--band` is given), the evidence per fault family and the graded
//! verdict. Several records (files, or folders of them) are diagnosed one after the other;
//! `--plot DIR` draws each one's figures and `--report FILE.html` writes one report of all.
//!
//! ```text
//! cargo run --release --example diagnose -- ../shared/data/cwru/1797_OR_at6_7_DE12.npz --fs 12000 --rpm 1797
//! cargo run --release --example diagnose -- rec.csv --key accel --fs 20000 --rpm 1500 --ball-diameter 7.94e-3 --pitch-diameter 39.04e-3 --balls 9 --json
//! cargo run --release --example diagnose -- rec.csv --key accel --fs 16000 --rpm 1200 --bearing NJ204   # a catalogue designation
//! cargo run --release --example diagnose -- 97.mat --key DE --fs 12000          # CWRU original: rpm from X097RPM
//! cargo run --release --example diagnose -- baseline_1.mat --key bearing.gs     # MFPT: fs and rpm from the file
//! cargo run --release --example diagnose -- ../shared/data/cwru/1797_OR_at6_7_DE12.npz --plot docs/figures
//! cargo run --release --example diagnose -- ../shared/data/cwru --report target/cwru_report.html
//! cargo run --release --example diagnose -- ../shared/data/cwru ../shared/data/cwru-extra --table target/cwru.csv --table-json target/cwru.json
//! ```
//!
//! `--table FILE.csv` and `--table-json FILE.json` write one table of every record
//! (verdict, grade, band, estimated speed, ...; `bearing_vibration::batch`) and, where
//! the labels can be read from CWRU-style names, the confusion table. A CWRU fan-end name
//! (`*_FE`) selects the `FE` channel and the 6203 unless `--key`/`--bearing` say
//! otherwise. The shaft speed is refined from the shaft harmonics (`speed` in the JSON,
//! `shaft speed estimated` in the text). A `.npz` holding a `shaft_angle` array (as
//! `simulate` writes) is order-tracked: it is diagnosed over shaft orders
//! (`diagnose_in_orders`, `"domain": {"orders": …}` in the JSON), so that a run-up is
//! diagnosed as a constant-speed record is, and its figures show the envelope order
//! spectrum.
//!
//! Where `--fs` or `--rpm` is not given and the file states the value (a `.wav` header,
//! a `.mat` file's `sr`/`rate`/`X097RPM`, the `meta` of a `.npz` that `simulate`
//! wrote), the file's value is used, else the value a
//! CWRU-style file name states (`1797_OR_at6_7_DE12.npz`: 1797 rpm, 12 kHz), and the
//! output says so (`sample_rate_source`, `rpm_source` in the JSON). Such a name also
//! gives the record's label, from which `--report` builds a confusion table.

use std::fmt::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use bearing_vibration::batch::{BatchRow, BatchTable};
use bearing_vibration::bearing_kinematics::{catalogue, Geometry};
use bearing_vibration::diagnostics::diagnosis::{
    BandSelection, DiagnosisConfig, Domain, Prewhitening,
};
use bearing_vibration::diagnostics::order::ShaftAngle;
use bearing_vibration::io;
use bearing_vibration::report::{self, DiagnosedRecord, FigureOptions, Recording, Report};
use bearing_vibration::study::{self, CwruRecord};
use bearing_vibration::sweep::par_map;
use bearing_vibration::Error;
use clap::Parser;

#[path = "common/cli.rs"]
mod cli;

/// Diagnose a bearing vibration record (.npz, .npy, .wav, .csv or .mat).
#[derive(Parser, Debug)]
#[command(version)]
struct Args {
    /// The records: .npz (array chosen by --key), .npy (1-D, or column --key of a 2-D
    /// array), .wav (channel --key as a number, default 0), .csv (column --key by name or
    /// index) or .mat (MATLAB level 5, variable or struct field --key) files, or folders
    /// (their files of these types, sorted by name)
    #[arg(required = true, value_name = "FILE")]
    files: Vec<PathBuf>,
    /// Array name in a .npz (e.g. DE, FE, BA), column index in a .npy, column name/index in
    /// a .csv, channel index in a .wav; in a .mat a variable, a struct field such as
    /// bearing.gs, or a unique suffix such as DE for X097_DE_time; default DE for .npz, the
    /// whole array or column 0 otherwise, the only signal (else DE) for .mat
    #[arg(long)]
    key: Option<String>,
    /// Sample rate in Hz (default: the rate the file states, e.g. a .wav header or MFPT's
    /// bearing.sr)
    #[arg(long)]
    fs: Option<f64>,
    /// Shaft speed in rpm (default: the speed the file states, e.g. CWRU's X097RPM or
    /// MFPT's bearing.rate)
    #[arg(long)]
    rpm: Option<f64>,
    /// Bearing by designation, from the catalogue (default: 6203-2RS JEM for a CWRU-style
    /// fan-end name such as 1797_OR_at12_7_FE.npz, else 6205-2RS JEM; not with the
    /// geometry flags)
    #[arg(long, value_parser = parse_bearing, long_help = bearing_help(),
          conflicts_with_all = ["balls", "ball_diameter", "pitch_diameter"])]
    bearing: Option<String>,
    /// Custom geometry: number of balls
    #[arg(long, requires_all = ["ball_diameter", "pitch_diameter"])]
    balls: Option<usize>,
    /// Custom geometry: ball diameter (any length unit, same as --pitch-diameter: only
    /// their ratio enters the fault frequencies)
    #[arg(long, requires_all = ["balls", "pitch_diameter"])]
    ball_diameter: Option<f64>,
    /// Custom geometry: pitch diameter (same unit as --ball-diameter)
    #[arg(long, requires_all = ["balls", "ball_diameter"])]
    pitch_diameter: Option<f64>,
    /// Custom geometry: contact angle in degrees
    #[arg(long, default_value_t = 0.0)]
    contact_angle: f64,
    /// Fixed demodulation band LO:HI in Hz instead of the kurtogram, e.g. 2000:5000
    #[arg(long, value_parser = parse_band)]
    band: Option<(f64, f64)>,
    /// Mains frequency in Hz (e.g. 50 or 60), an override: by default the diagnosis finds
    /// a 50 or 60 Hz series in the raw spectrum by itself; lines at the mains' multiples in
    /// the envelope spectrum are discounted as electrical interference, not taken as fault
    /// evidence
    #[arg(long)]
    mains_hz: Option<f64>,
    /// Family-wise false-alarm rate on stationary Gaussian noise: each fault family is
    /// called with probability at most ALPHA on a healthy, non-impulsive record; the line
    /// thresholds follow from it (docs/diagnostics.md)
    #[arg(long, default_value_t = bearing_vibration::diagnostics::diagnosis::DEFAULT_ALPHA)]
    alpha: f64,
    /// Pre-whitening before the band selection: none (default), cepstrum (Borghesani et
    /// al. 2013) or drs (discrete/random separation, Antoni & Randall 2004)
    #[arg(long, value_parser = parse_prewhitening, default_value = "none")]
    prewhitening: Prewhitening,
    /// Write the (squared) envelope spectrum as CSV (frequency_hz,amplitude); one record only
    #[arg(long)]
    spectrum_out: Option<PathBuf>,
    /// Print the result as JSON (keys verdict, grade, band, fault_frequencies, evidence, ...);
    /// an array of such objects for several records
    #[arg(long)]
    json: bool,
    /// Write each record's figures into DIR as <stem>_envelope_spectrum.svg,
    /// <stem>_envelope_spectrum_db.svg, <stem>_kurtogram.svg and <stem>_time_signal.svg
    #[arg(long, value_name = "DIR")]
    plot: Option<PathBuf>,
    /// Write one self-contained HTML report of every record (table, confusion table for
    /// CWRU-style names, each record's figures)
    #[arg(long, value_name = "FILE.html")]
    report: Option<PathBuf>,
    /// Write one CSV table of every record (file, expected, channel, bearing, verdict, grade,
    /// correct, band, band source, rpm given/estimated/used, summary); with labels read from
    /// CWRU-style names also the confusion table to <stem>_confusion.csv
    #[arg(long, value_name = "FILE.csv")]
    table: Option<PathBuf>,
    /// Write the same table as JSON (rows, confusion table, number correct)
    #[arg(long, value_name = "FILE.json")]
    table_json: Option<PathBuf>,
    /// Unit of the samples, shown on the figures' axes (CWRU's and MFPT's records are in g)
    #[arg(long, default_value = "g")]
    unit: String,
}

fn parse_band(s: &str) -> Result<(f64, f64), String> {
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| format!("band `{s}` must be LO:HI in Hz, e.g. 2000:5000"))?;
    let lo: f64 = a
        .trim()
        .parse()
        .map_err(|_| format!("band low edge `{a}` is not a number"))?;
    let hi: f64 = b
        .trim()
        .parse()
        .map_err(|_| format!("band high edge `{b}` is not a number"))?;
    if !(lo > 0.0 && hi > lo && hi.is_finite()) {
        return Err(format!("band {lo}:{hi} must satisfy 0 < LO < HI"));
    }
    Ok((lo, hi))
}

/// `--bearing`: a catalogue designation or alias, as the entry's designation.
fn parse_bearing(s: &str) -> Result<String, String> {
    catalogue::entry(s)
        .map(|e| e.designation.to_owned())
        .map_err(|e| e.to_string())
}

/// `--bearing --help`: the designations the catalogue knows, with their sources.
fn bearing_help() -> String {
    let mut help = String::from(
        "Bearing by designation, from the catalogue (bearing_kinematics::catalogue); \
         default: 6203-2RS JEM for a CWRU-style fan-end name such as \
         1797_OR_at12_7_FE.npz, else 6205-2RS JEM; not with the geometry flags, which \
         give any other bearing. Case, spaces and _/- do not matter; aliases such as \
         cwru-6205 and cwru-6203 are accepted. Known:",
    );
    for e in &catalogue::ENTRIES {
        let kind = match e.rolling_element {
            catalogue::RollingElement::Ball => "balls",
            catalogue::RollingElement::CylindricalRoller => "cylindrical rollers",
        };
        let _ = write!(
            help,
            "\n  {} ({}): {} {kind}, d = {:.3} mm, D = {:.2} mm; {}",
            e.designation,
            e.aliases.join(", "),
            e.n_balls,
            e.ball_diameter_m * 1e3,
            e.pitch_diameter_m * 1e3,
            e.source
        );
    }
    help
}

fn parse_prewhitening(s: &str) -> Result<Prewhitening, String> {
    Prewhitening::from_name(s).ok_or_else(|| format!("`{s}`: expected none, cepstrum or drs"))
}

/// A value of the run and where it came from: its flag, or the file.
struct Setting {
    value: f64,
    /// `"--fs"`, or `"file: bearing.sr"`.
    source: String,
    from_file: bool,
}

impl Setting {
    /// The flag `name` (`--fs`) if given, else the file's value, else the file name's,
    /// else an error asking for the flag.
    fn resolve(
        flag: Option<f64>,
        file: Option<&io::FileValue>,
        from_name: Option<f64>,
        name: &'static str,
        path: &std::path::Path,
    ) -> Result<Self, Error> {
        match (flag, file, from_name) {
            (Some(value), _, _) => Ok(Self {
                value,
                source: name.to_owned(),
                from_file: false,
            }),
            (None, Some(v), _) => Ok(Self {
                value: v.value(),
                source: format!("file: {}", v.source()),
                from_file: true,
            }),
            (None, None, Some(value)) => Ok(Self {
                value,
                source: "file name".into(),
                from_file: true,
            }),
            (None, None, None) => Err(Error::Combination {
                name,
                value: "none".into(),
                other: "FILE",
                other_value: path.display().to_string(),
                expected: "neither the file nor its name states it: give the flag",
            }),
        }
    }
}

/// The bearing of a record: the geometry flags, else `--bearing`, else the bearing a
/// CWRU-style name states (fan end: 6203), else the 6205; with its name for the table.
fn bearing_of(args: &Args, named: Option<&CwruRecord>) -> Result<(Geometry, String), Error> {
    if let (Some(z), Some(d), Some(dm)) = (args.balls, args.ball_diameter, args.pitch_diameter) {
        let g = Geometry::new(z, d, dm)?.with_contact_angle_deg(args.contact_angle)?;
        return Ok((g, format!("{z} balls, d = {d}, D = {dm}")));
    }
    let name = match (&args.bearing, named) {
        (Some(name), _) => name.as_str(),
        (None, Some(n)) => n.bearing.as_str(),
        (None, None) => study::DRIVE_END,
    };
    Ok((catalogue::lookup(name)?, name.to_owned()))
}

fn run(args: Args) -> Result<(), Error> {
    let mut config = DiagnosisConfig::default();
    if let Some((lo, hi)) = args.band {
        config = config.with_band(BandSelection::fixed(lo, hi)?)?;
    }
    if args.mains_hz.is_some() {
        config = config.with_mains_hz(args.mains_hz)?;
    }
    config = config
        .with_prewhitening(args.prewhitening)?
        .with_alpha(args.alpha)?;
    let files = report::record_files(&args.files)?;
    if let (Some(out), 2..) = (&args.spectrum_out, files.len()) {
        return Err(Error::Combination {
            name: "--spectrum-out",
            value: out.display().to_string(),
            other: "FILE",
            other_value: format!("{} records", files.len()),
            expected: "the spectrum is of one record: give one file",
        });
    }
    // Diagnosed in parallel, printed in the order given.
    let results = par_map(&files, |file| {
        let (r, row, out) = diagnose_file(&args, file, &config)?;
        if let Some(dir) = &args.plot {
            let stem = file
                .file_stem()
                .and_then(|s| s.to_str())
                .unwrap_or("record");
            for p in r.figures(&FigureOptions::default())?.write(dir, stem)? {
                eprintln!("figure written to {}", p.display());
            }
        }
        Ok::<_, Error>((args.report.is_some().then_some(r), row, out))
    });
    let mut json = Vec::new();
    let mut diagnosed = Vec::new();
    let mut table = BatchTable::default();
    for result in results {
        let (r, row, out) = result?;
        match out {
            Output::Text(t) => print!("{t}"),
            Output::Json(v) => json.push(v),
        }
        diagnosed.extend(r);
        table.rows.push(row);
    }
    if let Some(path) = &args.table {
        for p in table.write_csv(path)? {
            eprintln!("table written to {}", p.display());
        }
    }
    if let Some(path) = &args.table_json {
        table.write_json(path)?;
        eprintln!("table written to {}", path.display());
    }
    if args.json {
        let out = match <[serde_json::Value; 1]>::try_from(json) {
            Ok([one]) => one,
            Err(many) => serde_json::Value::Array(many),
        };
        println!("{}", serde_json::to_string_pretty(&out)?);
    }
    if let Some(path) = &args.report {
        let names: Vec<String> = args.files.iter().map(|p| p.display().to_string()).collect();
        Report::new(format!("Bearing diagnosis: {}", names.join(", ")))
            .with_records(diagnosed)
            .write(path)?;
        eprintln!("report written to {}", path.display());
    }
    Ok(())
}

/// What is printed for one record.
enum Output {
    /// The text report.
    Text(String),
    /// The JSON object (`--json`).
    Json(serde_json::Value),
}

/// Reads and diagnoses one record; returns it with its table row and its text or JSON
/// output.
fn diagnose_file(
    args: &Args,
    file: &std::path::Path,
    config: &DiagnosisConfig,
) -> Result<(DiagnosedRecord, BatchRow, Output), Error> {
    let named = CwruRecord::parse(file).ok();
    let (geometry, bearing) = bearing_of(args, named.as_ref())?;
    // A CWRU fan-end name analyses its FE channel unless --key says otherwise.
    let key = args
        .key
        .as_deref()
        .or_else(|| named.as_ref().map(|n| n.channel.as_str()));
    let record = io::read_signal(file, key)?;
    let fs = Setting::resolve(
        args.fs,
        record.sample_rate_hz(),
        named.as_ref().map(|n| n.sample_rate_hz),
        "--fs",
        file,
    )?;
    let rpm = Setting::resolve(
        args.rpm,
        record.rpm(),
        named.as_ref().map(|n| n.rpm),
        "--rpm",
        file,
    )?;
    let key = record.key().to_owned();
    let stem = file
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or_default();
    let mut recording =
        Recording::new(stem, record.into_samples(), fs.value, rpm.value)?.with_unit(&args.unit)?;
    if let Some(n) = &named {
        recording = recording.with_label(n.expected);
    }
    if let Some(angle) = shaft_angle(file, fs.value)? {
        recording = recording.with_shaft_angle(angle)?;
    }
    let r = DiagnosedRecord::new(recording, &geometry, config)?;
    let row = BatchRow::new(&r, &file.display().to_string(), &key, &bearing);
    let d = r.diagnosis();
    if let Some(p) = &args.spectrum_out {
        let f = d.spectrum.frequencies();
        io::write_csv(
            p,
            &[("frequency_hz", &f), ("amplitude", &d.spectrum.values)],
        )?;
        eprintln!("envelope spectrum written to {}", p.display());
    }
    if args.json {
        let mut v = serde_json::to_value(d)?;
        v["file"] = file.display().to_string().into();
        v["key"] = key.into();
        v["sample_rate_hz"] = fs.value.into();
        v["sample_rate_source"] = fs.source.into();
        v["rpm"] = rpm.value.into();
        v["rpm_source"] = rpm.source.into();
        return Ok((r, row, Output::Json(v)));
    }
    let f = &d.fault_frequencies;
    let mut t = String::new();
    let _ = writeln!(
        t,
        "file: {} ({key}: {} samples at {} Hz, {} rpm)",
        file.display(),
        r.recording().samples().len(),
        fs.value,
        rpm.value
    );
    for (what, s, flag) in [("sample rate", &fs, "--fs"), ("shaft speed", &rpm, "--rpm")] {
        if s.from_file {
            let _ = writeln!(t, "{what} from the {} ({flag} not given)", s.source);
        }
    }
    let unit = d.domain.unit();
    let _ = match &d.speed.estimate {
        _ if d.domain != Domain::Time => writeln!(
            t,
            "order-tracked by the record's shaft_angle: mean shaft speed {:.2} rpm; every line below in orders",
            d.speed.rpm()
        ),
        Some(e) => writeln!(
            t,
            "shaft speed estimated {:.2} rpm from {} shaft harmonics (given {})",
            e.shaft_rpm(),
            e.comb.harmonics_used,
            rpm.value
        ),
        None => writeln!(t, "shaft speed as given, {} rpm (no estimate)", rpm.value),
    };
    let _ = writeln!(
        t,
        "fault frequencies ({unit}): shaft {:.2}, FTF {:.2}, BPFO {:.2}, BPFI {:.2}, BSF {:.2}",
        f.shaft, f.ftf, f.bpfo, f.bpfi, f.bsf
    );
    let _ = writeln!(
        t,
        "band: {:.0}-{:.0} Hz ({:?}); kurtosis raw {:.2}, band-passed {:.2}",
        d.band.low_hz, d.band.high_hz, d.band.source, d.indicators.kurtosis, d.filtered_kurtosis
    );
    if let Some(w) = &d.working_rate {
        let _ = writeln!(
            t,
            "working rate: {} Hz (the record's {} Hz decimated by {}); signal up to {:.0} Hz{}, kurtogram to level {}",
            w.working_hz,
            w.record_hz,
            w.decimation,
            w.occupied_hz,
            if w.full_band { " (full band)" } else { ", bands above not searched" },
            w.kurtogram_levels
        );
    }
    for e in &d.evidence {
        let _ = write!(
            t,
            "{:<6} nominal {:>7.2} {unit}, estimated {:>7.2} {unit}, harmonics detected {}, sidebands {}, score {:>5.1} dB, grade {}:",
            format!("{:?}", e.kind).to_lowercase(),
            e.nominal_hz,
            e.estimated_hz,
            e.detected_harmonics,
            e.detected_sidebands,
            e.score_db,
            e.grade.name()
        );
        for h in &e.harmonics {
            let _ = write!(
                t,
                " {}x {:.1} dB{}",
                h.order,
                h.line.level_db,
                if h.line.detected { "*" } else { "" }
            );
        }
        t.push('\n');
    }
    let _ = writeln!(t, "verdict: {} ({})", d.verdict.name(), d.grade.name());
    let _ = writeln!(t, "{}", d.summary);
    Ok((r, row, Output::Text(t)))
}

/// The shaft angle of a `.npz` record that holds one (the `shaft_angle` array the
/// `simulate` example writes, rad per sample), for order tracking.
fn shaft_angle(file: &std::path::Path, fs: f64) -> Result<Option<ShaftAngle>, Error> {
    let is_npz = file
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("npz"));
    if !is_npz {
        return Ok(None);
    }
    match io::read_npz(file, SHAFT_ANGLE_KEY) {
        Ok(a) => Ok(Some(ShaftAngle::from_angle_rad(&a, fs)?)),
        Err(_) => Ok(None),
    }
}

/// The array of a `.npz` that holds the shaft angle.
const SHAFT_ANGLE_KEY: &str = "shaft_angle";

fn main() -> ExitCode {
    cli::exit_code(run(Args::parse()))
}
