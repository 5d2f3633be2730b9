//! The figures of a diagnosed record ([`Figures`]) and the options they are drawn with
//! ([`FigureOptions`]), with the style every figure shares: 900 px wide, 13 px tick
//! labels and 14.5 px axis titles (readable at the width a docs page shows them), a
//! light grid at the ticks, plain tick labels ([`crate::plot`]), one colour per fault
//! family.

use std::path::{Path, PathBuf};

use bearing_kinematics::check;
use diagnostics::diagnosis::{Grade, Verdict};
use diagnostics::frequencies::FaultKind;
use plotters::chart::MeshStyle;
use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::record::DiagnosedRecord;
use super::{envelope, kurtogram_map, order_spectrum, time_signal};
use crate::plot;
use crate::Error;

/// Width of every figure, px.
pub(super) const WIDTH: u32 = 900;
/// Font sizes in plotters' units (the SVG backend writes `size / 1.24` px).
pub(super) const TICK_FONT: f64 = 16.0;
/// Axis titles.
pub(super) const DESC_FONT: f64 = 18.0;
/// Title, subtitle and label sizes of the overlay, px.
pub(super) const TITLE_PX: f64 = 17.0;
/// Subtitle.
pub(super) const SUBTITLE_PX: f64 = 13.0;
/// Marker labels and legend.
pub(super) const LABEL_PX: f64 = 12.5;
/// Text colour.
pub(super) const INK: (u8, u8, u8) = (30, 30, 30);
/// Shaft and cage lines.
pub(super) const GREY: (u8, u8, u8) = (110, 110, 110);

/// The colour of a fault family: outer blue, inner red, ball green.
pub(super) fn family_colour(kind: FaultKind) -> (u8, u8, u8) {
    let RGBColor(r, g, b) = match kind {
        FaultKind::Outer => plot::PALETTE[0],
        FaultKind::Inner => plot::PALETTE[1],
        FaultKind::Ball => plot::PALETTE[2],
    };
    (r, g, b)
}

/// `"outer (clear)"`: the verdict and grade as the command line prints them.
pub(super) fn verdict_text(v: Verdict, g: Grade) -> String {
    format!("{} ({})", v.name(), g.name())
}

/// `1`, `1.6`: a kurtogram level to one decimal, without a trailing `.0`.
pub(super) fn level_label(level: f64) -> String {
    let t = format!("{level:.1}");
    t.strip_suffix(".0").map_or(t.clone(), str::to_owned)
}

/// `"g²"`, `"(m/s²)²"`.
pub(super) fn squared(unit: &str) -> String {
    if unit.chars().all(char::is_alphanumeric) {
        format!("{unit}²")
    } else {
        format!("({unit})²")
    }
}

/// The mesh of `chart` in the figures' style: plain tick labels and axis titles at the
/// figures' font sizes, a light grid at the ticks; add titles and `.draw()`.
pub(super) fn mesh<'a, 'b, X, Y>(
    chart: &'b mut ChartContext<'a, SVGBackend<'a>, Cartesian2d<X, Y>>,
) -> MeshStyle<'a, 'b, X, Y, SVGBackend<'a>>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut m = chart.configure_mesh();
    m.label_style(("sans-serif", TICK_FONT).into_font().color(&BLACK))
        .axis_desc_style(("sans-serif", DESC_FONT).into_font().color(&BLACK))
        .bold_line_style(BLACK.mix(0.07))
        .light_line_style(TRANSPARENT);
    m
}

/// Draws the axes of `chart` ([`mesh`]) with titles `x_desc` and `y_desc`.
pub(super) fn draw_axes<'a, X, Y>(
    chart: &mut ChartContext<'a, SVGBackend<'a>, Cartesian2d<X, Y>>,
    x_desc: &str,
    y_desc: &str,
) -> Result<(), Error>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    mesh(chart).x_desc(x_desc).y_desc(y_desc).draw()?;
    Ok(())
}

/// The pixel rectangle `(left, top, right, bottom)` of a chart's plotting area.
pub(super) fn plot_box<X: Ranged, Y: Ranged>(
    chart: &ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>,
) -> (f64, f64, f64, f64) {
    let (x, y) = chart.plotting_area().get_pixel_range();
    (
        f64::from(x.start),
        f64::from(y.start),
        f64::from(x.end - 1),
        f64::from(y.end - 1),
    )
}

/// The pixel position of data point `p` on `chart`, plotters' own mapping.
pub(super) fn pixel<X, Y>(
    chart: &ChartContext<'_, SVGBackend<'_>, Cartesian2d<X, Y>>,
    p: (f64, f64),
) -> (f64, f64)
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let (x, y) = chart.as_coord_spec().translate(&p);
    (f64::from(x), f64::from(y))
}

/// A plain linear axis, e.g. a colour bar's (for `build_cartesian_2d`).
pub(super) fn linear(lo: f64, hi: f64) -> RangedCoordf64 {
    (lo..hi).into()
}

/// How the figures of a record are drawn. `Default`: frequencies up to
/// 5 × max(BPFO, BPFI, BSF) of the record, the first 0.1 s of the time signal, the dB
/// range of the record's own spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FigureOptions {
    max_frequency_hz: Option<f64>,
    time_window_s: f64,
    db_range: Option<(f64, f64)>,
}

impl Default for FigureOptions {
    fn default() -> Self {
        Self {
            max_frequency_hz: None,
            time_window_s: 0.1,
            db_range: None,
        }
    }
}

