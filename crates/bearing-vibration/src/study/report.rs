//! Report writing: the paper study's text table, data files (CSV or NPY) and SVG figures,
//! the CWRU validation's text table, the positions figure, and the verdict and grade names
//! used in text and JSON output.

use std::path::{Path, PathBuf};

use diagnostics::frequencies::FaultKind;

use super::cwru::{CwruValidation, PositionRow, VERDICTS};
use super::paper::{AngleRow, PresetStudy};
use crate::scenario::ScenarioResult;
use crate::{io, plot, Error};

/// Formats a preset's table as fixed-width text.
pub fn format_table(study: &PresetStudy) -> String {
    let mut s = format!(
        "preset {} — BPFO {:.2} Hz, FTF {:.2} Hz, shaft {:.2} Hz; band {:.0}-{:.0} Hz\n",
        study.preset,
        study.frequencies.bpfo,
        study.frequencies.ftf,
        study.frequencies.shaft,
        study.table.first().map_or(0.0, |r| r.band_hz.0),
        study.table.first().map_or(0.0, |r| r.band_hz.1),
    );
    s.push_str(
        "angle°   peak m/s²    rms m/s²   kurt  BPFO exp  BPFO det    A(BPFO)   A(2xBPFO)   A(3xBPFO)  SNR1  SNR2  SNR3\n",
    );
    for r in &study.table {
        s.push_str(&format!(
            "{:>6.0} {:>11.4e} {:>11.4e} {:>6.2} {:>9.2} {:>9.2} {:>10.3e} {:>11.3e} {:>11.3e} {:>5.1} {:>5.1} {:>5.1}\n",
            r.defect_deg,
            r.peak_accel,
            r.rms,
            r.kurtosis,
            r.bpfo_expected_hz,
            r.bpfo_detected_hz,
            r.bpfo_amplitude,
            r.bpfo2_amplitude,
            r.bpfo3_amplitude,
            r.bpfo_snr,
            r.bpfo2_snr,
            r.bpfo3_snr
        ));
    }
    s
}

/// File format of the data written by [`write_paper_outputs`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DataFormat {
    /// CSV with a header line.
    Csv,
    /// NumPy `.npy` (2-D, one column per quantity; column names in the module docs).
    Npy,
}

/// Writes, for each preset, into `dir`:
///
/// * `signal_<preset>_<deg>.{csv,npy}`: columns `time_s, accel_x, accel_y` (m/s²);
/// * `envelope_spectrum_<preset>_<deg>.{csv,npy}`: columns `frequency_hz, amplitude`
///   (up to 1 kHz);
/// * `sweep_<preset>.csv`: the sweep rows; `table_<preset>.csv`: the table rows;
/// * `fig4_time_<preset>.svg` (vertical response at the table's angles, first 0.1 s after
///   settling), `fig5_envelope_<preset>.svg` (envelope spectra to 400 Hz with FTF, shaft,
///   BPFO, 2× and 3×BPFO marked), `sweep_<preset>.svg` (peak, RMS and BPFO amplitude
///   versus angle, each divided by its maximum over the sweep).
///
/// Returns the paths written.
///
/// # Errors
/// [`Error::Io`] if the folder cannot be created or a file written.
pub fn write_paper_outputs(
    studies: &[PresetStudy],
    dir: &Path,
    format: DataFormat,
) -> Result<Vec<PathBuf>, Error> {
    std::fs::create_dir_all(dir)?;
    let mut written = Vec::new();
    let ext = match format {
        DataFormat::Csv => "csv",
        DataFormat::Npy => "npy",
    };
    let write_cols = |path: &Path, cols: &[(&str, &[f64])]| -> Result<(), Error> {
        match format {
            DataFormat::Csv => Ok(io::write_csv(path, cols)?),
            DataFormat::Npy => {
                let c: Vec<&[f64]> = cols.iter().map(|(_, c)| *c).collect();
                Ok(io::write_npy_columns(path, &c)?)
            }
        }
    };
    for st in studies {
        for r in &st.results {
            let deg = first_defect_deg(r);
            let p = dir.join(format!("signal_{}_{deg:03.0}.{ext}", st.preset));
            write_cols(
                &p,
                &[
                    ("time_s", &r.signal.t),
                    ("accel_x", &r.signal.ax),
                    ("accel_y", &r.signal.ay),
                ],
            )?;
            written.push(p);
            let (f, a) = spectrum_up_to(&r.analysis.spectrum, 1000.0);
            let p = dir.join(format!("envelope_spectrum_{}_{deg:03.0}.{ext}", st.preset));
            write_cols(&p, &[("frequency_hz", &f), ("amplitude", &a)])?;
            written.push(p);
        }
        for (name, rows) in [("table", &st.table), ("sweep", &st.sweep)] {
            let col = |f: fn(&AngleRow) -> f64| rows.iter().map(f).collect::<Vec<f64>>();
            let cols = [
                ("defect_deg", col(|r| r.defect_deg)),
                ("peak_accel", col(|r| r.peak_accel)),
                ("rms", col(|r| r.rms)),
                ("kurtosis", col(|r| r.kurtosis)),
                ("bpfo_expected_hz", col(|r| r.bpfo_expected_hz)),
                ("bpfo_detected_hz", col(|r| r.bpfo_detected_hz)),
                ("bpfo_amplitude", col(|r| r.bpfo_amplitude)),
                ("bpfo2_amplitude", col(|r| r.bpfo2_amplitude)),
                ("bpfo3_amplitude", col(|r| r.bpfo3_amplitude)),
                ("bpfo_snr", col(|r| r.bpfo_snr)),
                ("bpfo2_snr", col(|r| r.bpfo2_snr)),
                ("bpfo3_snr", col(|r| r.bpfo3_snr)),
            ];
            let refs: Vec<(&str, &[f64])> = cols.iter().map(|(n, c)| (*n, c.as_slice())).collect();
            let p = dir.join(format!("{name}_{}.csv", st.preset));
            io::write_csv(&p, &refs)?;
            written.push(p);
        }
        for (name, svg) in paper_figures(st)? {
            let p = dir.join(name);
            plot::save_svg(&p, &svg)?;
            written.push(p);
        }
    }
    Ok(written)
}

