//! `simulate`: one run of the facade's `Scenario`, returned as arrays plus a `meta` JSON
//! string that says what the record is (every parameter, the fault labels, the version):
//! the content of the `simulate` example's `.npz` (`t`, `ax`, `ay`, `shaft_angle`, `meta`,
//! whose `scenario` entry is [`Scenario::metadata`] in both). With `preset="cwru_rig"` (or
//! `"cwru_rig_fe"`, the fan end) the record also has a sensor channel, built by the
//! facade's `rig::ChannelOptions` as the example's flags build it: `sensor` (the
//! simulated sensor signal, m/s²) and `DE` (`FE` for the fan end: the measured record in
//! g, the `.npz`'s `DE`/`FE`; `meta["sensor_channel"]` names it).

use bearing_vibration::bearing_kinematics::check;
use bearing_vibration::bearing_model::RollingElements;
use bearing_vibration::dataset::Fault;
use bearing_vibration::ode::DormandPrince54;
use bearing_vibration::rig::{
    edm_pit, is_cwru_rig, measure_g, preset_slip_percent, with_resonance_axes,
    with_sensor_direction, ChannelOptions, CwruRig, RigEnd, RIG_SAMPLE_RATE_HZ,
};
use bearing_vibration::scenario::RotorForces;
use bearing_vibration::{Bearing, Error, Scenario, Signal};
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;

use crate::errors::py_err_named;

/// The model preset of a bearing name: `6205` / `cwru_6205` (SKF 6205-2RS with Hertz
/// contacts), `6203` / `cwru_6203` (SKF 6203-2RS) or `paper_table_i` / `paper`.
fn preset(name: &str) -> Result<Bearing, Error> {
    match name {
        "6205" | "6205-2RS JEM" => Ok(Bearing::Cwru6205),
        "6203" | "6203-2RS JEM" => Ok(Bearing::Cwru6203),
        other => Ok(Bearing::from_name(other)?),
    }
}

/// What [`simulate`] returns: time (s), horizontal and vertical inner-race acceleration
/// (m/s²), shaft angle (rad), the simulated sensor signal (m/s²) and the measured record
/// (g) when the preset has a sensor, and the `meta` JSON.
type Simulated<'py> = (
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Option<Bound<'py, PyArray1<f64>>>,
    Option<Bound<'py, PyArray1<f64>>>,
    String,
);

/// The fault label of a record: `none`, the race (`outer`, `inner`, `ball`) of a single
/// defect, or the races joined by `+` (`inner+ball`) for several.
fn label(faults: &[Fault]) -> String {
    if faults.is_empty() {
        return "none".into();
    }
    let names: Vec<&str> = faults.iter().map(|f| f.race().label()).collect();
    names.join("+")
}

/// The size keys of a fault object, which need its `shape` on the `cwru_rig` preset.
const SIZE_KEYS: [&str; 3] = ["defect_length_m", "defect_depth_m", "edge_radius_m"];

/// The faults of `faults_json` and, per fault, whether it names its `shape`: on the
/// `cwru_rig` preset a fault without one is the EDM pit of `cwru_size` inches, and giving
/// its sizes without the shape is an error (they would be unused).
fn parse_faults(faults_json: &str, rig: bool) -> Result<Vec<(Fault, bool)>, Error> {
    let values: Vec<serde_json::Value> = serde_json::from_str(faults_json)?;
    values
        .into_iter()
        .enumerate()
        .map(|(i, v)| {
            let shaped = v.get("shape").is_some();
            if let Some(key) = SIZE_KEYS
                .iter()
                .find(|k| rig && !shaped && v.get(**k).is_some())
            {
                return Err(Error::Combination {
                    name: "faults",
                    value: format!("faults[{i}].{key} without `shape`"),
                    other: "preset",
                    other_value: "cwru_rig".into(),
                    expected: "a fault's size needs its `shape` (without one the fault is \
                               the EDM pit of cwru_size inches)",
                });
            }
            Ok((serde_json::from_value(v)?, shaped))
        })
        .collect()
}

/// The base scenario of `preset` (`None`: the model preset `bearing`; `cwru_rig`: the
/// CWRU drive end with its housing, whose bearing is the 6205; `cwru_rig_fe`: the fan
/// end, the 6203, for which the default `bearing`, `6205`, stands for "the rig's").
fn base_scenario(preset_name: Option<&str>, bearing: &str) -> Result<Scenario, Error> {
    match preset_name.map(|p| (p, RigEnd::from_preset(p))) {
        None => Ok(Scenario::new(preset(bearing)?)?),
        Some((_, Some(end))) => {
            let given = preset(bearing)?;
            let fits = match end {
                RigEnd::DriveEnd => matches!(given, Bearing::Cwru6205),
                // the Python default `bearing="6205"`, or the fan end's own
                RigEnd::FanEnd => matches!(given, Bearing::Cwru6205 | Bearing::Cwru6203),
            };
            if !fits {
                return Err(Error::Combination {
                    name: "bearing",
                    value: bearing.into(),
                    other: "preset",
                    other_value: end.preset().into(),
                    expected: match end {
                        RigEnd::DriveEnd => "preset cwru_rig is the 6205 of the CWRU drive end",
                        RigEnd::FanEnd => "preset cwru_rig_fe is the 6203 of the CWRU fan end",
                    },
                });
            }
            Ok(CwruRig::for_end(end).scenario()?)
        }
        Some((other, None)) => Err(Error::UnknownName {
            name: "preset",
            value: other.into(),
            expected: &[
                "cwru_rig",
                "cwru_rig_fe",
                "None (the model preset in `bearing`)",
            ],
        }),
    }
}

