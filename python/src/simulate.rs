//! `simulate`: one run of the facade's `Scenario`, returned as arrays plus a `meta` JSON
//! string that says what the record is (every parameter, the fault labels, the version):
//! the content of the `simulate` example's `.npz` (`t`, `ax`, `ay`, `shaft_angle`, `meta`,
//! whose `scenario` entry is [`Scenario::metadata`] in both).

use bearing_vibration::dataset::Fault;
use bearing_vibration::ode::DormandPrince54;
use bearing_vibration::{Bearing, Error, Scenario, Signal};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;

use crate::errors::py_err;

/// The model preset of a bearing name: `6205` / `cwru_6205` (SKF 6205-2RS with Hertz
/// contacts) or `paper_table_i` / `paper`.
fn preset(name: &str) -> Result<Bearing, Error> {
    match name {
        "6205" | "6205-2RS JEM" => Ok(Bearing::Cwru6205),
        other => Bearing::from_name(other),
    }
}

/// What [`simulate`] returns: time (s), horizontal and vertical inner-race acceleration
/// (m/s²), shaft angle (rad) and the `meta` JSON.
type Simulated<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    String,
);

/// The fault label of a record: `none`, the race (`outer`, `inner`, `ball`) of a single
/// defect, or the races joined by `+` (`inner+ball`) for several.
fn label(faults: &[Fault]) -> String {
    if faults.is_empty() {
        return "none".into();
    }
    let names: Vec<&str> = faults.iter().map(|f| f.race().name()).collect();
    names.join("+")
}

/// Simulates `bearing` at `rpm` (or a linear ramp from `rpm` at `t = 0` to `rpm_end` at
/// the end of the run) under `load_n` N with the `faults` (a JSON list of fault objects:
/// outer, inner or ball defects, any number) for `duration_s` s, output at `fs` Hz
/// (anti-alias decimated from `oversampling · fs`, automatic when `None`), with a random
/// slip of `slip_percent` % rms of the cage speed drawn from `seed`, Dormand-Prince 5(4) at
/// `rtol`/`atol`. Returns `(t, ax, ay, shaft_angle, meta)`.
#[pyfunction]
#[pyo3(signature = (bearing, faults_json, rpm, rpm_end, load_n, slip_percent, duration_s, fs, seed, oversampling, rtol, atol))]
#[allow(clippy::too_many_arguments)] // mirrors the keyword arguments of the Python function
pub fn simulate<'py>(
    py: Python<'py>,
    bearing: &str,
    faults_json: &str,
    rpm: Option<f64>,
    rpm_end: Option<f64>,
    load_n: Option<f64>,
    slip_percent: f64,
    duration_s: f64,
    fs: f64,
    seed: u64,
    oversampling: Option<usize>,
    rtol: f64,
    atol: f64,
) -> PyResult<Simulated<'py>> {
    let faults: Vec<Fault> =
        serde_json::from_str(faults_json).map_err(|e| py_err(Error::Json(e)))?;
    let run = || -> Result<(Signal, String), Error> {
        let mut s = Scenario::new(preset(bearing)?)?
            .with_duration_s(duration_s)?
            .with_sample_rate_hz(fs)?
            .with_integrator(DormandPrince54::new().with_rtol(rtol)?.with_atol(atol)?);
        if let Some(rpm) = rpm {
            s = s.with_shaft_rpm(rpm)?;
        }
        let rpm_start = s.shaft_rpm();
        if let Some(end) = rpm_end {
            s = s.with_rpm_ramp(rpm_start, end, duration_s)?;
        }
        s = s.with_slip_percent(slip_percent)?.with_seed(seed)?;
        if let Some(load) = load_n {
            s = s.with_load_n(load)?;
        }
        if let Some(q) = oversampling {
            s = s.with_oversampling(q)?;
        }
        for f in &faults {
            s = f.add_to(s)?;
        }
        let signal = s.simulate()?;
        let meta = serde_json::json!({
            "bearing": s.bearing().name(),
            "rpm": rpm_start,
            "rpm_end": rpm_end,
            "load_n": s.load_n(),
            "slip_percent": slip_percent,
            "duration_s": s.duration_s(),
            "sample_rate_hz": fs,
            "oversampling": signal.oversampling,
            "seed": seed,
            "fault": label(&faults),
            "faults": faults,
            "solver": {"method": "dormand_prince54", "rtol": rtol, "atol": atol},
            "channels": {"t": "s", "ax": "m/s^2, inner race, horizontal",
                         "ay": "m/s^2, inner race, vertical (positive up)",
                         "shaft_angle": "rad, unwrapped, 0 at t = 0"},
            "generator": concat!("bearing-vibration ", env!("CARGO_PKG_VERSION")),
            "scenario": s.metadata(),
        });
        Ok((signal, meta.to_string()))
    };
    let (signal, meta) = py.detach(run).map_err(py_err)?;
    Ok((
        signal.t.into_pyarray(py),
        signal.ax.into_pyarray(py),
        signal.ay.into_pyarray(py),
        signal.shaft_angle.into_pyarray(py),
        meta,
    ))
}
