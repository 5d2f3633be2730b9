//! SVG figures: stacked time-series panels, spectra with harmonic markers, and curves
//! (e.g. amplitude versus defect angle).
//!
//! Figures are drawn with plotters' SVG backend and *no* font library: text is written as
//! SVG `<text>` elements (sans-serif) and laid out by the browser, so nothing depends on
//! system fonts. Every function returns the SVG document as a `String`; [`save_svg`] writes
//! it to a file.
//!
//! ```
//! use bearing_vibration::plot::{self, Panel};
//! let t: Vec<f64> = (0..200).map(|i| i as f64 * 1e-3).collect();
//! let y: Vec<f64> = t.iter().map(|t| (60.0 * t).sin()).collect();
//! let svg = plot::time_panels(
//!     "Demo",
//!     "acceleration (m/s²)",
//!     &[Panel { title: "sine".into(), x: &t, y: &y, markers: vec![] }],
//! )?;
//! assert!(svg.starts_with("<svg"));
//! # Ok::<(), bearing_vibration::Error>(())
//! ```

use std::path::Path;

use plotters::prelude::*;

use crate::Error;

/// One panel: a curve `y(x)` and optional vertical markers (position, label).
#[derive(Debug, Clone)]
pub struct Panel<'a> {
    /// Panel title, e.g. `"defect at 270°"`.
    pub title: String,
    /// Abscissae (time in s or frequency in Hz).
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
    /// Vertical dashed markers at these abscissae, with their labels (e.g. `"BPFO"`).
    pub markers: Vec<(f64, String)>,
}

/// A labelled curve for [`curves`].
#[derive(Debug, Clone)]
pub struct Curve<'a> {
    /// Legend label.
    pub label: String,
    /// Abscissae.
    pub x: &'a [f64],
    /// Ordinates.
    pub y: &'a [f64],
}

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

fn plot_err<E: std::fmt::Display>(e: E) -> Error {
    Error::Plot(e.to_string())
}

fn range(v: &[f64]) -> (f64, f64) {
    let (lo, hi) = v
        .iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    if !lo.is_finite() {
        (0.0, 1.0)
    } else if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0))
    }
}

/// Tick label: 3 significant digits in scientific notation, exact 0 for round-off
/// residues below 1e-9 of the axis scale.
fn tick(v: f64, scale: f64) -> String {
    if v.abs() <= 1e-9 * scale {
        "0".to_owned()
    } else {
        format!("{v:.2e}")
    }
}

fn check_panel(x: &[f64], y: &[f64]) -> Result<(), Error> {
    if x.len() != y.len() || x.is_empty() {
        return Err(Error::InvalidParameter {
            name: "panel",
            value: format!("x.len() = {}, y.len() = {}", x.len(), y.len()),
            reason: "x and y must be non-empty and of equal length".into(),
        });
    }
    Ok(())
}

