//! The figures and the HTML report of `bearing_vibration::report`, read back.
//!
//! Positions are read from the SVG as a viewer draws it: the pixel position of a marker
//! (`x1` of its `<line>`, `cx` of a `<circle>`) is converted to Hz (or to an amplitude)
//! with the axis scale fitted to the drawn tick labels (their pixel positions and their
//! numbers), so a marker drawn at the wrong place, an axis with wrong ticks or a label
//! on the wrong line fails. The resolution is one pixel. The report is rendered by
//! headless Chromium and checked from the page it dumps and the screenshot it takes.
//!
//! References: the diagnosis (`diagnostics::diagnosis`) for the frequencies and
//! amplitudes the figures must show; the CWRU file labels for the report's table.

mod common;
use common::cwru_dir;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use bearing_vibration::diagnostics::diagnosis::{DiagnosisConfig, Verdict};
use bearing_vibration::diagnostics::frequencies::FaultKind;
use bearing_vibration::report::Error;
use bearing_vibration::report::{
    record_files, DiagnosedRecord, FigureOptions, Recording, Report, STANDARD_GRAVITY_M_S2,
};
use bearing_vibration::study;

// ---------------------------------------------------------------------------------
// Reading an SVG back
// ---------------------------------------------------------------------------------

/// The value of attribute `name` in a start tag.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    Some(&tag[start..start + tag[start..].find('"')?])
}

fn num(tag: &str, name: &str) -> f64 {
    attr(tag, name)
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no numeric {name} in {tag}"))
}

/// Each `<tag …>…</tag>` (or `<tag …/>`) of `svg`: its start tag and its content.
fn elements<'a>(svg: &'a str, tag: &str) -> Vec<(&'a str, &'a str)> {
    let open = format!("<{tag} ");
    let close = format!("</{tag}>");
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find(&open) {
        rest = &rest[i..];
        let end = rest.find('>').unwrap();
        let start_tag = &rest[..=end];
        let content = if start_tag.ends_with("/>") {
            ""
        } else {
            let c = rest[end + 1..].find(&close).unwrap();
            &rest[end + 1..end + 1 + c]
        };
        out.push((start_tag, content));
        rest = &rest[end + 1..];
    }
    out
}

/// A linear axis scale `pixel = offset + slope × value`, fitted to the drawn ticks.
#[derive(Debug, Clone, Copy)]
struct Scale {
    offset: f64,
    slope: f64,
}

impl Scale {
    /// Least-squares fit to (value, pixel) pairs; at least three ticks.
    fn fit(ticks: &[(f64, f64)]) -> Self {
        assert!(ticks.len() >= 3, "too few ticks: {ticks:?}");
        let n = ticks.len() as f64;
        let mv = ticks.iter().map(|t| t.0).sum::<f64>() / n;
        let mp = ticks.iter().map(|t| t.1).sum::<f64>() / n;
        let sxy: f64 = ticks.iter().map(|t| (t.0 - mv) * (t.1 - mp)).sum();
        let sxx: f64 = ticks.iter().map(|t| (t.0 - mv).powi(2)).sum();
        let slope = sxy / sxx;
        let s = Self {
            offset: mp - slope * mv,
            slope,
        };
        for t in ticks {
            assert!(
                (s.pixel(t.0) - t.1).abs() <= 1.0,
                "tick {t:?} off the fitted axis {s:?}: not a linear axis"
            );
        }
        s
    }
    fn pixel(&self, v: f64) -> f64 {
        self.offset + self.slope * v
    }
    fn value(&self, px: f64) -> f64 {
        (px - self.offset) / self.slope
    }
    /// One pixel in axis units.
    fn per_pixel(&self) -> f64 {
        1.0 / self.slope.abs()
    }
}

/// The tick labels of the axes: plotters writes each as a `<text>` whose content is the
/// number, centred under its tick (x axes, `text-anchor="middle"`, one row per axis) or
/// right-aligned beside it (y axes, `text-anchor="end"`, one column per axis).
/// Returns the scales of the axes found, grouped by their row or column, in drawing order.
fn axes(svg: &str, anchor: &str) -> Vec<Scale> {
    let mut groups: Vec<(f64, Vec<(f64, f64)>)> = Vec::new();
    for (tag, content) in elements(svg, "text") {
        let Ok(v) = content.trim().parse::<f64>() else {
            continue;
        };
        if attr(tag, "text-anchor") != Some(anchor) || attr(tag, "class").is_some() {
            continue;
        }
        let (along, across) = if anchor == "middle" {
            (num(tag, "x"), num(tag, "y"))
        } else {
            (num(tag, "y"), num(tag, "x"))
        };
        match groups.iter_mut().find(|g| g.0 == across) {
            Some(g) => g.1.push((v, along)),
            None => groups.push((across, vec![(v, along)])),
        }
    }
    groups
        .into_iter()
        .filter(|g| g.1.len() >= 3)
        .map(|g| Scale::fit(&g.1))
        .collect()
}

