//! The fast kurtogram of a diagnosed record as a map: level (rows, 0 at the top) by
//! frequency, each band coloured by its spectral kurtosis (viridis, with a colour bar),
//! the band the diagnosis used outlined, and the kurtogram's overall maximum marked.

use diagnostics::diagnosis::BandSource;
use diagnostics::kurtogram::Kurtogram;
use plotters::prelude::*;

use super::figures::{
    draw_axes, level_label, linear, mesh, pixel, plot_box, INK, LABEL_PX, SUBTITLE_PX, TITLE_PX,
    WIDTH,
};
use super::overlay::{Anchor, Overlay, Stroke};
use super::record::DiagnosedRecord;
use crate::plot::{LabelledAxis, TickAxis};
use crate::Error;

const HEIGHT: u32 = 470;
const COLOUR_BAR_WIDTH: u32 = 130;
const MARGIN_TOP: u32 = 78;
const MARGIN_BOTTOM: u32 = 14;
const X_LABELS: u32 = 48;

/// Viridis (matplotlib's default colour map) at 9 evenly spaced stops.
const VIRIDIS: [(u8, u8, u8); 9] = [
    (68, 1, 84),
    (71, 44, 122),
    (59, 81, 139),
    (44, 113, 142),
    (33, 144, 141),
    (39, 173, 129),
    (92, 200, 99),
    (170, 220, 50),
    (253, 231, 37),
];