/// The angle of a run's first defect (0 for a run without one), as the file names and
/// panel titles show it.
fn first_defect_deg(r: &ScenarioResult) -> f64 {
    r.defect_deg.first().copied().unwrap_or(0.0)
}

fn spectrum_up_to(s: &diagnostics::spectrum::Spectrum, f_max: f64) -> (Vec<f64>, Vec<f64>) {
    let n = s.bin_range(0.0, f_max).end.min(s.len());
    (
        (0..n).map(|k| s.frequency(k)).collect(),
        s.values[..n].to_vec(),
    )
}

/// The SVG figures of one preset: `(file name, svg)` for Fig. 4, Fig. 5 and (if the
/// sweep is not empty) the sweep (see [`write_paper_outputs`]).
///
/// # Errors
/// [`Error::Report`] if drawing fails.
pub fn paper_figures(st: &PresetStudy) -> Result<Vec<(String, String)>, Error> {
    let f = &st.frequencies;
    let mut time_data = Vec::new();
    let mut spec_data = Vec::new();
    for r in &st.results {
        let fs = r.signal.sample_rate_hz;
        let from = r.analysed_from;
        let to = (from + (0.1 * fs) as usize).min(r.signal.t.len());
        let deg = first_defect_deg(r);
        time_data.push((
            deg,
            r.signal.t[from..to].to_vec(),
            r.signal.ay[from..to].to_vec(),
        ));
        let (fr, a) = spectrum_up_to(&r.analysis.spectrum, 400.0);
        spec_data.push((deg, fr, a));
    }
    let time_panels: Vec<plot::Panel<'_>> = time_data
        .iter()
        .map(|(d, t, y)| plot::Panel {
            title: format!("defect at {d:.0}°"),
            x: t,
            y,
            markers: vec![],
        })
        .collect();
    let markers = plot::fault_markers(f, FaultKind::Outer, 3);
    let spec_panels: Vec<plot::Panel<'_>> = spec_data
        .iter()
        .map(|(d, fr, a)| plot::Panel {
            title: format!("defect at {d:.0}°"),
            x: fr,
            y: a,
            markers: markers.clone(),
        })
        .collect();
    let deg: Vec<f64> = st.sweep.iter().map(|r| r.defect_deg).collect();
    let norm = |v: Vec<f64>| {
        let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        v.into_iter()
            .map(|x| if m > 0.0 { x / m } else { x })
            .collect::<Vec<f64>>()
    };
    let peak = norm(st.sweep.iter().map(|r| r.peak_accel).collect());
    let rms = norm(st.sweep.iter().map(|r| r.rms).collect());
    let bpfo = norm(st.sweep.iter().map(|r| r.bpfo_amplitude).collect());
    let curves = [
        plot::Curve {
            label: "peak |ÿ| / max".into(),
            x: &deg,
            y: &peak,
        },
        plot::Curve {
            label: "RMS ÿ / max".into(),
            x: &deg,
            y: &rms,
        },
        plot::Curve {
            label: "envelope BPFO amplitude / max".into(),
            x: &deg,
            y: &bpfo,
        },
    ];
    let mut figures = vec![
        (
            format!("fig4_time_{}.svg", st.preset),
            plot::time_panels(
                &format!(
                    "{}: vertical inner-race acceleration (cf. paper Fig. 4)",
                    st.preset
                ),
                "ÿ (m/s²)",
                &time_panels,
            )?,
        ),
        (
            format!("fig5_envelope_{}.svg", st.preset),
            plot::spectrum_panels(
                &format!("{}: envelope spectra (cf. paper Fig. 5)", st.preset),
                "envelope amplitude",
                "m/s²",
                &plot::SpectrumScale::Linear,
                &spec_panels,
            )?,
        ),
    ];
    if !st.sweep.is_empty() {
        figures.push((
            format!("sweep_{}.svg", st.preset),
            plot::curves(
                &format!(
                    "{}: response versus defect angle (270° = load zone)",
                    st.preset
                ),
                "defect angle (deg)",
                "relative amplitude (ratio to the sweep maximum)",
                &curves,
            )?,
        ));
    }
    Ok(figures)
}