fn only_axis(svg: &str, anchor: &str) -> Scale {
    let a = axes(svg, anchor);
    assert_eq!(a.len(), 1, "expected one {anchor} axis, found {a:?}");
    a[0]
}

/// The nominal marker line labelled `label`.
fn marker<'a>(svg: &'a str, label: &str) -> &'a str {
    let m: Vec<&str> = elements(svg, "line")
        .into_iter()
        .map(|(t, _)| t)
        .filter(|t| {
            attr(t, "class").is_some_and(|c| c.starts_with("marker nominal"))
                && attr(t, "data-label") == Some(label)
        })
        .collect();
    assert_eq!(m.len(), 1, "one {label} marker expected: {m:?}");
    m[0]
}

/// The texts of the SVG, trimmed.
fn texts(svg: &str) -> Vec<String> {
    elements(svg, "text")
        .into_iter()
        .map(|(_, c)| c.trim().to_owned())
        .collect()
}

// ---------------------------------------------------------------------------------
// Records
// ---------------------------------------------------------------------------------

fn diagnosed(rec: Recording) -> DiagnosedRecord {
    DiagnosedRecord::new(
        rec,
        &study::cwru_drive_end().unwrap(),
        &DiagnosisConfig::default(),
    )
    .unwrap()
}

fn cwru(dir: &Path, name: &str) -> DiagnosedRecord {
    let rec = study::CwruRecord::parse(&dir.join(name)).unwrap();
    diagnosed(Recording::from_cwru(&rec).unwrap())
}

/// Decaying 3 kHz bursts at BPFO of the 6205 at 30 Hz (1800 rpm), sampled at 12 kHz, plus
/// a little deterministic noise (the signal of the `diagnostics::diagnosis` docs).
fn synthetic_outer(name: &str) -> DiagnosedRecord {
    let fs = 12_000.0;
    let bpfo = study::cwru_drive_end()
        .unwrap()
        .fault_frequencies_hz(30.0)
        .unwrap()
        .bpfo;
    let x: Vec<f64> = (0..48_000)
        .map(|i| {
            let t = i as f64 / fs;
            let tau = t % (1.0 / bpfo);
            (-600.0 * tau).exp() * (2.0 * std::f64::consts::PI * 3000.0 * tau).sin()
                + 0.05 * ((i * 7919 % 1000) as f64 / 500.0 - 1.0)
        })
        .collect();
    let r = diagnosed(
        Recording::new(name, x, fs, 1800.0)
            .unwrap()
            .with_label(Verdict::Outer),
    );
    assert_eq!(r.diagnosis().verdict, Verdict::Outer);
    r
}

// ---------------------------------------------------------------------------------
// Figures
// ---------------------------------------------------------------------------------

