//! The annotated envelope spectrum of a diagnosed record (linear or dB).
//!
//! Drawn from the diagnosis itself, so that the figure shows what the rule read:
//! the spectrum of the chosen band from 0 to 5 × max(BPFO, BPFI, BSF); for each family,
//! dashed lines at the nominal harmonics `h f0` that were searched (labelled `BPFO`,
//! `2×BPFO`, …), triangles at the comb estimate `h f̂`, the peak found for each
//! harmonic (filled: detected and counted; open: below the threshold; grey: attributed
//! to another family), the sidebands (diamonds), and the local background (solid) with
//! the detection threshold (dotted) over each harmonic's background window; grey dashed
//! lines at `f_r` and `FTF`. The verdict's family is drawn last and strongest.

use diagnostics::background::BackgroundWindow;
use diagnostics::demodulation::EnvelopeKind;
use diagnostics::diagnosis::{BandSource, Diagnosis, Domain, FaultEvidence};
use diagnostics::frequencies::{FaultKind, Line, LineKey};
use plotters::prelude::*;

use super::figures::{
    draw_axes, family_colour, level_label, pixel, plot_box, squared, verdict_text, FigureOptions,
    GREY, INK, LABEL_PX, SUBTITLE_PX, TITLE_PX, WIDTH,
};
use super::overlay::{lanes, Anchor, Overlay, Stroke};
use super::record::DiagnosedRecord;
use crate::plot::{min_max_points, to_db, TickAxis};
use crate::Error;

/// Amplitude scale of the envelope spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Scale {
    /// Amplitudes in unit².
    Linear,
    /// `20 log10(A / 1 unit²)`.
    Decibel,
}

const HEIGHT: u32 = 500;
/// Baselines of the label lanes above the plot, the nearest first.
const LANES_Y: [f64; 3] = [99.0, 84.0, 69.0];
const PLOT_TOP: u32 = 106;

/// 5 × max(BPFO, BPFI, BSF), Hz.
pub(super) fn default_max_frequency_hz(d: &Diagnosis) -> f64 {
    let f = &d.fault_frequencies;
    5.0 * f.bpfo.max(f.bpfi).max(f.bsf)
}

/// The bins drawn: `1..` up to `max_frequency_hz` (DC, zero after the mean is removed,
/// is left out).
fn shown_bins(d: &Diagnosis, max_frequency_hz: Option<f64>) -> (std::ops::Range<usize>, f64) {
    let top = max_frequency_hz.unwrap_or_else(|| default_max_frequency_hz(d));
    let r = d.spectrum.bin_range(0.0, top);
    (r.start.max(1)..r.end.max(2).min(d.spectrum.len()), top)
}

/// The level range of the dB figure: 3 dB above the highest line to 5 dB below the 1st
/// percentile of the levels shown (the noise floor, not the odd empty bin).
pub(super) fn db_limits(r: &DiagnosedRecord, max_frequency_hz: Option<f64>) -> (f64, f64) {
    let d = r.diagnosis();
    let (bins, _) = shown_bins(d, max_frequency_hz);
    let mut db = to_db(&d.spectrum.values[bins], 1.0);
    db.sort_by(f64::total_cmp);
    let top = db.last().copied().unwrap_or(0.0);
    let low = db.get(db.len() / 100).copied().unwrap_or(top - 60.0);
    (low - 5.0, top + 3.0)
}

fn line_name(line: Line, h: usize) -> String {
    LineKey::new(line, h).map_or_else(|_| line.name().to_owned(), |k| k.to_string())
}

/// The plot area of an envelope figure: plotters' mapping, the pixel rows of its top
/// and bottom, the y range and the scale of the amplitudes.
struct Frame<'c, 'a> {
    chart: &'c ChartContext<'a, SVGBackend<'a>, Cartesian2d<TickAxis, TickAxis>>,
    top: f64,
    bottom: f64,
    top_hz: f64,
    y_range: (f64, f64),
    scale: Scale,
    /// The axis unit, `Hz` or `orders` ([`diagnostics::diagnosis::Domain::unit`]).
    unit: &'static str,
}