/// Stacked panels sharing a y label (one panel per row), e.g. the time response at four
/// defect angles (the paper's Fig. 4) or envelope spectra with BPFO harmonics marked
/// (Fig. 5). Each panel has its own y range (symmetric about 0 when the data change
/// sign) and shows its markers as dashed vertical lines.
///
/// # Errors
/// [`Error::InvalidParameter`] if a panel has empty or unequal `x`/`y`;
/// [`Error::Plot`] if drawing fails.
pub fn time_panels(title: &str, y_label: &str, panels: &[Panel<'_>]) -> Result<String, Error> {
    stacked(title, "time (s)", y_label, panels)
}

/// As [`time_panels`] with frequency on the x axis (`"frequency (Hz)"`).
///
/// # Errors
/// As [`time_panels`].
pub fn spectrum_panels(title: &str, y_label: &str, panels: &[Panel<'_>]) -> Result<String, Error> {
    stacked(title, "frequency (Hz)", y_label, panels)
}

fn stacked(
    title: &str,
    x_label: &str,
    y_label: &str,
    panels: &[Panel<'_>],
) -> Result<String, Error> {
    for p in panels {
        check_panel(p.x, p.y)?;
    }
    let rows = panels.len().max(1) as u32;
    let (w, h) = (900u32, 60 + 210 * rows);
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let root = root.titled(title, ("sans-serif", 22)).map_err(plot_err)?;
        let areas = root.split_evenly((rows as usize, 1));
        for (i, (p, area)) in panels.iter().zip(areas.iter()).enumerate() {
            let (x0, x1) = range(p.x);
            let (mut y0, mut y1) = range(p.y);
            if y0 < 0.0 && y1 > 0.0 {
                let m = y0.abs().max(y1);
                (y0, y1) = (-m, m);
            } else if y0 >= 0.0 {
                y0 = 0.0;
            }
            let pad = 0.05 * (y1 - y0);
            let mut chart = ChartBuilder::on(area)
                .caption(&p.title, ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(36)
                .y_label_area_size(80)
                .build_cartesian_2d(x0..x1, (y0 - if y0 < 0.0 { pad } else { 0.0 })..(y1 + pad))
                .map_err(plot_err)?;
            let scale = y0.abs().max(y1.abs());
            chart
                .configure_mesh()
                .x_desc(x_label)
                .y_desc(y_label)
                .y_label_formatter(&|v| tick(*v, scale))
                .light_line_style(WHITE.mix(0.0))
                .draw()
                .map_err(plot_err)?;
            let color = PALETTE[i % PALETTE.len()];
            chart
                .draw_series(LineSeries::new(
                    p.x.iter().zip(p.y).map(|(&a, &b)| (a, b)),
                    color.stroke_width(1),
                ))
                .map_err(plot_err)?;
            for (k, (xm, label)) in p.markers.iter().enumerate() {
                if *xm < x0 || *xm > x1 {
                    continue;
                }
                let style = BLACK.mix(0.5).stroke_width(1);
                let top = y1 + pad;
                // dashed line drawn as short segments
                let n = 40;
                let bottom = if y0 < 0.0 { y0 - pad } else { 0.0 };
                let seg = (top - bottom) / n as f64;
                chart
                    .draw_series((0..n).step_by(2).map(|j| {
                        let a = bottom + j as f64 * seg;
                        PathElement::new(vec![(*xm, a), (*xm, a + seg)], style)
                    }))
                    .map_err(plot_err)?;
                // stagger labels so neighbouring markers stay legible
                let yl = top - (0.08 + 0.1 * (k % 3) as f64) * (top - bottom);
                chart
                    .draw_series(std::iter::once(Text::new(
                        label.clone(),
                        (*xm, yl),
                        ("sans-serif", 12).into_font().color(&BLACK),
                    )))
                    .map_err(plot_err)?;
            }
        }
        root.present().map_err(plot_err)?;
    }
    Ok(out)
}

/// Several labelled curves on one chart with markers at the data points and a legend, e.g.
/// BPFO amplitude versus defect angle for two bearings.
///
/// # Errors
/// As [`time_panels`].
pub fn curves(
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Curve<'_>],
) -> Result<String, Error> {
    for c in series {
        check_panel(c.x, c.y)?;
    }
    let all_x: Vec<f64> = series.iter().flat_map(|c| c.x.iter().copied()).collect();
    let all_y: Vec<f64> = series.iter().flat_map(|c| c.y.iter().copied()).collect();
    let (x0, x1) = range(&all_x);
    let (y0, y1) = range(&all_y);
    let y0 = y0.min(0.0);
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, (900, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(90)
            .build_cartesian_2d(x0..x1, y0..(y1 + 0.08 * (y1 - y0)))
            .map_err(plot_err)?;
        let scale = y0.abs().max(y1.abs());
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .y_label_formatter(&|v| tick(*v, scale))
            .draw()
            .map_err(plot_err)?;
        for (i, c) in series.iter().enumerate() {
            let color = PALETTE[i % PALETTE.len()];
            let pts: Vec<(f64, f64)> = c.x.iter().zip(c.y).map(|(&a, &b)| (a, b)).collect();
            chart
                .draw_series(LineSeries::new(pts.clone(), color.stroke_width(2)))
                .map_err(plot_err)?
                .label(c.label.clone())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            chart
                .draw_series(pts.into_iter().map(|p| Circle::new(p, 3, color.filled())))
                .map_err(plot_err)?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperMiddle)
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(plot_err)?;
        root.present().map_err(plot_err)?;
    }
    Ok(out)
}

/// Writes an SVG document to `path`.
///
/// # Errors
/// [`Error::Io`] if the file cannot be written.
pub fn save_svg(path: impl AsRef<Path>, svg: &str) -> Result<(), Error> {
    std::fs::write(path, svg)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn svg_contains_text_and_markers() {
        let x: Vec<f64> = (0..100).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|v| v * v).collect();
        let svg = spectrum_panels(
            "T",
            "amp",
            &[Panel {
                title: "p".into(),
                x: &x,
                y: &y,
                markers: vec![(50.0, "BPFO".into())],
            }],
        )
        .unwrap();
        assert!(svg.contains("<text") && svg.contains("BPFO") && svg.ends_with("</svg>\n"));
        let bad = curves(
            "c",
            "x",
            "y",
            &[Curve {
                label: "a".into(),
                x: &x,
                y: &y[..3],
            }],
        );
        assert!(matches!(bad, Err(Error::InvalidParameter { .. })));
    }
}