/// The BPFO marker of `1797_OR_at6_7_DE12`'s envelope spectrum is drawn at the BPFO the
/// diagnosis reports, the comb estimate's triangle at the estimate, and the peak found
/// for 1×BPFO at its frequency and amplitude (linear and dB figures).
#[test]
fn bpfo_marker_is_drawn_at_the_diagnosed_frequency() {
    let Some(dir) = cwru_dir() else { return };
    let r = cwru(&dir, "1797_OR_at6_7_DE12.npz");
    let d = r.diagnosis();
    assert_eq!(d.verdict, Verdict::Outer);
    let outer = d.evidence_for(FaultKind::Outer).unwrap();
    let peak = outer.harmonics[0];
    let figs = r.figures(&FigureOptions::default()).unwrap();
    for (svg, level) in [
        (&figs.envelope_spectrum, peak.line.amplitude),
        (
            &figs.envelope_spectrum_db,
            20.0 * peak.line.amplitude.log10(),
        ),
    ] {
        let x = only_axis(svg, "middle");
        let y = only_axis(svg, "end");
        // 5 × BPFI ≈ 811 Hz on about 780 px: about 1 Hz per pixel.
        assert!(x.per_pixel() < 1.1, "{x:?}");
        let m = marker(svg, "BPFO");
        assert_eq!(num(m, "x1"), num(m, "x2"), "vertical marker");
        let hz = x.value(num(m, "x1"));
        assert!(
            (hz - d.fault_frequencies.bpfo).abs() <= x.per_pixel(),
            "BPFO marker drawn at {hz:.2} Hz, diagnosis {:.2} Hz",
            d.fault_frequencies.bpfo
        );
        // 2×BPFO too, and its label sits on its line.
        let hz2 = x.value(num(marker(svg, "2×BPFO"), "x1"));
        assert!((hz2 - 2.0 * d.fault_frequencies.bpfo).abs() <= x.per_pixel());
        let label = elements(svg, "text")
            .into_iter()
            .find(|(t, c)| attr(t, "class") == Some("marker-label") && c.trim() == "BPFO")
            .expect("BPFO label");
        assert!((num(label.0, "x") - num(m, "x1")).abs() < 0.5);
        // The comb estimate: a triangle whose tip is at f̂.
        let (tri, _) = elements(svg, "polygon")
            .into_iter()
            .find(|(t, c)| {
                attr(t, "class") == Some("marker estimated") && c.contains("BPFO estimated")
            })
            .expect("BPFO estimate");
        let tip: Vec<f64> = attr(tri, "points")
            .unwrap()
            .split(' ')
            .nth(2)
            .unwrap()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect();
        assert!((x.value(tip[0]) - outer.estimated_hz).abs() <= x.per_pixel());
        // The peak found for 1×BPFO, at its frequency and amplitude.
        let (c, _) = elements(svg, "circle")
            .into_iter()
            .find(|(_, c)| c.contains("<title>BPFO: peak at"))
            .expect("1×BPFO peak");
        assert_eq!(attr(c, "class"), Some("line detected"));
        assert!((x.value(num(c, "cx")) - peak.line.frequency_hz).abs() <= x.per_pixel());
        assert!(
            (y.value(num(c, "cy")) - level).abs() <= y.per_pixel(),
            "peak drawn at {}, diagnosis {level}",
            y.value(num(c, "cy"))
        );
    }
}

/// Every figure names its units, uses the standard line names (never `fs` for the
/// shaft), plain tick labels, and the verdict and grade in its title.
#[test]
fn figures_name_units_lines_verdict_and_grade() {
    let r = synthetic_outer("synthetic outer");
    let figs = r.figures(&FigureOptions::default()).unwrap();
    let names: Vec<&str> = figs.named().iter().map(|(n, _)| *n).collect();
    assert_eq!(
        names,
        [
            "envelope_spectrum",
            "envelope_spectrum_db",
            "kurtogram",
            "time_signal"
        ]
    );
    let t = texts(&figs.envelope_spectrum);
    for label in [
        "BPFO",
        "2×BPFO",
        "3×BPFO",
        "BPFI",
        "BSF",
        "FTF",
        "f_r",
        "frequency (Hz)",
        "squared envelope (g²)",
    ] {
        assert!(t.iter().any(|s| s == label), "{label} missing in {t:?}");
    }
    assert!(
        t.iter()
            .any(|s| s == "synthetic outer — verdict outer (clear)"),
        "{t:?}"
    );
    assert!(texts(&figs.envelope_spectrum_db)
        .iter()
        .any(|s| s == "squared envelope (dB re 1 g²)"));
    assert!(texts(&figs.time_signal).iter().any(|s| s == "time (ms)"));
    assert!(texts(&figs.time_signal)
        .iter()
        .any(|s| s == "acceleration (g)"));
    let k = figs.kurtogram.as_deref().unwrap();
    assert!(texts(k).iter().any(|s| s == "spectral kurtosis"));
    for (name, svg) in figs.named() {
        let t = texts(svg);
        assert!(
            !t.iter().any(|s| s == "fs"),
            "{name}: `fs` means the sample rate"
        );
        // Plain ticks (`crate::plot`): decimals, or engineering notation (exponent a
        // multiple of 3) for tiny steps, never `2.00e-1`.
        for s in t.iter().filter(|s| s.parse::<f64>().is_ok()) {
            if let Some((m, e)) = s.split_once('e') {
                let e: i32 = e.parse().unwrap();
                assert!(e % 3 == 0 && e != 0, "{name}: {s}");
                assert!(!(m.contains('.') && m.ends_with('0')), "{name}: {s}");
            } else {
                assert!(!(s.contains('.') && s.ends_with('0')), "{name}: {s}");
            }
        }
        assert!(
            svg.starts_with("<svg") && svg.ends_with("</svg>\n"),
            "{name}"
        );
        assert!(svg.contains("<title>"), "{name}");
    }
}