impl Frame<'_, '_> {
    /// Pixel column of `hz`.
    fn x(&self, hz: f64) -> f64 {
        pixel(self.chart, (hz, self.y_range.0)).0
    }

    /// Pixel position of amplitude `a` at `hz`, the level kept inside the plot.
    fn at(&self, hz: f64, a: f64) -> (f64, f64) {
        let v = match self.scale {
            Scale::Linear => a,
            Scale::Decibel => 20.0 * a.log10(),
        };
        let (y0, y1) = self.y_range;
        let v = if v.is_nan() { y0 } else { v.clamp(y0, y1) };
        pixel(self.chart, (hz, v))
    }

    /// A dashed (or dotted) vertical marker over the whole plot.
    fn marker(
        &self,
        o: &mut Overlay,
        hz: f64,
        label: &str,
        stroke: Stroke<'_>,
        class: &str,
        note: &str,
    ) {
        let xp = self.x(hz);
        o.line(
            (xp, self.top),
            (xp, self.bottom),
            stroke,
            class,
            &[
                ("data-label", label.to_owned()),
                ("data-hz", format!("{hz}")),
            ],
            Some(&format!("{label} = {hz:.2} {} ({note})", self.unit)),
        );
    }
}

/// A marker label waiting for a lane: lower `priority` is placed first.
struct Label {
    x: f64,
    text: String,
    colour: (u8, u8, u8),
    priority: u8,
}

/// Priorities of [`Label`]s: the verdict's family, then `f_r` and `FTF`, then the other
/// families, then the verdict's harmonics that were not searched.
const VERDICT: u8 = 0;
const REFERENCE: u8 = 1;
const OTHER: u8 = 2;
const NOT_SEARCHED: u8 = 3;

/// Draws the envelope spectrum of `r` in `scale`.
pub(super) fn figure(
    r: &DiagnosedRecord,
    opts: &FigureOptions,
    scale: Scale,
) -> Result<String, Error> {
    let d = r.diagnosis();
    let rec = r.recording();
    let (bins, top_hz) = shown_bins(d, opts.max_frequency_hz());
    let x: Vec<f64> = bins.clone().map(|k| d.spectrum.frequency(k)).collect();
    let raw = &d.spectrum.values[bins];
    let (quantity, unit) = match r.config().envelope() {
        EnvelopeKind::Squared => ("squared envelope", squared(rec.unit())),
        EnvelopeKind::Envelope => ("envelope", rec.unit().to_owned()),
    };
    let (y, (y0, y1), y_desc): (Vec<f64>, (f64, f64), String) = match scale {
        Scale::Linear => {
            let m = raw.iter().copied().fold(0.0, f64::max);
            let m = if m > 0.0 { m } else { 1.0 };
            (
                raw.to_vec(),
                (0.0, 1.08 * m),
                format!("{quantity} ({unit})"),
            )
        }
        Scale::Decibel => {
            let lim = opts
                .db_range()
                .unwrap_or_else(|| db_limits(r, opts.max_frequency_hz()));
            (to_db(raw, 1.0), lim, format!("{quantity} (dB re 1 {unit})"))
        }
    };
    let mut overlay = Overlay::default();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .margin_top(PLOT_TOP)
            .margin_bottom(26)
            .margin_left(12)
            .margin_right(24)
            .x_label_area_size(48)
            .y_label_area_size(92)
            .build_cartesian_2d(TickAxis::new(0.0, top_hz, 10), TickAxis::new(y0, y1, 6))?;
        let axis = match d.domain {
            Domain::Time => "frequency (Hz)",
            Domain::Orders { .. } => "order (cycles per shaft revolution)",
        };
        draw_axes(&mut chart, axis, &y_desc)?;
        let (left, top, right, bottom) = plot_box(&chart);
        let grey = match scale {
            Scale::Linear => RGBColor(60, 60, 60),
            Scale::Decibel => RGBColor(125, 125, 125),
        };
        chart.draw_series(LineSeries::new(
            min_max_points(&x, &y, (0.0, top_hz), (right - left) as usize)
                .into_iter()
                .map(|(a, b)| (a, b.clamp(y0, y1))),
            grey.stroke_width(1),
        ))?;
        let frame = Frame {
            chart: &chart,
            top,
            bottom,
            top_hz,
            y_range: (y0, y1),
            scale,
            unit: d.domain.unit(),
        };
        let mut labels = Vec::new();
        overlay.open("markers reference", &[]);
        for line in [Line::Shaft, Line::Ftf] {
            let hz = line.frequency(&d.fault_frequencies);
            if hz <= top_hz {
                let stroke = Stroke {
                    colour: GREY,
                    width: 1.0,
                    dash: Some("3 3"),
                    opacity: 0.8,
                };
                frame.marker(
                    &mut overlay,
                    hz,
                    line.name(),
                    stroke,
                    "marker nominal",
                    "nominal",
                );
                labels.push(Label {
                    x: frame.x(hz),
                    text: line.name().into(),
                    colour: GREY,
                    priority: REFERENCE,
                });
            }
        }
        overlay.close();
        let verdict = d.verdict.fault_kind();
        let mut families: Vec<&FaultEvidence> = d.evidence.iter().collect();
        families.sort_by_key(|e| Some(e.kind) == verdict);
        for e in families {
            family(&mut overlay, &frame, r, e, verdict, &mut labels);
        }
        place_labels(&mut overlay, labels, top);
        legend(
            &mut overlay,
            f64::from(HEIGHT) - 9.0,
            r.config().detection_db(),
        );
    }
    let title = format!(
        "{} — verdict {}",
        rec.name(),
        verdict_text(d.verdict, d.grade)
    );
    overlay.text((12.0, 24.0), Anchor::Start, TITLE_PX, INK, &title, "title");
    overlay.text(
        (12.0, 44.0),
        Anchor::Start,
        SUBTITLE_PX,
        INK,
        &subtitle(d, quantity),
        "subtitle",
    );
    Ok(overlay.apply(out, &format!("{title}: {quantity} spectrum")))
}

