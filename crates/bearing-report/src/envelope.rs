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
use diagnostics::diagnosis::{
    BandSource, Diagnosis, Domain, FaultEvidence, HarmonicEvidence, SidebandEvidence,
};
use diagnostics::frequencies::{FaultKind, Line, LineKey};
use plotters::prelude::*;

use crate::error::Error;
use crate::frame::{draw_axes, pixel, plot_box, Chart, Frame, Heading, Legend, Page};
use crate::options::{db_limits, shown_bins, FigureOptions};
use crate::overlay::{lanes, Anchor, Overlay, Stroke};
use crate::plot::{min_max_points, to_db, TickAxis};
use crate::record::DiagnosedRecord;
use crate::style::{
    family_colour, level_label, squared, verdict_text, GREY, LABEL_PX, SUBTITLE_PX, WIDTH,
};

/// Amplitude scale of the envelope spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scale {
    /// Amplitudes in unit².
    Linear,
    /// `20 log10(A / 1 unit²)`.
    Decibel,
}

const HEIGHT: u32 = 500;
/// Baselines of the label lanes above the plot, the nearest first.
const LANES_Y: [f64; 3] = [99.0, 84.0, 69.0];
const PLOT_TOP: u32 = 106;

fn line_name(line: Line, h: usize) -> String {
    LineKey::new(line, h).map_or_else(|_| line.name().to_owned(), |k| k.to_string())
}

/// The plot area of an envelope figure: plotters' mapping, the pixel rows of its top
/// and bottom, the y range and the scale of the amplitudes.
struct PlotArea<'c, 'a, 's> {
    chart: &'c Chart<'a, 's, TickAxis, TickAxis>,
    top: f64,
    bottom: f64,
    top_hz: f64,
    y_range: (f64, f64),
    scale: Scale,
    /// The axis unit, `Hz` or `orders` ([`diagnostics::diagnosis::Domain::unit`]).
    unit: &'static str,
}

impl PlotArea<'_, '_, '_> {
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
pub(crate) fn figure(
    r: &DiagnosedRecord,
    opts: &FigureOptions,
    scale: Scale,
) -> Result<String, Error> {
    let d = r.diagnosis();
    let rec = r.recording();
    let (quantity, unit) = match r.config().envelope() {
        EnvelopeKind::Squared => ("squared envelope", squared(rec.unit())),
        EnvelopeKind::Envelope => ("envelope", rec.unit().to_owned()),
    };
    let curve = curve(r, opts, scale, (quantity, &unit));
    let frame = Frame::draw((WIDTH, HEIGHT), |page, o| {
        draw_plot(o, page, r, &curve, scale)
    })?;
    let title = format!(
        "{} — verdict {}",
        rec.name(),
        verdict_text(d.verdict, d.grade)
    );
    let heading = Heading {
        title: &title,
        subtitle: &subtitle(d, quantity),
        subtitle_px: SUBTITLE_PX,
    };
    Ok(frame.finish(&heading, &format!("{title}: {quantity} spectrum")))
}

/// The spectrum as drawn: frequencies, amplitudes on the scale, the y range and the
/// y-axis title, up to `top_hz`.
struct Curve {
    x: Vec<f64>,
    y: Vec<f64>,
    range: (f64, f64),
    y_desc: String,
    top_hz: f64,
}

