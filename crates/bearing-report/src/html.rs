//! The HTML report of a batch of diagnosed records ([`Report`]).

use std::fmt::Write;
use std::path::Path;

use diagnostics::diagnosis::{BandSource, Diagnosis, FaultEvidence, Grade};

use bearing_simulation::sweep::par_map;

use crate::error::Error;
use crate::figures::Figures;
use crate::options::FigureOptions;
use crate::overlay::escape;
use crate::record::DiagnosedRecord;
use crate::style::verdict_text;
use crate::table::{confusion_table, VERDICTS};

/// A self-contained HTML report: a table of the records (verdict, grade, band, speed,
/// top evidence), the confusion table when records are labelled, and each record's
/// [`Figures`] in a collapsible `<details>` section; records added together with
/// [`Report::with_side_by_side`] are shown in columns with the same axes
/// ([`FigureOptions::shared`]). The file holds inline SVG and CSS only: it opens from
/// disk in any browser, needs no network and no JavaScript.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    title: String,
    options: FigureOptions,
    groups: Vec<Vec<DiagnosedRecord>>,
}

impl Report {
    /// An empty report titled `title`, figures drawn with the default [`FigureOptions`].
    pub fn new(title: impl Into<String>) -> Self {
        Self {
            title: title.into(),
            options: FigureOptions::default(),
            groups: Vec::new(),
        }
    }

    /// Draws the figures with `options`.
    pub fn with_options(mut self, options: FigureOptions) -> Self {
        self.options = options;
        self
    }

    /// Adds a record.
    pub fn with_record(mut self, record: DiagnosedRecord) -> Self {
        self.groups.push(vec![record]);
        self
    }

    /// Adds records, each on its own.
    pub fn with_records(mut self, records: impl IntoIterator<Item = DiagnosedRecord>) -> Self {
        self.groups.extend(records.into_iter().map(|r| vec![r]));
        self
    }

    /// Adds records to be shown side by side with the same frequency, time and dB axes,
    /// e.g. a simulation beside a measurement.
    ///
    /// # Errors
    /// [`Error::TooFewRecords`] for fewer than two records.
    pub fn with_side_by_side(mut self, records: Vec<DiagnosedRecord>) -> Result<Self, Error> {
        if records.len() < 2 {
            return Err(Error::TooFewRecords {
                records: records.len(),
            });
        }
        self.groups.push(records);
        Ok(self)
    }

    /// Every record, in the order added.
    pub fn records(&self) -> impl Iterator<Item = &DiagnosedRecord> {
        self.groups.iter().flatten()
    }

    /// `confusion[label][verdict]` over the labelled records (indices in the order of
    /// [`crate::table::VERDICTS`]), `None` if no record is labelled.
    pub fn confusion(&self) -> Option<[[usize; 4]; 4]> {
        let pairs: Vec<_> = self
            .records()
            .filter_map(|r| Some((r.recording().label()?, r.diagnosis().verdict)))
            .collect();
        (!pairs.is_empty()).then(|| confusion_table(pairs))
    }

