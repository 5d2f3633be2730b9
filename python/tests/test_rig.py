"""simulate(preset="cwru_rig"): the sensor channel against the CLI's `--preset cwru_rig`
`.npz` (the same record read with numpy), its seeding, its unit (g = m/s² / 9.80665, the
standard gravity of ISO 80000-3), and the rejection of bad values."""

from __future__ import annotations

import json
import shutil
import subprocess

import numpy as np
import pytest

import bearing_vibration as bv
from conftest import REPO, in_ci

G = 9.80665  # standard gravity, m/s² (ISO 80000-3)
T = 0.25  # s: the rig settles for 0.1 s; kept short for the test's runtime
OUTER = [{"race": "outer", "defect_deg": 270.0}]


def cli_npz(tmp_path, *flags: str):
    """The record of `cargo run --release --example simulate -- FLAGS --out x.npz`."""
    if shutil.which("cargo") is None:
        msg = "cargo not on PATH: cannot run the simulate example"
        if in_ci():
            pytest.fail(msg)
        pytest.skip(msg)
    out = tmp_path / "x.npz"
    cmd = ["cargo", "run", "--quiet", "--release", "--example", "simulate", "--", *flags, "--out", str(out)]
    subprocess.run(cmd, cwd=REPO, check=True, capture_output=True)
    return np.load(out)


def test_cwru_rig_equals_the_cli_record(tmp_path):
    sim = bv.simulate(preset="cwru_rig", faults=OUTER, cwru_size=0.014, duration_s=T, seed=5, noise_snr_db=3.0)
    cli = cli_npz(
        tmp_path,
        "--preset", "cwru_rig", "--defect-deg", "270", "--cwru-size", "0.014",
        "--duration", str(T), "--seed", "5", "--noise-snr-db", "3",
    )
    assert sim["DE"].shape == cli["DE"].shape == (len(sim["t"]), 1)
    assert sim["DE"].dtype == np.float64
    for key in ("t", "ax", "ay", "shaft_angle", "DE"):
        np.testing.assert_array_equal(sim[key], cli[key], err_msg=key)
    meta = json.loads(sim["meta"])
    cli_meta = json.loads(str(cli["meta"]))
    assert meta["scenario"] == cli_meta["scenario"]
    assert meta["measurement"] == cli_meta["measurement"]
    assert meta["sample_rate_hz"] == 12_000.0


def test_cwru_rig_fe_equals_the_cli_record_in_channel_fe(tmp_path):
    sim = bv.simulate(preset="cwru_rig_fe", faults=OUTER, duration_s=T, seed=3)
    cli = cli_npz(tmp_path, "--preset", "cwru_rig_fe", "--defect-deg", "270", "--duration", str(T), "--seed", "3")
    assert "DE" not in sim and "DE" not in cli
    assert sim["FE"].shape == cli["FE"].shape == (len(sim["t"]), 1)
    for key in ("t", "ax", "ay", "shaft_angle", "FE"):
        np.testing.assert_array_equal(sim[key], cli[key], err_msg=key)
    meta = json.loads(sim["meta"])
    assert meta["sensor_channel"] == "FE" and meta["bearing"] == "cwru_6203"
    assert meta["scenario"] == json.loads(str(cli["meta"]))["scenario"]
    # the fan end is its own rig: another bearing, channel and record than the drive end's
    de = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=3)
    assert json.loads(de["meta"])["sensor_channel"] == "DE"
    assert not np.array_equal(de["DE"], sim["FE"])


def test_cwru_rig_density_noise_equals_the_cli_record(tmp_path):
    sim = bv.simulate(preset="cwru_rig", duration_s=T, seed=2, noise_density=0.02)
    cli = cli_npz(tmp_path, "--preset", "cwru_rig", "--duration", str(T), "--seed", "2", "--noise-density", "0.02")
    np.testing.assert_array_equal(sim["DE"], cli["DE"])