/// Draws the evidence of one family: nominal markers, background and threshold, the
/// comb estimate, the peaks found, the sidebands and, for the verdict's family, the
/// further harmonics up to the top of the axis.
fn family(
    o: &mut Overlay,
    frame: &Frame<'_, '_>,
    r: &DiagnosedRecord,
    e: &FaultEvidence,
    verdict: Option<FaultKind>,
    labels: &mut Vec<Label>,
) {
    let d = r.diagnosis();
    let colour = family_colour(e.kind);
    let is_verdict = Some(e.kind) == verdict;
    let strong = is_verdict || verdict.is_none();
    let opacity = if is_verdict { 0.95 } else { 0.55 };
    let solid = |width| Stroke {
        colour,
        width,
        dash: None,
        opacity,
    };
    let line = e.kind.line();
    let half =
        BackgroundWindow::default().half_width_hz(e.nominal_hz, d.spectrum.frequency_step_hz);
    let threshold = 10f64.powf(r.config().detection_db() / 20.0);
    let top_hz = frame.top_hz;
    o.open(
        "family",
        &[
            ("data-family", format!("{:?}", e.kind).to_lowercase()),
            ("data-grade", e.grade.name().into()),
        ],
    );
    for h in &e.harmonics {
        let name = line_name(line, h.order);
        let nominal = h.order as f64 * e.nominal_hz;
        if nominal > top_hz {
            continue;
        }
        let dashed = Stroke {
            dash: Some("6 4"),
            ..solid(if strong { 1.3 } else { 1.0 })
        };
        frame.marker(o, nominal, &name, dashed, "marker nominal", "nominal");
        labels.push(Label {
            x: frame.x(nominal),
            text: name.clone(),
            colour,
            priority: if is_verdict { VERDICT } else { OTHER },
        });
        // Local background and detection threshold over the background window.
        let (a, b) = ((nominal - half).max(0.0), (nominal + half).min(top_hz));
        for (value, dash, class) in [
            (h.background, None, "background"),
            (h.background * threshold, Some("2 3"), "threshold"),
        ] {
            o.line(
                frame.at(a, value),
                frame.at(b, value),
                Stroke { dash, ..solid(1.6) },
                class,
                &[("data-label", name.clone())],
                Some(&format!(
                    "{name}: {class} {value:.3e} over {a:.1}-{b:.1} {}",
                    frame.unit
                )),
            );
        }
        // The comb estimate: a triangle pointing at f̂ from the top.
        let est = h.order as f64 * e.estimated_hz;
        if est <= top_hz {
            let xe = frame.x(est);
            let t = frame.top;
            o.polygon(
                &[(xe - 5.0, t), (xe + 5.0, t), (xe, t + 8.0)],
                Some(colour),
                solid(1.0),
                "marker estimated",
                Some(&format!("{name} estimated {est:.2} {}", frame.unit)),
            );
        }
        // The peak found.
        let (fill, ring, class, note) = match (h.detected, h.shared_with) {
            (_, Some(other)) => (
                Some((190, 190, 190)),
                GREY,
                "line shared",
                format!("attributed to the {other:?} family"),
            ),
            (true, None) => (Some(colour), colour, "line detected", "detected".into()),
            (false, None) => (
                None,
                colour,
                "line not-detected",
                "below the threshold".into(),
            ),
        };
        o.circle(
            frame.at(h.frequency_hz, h.amplitude),
            if fill == Some(colour) { 5.0 } else { 4.0 },
            fill,
            Stroke {
                colour: ring,
                width: 1.5,
                dash: None,
                opacity: 1.0,
            },
            class,
            Some(&format!(
                "{name}: peak at {:.2} {}, {:.1} dB over the background ({note})",
                h.frequency_hz, frame.unit, h.level_db
            )),
        );
    }
    if is_verdict {
        let searched = e.harmonics.last().map_or(0, |h| h.order);
        for order in searched + 1.. {
            let nominal = order as f64 * e.nominal_hz;
            if nominal > top_hz {
                break;
            }
            let name = line_name(line, order);
            let dotted = Stroke {
                dash: Some("1 3"),
                ..solid(1.0)
            };
            frame.marker(
                o,
                nominal,
                &name,
                dotted,
                "marker nominal not-searched",
                "nominal, not searched",
            );
            labels.push(Label {
                x: frame.x(nominal),
                text: name,
                colour,
                priority: NOT_SEARCHED,
            });
        }
    }
    let spacing = e.kind.sideband_line().map_or("", |l| l.name());
    for s in e.sidebands.iter().filter(|s| s.frequency_hz <= top_hz) {
        let (cx, cy) = frame.at(s.frequency_hz, s.amplitude);
        let sign = if s.offset < 0 { '−' } else { '+' };
        let n = s.offset.unsigned_abs();
        let k = if n == 1 { String::new() } else { n.to_string() };
        o.polygon(
            &[
                (cx, cy - 5.0),
                (cx + 4.0, cy),
                (cx, cy + 5.0),
                (cx - 4.0, cy),
            ],
            s.detected.then_some(colour),
            Stroke {
                opacity: 1.0,
                ..solid(1.3)
            },
            if s.detected {
                "sideband detected"
            } else {
                "sideband not-detected"
            },
            Some(&format!(
                "{} {sign} {k}{spacing} sideband: {:.2} {}, {:.1} dB{}",
                line_name(line, s.harmonic),
                s.frequency_hz,
                frame.unit,
                s.level_db,
                if s.detected { " (detected)" } else { "" }
            )),
        );
    }
    o.close();
}