    /// The report as one HTML document. The figures of the records are drawn in
    /// parallel; the document is the same on any number of threads.
    ///
    /// # Errors
    /// As [`DiagnosedRecord::figures`].
    pub fn to_html(&self) -> Result<String, Error> {
        let jobs: Vec<(&DiagnosedRecord, FigureOptions)> = self
            .groups
            .iter()
            .flat_map(|g| {
                let options = if g.len() > 1 {
                    self.options.shared(&g.iter().collect::<Vec<_>>())
                } else {
                    self.options
                };
                g.iter().map(move |r| (r, options))
            })
            .collect();
        let figures = par_map(&jobs, |(r, o)| r.figures(o))
            .into_iter()
            .collect::<Result<Vec<Figures>, Error>>()?;
        let mut h = String::with_capacity(figures.iter().map(|f| f.size()).sum::<usize>() + 20_000);
        let _ = write!(
            h,
            "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
             <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
             <title>{t}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n<h1>{t}</h1>\n",
            t = escape(&self.title)
        );
        let n = jobs.len();
        let _ = writeln!(
            h,
            "<p class=\"note\">{n} record{} diagnosed by bearing-vibration {}: band by the fast \
             kurtogram (unless stated), squared envelope spectrum of the band, evidence per fault \
             family, graded verdict. Each record's name links to its figures; hover a marker in a \
             figure for its value.</p>",
            if n == 1 { "" } else { "s" },
            env!("CARGO_PKG_VERSION")
        );
        self.table(&mut h);
        self.confusion_section(&mut h);
        h.push_str("<h2>Figures</h2>\n");
        let mut i = 0;
        for (gi, g) in self.groups.iter().enumerate() {
            let open = if gi == 0 { " open" } else { "" };
            let figs = &figures[i..i + g.len()];
            if let [r] = g.as_slice() {
                let _ = write!(
                    h,
                    "<details class=\"record\" id=\"rec-{i}\"{open}>\n<summary>{}</summary>\n<div class=\"figures\">\n",
                    summary(r)
                );
                for (name, svg) in figs[0].named() {
                    figure(&mut h, i, name, svg);
                }
                h.push_str("</div>\n</details>\n");
            } else {
                let names: Vec<String> = g.iter().map(|r| escape(r.recording().name())).collect();
                let _ = write!(
                    h,
                    "<details class=\"group\" id=\"group-{gi}\"{open}>\n<summary>side by side, same axes: {}</summary>\n\
                     <div class=\"side-by-side\" style=\"grid-template-columns: repeat({}, minmax(0, 1fr))\">\n",
                    names.join(" | "),
                    g.len()
                );
                for (k, r) in g.iter().enumerate() {
                    let _ = write!(
                        h,
                        "<div class=\"record\" id=\"rec-{}\">\n<h3>{}</h3>\n",
                        i + k,
                        summary(r)
                    );
                    for (name, svg) in figs[k].named() {
                        figure(&mut h, i + k, name, svg);
                    }
                    h.push_str("</div>\n");
                }
                h.push_str("</div>\n</details>\n");
            }
            i += g.len();
        }
        h.push_str("</body>\n</html>\n");
        Ok(h)
    }

    /// Writes [`Report::to_html`] to `path`.
    ///
    /// # Errors
    /// As [`Report::to_html`], and [`Error::Io`] if the file cannot be written.
    pub fn write(&self, path: impl AsRef<Path>) -> Result<(), Error> {
        std::fs::write(path, self.to_html()?)?;
        Ok(())
    }

    fn table(&self, h: &mut String) {
        let labelled = self.records().any(|r| r.recording().label().is_some());
        h.push_str("<table class=\"records\">\n<thead><tr><th>#</th><th>record</th>");
        if labelled {
            h.push_str("<th>label</th>");
        }
        h.push_str(
            "<th>verdict</th><th>grade</th><th>band (Hz)</th><th>band from</th>\
             <th>estimated speed (rpm)</th><th>top evidence</th></tr></thead>\n<tbody>\n",
        );
        for (i, r) in self.records().enumerate() {
            let d = r.diagnosis();
            let rec = r.recording();
            let class = match r.is_correct() {
                Some(true) => " class=\"correct\"",
                Some(false) => " class=\"wrong\"",
                None => "",
            };
            let _ = write!(
                h,
                "<tr id=\"row-{i}\"{class} data-name=\"{name}\"><td>{}</td><td><a href=\"#rec-{i}\">{name}</a></td>",
                i + 1,
                name = escape(rec.name())
            );
            if labelled {
                let _ = write!(h, "<td>{}</td>", rec.label().map_or("", |l| l.name()));
            }
            let _ = writeln!(
                h,
                "<td class=\"verdict\">{}</td><td class=\"grade-{g}\">{g}</td><td class=\"band\">{:.0}–{:.0}</td><td>{}</td>\
                 <td class=\"speed\">{}</td><td>{}</td></tr>",
                d.verdict.name(),
                d.band.low_hz,
                d.band.high_hz,
                escape(&band_source(&d.band.source)),
                speed_cell(d, rec.rpm()),
                escape(&top_evidence(d)),
                g = d.grade.name(),
            );
        }
        h.push_str("</tbody>\n</table>\n");
    }

    fn confusion_section(&self, h: &mut String) {
        let Some(c) = self.confusion() else { return };
        let total: usize = c.iter().flatten().sum();
        let right: usize = (0..4).map(|i| c[i][i]).sum();
        h.push_str(
            "<h2>Confusion table</h2>\n<table class=\"confusion\">\n<thead><tr><th>label \\ verdict</th>",
        );
        for v in VERDICTS {
            let _ = write!(h, "<th>{}</th>", v.name());
        }
        h.push_str("</tr></thead>\n<tbody>\n");
        for (i, v) in VERDICTS.iter().enumerate() {
            let _ = write!(h, "<tr><th>{}</th>", v.name());
            for (j, n) in c[i].iter().enumerate() {
                let class = if i == j { " class=\"diagonal\"" } else { "" };
                let _ = write!(h, "<td{class}>{n}</td>");
            }
            h.push_str("</tr>\n");
        }
        let _ = writeln!(
            h,
            "</tbody>\n</table>\n<p class=\"note\">{right} of {total} labelled records diagnosed as labelled.</p>"
        );
    }
}