/// The time signal's dashed lines are one impact period `1/f̂` apart (read back with the
/// time axis of each panel), on both panels.
#[test]
fn time_signal_marks_the_impact_period() {
    let r = synthetic_outer("s");
    let f_hat = r
        .diagnosis()
        .evidence_for(FaultKind::Outer)
        .unwrap()
        .estimated_hz;
    let svg = r.figures(&FigureOptions::default()).unwrap().time_signal;
    let panels = axes(&svg, "middle");
    assert_eq!(panels.len(), 2);
    let lines: Vec<f64> = elements(&svg, "line")
        .into_iter()
        .filter(|(t, _)| attr(t, "class") == Some("marker period"))
        .map(|(t, _)| num(t, "x1"))
        .collect();
    // 100 ms at 107.5 Hz: 10 or 11 impacts per panel.
    assert!((20..=22).contains(&lines.len()), "{}", lines.len());
    let (top, bottom) = lines.split_at(lines.len() / 2);
    assert_eq!(top, bottom, "same instants on both panels");
    let ms: Vec<f64> = top.iter().map(|&px| panels[0].value(px)).collect();
    for w in ms.windows(2) {
        assert!(
            (w[1] - w[0] - 1e3 / f_hat).abs() <= 2.0 * panels[0].per_pixel(),
            "spacing {} ms, period {} ms",
            w[1] - w[0],
            1e3 / f_hat
        );
    }
}

/// The kurtogram's red box spans the band the diagnosis used.
#[test]
fn kurtogram_outlines_the_chosen_band() {
    let r = synthetic_outer("s");
    let d = r.diagnosis();
    let svg = r
        .figures(&FigureOptions::default())
        .unwrap()
        .kurtogram
        .unwrap();
    let x = only_axis(&svg, "middle");
    let (b, _) = elements(&svg, "rect")
        .into_iter()
        .find(|(t, _)| attr(t, "class") == Some("band chosen"))
        .expect("band outline");
    let (lo, hi) = (num(b, "x"), num(b, "x") + num(b, "width"));
    assert!(
        (x.value(lo) - d.band.low_hz).abs() <= x.per_pixel(),
        "{} vs {}",
        x.value(lo),
        d.band.low_hz
    );
    assert!(
        (x.value(hi) - d.band.high_hz).abs() <= x.per_pixel(),
        "{} vs {}",
        x.value(hi),
        d.band.high_hz
    );
    // Every band of every level is drawn.
    let k = d.kurtogram.as_ref().unwrap();
    let cells = svg
        .split("<g class=\"kurtogram\"")
        .nth(1)
        .unwrap()
        .split("</g>")
        .next()
        .unwrap();
    assert_eq!(
        cells.matches("<rect").count(),
        k.rows.iter().map(Vec::len).sum::<usize>()
    );
}