/// The Rust parameters that `simulate`'s keyword arguments set under another name, with
/// the value unchanged (`rpm_end` is checked here instead: the ramp takes rad/s;
/// `size_in` is `edm_pit`'s, the pit's width in inches).
const SIMULATE_NAMES: &[(&str, &str)] = &[
    ("shaft_rpm", "rpm"),
    ("sample_rate_hz", "fs"),
    ("size_in", "cwru_size"),
];

/// Simulates `bearing` (or the `preset`, `cwru_rig`: the CWRU drive end with housing,
/// resonances, accelerometer and noise, the `simulate` example's `--preset cwru_rig`) at
/// `rpm` (or a linear ramp from `rpm` at `t = 0` to `rpm_end` at the end of the run) under
/// `load_n` N with the `faults` (a JSON list of fault objects: outer, inner or ball
/// defects, any number; on `cwru_rig` without `shape` the EDM pit of `cwru_size` inches)
/// for `duration_s` s, output at `fs` Hz (default 20 kHz, `cwru_rig` 12 kHz; anti-alias
/// decimated from `oversampling · fs`, automatic when `None`), with a random slip of
/// `slip_percent` % rms of the cage speed (`None`: 0, on `cwru_rig` its
/// [`CwruRig::SLIP_PERCENT`]) drawn from `seed`, Dormand-Prince 5(4) at
/// `rtol`/`atol`. The sensor channel's noise (`noise_snr_db` dB, `noise_density`
/// (m/s²)/√Hz, `no_noise`) and `background` (`FILE.npz[:KEY]`) as
/// [`ChannelOptions`], its noise drawn from `seed`; `sensor_direction_deg` the sensor's
/// measuring direction (`cwru_rig` only, default vertical); `diametral_clearance_um` the
/// operating clearance (µm, `None`: the preset's), `resonance_frequency_ratio` and
/// `resonance_axis_deg` the resonance links' principal axes (`cwru_rig`, `cwru_rig_fe`
/// only, `None`: the preset's); `rolling_elements`
/// `inertial` (default) or `quasi_static` (massless balls). Returns `(t, ax, ay, shaft_angle,
/// sensor, de, meta)`, `sensor` (m/s²) and `de` (g) `None` without a sensor.
#[pyfunction]
#[pyo3(signature = (bearing, faults_json, rpm, rpm_end, load_n, slip_percent, duration_s, fs, seed, oversampling, rtol, atol, preset=None, cwru_size=0.007, noise_snr_db=None, noise_density=None, no_noise=false, background=None, sensor_direction_deg=None, rolling_elements=None, ball_axis_wander_deg=None, roughness_um=None, diametral_clearance_um=None, resonance_frequency_ratio=None, resonance_axis_deg=None, unbalance_g_mm=None, misalignment_n=None, misalignment_4x_n=None, mains_pull_n=None, mains_hz=60.0))]
#[allow(clippy::too_many_arguments)] // mirrors the keyword arguments of the Python function
pub fn simulate<'py>(
    py: Python<'py>,
    bearing: &str,
    faults_json: &str,
    rpm: Option<f64>,
    rpm_end: Option<f64>,
    load_n: Option<f64>,
    slip_percent: Option<f64>,
    duration_s: f64,
    fs: Option<f64>,
    seed: u64,
    oversampling: Option<usize>,
    rtol: f64,
    atol: f64,
    preset: Option<&str>,
    cwru_size: f64,
    noise_snr_db: Option<f64>,
    noise_density: Option<f64>,
    no_noise: bool,
    background: Option<String>,
    sensor_direction_deg: Option<f64>,
    rolling_elements: Option<&str>,
    ball_axis_wander_deg: Option<f64>,
    roughness_um: Option<f64>,
    diametral_clearance_um: Option<f64>,
    resonance_frequency_ratio: Option<f64>,
    resonance_axis_deg: Option<f64>,
    unbalance_g_mm: Option<f64>,
    misalignment_n: Option<f64>,
    misalignment_4x_n: Option<f64>,
    mains_pull_n: Option<f64>,
    mains_hz: f64,
) -> PyResult<Simulated<'py>> {
    type Run = (Signal, Option<Vec<f64>>, String);
    let run = || -> Result<Run, Error> {
        let rig = preset.is_some_and(is_cwru_rig);
        let faults = parse_faults(faults_json, rig)?;
        let fs = fs.unwrap_or(if rig { RIG_SAMPLE_RATE_HZ } else { 20_000.0 });
        let mut s = base_scenario(preset, bearing)?
            .with_duration_s(duration_s)?
            .with_sample_rate_hz(fs)?
            .with_integrator(DormandPrince54::new().with_rtol(rtol)?.with_atol(atol)?);
        let chain = ChannelOptions::new()
            .with_noise_snr_db(noise_snr_db)
            .with_noise_density(noise_density)
            .with_no_noise(no_noise)
            .with_background(background)
            .chain(preset.unwrap_or(bearing), seed, fs)?;
        if let Some(rpm) = rpm {
            s = s.with_shaft_rpm(rpm)?;
        }
        let rpm_start = s.shaft_rpm();
        if let Some(end) = rpm_end {
            let end = check::finite("rpm_end", end)?;
            s = s.with_rpm_ramp(rpm_start, end, duration_s)?;
        }
        let slip_percent = preset_slip_percent(preset.unwrap_or(bearing), slip_percent);
        s = s.with_slip_percent(slip_percent)?.with_seed(seed)?;
        if let Some(load) = load_n {
            s = s.with_load_n(load)?;
        }
        if let Some(name) = rolling_elements {
            let r = RollingElements::from_name(name).ok_or_else(|| Error::UnknownName {
                name: "rolling_elements",
                value: name.into(),
                expected: &["inertial", "quasi_static"],
            })?;
            s = s.with_rolling_elements(r)?;
        }
        if let Some(w) = ball_axis_wander_deg {
            s = s.with_ball_axis_wander_deg(w)?;
        }
        if let Some(r) = roughness_um {
            s = s.with_roughness_um(r)?;
        }
        if let Some(c) = diametral_clearance_um {
            s = s.with_diametral_clearance_um(c)?;
        }
        let forces = [
            unbalance_g_mm,
            misalignment_n,
            misalignment_4x_n,
            mains_pull_n,
        ];
        if forces.iter().any(Option::is_some) {
            let [u, m2, m4, p] = forces.map(|f| f.unwrap_or(0.0));
            let rotor = RotorForces {
                unbalance_g_mm: u,
                misalignment_n: m2,
                misalignment_4x_n: m4,
                mains_pull_n: p,
                mains_hz,
            };
            s = s.with_rotor(rotor.rotor()?)?;
        }
        s = with_resonance_axes(
            s,
            preset.unwrap_or(bearing),
            resonance_frequency_ratio,
            resonance_axis_deg,
        )?;
        s = with_sensor_direction(s, preset.unwrap_or(bearing), sensor_direction_deg)?;
        if let Some(q) = oversampling {
            s = s.with_oversampling(q)?;
        }
        // on the rig, a fault without a `shape` is the EDM pit of `cwru_size` inches
        let pit = if rig { Some(edm_pit(cwru_size)?) } else { None };
        let faults: Vec<Fault> = faults
            .into_iter()
            .map(|(f, shaped)| match pit {
                Some(p) if !shaped => f.with_profile(p),
                _ => f,
            })
            .collect();
        for f in &faults {
            s = s.with_fault(f)?;
        }
        let signal = s.simulate()?;
        let de = match (&chain, &signal.sensor) {
            (Some(c), Some(sensor)) => Some(measure_g(c, sensor, fs)?.1),
            _ => None,
        };
        let mut meta = serde_json::json!({
            "bearing": s.bearing().name(),
            "preset": preset,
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
        if let (Some(c), serde_json::Value::Object(m)) = (&chain, &mut meta) {
            m.insert("measurement".into(), c.metadata());
            m.insert("cwru_size_in".into(), cwru_size.into());
            let key = preset
                .and_then(RigEnd::from_preset)
                .unwrap_or_default()
                .channel();
            m.insert("sensor_channel".into(), key.into());
            if let Some(serde_json::Value::Object(ch)) = m.get_mut("channels") {
                ch.insert("sensor".into(), "m/s^2, simulated sensor signal".into());
                ch.insert(
                    key.into(),
                    "g, measured sensor channel, shape (n, 1)".into(),
                );
            }
        }
        Ok((signal, de, meta.to_string()))
    };
    let (signal, de, meta) = py
        .detach(run)
        .map_err(|e| py_err_named(e, SIMULATE_NAMES))?;
    Ok((
        signal.t.into_pyarray(py),
        signal.ax.into_pyarray(py),
        signal.ay.into_pyarray(py),
        signal.shaft_angle.into_pyarray(py),
        signal.sensor.map(|v| v.into_pyarray(py)),
        de.map(|v| v.into_pyarray(py)),
        meta,
    ))
}