impl Figures {
    /// Total length of the SVG documents, bytes.
    fn size(&self) -> usize {
        self.named().iter().map(|(_, s)| s.len()).sum()
    }
}

fn figure(h: &mut String, record: usize, name: &str, svg: &str) {
    let _ = write!(
        h,
        "<figure class=\"fig\" data-record=\"{record}\" data-figure=\"{name}\">\n{svg}</figure>\n"
    );
}

/// `name — verdict outer (clear)`, escaped.
fn summary(r: &DiagnosedRecord) -> String {
    let d = r.diagnosis();
    format!(
        "{} — verdict {}",
        escape(r.recording().name()),
        verdict_text(d.verdict, d.grade)
    )
}

/// `1796.4 (given 1797)`: the speed estimated from the signal and the one given, rpm;
/// `1797 (given)` when the diagnosis used the given speed.
fn speed_cell(d: &Diagnosis, given_rpm: f64) -> String {
    match d.speed.estimated_rpm() {
        Some(rpm) => format!("{rpm:.1} (given {given_rpm})"),
        None => format!("{given_rpm} (given)"),
    }
}

fn band_source(s: &BandSource) -> String {
    match s {
        BandSource::Kurtogram { level, kurtosis } => {
            format!("kurtogram, level {level:.1}, SK {kurtosis:.2}")
        }
        BandSource::Fixed => "fixed".into(),
        BandSource::Fallback { reason } => format!("fallback: {reason}"),
    }
}

/// The evidence of the verdict's family (or, for no verdict, of the family with the
/// best grade and score), e.g. `BPFO 107.02 Hz (nominal 107.36): 3 of 3 harmonics, 1×
/// at 28.1 dB, score 62.3 dB`.
fn top_evidence(d: &Diagnosis) -> String {
    let best = d
        .verdict
        .fault_kind()
        .and_then(|k| d.evidence_for(k))
        .or_else(|| {
            d.evidence.iter().max_by(|a, b| {
                a.grade
                    .cmp(&b.grade)
                    .then(a.score_db.total_cmp(&b.score_db))
            })
        });
    let Some(e) = best else {
        return String::new();
    };
    evidence_text(e)
}

fn evidence_text(e: &FaultEvidence) -> String {
    let mut s = format!(
        "{} {:.2} Hz (nominal {:.2}): {} of {} harmonics",
        e.kind.line().name(),
        e.estimated_hz,
        e.nominal_hz,
        e.detected_harmonics,
        e.harmonics.len()
    );
    if let Some(h) = e.harmonics.first().filter(|h| h.order == 1) {
        let _ = write!(s, ", 1× at {:.1} dB", h.line.level_db);
    }
    if !e.sidebands.is_empty() {
        let _ = write!(
            s,
            ", {} of {} sidebands",
            e.detected_sidebands,
            e.sidebands.len()
        );
    }
    // `+ 0.0` prints a score of -0.0 (no harmonic counted) as 0.0.
    let _ = write!(s, ", score {:.1} dB", e.score_db + 0.0);
    if e.grade == Grade::NotDiagnosable {
        s.push_str(" (not diagnosable)");
    }
    s
}

const STYLE: &str = "
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1900px; padding: 0 1em; color: #1e1e1e; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; margin-top: 1.5em; } h3 { font-size: 1em; }
.note { color: #444; max-width: 70em; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; text-align: left; vertical-align: top; }
thead th { background: #eee; }
tr.wrong td { background: #fde8e8; }
tr.correct td.verdict { color: #186a1f; font-weight: bold; }
td.grade-clear { font-weight: bold; }
td.band { white-space: nowrap; }
table.confusion td { text-align: right; min-width: 3em; }
table.confusion td.diagonal { background: #e6f3e6; font-weight: bold; }
details { border: 1px solid #ccc; border-radius: 4px; margin: 0.6em 0; padding: 0.3em 0.8em; }
summary { cursor: pointer; font-weight: bold; padding: 0.3em 0; }
.figures { display: flex; flex-wrap: wrap; gap: 10px; }
.side-by-side { display: grid; gap: 16px; }
figure.fig { margin: 0; flex: 0 1 900px; max-width: 900px; }
.side-by-side figure.fig { max-width: none; }
figure.fig svg { width: 100%; height: auto; display: block; }
";