def test_cwru_rig_sensor_direction_equals_the_cli_record(tmp_path):
    at_3 = [{"race": "outer", "defect_deg": 0.0}]
    sim = bv.simulate(preset="cwru_rig", faults=at_3, duration_s=T, seed=4, sensor_direction_deg=0.0)
    cli = cli_npz(
        tmp_path,
        "--preset", "cwru_rig", "--defect-deg", "0", "--duration", str(T), "--seed", "4",
        "--sensor-direction-deg", "0",
    )
    np.testing.assert_array_equal(sim["DE"], cli["DE"])
    assert json.loads(sim["meta"])["scenario"] == json.loads(str(cli["meta"]))["scenario"]
    vertical = bv.simulate(preset="cwru_rig", faults=at_3, duration_s=T, seed=4)
    assert not np.array_equal(sim["DE"], vertical["DE"])
    for bad in (float("nan"), float("inf")):
        with pytest.raises(ValueError, match="sensor_direction_deg"):
            bv.simulate(preset="cwru_rig", duration_s=T, sensor_direction_deg=bad)
    with pytest.raises(ValueError, match="sensor_direction_deg"):
        bv.simulate(duration_s=T, sensor_direction_deg=0.0)


def test_quasi_static_balls_equal_the_cli_record(tmp_path):
    sim = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=6, rolling_elements="quasi_static")
    cli = cli_npz(
        tmp_path, "--preset", "cwru_rig", "--defect-deg", "270", "--duration", str(T), "--seed", "6",
        "--quasi-static",
    )
    np.testing.assert_array_equal(sim["DE"], cli["DE"])
    assert json.loads(sim["meta"])["scenario"]["rolling_elements"] == "quasi_static"
    inertial = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=6, rolling_elements="inertial")
    assert not np.array_equal(sim["DE"], inertial["DE"])
    with pytest.raises(ValueError, match="rolling_elements"):
        bv.simulate(duration_s=T, rolling_elements="massless")


def test_cwru_rig_seed_decides_the_noise():
    a = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=11, slip_percent=0.0)
    b = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=11, slip_percent=0.0)
    c = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=12, slip_percent=0.0)
    np.testing.assert_array_equal(a["DE"], b["DE"])
    np.testing.assert_array_equal(a["sensor"], c["sensor"])  # no slip: the seed only draws the noise
    assert not np.array_equal(a["DE"], c["DE"])
    # the preset's noise: density 8.954e-3 (m/s²)/√Hz up to fs/2, σ = ρ √(fs/2)
    noise = a["DE"][:, 0] * G - a["sensor"]
    sigma = 8.954e-3 * np.sqrt(12_000.0 / 2)
    assert abs(np.std(noise) / sigma - 1) < 0.05  # 3000 samples: 1.3 % standard error


def test_cwru_rig_slip_is_the_presets_unless_given(tmp_path):
    # the rig's identified slip by default, drawn from the seed: the simulated sensor
    # signal then depends on the seed; slip_percent overrides it, as the CLI's --slip
    a = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=11)
    c = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=12)
    assert json.loads(a["meta"])["scenario"]["slip_percent"] == 0.05
    assert not np.array_equal(a["sensor"], c["sensor"])
    cli = cli_npz(tmp_path, "--preset", "cwru_rig", "--defect-deg", "270", "--duration", str(T), "--seed", "11", "--slip", "1")
    sim = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, seed=11, slip_percent=1.0)
    np.testing.assert_array_equal(sim["DE"], cli["DE"])
    assert json.loads(sim["meta"])["scenario"]["slip_percent"] == 1.0


def test_cwru_rig_without_noise_is_the_sensor_in_g():
    sim = bv.simulate(preset="cwru_rig", faults=OUTER, duration_s=T, no_noise=True)
    assert sim["sensor"].shape == (len(sim["t"]),)
    np.testing.assert_allclose(sim["DE"][:, 0], sim["sensor"] / G, rtol=1e-15, atol=0)
    assert np.std(sim["sensor"]) > 0


def test_default_preset_has_no_sensor():
    sim = bv.simulate(duration_s=0.05)
    assert "DE" not in sim and "sensor" not in sim
    assert json.loads(sim["meta"])["sample_rate_hz"] == 20_000.0