/// Side by side, a simulated-like record in m/s² shown in g and a measured-like one share
/// the frequency axis and the dB range.
#[test]
fn side_by_side_records_share_their_axes() {
    let a = synthetic_outer("a");
    let samples: Vec<f64> = a
        .recording()
        .samples()
        .iter()
        .map(|v| 3.0 * STANDARD_GRAVITY_M_S2 * v)
        .collect();
    let b = diagnosed(
        Recording::new("b", samples, 12_000.0, 1800.0)
            .unwrap()
            .with_unit("m/s²")
            .unwrap()
            .with_scale(1.0 / STANDARD_GRAVITY_M_S2, "g")
            .unwrap(),
    );
    assert_eq!(b.recording().unit(), "g");
    let shared = FigureOptions::default().shared(&[&a, &b]);
    let (fa, fb) = (a.figures(&shared).unwrap(), b.figures(&shared).unwrap());
    for (sa, sb) in [
        (&fa.envelope_spectrum_db, &fb.envelope_spectrum_db),
        (&fa.time_signal, &fb.time_signal),
    ] {
        let (xa, xb) = (axes(sa, "middle"), axes(sb, "middle"));
        assert_eq!(xa.len(), xb.len());
        for (p, q) in xa.iter().zip(&xb) {
            assert!((p.slope - q.slope).abs() < 1e-9 && (p.offset - q.offset).abs() < 1e-9);
        }
    }
    let (ya, yb) = (
        only_axis(&fa.envelope_spectrum_db, "end"),
        only_axis(&fb.envelope_spectrum_db, "end"),
    );
    assert!((ya.slope - yb.slope).abs() < 1e-9 && (ya.offset - yb.offset).abs() < 1e-9);
    // b is a scaled by 3: its levels are 20 log10(9) = 19.1 dB higher, on the same axis.
    let peak = |s: &str, y: Scale| {
        let (c, _) = elements(s, "circle")
            .into_iter()
            .find(|(_, c)| c.contains("<title>BPFO: peak"))
            .unwrap();
        y.value(num(c, "cy"))
    };
    let rise = peak(&fb.envelope_spectrum_db, yb) - peak(&fa.envelope_spectrum_db, ya);
    assert!(
        (rise - 20.0 * 9f64.log10()).abs() <= 2.0 * ya.per_pixel(),
        "{rise}"
    );
    let html = Report::new("t")
        .with_side_by_side(vec![a.clone(), b])
        .unwrap()
        .to_html()
        .unwrap();
    assert!(html.contains("side by side, same axes: a | b"));
    assert!(Report::new("t").with_side_by_side(vec![a]).is_err());
}

#[test]
fn bad_recordings_and_options_are_typed_errors() {
    let name = |r: Result<Recording, Error>| match r {
        Err(Error::Parameter(p)) => p.name.to_owned(),
        Err(Error::NonFiniteSample { .. } | Error::NoSamples) => "samples".to_owned(),
        Err(Error::BlankUnit { .. }) => "unit".to_owned(),
        other => panic!("{other:?}"),
    };
    assert_eq!(
        name(Recording::new("x", vec![1.0], 0.0, 1.0)),
        "sample_rate_hz"
    );
    assert_eq!(name(Recording::new("x", vec![1.0], 1.0, f64::NAN)), "rpm");
    assert_eq!(
        name(Recording::new("x", vec![1.0, f64::NAN], 1.0, 1.0)),
        "samples"
    );
    assert_eq!(name(Recording::new("x", vec![], 1.0, 1.0)), "samples");
    assert_eq!(
        name(
            Recording::new("x", vec![1.0], 1.0, 1.0)
                .unwrap()
                .with_unit(" ")
        ),
        "unit"
    );
    assert_eq!(
        name(
            Recording::new("x", vec![1.0], 1.0, 1.0)
                .unwrap()
                .with_scale(0.0, "g")
        ),
        "factor"
    );
    let o = FigureOptions::default();
    assert!(matches!(
        o.with_time_window_s(0.0),
        Err(Error::Parameter(_))
    ));
    assert!(matches!(
        o.with_max_frequency_hz(Some(-1.0)),
        Err(Error::Parameter(_))
    ));
    assert!(matches!(
        o.with_db_range(Some((0.0, -1.0))),
        Err(Error::DbRange {
            low_db: 0.0,
            high_db: -1.0
        })
    ));
    assert_eq!(o.with_time_window_s(0.2).unwrap().time_window_s(), 0.2);
}

// ---------------------------------------------------------------------------------
// The HTML report, rendered by Chromium
// ---------------------------------------------------------------------------------

/// Chromium, or `None` (a failure under `CI=true`) with the reason printed.
fn chromium() -> Option<PathBuf> {
    let names = [
        "chromium",
        "chromium-browser",
        "google-chrome",
        "google-chrome-stable",
    ];
    let found = std::env::var_os("CHROMIUM").map(PathBuf::from).or_else(|| {
        let path = std::env::var_os("PATH")?;
        std::env::split_paths(&path)
            .flat_map(|d| names.iter().map(move |n| d.join(n)))
            .find(|p| p.is_file())
    });
    if found.is_none() {
        assert!(
            std::env::var("CI").as_deref() != Ok("true"),
            "Chromium not found (required when CI=true: apt-get install -y chromium, as .ci/run does; or set CHROMIUM)"
        );
        eprintln!("skipping: Chromium not found (apt-get install -y chromium, or set CHROMIUM)");
    }
    found
}

