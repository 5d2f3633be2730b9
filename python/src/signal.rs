//! The SciPy-compatible signal functions (`butter`, `sosfiltfilt`, `hilbert`) and the
//! envelope spectrum, each a thin call of `bearing_vibration::diagnostics`.
//! The Python layer (`bearing_vibration/__init__.py`) turns SciPy's arguments (`Wn`
//! normalised or in Hz, `btype` aliases, `axis`, `padtype`, `N`) into these calls.

use bearing_vibration::diagnostics::envelope::EnvelopePlanner;
use bearing_vibration::diagnostics::filter::{self, BandType, Sos};
use bearing_vibration::diagnostics::spectrum::{SpectrumPlanner, Window};
use bearing_vibration::num_complex::Complex64;
use bearing_vibration::Error;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyReadonlyArray2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::arrays::{rows_to_numpy, Signals};
use crate::errors::py_err;

/// Butterworth design as second-order sections (`scipy.signal.butter(..., output='sos')`).
/// `btype` is `lowpass`, `highpass`, `bandpass` or `bandstop`; `low_hz` is the cut-off
/// of a low/high-pass, `low_hz`, `high_hz` the edges of a band, all in Hz at sample rate
/// `fs` (Hz). Returns the `(n_sections, 6)` array `[b0, b1, b2, 1, a1, a2]`.
#[pyfunction]
#[pyo3(signature = (order, btype, low_hz, high_hz, fs))]
pub fn butter_sos<'py>(
    py: Python<'py>,
    order: usize,
    btype: &str,
    low_hz: f64,
    high_hz: Option<f64>,
    fs: f64,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let band = match (btype, high_hz) {
        ("lowpass", None) => BandType::Lowpass(low_hz),
        ("highpass", None) => BandType::Highpass(low_hz),
        ("bandpass", Some(h)) => BandType::Bandpass(low_hz, h),
        ("bandstop", Some(h)) => BandType::Bandstop(low_hz, h),
        _ => {
            return Err(PyValueError::new_err(format!(
                "btype `{btype}` with {} edge(s): lowpass/highpass take one, bandpass/bandstop two",
                if high_hz.is_some() { 2 } else { 1 }
            )))
        }
    };
    let sos = filter::butter(order, band, fs).map_err(py_err)?;
    sos_to_numpy(py, &sos)
}

fn sos_to_numpy<'py>(py: Python<'py>, sos: &Sos) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let flat: Vec<f64> = sos.sections().iter().flatten().copied().collect();
    let array = Array2::from_shape_vec((sos.len(), 6), flat)
        .map_err(|e| PyValueError::new_err(e.to_string()))?;
    Ok(PyArray2::from_owned_array(py, array))
}

fn sos_from_numpy(sos: &PyReadonlyArray2<'_, f64>) -> PyResult<Sos> {
    let view = sos.as_array();
    if view.ncols() != 6 {
        return Err(PyValueError::new_err(format!(
            "`sos` must have shape (n_sections, 6), got {:?}",
            view.shape()
        )));
    }
    let rows: Vec<[f64; 6]> = view
        .rows()
        .into_iter()
        .map(|r| std::array::from_fn(|j| r[j]))
        .collect();
    Sos::new(rows).map_err(py_err)
}

/// SciPy's default `padlen` of `sosfiltfilt` for these sections:
/// `3 (2 n_sections + 1 - min(#{b2 = 0}, #{a2 = 0}))`.
#[pyfunction]
pub fn default_padlen(sos: PyReadonlyArray2<'_, f64>) -> PyResult<usize> {
    Ok(sos_from_numpy(&sos)?.default_padlen())
}

/// Zero-phase filtering of each signal of `x` (1-D, or 2-D with one signal per row)
/// through `sos` with SciPy's odd extension of `padlen` samples (`None`: SciPy's default
/// `3 (2 n_sections + 1 - ...)`; `0`: no extension).
#[pyfunction]
#[pyo3(signature = (sos, x, padlen=None))]
pub fn sosfiltfilt<'py>(
    py: Python<'py>,
    sos: PyReadonlyArray2<'py, f64>,
    x: &Bound<'py, PyAny>,
    padlen: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    let sos = sos_from_numpy(&sos)?;
    let padlen = padlen.unwrap_or_else(|| sos.default_padlen());
    let signals = Signals::extract(x, "x")?;
    let rows = signals.map(py, |s| {
        Ok(filter::sosfiltfilt_with_padlen(&sos, s, padlen)?)
    })?;
    rows_to_numpy(py, rows, signals.is_batch())
}

/// The analytic signal `x + i H[x]` of each signal of `x` (`scipy.signal.hilbert`), complex128.
#[pyfunction]
pub fn hilbert<'py>(py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let signals = Signals::extract(x, "x")?;
    let rows: Vec<Vec<Complex64>> =
        signals.map(py, |s| Ok(EnvelopePlanner::new().analytic_signal(s)?))?;
    rows_to_numpy(py, rows, signals.is_batch())
}

/// Envelope spectrum of each signal of `x` sampled at `fs` Hz: optional zero-phase
/// Butterworth band-pass of `order` between `band = (low_hz, high_hz)`, Hilbert envelope,
/// mean removed, Hann-windowed one-sided amplitude spectrum (a modulation of amplitude A
/// reads A). Returns `(f_hz, amplitude)`; `amplitude` has one row per signal for a batch.
#[pyfunction]
#[pyo3(signature = (x, fs, band=None, order=4))]
pub fn envelope_spectrum<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    fs: f64,
    band: Option<(f64, f64)>,
    order: usize,
) -> PyResult<(Bound<'py, PyArray1<f64>>, Bound<'py, PyAny>)> {
    let sos = band
        .map(|(lo, hi)| filter::butter(order, BandType::Bandpass(lo, hi), fs))
        .transpose()
        .map_err(py_err)?;
    let signals = Signals::extract(x, "x")?;
    let spectra = signals.map(py, |s| {
        let filtered;
        let s = match &sos {
            Some(sos) => {
                filtered = filter::sosfiltfilt(sos, s)?;
                &filtered[..]
            }
            None => s,
        };
        Ok::<_, Error>(SpectrumPlanner::new().envelope_spectrum(s, fs, Window::Hann)?)
    })?;
    let f = spectra[0].frequencies().into_pyarray(py);
    let rows = spectra.into_iter().map(|s| s.values).collect();
    Ok((f, rows_to_numpy(py, rows, signals.is_batch())?))
}