@pytest.mark.parametrize(
    "kwargs, name",
    [
        ({"noise_snr_db": 0.0}, "noise_snr_db"),
        ({"noise_density": 0.01}, "noise_density"),
        ({"background": "x.npz"}, "background"),
        ({"preset": "cwru_rig", "noise_density": -1.0}, "noise_density"),
        ({"preset": "cwru_rig", "noise_snr_db": float("nan")}, "noise_snr_db"),
        ({"preset": "cwru_rig", "noise_snr_db": 0.0, "noise_density": 0.01}, "noise_density"),
        ({"preset": "cwru_rig", "noise_snr_db": 0.0, "no_noise": True}, "noise_snr_db"),
        ({"preset": "cwru_rig", "cwru_size": -0.007}, "cwru_size"),
        ({"preset": "cwru_rig", "cwru_size": float("inf")}, "cwru_size"),
        ({"preset": "cwru_rig", "bearing": "paper_table_i"}, "bearing"),
        ({"preset": "cwru_rig", "bearing": "6203"}, "bearing"),
        ({"preset": "cwru_rig_fe", "bearing": "paper_table_i"}, "bearing"),
        ({"preset": "cwru_rig_fe", "noise_density": -1.0}, "noise_density"),
        ({"preset": "cwru_rug"}, "preset"),
        ({"preset": "cwru_rig", "faults": [{"race": "outer", "defect_deg": 0.0, "defect_length_m": 1e-3}]}, "faults"),
    ],
)
def test_bad_values_raise_value_error_naming_the_parameter(kwargs, name):
    with pytest.raises(ValueError, match=name):
        bv.simulate(duration_s=T, **kwargs)


def test_missing_background_is_an_os_error(tmp_path):
    with pytest.raises(OSError):
        bv.simulate(preset="cwru_rig", duration_s=T, background=str(tmp_path / "missing.npz"))
    with pytest.raises(TypeError):
        bv.simulate(preset="cwru_rig", duration_s=T, no_noise="yes")


def test_ball_axis_wander_equals_the_cli_record_and_strikes_less(tmp_path):
    # the balls' wandering spin axis (docs/model.md §17): the CLI's record, a lower level
    # than the fixed axis's (the pit leaves the track part of the time), a typed error
    ball = [{"race": "ball", "defect_deg": 0.0}]
    sim = bv.simulate(preset="cwru_rig", faults=ball, duration_s=0.5, seed=3, no_noise=True,
                      ball_axis_wander_deg=60.0)
    cli = cli_npz(tmp_path, "--preset", "cwru_rig", "--fault", "ball", "--defect-deg", "0",
                  "--duration", "0.5", "--seed", "3", "--no-noise", "--ball-axis-wander-deg", "60")
    np.testing.assert_array_equal(sim["DE"], cli["DE"])
    fixed = bv.simulate(preset="cwru_rig", faults=ball, duration_s=0.5, seed=3, no_noise=True)
    rms = lambda x: float(np.sqrt(np.mean(np.square(x[2000:]))))  # noqa: E731 (after settling)
    assert rms(sim["DE"]) < 0.8 * rms(fixed["DE"])
    assert json.loads(sim["meta"])["scenario"]["ball_axis_wander_deg"] == 60.0
    for bad in (-1.0, 200.0, float("nan")):
        with pytest.raises(ValueError, match="ball_axis_wander_deg"):
            bv.simulate(preset="cwru_rig", faults=ball, duration_s=T, ball_axis_wander_deg=bad)


def test_roughness_equals_the_cli_record_and_is_checked(tmp_path):
    # rough surfaces (docs/model.md §18): the CLI's record, a healthy bearing that
    # vibrates by itself (no noise: the smooth rig is nearly silent), a typed error
    sim = bv.simulate(preset="cwru_rig", duration_s=0.3, seed=4, no_noise=True,
                      roughness_um=0.006)
    cli = cli_npz(tmp_path, "--preset", "cwru_rig", "--duration", "0.3", "--seed", "4",
                  "--no-noise", "--roughness-um", "0.006")
    np.testing.assert_array_equal(sim["DE"], cli["DE"])
    smooth = bv.simulate(preset="cwru_rig", duration_s=0.3, seed=4, no_noise=True)
    rms = lambda x: float(np.sqrt(np.mean(np.square(x[1200:]))))  # noqa: E731 (after settling)
    assert rms(sim["DE"]) > 5.0 * rms(smooth["DE"])
    assert json.loads(sim["meta"])["scenario"]["roughness_um"] == 0.006
    for bad in (-0.001, 11.0, float("nan")):
        with pytest.raises(ValueError, match="roughness_um"):
            bv.simulate(preset="cwru_rig", duration_s=T, roughness_um=bad)