/// Writes the labels in the lanes above the plot (top at pixel row `top`), by priority
/// and then left to right, each with a thin leader down to the plot.
fn place_labels(o: &mut Overlay, mut labels: Vec<Label>, top: f64) {
    labels.sort_by(|a, b| a.priority.cmp(&b.priority).then(a.x.total_cmp(&b.x)));
    let spots: Vec<(f64, &str)> = labels.iter().map(|l| (l.x, l.text.as_str())).collect();
    for (l, lane) in labels.iter().zip(lanes(&spots, LANES_Y.len(), LABEL_PX)) {
        let Some(lane) = lane else { continue };
        let y = LANES_Y[lane];
        let leader = Stroke {
            colour: l.colour,
            width: 0.8,
            dash: None,
            opacity: 0.5,
        };
        o.line((l.x, y + 3.0), (l.x, top), leader, "leader", &[], None);
        o.text(
            (l.x, y),
            Anchor::Middle,
            LABEL_PX,
            l.colour,
            &l.text,
            "marker-label",
        );
    }
}

/// `squared envelope spectrum of the 2813–3750 Hz band (kurtogram level 3.6, SK 4.21);
/// f_r 29.95 Hz`.
fn subtitle(d: &Diagnosis, quantity: &str) -> String {
    let source = match &d.band.source {
        BandSource::Kurtogram { level, kurtosis } => {
            format!("kurtogram level {}, SK {kurtosis:.2}", level_label(*level))
        }
        BandSource::Fixed => "fixed band".to_owned(),
        BandSource::Fallback { reason } => format!("fallback band: {reason}"),
    };
    let shaft = match d.domain {
        Domain::Time => format!("f_r {:.2} Hz", d.fault_frequencies.shaft),
        Domain::Orders { .. } => format!("over shaft orders, mean f_r {:.2} Hz", d.speed.shaft_hz),
    };
    format!(
        "{quantity} spectrum of the {:.0}–{:.0} Hz band ({source}); {shaft}",
        d.band.low_hz, d.band.high_hz
    )
}