/// The curve of `r`'s envelope spectrum of `quantity` in `unit`, on `scale`.
fn curve(
    r: &DiagnosedRecord,
    opts: &FigureOptions,
    scale: Scale,
    (quantity, unit): (&str, &str),
) -> Curve {
    let d = r.diagnosis();
    let (bins, top_hz) = shown_bins(d, opts.max_frequency_hz());
    let x: Vec<f64> = bins.clone().map(|k| d.spectrum.frequency(k)).collect();
    let raw = &d.spectrum.values[bins];
    let (y, range, y_desc) = match scale {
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
    Curve {
        x,
        y,
        range,
        y_desc,
        top_hz,
    }
}

/// Draws the plot on `page`: the axes, the curve, the evidence of every family (the
/// verdict's last), the marker labels and the legend.
fn draw_plot(
    o: &mut Overlay,
    page: &Page<'_>,
    r: &DiagnosedRecord,
    curve: &Curve,
    scale: Scale,
) -> Result<(), Error> {
    let d = r.diagnosis();
    let (y0, y1) = curve.range;
    let top_hz = curve.top_hz;
    let mut chart = ChartBuilder::on(page)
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
    draw_axes(&mut chart, axis, &curve.y_desc)?;
    let (left, top, right, bottom) = plot_box(&chart);
    let grey = match scale {
        Scale::Linear => RGBColor(60, 60, 60),
        Scale::Decibel => RGBColor(125, 125, 125),
    };
    chart.draw_series(LineSeries::new(
        min_max_points(&curve.x, &curve.y, (0.0, top_hz), (right - left) as usize)
            .into_iter()
            .map(|(a, b)| (a, b.clamp(y0, y1))),
        grey.stroke_width(1),
    ))?;
    let area = PlotArea {
        chart: &chart,
        top,
        bottom,
        top_hz,
        y_range: (y0, y1),
        scale,
        unit: d.domain.unit(),
    };
    let mut labels = Vec::new();
    reference_lines(o, &area, d, &mut labels);
    let verdict = d.verdict.fault_kind();
    let mut families: Vec<&FaultEvidence> = d.evidence.iter().collect();
    families.sort_by_key(|e| Some(e.kind) == verdict);
    for e in families {
        family(o, &area, r, &Family::new(e, verdict), &mut labels);
    }
    place_labels(o, labels, top);
    legend(o, f64::from(HEIGHT) - 9.0, r.config().detection_db());
    Ok(())
}

/// Grey dashed markers at `f_r` and `FTF`.
fn reference_lines(
    o: &mut Overlay,
    area: &PlotArea<'_, '_, '_>,
    d: &Diagnosis,
    labels: &mut Vec<Label>,
) {
    o.open("markers reference", &[]);
    for line in [Line::Shaft, Line::Ftf] {
        let hz = line.frequency(&d.fault_frequencies);
        if hz <= area.top_hz {
            let stroke = Stroke {
                colour: GREY,
                width: 1.0,
                dash: Some("3 3"),
                opacity: 0.8,
            };
            area.marker(o, hz, line.name(), stroke, "marker nominal", "nominal");
            labels.push(Label {
                x: area.x(hz),
                text: line.name().into(),
                colour: GREY,
                priority: REFERENCE,
            });
        }
    }
    o.close();
}

/// One family's evidence as drawn: its colour, whether it is the verdict's and how
/// strongly it is drawn.
struct Family<'e> {
    e: &'e FaultEvidence,
    colour: (u8, u8, u8),
    is_verdict: bool,
    strong: bool,
    opacity: f64,
}

impl<'e> Family<'e> {
    fn new(e: &'e FaultEvidence, verdict: Option<FaultKind>) -> Self {
        let is_verdict = Some(e.kind) == verdict;
        Self {
            e,
            colour: family_colour(e.kind),
            is_verdict,
            strong: is_verdict || verdict.is_none(),
            opacity: if is_verdict { 0.95 } else { 0.55 },
        }
    }

    /// A solid stroke of `width` in the family's colour.
    fn solid(&self, width: f64) -> Stroke<'static> {
        Stroke {
            colour: self.colour,
            width,
            dash: None,
            opacity: self.opacity,
        }
    }

    /// `BPFO`, `2×BPFO`, …
    fn name(&self, order: usize) -> String {
        line_name(self.e.kind.line(), order)
    }

    /// A marker label at `x`.
    fn label(&self, x: f64, text: String, priority: u8) -> Label {
        Label {
            x,
            text,
            colour: self.colour,
            priority,
        }
    }
}

/// Draws the evidence of one family: its harmonics, for the verdict's family the
/// further harmonics up to the top of the axis, and the sidebands.
fn family(
    o: &mut Overlay,
    area: &PlotArea<'_, '_, '_>,
    r: &DiagnosedRecord,
    f: &Family<'_>,
    labels: &mut Vec<Label>,
) {
    o.open(
        "family",
        &[
            ("data-family", format!("{:?}", f.e.kind).to_lowercase()),
            ("data-grade", f.e.grade.name().into()),
        ],
    );
    for h in &f.e.harmonics {
        let nominal = h.order as f64 * f.e.nominal_hz;
        if nominal > area.top_hz {
            continue;
        }
        let name = f.name(h.order);
        let dashed = Stroke {
            dash: Some("6 4"),
            ..f.solid(if f.strong { 1.3 } else { 1.0 })
        };
        area.marker(o, nominal, &name, dashed, "marker nominal", "nominal");
        let priority = if f.is_verdict { VERDICT } else { OTHER };
        labels.push(f.label(area.x(nominal), name.clone(), priority));
        background(o, area, r, f, h, &name);
        found(o, area, f, h, &name);
    }
    if f.is_verdict {
        not_searched(o, area, f, labels);
    }
    sidebands(o, area, f);
    o.close();
}