def test_clearance_and_resonance_axes_equal_the_cli_record_and_are_checked(tmp_path):
    # the operating clearance and the resonance links' principal axes (issue 21 item 2):
    # the CLI's record bit for bit, another record than the preset's, the metadata, and a
    # ValueError naming each option
    outer = [{"race": "outer", "defect_deg": 270.0}]
    kw = dict(preset="cwru_rig", faults=outer, duration_s=0.3, seed=5, no_noise=True)
    base = bv.simulate(**kw)
    opts = dict(diametral_clearance_um=6.0, resonance_frequency_ratio=1.5,
                resonance_axis_deg=10.0)
    flags = {"diametral_clearance_um": "--diametral-clearance-um",
             "resonance_frequency_ratio": "--resonance-frequency-ratio",
             "resonance_axis_deg": "--resonance-axis-deg"}
    for name, value in opts.items():
        sim = bv.simulate(**kw, **{name: value})
        cli = cli_npz(tmp_path, "--preset", "cwru_rig", "--defect-deg", "270",
                      "--duration", "0.3", "--seed", "5", "--no-noise", flags[name], str(value))
        np.testing.assert_array_equal(sim["DE"], cli["DE"])
        assert not np.array_equal(sim["DE"], base["DE"]), name
    meta = json.loads(bv.simulate(**kw, diametral_clearance_um=6.0)["meta"])
    assert meta["scenario"]["diametral_clearance_um"] == 6.0
    for name, bad in (("diametral_clearance_um", -100.0),
                      ("diametral_clearance_um", float("nan")),
                      ("resonance_frequency_ratio", 0.1),
                      ("resonance_frequency_ratio", float("nan")),
                      ("resonance_axis_deg", float("inf"))):
        with pytest.raises(ValueError, match=name):
            bv.simulate(preset="cwru_rig", duration_s=T, **{name: bad})
    # the model presets have no resonance chain
    for name in ("resonance_frequency_ratio", "resonance_axis_deg"):
        with pytest.raises(ValueError, match=name):
            bv.simulate(duration_s=T, **{name: 1.0})


def test_rotor_forces_equal_the_cli_record_and_are_checked(tmp_path):
    # the rotor's forces (docs/model.md §19): the CLI's record bit for bit, their lines in
    # the sensor channel (the 2× line of a 5 N misalignment: the rig's path gives
    # 0.080 mg/N, docs/identification.md step 7), the metadata, and a ValueError naming
    # each field
    kw = dict(unbalance_g_mm=100.0, misalignment_n=5.0, misalignment_4x_n=1.0,
              mains_pull_n=2.0, mains_hz=50.0)
    sim = bv.simulate(preset="cwru_rig", duration_s=1.1, seed=4, no_noise=True, **kw)
    cli = cli_npz(tmp_path, "--preset", "cwru_rig", "--duration", "1.1", "--seed", "4",
                  "--no-noise", "--unbalance-g-mm", "100", "--misalignment-n", "5",
                  "--misalignment-4x-n", "1", "--mains-pull-n", "2", "--mains-hz", "50")
    np.testing.assert_array_equal(sim["DE"], cli["DE"])
    x = sim["DE"].ravel()[1200:]  # after settling, g
    quiet = bv.simulate(preset="cwru_rig", duration_s=1.1, seed=4, no_noise=True)["DE"].ravel()[1200:]
    t = np.arange(x.size) / 12000.0
    w = np.hanning(x.size)

    def line(y, f):
        return 2.0 * abs(np.sum(w * y * np.exp(-2j * np.pi * f * t))) / w.sum()

    f2 = 2 * 1797.0 / 60.0
    assert line(x, f2) == pytest.approx(5.0 * 0.080e-3, rel=0.05)
    assert line(quiet, f2) < 1e-2 * line(x, f2)
    scenario = json.loads(sim["meta"])["scenario"]
    for key, value in kw.items():
        assert scenario[key] == value
    for name, bad in (("unbalance_g_mm", -1.0), ("misalignment_n", float("nan")),
                      ("misalignment_4x_n", 2e4), ("mains_pull_n", -2.0), ("mains_hz", 0.0)):
        with pytest.raises(ValueError, match=name):
            bv.simulate(preset="cwru_rig", duration_s=T, **{**kw, name: bad})