/// One line explaining the glyphs, at baseline `y`.
fn legend(o: &mut Overlay, y: f64, detection_db: f64) {
    let c = INK;
    let s = |width, dash| Stroke {
        colour: c,
        width,
        dash,
        opacity: 1.0,
    };
    let mut x = 14.0;
    let word = |o: &mut Overlay, x: &mut f64, text: &str| {
        o.text((*x, y), Anchor::Start, LABEL_PX, c, text, "legend");
        *x += 0.56 * LABEL_PX * text.chars().count() as f64 + 16.0;
    };
    o.open("legend", &[]);
    o.line(
        (x, y - 4.0),
        (x + 18.0, y - 4.0),
        s(1.3, Some("6 4")),
        "legend-glyph",
        &[],
        None,
    );
    x += 22.0;
    word(o, &mut x, "nominal");
    o.polygon(
        &[(x, y - 9.0), (x + 10.0, y - 9.0), (x + 5.0, y - 1.0)],
        Some(c),
        s(1.0, None),
        "legend-glyph",
        None,
    );
    x += 14.0;
    word(o, &mut x, "estimated");
    o.circle(
        (x + 4.0, y - 4.0),
        5.0,
        Some(c),
        s(1.5, None),
        "legend-glyph",
        None,
    );
    x += 13.0;
    word(o, &mut x, "line detected");
    o.circle(
        (x + 4.0, y - 4.0),
        4.0,
        None,
        s(1.5, None),
        "legend-glyph",
        None,
    );
    x += 13.0;
    word(o, &mut x, "not detected");
    o.polygon(
        &[
            (x + 4.0, y - 9.0),
            (x + 8.0, y - 4.0),
            (x + 4.0, y + 1.0),
            (x, y - 4.0),
        ],
        Some(c),
        s(1.3, None),
        "legend-glyph",
        None,
    );
    x += 13.0;
    word(o, &mut x, "sideband");
    o.line(
        (x, y - 4.0),
        (x + 18.0, y - 4.0),
        s(1.6, None),
        "legend-glyph",
        &[],
        None,
    );
    x += 22.0;
    word(o, &mut x, "local background");
    o.line(
        (x, y - 4.0),
        (x + 18.0, y - 4.0),
        s(1.6, Some("2 3")),
        "legend-glyph",
        &[],
        None,
    );
    x += 22.0;
    word(o, &mut x, &format!("threshold (+{detection_db:.0} dB)"));
    o.close();
}