/// The local background (solid) and the detection threshold (dotted) over the
/// background window of harmonic `h`.
fn background(
    o: &mut Overlay,
    area: &PlotArea<'_, '_, '_>,
    r: &DiagnosedRecord,
    f: &Family<'_>,
    h: &HarmonicEvidence,
    name: &str,
) {
    let step = r.diagnosis().spectrum.frequency_step_hz;
    let half = BackgroundWindow::default().half_width_hz(f.e.nominal_hz, step);
    let threshold = 10f64.powf(r.config().detection_db() / 20.0);
    let nominal = h.order as f64 * f.e.nominal_hz;
    let (a, b) = ((nominal - half).max(0.0), (nominal + half).min(area.top_hz));
    for (value, dash, class) in [
        (h.background, None, "background"),
        (h.background * threshold, Some("2 3"), "threshold"),
    ] {
        o.line(
            area.at(a, value),
            area.at(b, value),
            Stroke {
                dash,
                ..f.solid(1.6)
            },
            class,
            &[("data-label", name.to_owned())],
            Some(&format!(
                "{name}: {class} {value:.3e} over {a:.1}-{b:.1} {}",
                area.unit
            )),
        );
    }
}

/// What was found for harmonic `h`: the comb estimate, a triangle pointing at `h f̂`
/// from the top; the peak, filled when detected, open when below the threshold, grey
/// when attributed to another family.
fn found(
    o: &mut Overlay,
    area: &PlotArea<'_, '_, '_>,
    f: &Family<'_>,
    h: &HarmonicEvidence,
    name: &str,
) {
    let est = h.order as f64 * f.e.estimated_hz;
    if est <= area.top_hz {
        let xe = area.x(est);
        let t = area.top;
        o.polygon(
            &[(xe - 5.0, t), (xe + 5.0, t), (xe, t + 8.0)],
            Some(f.colour),
            f.solid(1.0),
            "marker estimated",
            Some(&format!("{name} estimated {est:.2} {}", area.unit)),
        );
    }
    let colour = f.colour;
    let (fill, ring, class, note) = match (h.line.detected, h.shared_with) {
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
        area.at(h.line.frequency_hz, h.line.amplitude),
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
            h.line.frequency_hz, area.unit, h.line.level_db
        )),
    );
}

/// Dotted markers at the verdict's harmonics above those searched, up to the top of
/// the axis.
fn not_searched(
    o: &mut Overlay,
    area: &PlotArea<'_, '_, '_>,
    f: &Family<'_>,
    labels: &mut Vec<Label>,
) {
    let searched = f.e.harmonics.last().map_or(0, |h| h.order);
    for order in searched + 1.. {
        let nominal = order as f64 * f.e.nominal_hz;
        if nominal > area.top_hz {
            break;
        }
        let name = f.name(order);
        let dotted = Stroke {
            dash: Some("1 3"),
            ..f.solid(1.0)
        };
        area.marker(
            o,
            nominal,
            &name,
            dotted,
            "marker nominal not-searched",
            "nominal, not searched",
        );
        labels.push(f.label(area.x(nominal), name, NOT_SEARCHED));
    }
}

/// The sidebands of the family (diamonds, filled when detected).
fn sidebands(o: &mut Overlay, area: &PlotArea<'_, '_, '_>, f: &Family<'_>) {
    let spacing = f.e.kind.sideband_line().map_or("", |l| l.name());
    for s in
        f.e.sidebands
            .iter()
            .filter(|s| s.line.frequency_hz <= area.top_hz)
    {
        let (cx, cy) = area.at(s.line.frequency_hz, s.line.amplitude);
        o.polygon(
            &[
                (cx, cy - 5.0),
                (cx + 4.0, cy),
                (cx, cy + 5.0),
                (cx - 4.0, cy),
            ],
            s.line.detected.then_some(f.colour),
            Stroke {
                opacity: 1.0,
                ..f.solid(1.3)
            },
            if s.line.detected {
                "sideband detected"
            } else {
                "sideband not-detected"
            },
            Some(&sideband_note(area, f, s, spacing)),
        );
    }
}

/// `BPFI + f_r sideband: 191.23 Hz, 7.1 dB (detected)`.
fn sideband_note(
    area: &PlotArea<'_, '_, '_>,
    f: &Family<'_>,
    s: &SidebandEvidence,
    spacing: &str,
) -> String {
    let sign = if s.offset < 0 { '−' } else { '+' };
    let n = s.offset.unsigned_abs();
    let k = if n == 1 { String::new() } else { n.to_string() };
    format!(
        "{} {sign} {k}{spacing} sideband: {:.2} {}, {:.1} dB{}",
        f.name(s.harmonic),
        s.line.frequency_hz,
        area.unit,
        s.line.level_db,
        if s.line.detected { " (detected)" } else { "" }
    )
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
    o.open("legend", &[]);
    Legend::new(o, (14.0, y))
        .line(1.3, Some("6 4"))
        .words("nominal")
        .triangle()
        .words("estimated")
        .dot(5.0, true)
        .words("line detected")
        .dot(4.0, false)
        .words("not detected")
        .diamond()
        .words("sideband")
        .line(1.6, None)
        .words("local background")
        .line(1.6, Some("2 3"))
        .words(&format!("threshold (+{detection_db:.0} dB)"));
    o.close();
}