/// Runs headless Chromium on `page` with `args`, its stdout to `stdout`; fails after 90 s.
fn headless(bin: &Path, page: &Path, args: &[String], stdout: &Path) {
    let profile = tempdir("chromium-profile");
    let mut child = Command::new(bin)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
            "--hide-scrollbars",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .arg(format!("file://{}", page.display()))
        .stdout(Stdio::from(std::fs::File::create(stdout).unwrap()))
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let deadline = Instant::now() + Duration::from_secs(90);
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            assert!(status.success(), "chromium {args:?} failed: {status}");
            break;
        }
        if Instant::now() > deadline {
            let _ = child.kill();
            panic!("chromium {args:?} did not finish in 90 s");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    let _ = std::fs::remove_dir_all(profile);
}

fn tempdir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.canonicalize().unwrap()
}

/// The report of the shared CWRU records opens in Chromium with every record's row and
/// figures; it holds no script and refers to nothing outside itself; the screenshot is
/// a full page of pixels.
#[test]
fn cwru_report_renders_in_chromium_with_every_row_and_figure() {
    let Some(dir) = cwru_dir() else { return };
    let Some(bin) = chromium() else { return };
    let files = record_files(&[dir]).unwrap();
    let records: Vec<DiagnosedRecord> = study::cwru_records(files[0].parent().unwrap())
        .unwrap()
        .iter()
        .map(|rec| diagnosed(Recording::from_cwru(rec).unwrap()))
        .collect();
    assert_eq!(records.len(), 9);
    let names: Vec<String> = records
        .iter()
        .map(|r| r.recording().name().to_owned())
        .collect();
    let report = Report::new("CWRU records").with_records(records);
    let html = report.to_html().unwrap();
    assert!(!html.contains("<script"), "no JavaScript");
    assert_eq!(
        html.matches("http").count(),
        html.matches("xmlns=\"http://www.w3.org/2000/svg\"").count(),
        "no reference outside the file but the SVG namespace"
    );
    let out = tempdir("report");
    let page = out.join("cwru_report.html");
    std::fs::write(&page, &html).unwrap();

    let dom_file = out.join("dom.html");
    headless(&bin, &page, &["--dump-dom".into()], &dom_file);
    let dom = std::fs::read_to_string(&dom_file).unwrap();
    assert!(
        dom.contains("<table class=\"confusion\">"),
        "confusion table"
    );
    for (i, name) in names.iter().enumerate() {
        assert!(
            dom.contains(&format!("<tr id=\"row-{i}\""))
                && dom.contains(&format!("data-name=\"{name}\"")),
            "row of {name}"
        );
        assert!(
            dom.contains(&format!("<details class=\"record\" id=\"rec-{i}\"")),
            "section of {name}"
        );
        for fig in [
            "envelope_spectrum",
            "envelope_spectrum_db",
            "kurtogram",
            "time_signal",
        ] {
            let key = format!("data-record=\"{i}\" data-figure=\"{fig}\">");
            let at = dom
                .find(&key)
                .unwrap_or_else(|| panic!("{fig} of {name} missing"));
            assert!(
                dom[at + key.len()..].trim_start().starts_with("<svg"),
                "{fig} of {name} is not an SVG"
            );
        }
    }

    let png = out.join("cwru_report.png");
    headless(
        &bin,
        &page,
        &[
            "--window-size=1400,1800".into(),
            format!("--screenshot={}", png.display()),
        ],
        &out.join("screenshot.log"),
    );
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let be = |i: usize| u32::from_be_bytes(bytes[i..i + 4].try_into().unwrap());
    assert_eq!((be(16), be(20)), (1400, 1800), "IHDR width and height");
    // A blank page compresses to a few kB; text, tables and a figure do not.
    assert!(bytes.len() > 100_000, "{} bytes", bytes.len());
    eprintln!("screenshot: {}", png.display());
}

// ---------------------------------------------------------------------------------
// Estimated speed and order tracking (issue 14)
// ---------------------------------------------------------------------------------