/// The colour of `t` in `[0, 1]` (clamped), linear between the stops.
fn viridis(t: f64) -> (u8, u8, u8) {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let pos = t * (VIRIDIS.len() - 1) as f64;
    let i = (pos.floor() as usize).min(VIRIDIS.len() - 2);
    let w = pos - i as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + w * (f64::from(b) - f64::from(a))).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    (mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The row of `k` whose level is `level`.
fn row_of(k: &Kurtogram, level: f64) -> Option<usize> {
    k.levels.iter().position(|l| (l - level).abs() < 1e-9)
}

/// Draws the kurtogram of `r` (`None` when the diagnosis computed none).
pub(super) fn figure(r: &DiagnosedRecord) -> Result<Option<String>, Error> {
    let d = r.diagnosis();
    let Some(k) = &d.kurtogram else {
        return Ok(None);
    };
    let nyquist = k.fs / 2.0;
    let rows = k.rows.len() as f64;
    let k_max = k.rows.iter().flatten().copied().fold(0.0, f64::max);
    let k_top = if k_max > 0.0 { k_max } else { 1.0 };
    // Row r spans [rows − r − 1, rows − r]: level 0 at the top.
    let y_of = |row: usize| rows - row as f64 - 1.0;
    let level_ticks: Vec<(f64, String)> = k
        .levels
        .iter()
        .enumerate()
        .map(|(row, &l)| (y_of(row) + 0.5, level_label(l)))
        .collect();
    // The narrowest band the rule allowed, when it chose from the kurtogram.
    let min_width = match (
        &d.band.source,
        r.config().kurtogram_rule(&d.fault_frequencies),
    ) {
        (BandSource::Kurtogram { .. }, Ok(rule)) => {
            rule.min_bandwidth_hz().map_or(String::new(), |w| {
                format!(" (bands at least {w:.0} Hz wide)")
            })
        }
        _ => String::new(),
    };
    let mut overlay = Overlay::default();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (WIDTH, HEIGHT)).into_drawing_area();
        root.fill(&WHITE)?;
        let (map_area, bar_area) = root.split_horizontally(WIDTH - COLOUR_BAR_WIDTH);
        let mut chart = ChartBuilder::on(&map_area)
            .margin_top(MARGIN_TOP)
            .margin_bottom(MARGIN_BOTTOM)
            .margin_left(12)
            .margin_right(8)
            .x_label_area_size(X_LABELS)
            .y_label_area_size(72)
            .build_cartesian_2d(
                TickAxis::new(0.0, nyquist, 10),
                LabelledAxis::new(0.0, rows, level_ticks),
            )?;
        draw_axes(
            &mut chart,
            "frequency (Hz)",
            "level k (bands fs/2^(k+1) wide)",
        )?;
        let (left, top, right, bottom) = plot_box(&chart);
        // The cells, drawn crisp so that neighbours leave no seam.
        overlay.open("kurtogram", &[("shape-rendering", "crispEdges".into())]);
        for (row, values) in k.rows.iter().enumerate() {
            let width = nyquist / values.len() as f64;
            for (i, &v) in values.iter().enumerate() {
                let a = pixel(&chart, (i as f64 * width, y_of(row) + 1.0));
                let b = pixel(&chart, ((i + 1) as f64 * width, y_of(row)));
                overlay.rect(a, b, viridis(v / k_top));
            }
        }
        overlay.close();
        let box_of = |lo: f64, hi: f64, row: Option<usize>| {
            let (y_lo, y_hi) = row.map_or((0.0, rows), |r| (y_of(r), y_of(r) + 1.0));
            (pixel(&chart, (lo, y_hi)), pixel(&chart, (hi, y_lo)))
        };
        // The overall maximum: a cross in its cell.
        let best = &k.best;
        let (a, b) = box_of(best.low_hz, best.high_hz, Some(best.row));
        let c = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
        let white = Stroke {
            colour: (255, 255, 255),
            width: 2.0,
            dash: None,
            opacity: 1.0,
        };
        overlay.line(
            (c.0 - 5.0, c.1 - 5.0),
            (c.0 + 5.0, c.1 + 5.0),
            white,
            "maximum",
            &[],
            None,
        );
        overlay.line(
            (c.0 - 5.0, c.1 + 5.0),
            (c.0 + 5.0, c.1 - 5.0),
            white,
            "maximum",
            &[],
            None,
        );
        // The band used: its cell (kurtogram), or a dashed box over every level.
        let (row, dash, what) = match &d.band.source {
            BandSource::Kurtogram { level, .. } => (row_of(k, *level), None, "chosen band"),
            BandSource::Fixed => (None, Some("6 4"), "fixed band"),
            BandSource::Fallback { .. } => (None, Some("6 4"), "fallback band"),
        };
        let (a, b) = box_of(d.band.low_hz, d.band.high_hz, row);
        let (a, b) = (
            (a.0.max(left), a.1.max(top)),
            (b.0.min(right), b.1.min(bottom)),
        );
        overlay.outline(
            a,
            b,
            Stroke {
                width: 4.0,
                ..white
            },
            "band-halo",
        );
        overlay.outline(
            a,
            b,
            Stroke {
                colour: (214, 39, 40),
                width: 2.0,
                dash,
                opacity: 1.0,
            },
            "band chosen",
        );
        overlay.text(
            (left, top - 9.0),
            Anchor::Start,
            LABEL_PX,
            INK,
            &format!(
                "red box: {what} {:.0}–{:.0} Hz{min_width} · ✕: maximum SK {:.2} at level {}, {:.0}–{:.0} Hz",
                d.band.low_hz,
                d.band.high_hz,
                best.kurtosis,
                level_label(best.level),
                best.low_hz,
                best.high_hz
            ),
            "legend",
        );

        // Colour bar, its axis on the right.
        let mut bar = ChartBuilder::on(&bar_area)
            .margin_top(MARGIN_TOP)
            .margin_bottom(MARGIN_BOTTOM + X_LABELS)
            .margin_left(10)
            .right_y_label_area_size(64)
            .build_cartesian_2d(linear(0.0, 1.0), TickAxis::new(0.0, k_top, 6))?;
        mesh(&mut bar)
            .disable_mesh()
            .disable_x_axis()
            .y_desc("spectral kurtosis")
            .draw()?;
        let steps = 64;
        overlay.open("colour-bar", &[("shape-rendering", "crispEdges".into())]);
        for i in 0..steps {
            let (a, b) = (i as f64 / steps as f64, (i + 1) as f64 / steps as f64);
            overlay.rect(
                pixel(&bar, (0.0, b * k_top)),
                pixel(&bar, (1.0, a * k_top)),
                viridis(0.5 * (a + b)),
            );
        }
        overlay.close();
        root.present()?;
    }
    let title = format!("{} — fast kurtogram", r.recording().name());
    overlay.text((12.0, 24.0), Anchor::Start, TITLE_PX, INK, &title, "title");
    overlay.text(
        (12.0, 44.0),
        Anchor::Start,
        SUBTITLE_PX,
        INK,
        &format!(
            "spectral kurtosis of the complex envelope of each band (Antoni 2007), fs {} Hz, {} levels",
            k.fs, k.nlevel
        ),
        "subtitle",
    );
    Ok(Some(overlay.apply(out, &title)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn viridis_runs_from_purple_to_yellow() {
        assert_eq!(viridis(0.0), (68, 1, 84));
        assert_eq!(viridis(1.0), (253, 231, 37));
        assert_eq!(viridis(0.5), (33, 144, 141));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        assert_eq!(viridis(2.0), viridis(1.0));
        assert_eq!(
            (level_label(0.0), level_label(3f64.log2())),
            ("0".into(), "1.6".into())
        );
    }
}
