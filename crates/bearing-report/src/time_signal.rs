//! The time signal of a diagnosed record: the raw samples and the signal band-passed
//! to the chosen band (the same zero-phase Butterworth filter as the diagnosis), over
//! the first [`FigureOptions::time_window_s`], with dashed lines one impact period
//! `T = 1/f̂` apart (`f̂` the comb estimate of the verdict's family), starting at the
//! largest band-passed sample of the first period.

use diagnostics::spectrum::SpectrumPlanner;
use plotters::prelude::*;

use super::figures::{
    draw_axes, family_colour, pixel, plot_box, verdict_text, FigureOptions, INK, LABEL_PX,
    SUBTITLE_PX, TITLE_PX, WIDTH,
};
use super::overlay::{Anchor, Overlay, Stroke};
use super::record::DiagnosedRecord;
use crate::plot::{min_max_points, TickAxis};
use crate::Error;

const HEIGHT: u32 = 560;
const HEADER: u32 = 52;

/// Draws the time signal of `r`.
pub(super) fn figure(r: &DiagnosedRecord, opts: &FigureOptions) -> Result<String, Error> {
    let rec = r.recording();
    let d = r.diagnosis();
    let fs = rec.sample_rate_hz();
    let filtered = r
        .config()
        .demodulation()
        .apply(&mut SpectrumPlanner::new(), rec.samples(), fs, &d.band)?
        .filtered;
    let n = ((opts.time_window_s() * fs).ceil() as usize).clamp(2, rec.samples().len());
    let t_ms: Vec<f64> = (0..n).map(|i| 1e3 * i as f64 / fs).collect();
    let t_end = t_ms[n - 1];
    // Impact period of the verdict's family and the first impact.
    let period = d.verdict.fault_kind().and_then(|kind| {
        let e = d.evidence_for(kind)?;
        let t_ms = 1e3 / e.estimated_hz;
        let first = (t_ms * 1e-3 * fs).ceil() as usize;
        let i0 =
            (0..first.min(n)).max_by(|&a, &b| filtered[a].abs().total_cmp(&filtered[b].abs()))?;
        Some((kind, t_ms, t_ms_of(i0, fs)))
    });
    let panels = [
        (format!("raw signal ({})", rec.unit()), &rec.samples()[..n]),
        (
            format!(
                "band-passed {:.0}–{:.0} Hz (order-{} Butterworth, zero-phase)",
                d.band.low_hz,
                d.band.high_hz,
                r.config().filter_order()
            ),
            &filtered[..n],
        ),
    ];
    let mut overlay = Overlay::default();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let (_, body) = root.split_vertically(HEADER);
        for ((title, y), area) in panels.iter().zip(body.split_evenly((2, 1))) {
            let m = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let m = if m > 0.0 { 1.05 * m } else { 1.0 };
            let mut chart = ChartBuilder::on(&area)
                .margin_top(26)
                .margin_bottom(6)
                .margin_left(12)
                .margin_right(24)
                .x_label_area_size(48)
                .y_label_area_size(92)
                .build_cartesian_2d(TickAxis::new(0.0, t_end, 10), TickAxis::new(-m, m, 4))?;
            draw_axes(
                &mut chart,
                "time (ms)",
                &format!("acceleration ({})", rec.unit()),
            )?;
            let (left, top, right, bottom) = plot_box(&chart);
            chart.draw_series(LineSeries::new(
                min_max_points(&t_ms, y, (0.0, t_end), (right - left) as usize),
                RGBColor(40, 40, 40).stroke_width(1),
            ))?;
            overlay.text(
                (left, top - 8.0),
                Anchor::Start,
                SUBTITLE_PX,
                INK,
                title,
                "panel-title",
            );
            if let Some((kind, t, t0)) = period {
                let colour = family_colour(kind);
                let mut k = 0.0;
                while t0 + k * t <= t_end {
                    let xp = pixel(&chart, (t0 + k * t, 0.0)).0;
                    overlay.line(
                        (xp, top),
                        (xp, bottom),
                        Stroke {
                            colour,
                            width: 1.2,
                            dash: Some("5 4"),
                            opacity: 0.85,
                        },
                        "marker period",
                        &[("data-ms", format!("{}", t0 + k * t))],
                        None,
                    );
                    k += 1.0;
                }
            }
        }
        root.present()?;
    }
    let title = format!(
        "{} — verdict {}",
        rec.name(),
        verdict_text(d.verdict, d.grade)
    );
    let note = match period {
        Some((kind, t, _)) => {
            let name = kind.line().name();
            let f = 1e3 / t;
            format!(
                "dashed: impact period T = 1/{name} = 1/{f:.2} Hz = {t:.2} ms, from the largest band-passed sample of the first period"
            )
        }
        None => "no fault family found: no impact period marked".to_owned(),
    };
    overlay.text((12.0, 24.0), Anchor::Start, TITLE_PX, INK, &title, "title");
    overlay.text(
        (12.0, 44.0),
        Anchor::Start,
        LABEL_PX,
        INK,
        &note,
        "subtitle",
    );
    Ok(overlay.apply(out, &format!("{title}: time signal")))
}

fn t_ms_of(i: usize, fs: f64) -> f64 {
    1e3 * i as f64 / fs
}