impl FigureOptions {
    /// Sets the top of the envelope spectrum's frequency axis, Hz (`None`: 5 × the
    /// highest fault frequency of the record).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a value that is not finite and positive.
    pub fn with_max_frequency_hz(mut self, max_frequency_hz: Option<f64>) -> Result<Self, Error> {
        self.max_frequency_hz = max_frequency_hz
            .map(|f| check::positive("max_frequency_hz", f))
            .transpose()?;
        Ok(self)
    }

    /// Sets the length of the time signal shown, s (the record's start).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a value that is not finite and positive.
    pub fn with_time_window_s(mut self, time_window_s: f64) -> Result<Self, Error> {
        self.time_window_s = check::positive("time_window_s", time_window_s)?;
        Ok(self)
    }

    /// Sets the level range of the dB envelope spectrum, dB (`None`: the record's own).
    ///
    /// # Errors
    /// [`Error::Parameter`] for a bound that is not finite, [`Error::DbRange`]
    /// unless `low_db < high_db`.
    pub fn with_db_range(mut self, db_range: Option<(f64, f64)>) -> Result<Self, Error> {
        if let Some((lo, hi)) = db_range {
            check::finite("low_db", lo)?;
            check::finite("high_db", hi)?;
            if lo >= hi {
                return Err(Error::DbRange {
                    low_db: lo,
                    high_db: hi,
                });
            }
        }
        self.db_range = db_range;
        Ok(self)
    }

    /// The top of the frequency axis, Hz (`None`: automatic).
    pub fn max_frequency_hz(&self) -> Option<f64> {
        self.max_frequency_hz
    }
    /// The time window, s.
    pub fn time_window_s(&self) -> f64 {
        self.time_window_s
    }
    /// The dB range (`None`: automatic).
    pub fn db_range(&self) -> Option<(f64, f64)> {
        self.db_range
    }

    /// These options with the axes `records` have in common, so that their figures can
    /// be compared side by side: the largest frequency axis and the union of the dB
    /// ranges (the options' own values where set). Linear amplitudes keep their own
    /// scales (a model and a rig differ by orders of magnitude).
    pub fn shared(&self, records: &[&DiagnosedRecord]) -> Self {
        let max_frequency_hz = self.max_frequency_hz.or_else(|| {
            records
                .iter()
                .map(|r| envelope::default_max_frequency_hz(r.diagnosis()))
                .reduce(f64::max)
        });
        let db_range = self.db_range.or_else(|| {
            records
                .iter()
                .map(|r| envelope::db_limits(r, max_frequency_hz))
                .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))
        });
        Self {
            max_frequency_hz,
            db_range,
            ..*self
        }
    }
}

/// The SVG figures of one diagnosed record.
#[derive(Debug, Clone, PartialEq)]
pub struct Figures {
    /// The (squared) envelope spectrum of the chosen band, linear amplitudes, with the
    /// fault lines and harmonics marked, the lines found, the sidebands, the local
    /// background and the detection threshold; verdict and grade in the title.
    pub envelope_spectrum: String,
    /// The same in dB re 1 unit².
    pub envelope_spectrum_db: String,
    /// The fast kurtogram (level × frequency, coloured by spectral kurtosis) with the
    /// chosen band outlined, when one was computed.
    pub kurtogram: Option<String>,
    /// The raw and the band-passed signal with the impact period of the verdict's
    /// family marked.
    pub time_signal: String,
    /// For an order-tracked record ([`super::Recording::with_shaft_angle`]): the
    /// envelope order spectrum with the fault orders marked, shown in place of the
    /// envelope spectra.
    pub order_spectrum: Option<String>,
}

impl Figures {
    /// Draws every figure of `record`.
    ///
    /// # Errors
    /// As [`DiagnosedRecord::figures`].
    pub fn draw(record: &DiagnosedRecord, options: &FigureOptions) -> Result<Self, Error> {
        Ok(Self {
            envelope_spectrum: envelope::figure(record, options, envelope::Scale::Linear)?,
            envelope_spectrum_db: envelope::figure(record, options, envelope::Scale::Decibel)?,
            kurtogram: kurtogram_map::figure(record)?,
            time_signal: time_signal::figure(record, options)?,
            order_spectrum: order_spectrum::figure(record)?,
        })
    }

    /// The figures with their names: `envelope_spectrum`, `envelope_spectrum_db` (for an
    /// order-tracked record `order_spectrum` instead), `kurtogram` (when there is one),
    /// `time_signal`.
    pub fn named(&self) -> Vec<(&'static str, &str)> {
        let mut v = match &self.order_spectrum {
            Some(o) => vec![("order_spectrum", o.as_str())],
            None => vec![
                ("envelope_spectrum", self.envelope_spectrum.as_str()),
                ("envelope_spectrum_db", self.envelope_spectrum_db.as_str()),
            ],
        };
        if let Some(k) = &self.kurtogram {
            v.push(("kurtogram", k.as_str()));
        }
        v.push(("time_signal", self.time_signal.as_str()));
        v
    }

    /// Writes every figure to `dir/<stem>_<name>.svg` (the folder is created) and
    /// returns the paths.
    ///
    /// # Errors
    /// [`Error::Io`] if the folder cannot be created or a file written.
    pub fn write(&self, dir: &Path, stem: &str) -> Result<Vec<PathBuf>, Error> {
        std::fs::create_dir_all(dir)?;
        self.named()
            .into_iter()
            .map(|(name, svg)| {
                let p = dir.join(format!("{stem}_{name}.svg"));
                plot::save_svg(&p, svg)?;
                Ok(p)
            })
            .collect()
    }
}
