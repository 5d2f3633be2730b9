//! Bearing-level functions: the kinematic fault frequencies and the graded diagnosis of a
//! measured (or simulated) signal, returned as the JSON of `examples/diagnose.rs --json`
//! (the Python layer turns it into a dict).

use bearing_vibration::bearing_kinematics::{catalogue, Geometry};
use bearing_vibration::diagnostics::diagnosis::{
    diagnose_in_orders, BandSelection, DiagnosisConfig, Prewhitening,
};
use bearing_vibration::diagnostics::order::ShaftAngle;
use bearing_vibration::study;
use bearing_vibration::Error;
use numpy::PyReadonlyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

use crate::arrays::{type_name, Signals};
use crate::errors::py_err;

/// A custom geometry given as a dict (lengths in m, angle in degrees).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
struct GeometryDict {
    n_balls: usize,
    ball_diameter_m: f64,
    pitch_diameter_m: f64,
    #[pyo3(default)]
    contact_angle_deg: f64,
}

/// The geometry of `bearing`: a designation of the catalogue (`"6205"`, `"6203"`,
/// `"6205-2RS JEM"`, `"NSK 6205 DDU"`, `"NJ204"`, ...: `catalogue::KNOWN`) or a dict
/// `{n_balls, ball_diameter_m, pitch_diameter_m, contact_angle_deg=0}`.
fn geometry(bearing: &Bound<'_, PyAny>) -> PyResult<Geometry> {
    if let Ok(name) = bearing.extract::<String>() {
        return catalogue::lookup(&name).map_err(py_err);
    }
    if bearing.cast::<pyo3::types::PyDict>().is_err() {
        return Err(PyTypeError::new_err(format!(
            "`bearing` must be a designation such as \"6205\" or a geometry dict, got {}",
            type_name(bearing)
        )));
    }
    let g: GeometryDict = bearing.extract().map_err(|e: PyErr| {
        PyValueError::new_err(format!(
            "geometry dict needs n_balls (int), ball_diameter_m, pitch_diameter_m and \
             optionally contact_angle_deg (numbers): {e}"
        ))
    })?;
    Geometry::new(g.n_balls, g.ball_diameter_m, g.pitch_diameter_m)
        .and_then(|g0| g0.with_contact_angle_deg(g.contact_angle_deg))
        .map_err(py_err)
}

/// The shaft speed at the user's edge: finite and > 0 rpm.
fn check_rpm(rpm: f64) -> PyResult<f64> {
    if rpm.is_finite() && rpm > 0.0 {
        Ok(rpm)
    } else {
        Err(PyValueError::new_err(format!(
            "`rpm` = {rpm} must be finite and > 0"
        )))
    }
}

/// Kinematic fault frequencies (Hz) of `bearing` at `rpm` as JSON: shaft, ftf, bpfo,
/// bpfi, bsf, two_bsf.
#[pyfunction]
pub fn fault_frequencies(bearing: &Bound<'_, PyAny>, rpm: f64) -> PyResult<String> {
    let f = geometry(bearing)?
        .fault_frequencies_hz(check_rpm(rpm)? / 60.0)
        .map_err(py_err)?;
    serde_json::to_string(&f).map_err(py_err)
}

/// Diagnoses each signal of `x` (1-D, or 2-D with one signal per row) sampled at `fs`
/// Hz from a shaft at `rpm`: one JSON document per signal with the keys of
/// `examples/diagnose.rs --json` (verdict, grade, band, fault_frequencies, indicators,
/// evidence, summary, sample_rate_hz, rpm, domain). `band = (low_hz, high_hz)` fixes
/// the demodulation band instead of the kurtogram's; `prewhitening` is `none`,
/// `cepstrum` or `drs` (the CLI's `--prewhitening`). With `shaft_angle` (rad per
/// sample, unwrapped, 1-D of the signals' length, shared by every row) the signals are
/// diagnosed over shaft orders (`diagnose_in_orders`) and `rpm` may be `None`.
#[pyfunction]
#[pyo3(signature = (x, fs, rpm, bearing, band=None, prewhitening="none", shaft_angle=None, alpha=1e-3))]
#[allow(clippy::too_many_arguments)]
pub fn diagnose(
    py: Python<'_>,
    x: &Bound<'_, PyAny>,
    fs: f64,
    rpm: Option<f64>,
    bearing: &Bound<'_, PyAny>,
    band: Option<(f64, f64)>,
    prewhitening: &str,
    shaft_angle: Option<PyReadonlyArray1<'_, f64>>,
    alpha: f64,
) -> PyResult<Vec<String>> {
    let geometry = geometry(bearing)?;
    let angle = shaft_angle
        .map(|a| ShaftAngle::from_angle_rad(&a.as_array().to_vec(), fs))
        .transpose()
        .map_err(py_err)?;
    let rpm = rpm.map(check_rpm).transpose()?;
    let whiten = Prewhitening::from_name(prewhitening).ok_or_else(|| {
        py_err(Error::UnknownName {
            name: "prewhitening",
            value: prewhitening.into(),
            expected: &["none", "cepstrum", "drs"],
        })
    })?;
    let mut config = DiagnosisConfig::default()
        .with_prewhitening(whiten)
        .and_then(|c| c.with_alpha(alpha))
        .map_err(py_err)?;
    if let Some((low_hz, high_hz)) = band {
        config = BandSelection::fixed(low_hz, high_hz)
            .and_then(|b| config.with_band(b))
            .map_err(py_err)?;
    }
    let signals = Signals::extract(x, "x")?;
    signals.map(py, |s| {
        // Over orders with a shaft angle (a given rpm is then only reported), else over
        // frequency at `rpm`.
        let d = match (&angle, rpm) {
            (Some(a), _) => diagnose_in_orders(s, a, &geometry, &config)?,
            (None, Some(rpm)) => study::diagnose_signal(s, fs, rpm, &geometry, &config)?,
            (None, None) => {
                return Err(Error::Combination {
                    name: "rpm",
                    value: "None".into(),
                    other: "shaft_angle",
                    other_value: "None".into(),
                    expected: "give the shaft speed, or the shaft_angle of every sample",
                })
            }
        };
        let mut v = serde_json::to_value(&d)?;
        v["sample_rate_hz"] = fs.into();
        v["rpm"] = rpm.unwrap_or_else(|| d.speed.rpm()).into();
        Ok::<_, Error>(v.to_string())
    })
}