/// 4 s of 3 kHz bursts at BPFO of the 6205, amplitude-modulated at the shaft rate and
/// twice it (so that the envelope spectrum holds shaft harmonics), in white noise, the
/// shaft turning at `true_rpm`; with the sample times' shaft angle.
fn modulated_outer(true_rpm: f64) -> (Vec<f64>, Vec<f64>, f64) {
    let fs = 12_000.0;
    let fr = true_rpm / 60.0;
    let bpfo = study::cwru_drive_end()
        .unwrap()
        .fault_frequencies_hz(fr)
        .unwrap()
        .bpfo;
    let two_pi = 2.0 * std::f64::consts::PI;
    // White noise from a 64-bit xorshift (no lines of its own, unlike a short-period
    // pseudo-noise).
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut noise = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let x = (0..48_000)
        .map(|i| {
            let t = i as f64 / fs;
            let tau = t % (1.0 / bpfo);
            let m = 1.0 + 0.4 * (two_pi * fr * t).cos() + 0.3 * (2.0 * two_pi * fr * t).cos();
            m * (-600.0 * tau).exp() * (two_pi * 3000.0 * tau).sin() + 0.1 * noise()
        })
        .collect();
    let angle = (0..48_000).map(|i| two_pi * fr * i as f64 / fs).collect();
    (x, angle, fs)
}

/// The report's speed column shows the speed estimated from the signal (the shaft
/// turns at 1790 rpm, 1797 rpm was given), not the given one.
#[test]
fn report_shows_the_estimated_speed() {
    let (x, _, fs) = modulated_outer(1790.0);
    let r = diagnosed(Recording::new("modulated", x, fs, 1797.0).unwrap());
    let est = r.diagnosis().speed.estimated_rpm().expect("an estimate");
    // Nearer the truth than the given speed (the accuracy on measured records is
    // checked in diagnostics' tests/cwru.rs).
    assert!((est - 1790.0).abs() < 3.5, "estimated {est} rpm");
    let html = Report::new("speed").with_record(r).to_html().unwrap();
    let cell = html
        .split("<td class=\"speed\">")
        .nth(1)
        .and_then(|s| s.split("</td>").next())
        .expect("speed cell");
    assert!(!cell.ends_with("(given)"), "{cell}");
    let shown: f64 = cell.split_whitespace().next().unwrap().parse().unwrap();
    assert!((shown - est).abs() <= 0.05, "{cell}, estimate {est}");
    assert!(cell.contains("given 1797"), "{cell}");
}

/// An order-tracked record (one given its shaft angle) shows the envelope order
/// spectrum in place of the envelope spectra, with orders on its x axis and the fault
/// orders marked; the same record without the angle keeps the envelope spectra.
#[test]
fn order_tracked_record_draws_the_order_spectrum() {
    let (x, angle, fs) = modulated_outer(1797.0);
    let plain = diagnosed(Recording::new("plain", x.clone(), fs, 1797.0).unwrap());
    let names = |r: &DiagnosedRecord| -> Vec<String> {
        let f = r.figures(&FigureOptions::default()).unwrap();
        f.named().iter().map(|(n, _)| n.to_string()).collect()
    };
    assert!(names(&plain).contains(&"envelope_spectrum".to_string()));
    let tracked = Recording::new("tracked", x, fs, 1797.0)
        .unwrap()
        .with_shaft_angle(
            bearing_vibration::diagnostics::order::ShaftAngle::from_angle_rad(&angle, fs).unwrap(),
        )
        .unwrap();
    let r = diagnosed(tracked);
    let n = names(&r);
    assert!(n.contains(&"order_spectrum".to_string()), "{n:?}");
    assert!(
        !n.iter().any(|n| n.starts_with("envelope_spectrum")),
        "{n:?}"
    );
    let figs = r.figures(&FigureOptions::default()).unwrap();
    let svg = figs.order_spectrum.as_deref().unwrap();
    let t = texts(svg);
    assert!(
        t.iter().any(|s| s == bearing_vibration::plot::ORDER_AXIS),
        "{t:?}"
    );
    assert!(t.iter().any(|s| s == "BPFO"), "{t:?}");
    // A recording at another rate is a typed error.
    let a =
        bearing_vibration::diagnostics::order::ShaftAngle::from_angle_rad(&angle, 1000.0).unwrap();
    let e = Recording::new("bad", vec![1.0; 10], fs, 1797.0)
        .unwrap()
        .with_shaft_angle(a)
        .unwrap_err();
    assert!(
        matches!(
            e,
            Error::ShaftAngleRate {
                angle_hz: 1000.0,
                ..
            }
        ),
        "{e}"
    );
}