impl CwruValidation {
    /// The confusion table and the per-record grades as text.
    pub fn format(&self) -> String {
        let mut s = String::from(
            "record                      expected  verdict  grade            band (Hz)\n",
        );
        for r in &self.rows {
            s.push_str(&format!(
                "{:<27} {:<9} {:<8} {:<16} {:.0}-{:.0}{}\n",
                r.record.name,
                r.record.expected.name(),
                r.diagnosis.verdict.name(),
                r.diagnosis.grade.name(),
                r.diagnosis.band.low_hz,
                r.diagnosis.band.high_hz,
                if r.correct { "" } else { "   <-- wrong" }
            ));
        }
        s.push_str(
            "\nconfusion (rows: label, columns: verdict)\n          outer  inner   ball   none\n",
        );
        for (i, v) in VERDICTS.iter().enumerate() {
            s.push_str(&format!("{:<8}", v.name()));
            for c in self.confusion[i] {
                s.push_str(&format!(" {c:>6}"));
            }
            s.push('\n');
        }
        s.push_str(&format!(
            "\n{} of {} records diagnosed as labelled\n",
            self.correct(),
            self.rows.len()
        ));
        s
    }
}

/// SVG comparing measured positions with the model: BPFO envelope amplitude and RMS, each
/// divided by its value at 6:00 (270°), versus the position in the paper's convention.
///
/// # Errors
/// [`Error::Report`] if drawing fails; [`Error::NoReferencePosition`] if `measured` has no
/// 6:00 record or the two lists differ in length.
pub fn positions_figure(measured: &[PositionRow], model: &[AngleRow]) -> Result<String, Error> {
    let mut pairs: Vec<(&PositionRow, &AngleRow)> = measured
        .iter()
        .filter_map(|m| {
            model
                .iter()
                .find(|r| r.defect_deg == m.angle_deg)
                .map(|r| (m, r))
        })
        .collect();
    let reference = pairs
        .iter()
        .find(|(m, _)| m.angle_deg == 270.0)
        .copied()
        .ok_or(Error::NoReferencePosition {
            records: measured.len(),
        })?;
    pairs.sort_by(|a, b| a.0.angle_deg.total_cmp(&b.0.angle_deg));
    let x: Vec<f64> = pairs.iter().map(|(m, _)| m.angle_deg).collect();
    let mb: Vec<f64> = pairs
        .iter()
        .map(|(m, _)| m.bpfo_amplitude_g / reference.0.bpfo_amplitude_g)
        .collect();
    let mr: Vec<f64> = pairs
        .iter()
        .map(|(m, _)| m.rms_g / reference.0.rms_g)
        .collect();
    let pb: Vec<f64> = pairs
        .iter()
        .map(|(_, r)| r.bpfo_amplitude / reference.1.bpfo_amplitude)
        .collect();
    let pr: Vec<f64> = pairs.iter().map(|(_, r)| r.rms / reference.1.rms).collect();
    Ok(plot::curves(
        "CWRU outer-race 0.007 in records vs model (relative to 6:00 = 270°)",
        "defect position (deg, paper convention: 0 = 3:00, 90 = 12:00, 270 = 6:00)",
        "value relative to 6:00 (ratio)",
        &[
            plot::Curve {
                label: "measured BPFO amplitude".into(),
                x: &x,
                y: &mb,
            },
            plot::Curve {
                label: "model BPFO amplitude".into(),
                x: &x,
                y: &pb,
            },
            plot::Curve {
                label: "measured RMS".into(),
                x: &x,
                y: &mr,
            },
            plot::Curve {
                label: "model RMS".into(),
                x: &x,
                y: &pr,
            },
        ],
    )?)
}
