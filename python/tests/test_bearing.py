"""Fault frequencies against CWRU's published multiples, the diagnosis on the real CWRU
records against their labels, read_record against numpy.load, and simulate."""

from __future__ import annotations

import json
import re

import numpy as np
import pytest

import bearing_vibration as bv

# CWRU Bearing Data Center ("bearing information"): multiples of the shaft speed, with
# the tolerance each is printed to (CWRU's BSF comes from rounded diameters: 5e-4, as in
# crates/bearing-kinematics; the fan-end figures agree to 1e-3).
CWRU_6205 = {"bpfi": (5.4152, 1e-4), "bpfo": (3.5848, 1e-4), "ftf": (0.39828, 5e-5), "bsf": (2.3570, 5e-4)}
CWRU_6203 = {"bpfi": (4.9469, 1e-3), "bpfo": (3.0530, 1e-3), "ftf": (0.3817, 1e-3), "bsf": (1.9940, 1e-3)}


@pytest.mark.parametrize("bearing, ref", [("6205", CWRU_6205), ("6203", CWRU_6203)])
@pytest.mark.parametrize("rpm", [1797.0, 1730.0, 600.0])
def test_fault_frequencies_match_cwru_multiples(bearing, ref, rpm):
    f = bv.fault_frequencies(bearing, rpm=rpm)
    shaft = rpm / 60.0
    assert f["shaft"] == pytest.approx(shaft, rel=1e-12)
    for key, (multiple, tol) in ref.items():
        assert f[key] / shaft == pytest.approx(multiple, abs=tol), key
    assert f["two_bsf"] == pytest.approx(2.0 * f["bsf"], rel=1e-12)


def test_catalogue_designations_beyond_cwru():
    # KAIST's NSK 6205 DDU (Jung et al., Data in Brief 48 (2023) 109049): its printed
    # frequencies at 3,010 rpm, to 0.01 Hz; "BSF" there is twice the ball spin.
    f = bv.fault_frequencies("NSK 6205 DDU", rpm=3010.0)
    for key, hz in {"bpfo": 179.43, "bpfi": 272.07, "ftf": 19.94, "two_bsf": 234.19}.items():
        assert f[key] == pytest.approx(hz, abs=0.005), key
    # the UOS cylindrical roller bearings (11 rollers): BPFO + BPFI = z x shaft
    for name in ("N204", "NJ204", "uos_n204"):
        g = bv.fault_frequencies(name, rpm=600.0)
        assert g["bpfo"] + g["bpfi"] == pytest.approx(11 * g["shaft"], rel=1e-12)


def test_geometry_dict_equals_designation():
    # CWRU's drive-end specification in mm (the catalogue's entry).
    g = {"n_balls": 9, "ball_diameter_m": 7.94e-3, "pitch_diameter_m": 39.04e-3}
    a, b = bv.fault_frequencies(g, rpm=1797.0), bv.fault_frequencies("6205", rpm=1797.0)
    for k in a:
        assert a[k] == pytest.approx(b[k], rel=1e-12)


def test_bad_bearing_and_speed_raise_clean_errors():
    with pytest.raises(ValueError, match="unknown bearing designation `6999`"):
        bv.fault_frequencies("6999", rpm=1797.0)
    with pytest.raises(ValueError, match="`rpm` = -5"):
        bv.fault_frequencies("6205", rpm=-5.0)
    with pytest.raises(ValueError, match="pitch_diameter_m` = 0.04"):
        bv.fault_frequencies({"n_balls": 9, "ball_diameter_m": 0.05, "pitch_diameter_m": 0.04}, rpm=1.0)
    with pytest.raises((KeyError, ValueError, TypeError)):
        bv.fault_frequencies({"n_balls": 9}, rpm=1.0)
    with pytest.raises(TypeError):
        bv.fault_frequencies(6205, rpm=1797.0)


LABELS = {"OR": "outer", "IR": "inner", "B": "ball", "Normal": "none"}


def label_of(name: str) -> str:
    return LABELS[name.split("_")[1].removesuffix(".npz")]


def test_read_record_equals_numpy_load(cwru_dir):
    for p in sorted(cwru_dir.glob("*.npz")):
        for key in np.load(p).files:
            ref = np.load(p)[key].ravel()
            got = bv.read_record(p, key)
            assert got.dtype == np.float64 and np.array_equal(got, ref), (p.name, key)


def test_diagnose_real_records_against_their_labels(cwru_dir):
    # The 0.021 in ball record is excluded: the diagnosis reports it as not diagnosable
    # (docs/validation.md); every other record must get its label.
    for p in sorted(cwru_dir.glob("*.npz")):
        if p.name.startswith("1797_B_21"):
            continue
        fs = 48_000.0 if "Normal" in p.name else 12_000.0
        d = bv.diagnose(bv.read_record(p, "DE"), fs=fs, rpm=1797.0, bearing="6205")
        assert d["verdict"] == label_of(p.name), (p.name, d["summary"])
        assert d["grade"] in ("clear", "probable", "not_diagnosable")
        assert set(d) >= {"band", "fault_frequencies", "indicators", "evidence", "summary"}
        assert d["sample_rate_hz"] == fs and d["rpm"] == 1797.0


def test_diagnose_batch_equals_single_calls(cwru_dir):
    x = bv.read_record(cwru_dir / "1797_OR_at6_7_DE12.npz", "DE")[: 4 * 12_000].reshape(4, -1)
    batch = bv.diagnose(x, fs=12_000.0, rpm=1797.0)
    assert isinstance(batch, list) and len(batch) == 4
    for i in range(4):
        assert batch[i] == bv.diagnose(x[i], fs=12_000.0, rpm=1797.0)


@pytest.mark.parametrize("prewhitening", ["none", "cepstrum", "drs"])
def test_diagnose_prewhitening_equals_the_cli(cwru_dir, prewhitening, tmp_path):
    import shutil
    import subprocess

    from conftest import REPO, in_ci

    if shutil.which("cargo") is None:
        if in_ci():
            pytest.fail("cargo not on PATH")
        pytest.skip("cargo not on PATH")
    path = cwru_dir / "1797_OR_at6_7_DE12.npz"
    d = bv.diagnose(bv.read_record(path, "DE"), fs=12_000.0, rpm=1797.0, prewhitening=prewhitening)
    cmd = ["cargo", "run", "--quiet", "--release", "--example", "diagnose", "--", str(path),
           "--json", "--prewhitening", prewhitening]
    cli = json.loads(subprocess.run(cmd, cwd=REPO, check=True, capture_output=True, text=True).stdout)
    for key in ("verdict", "grade", "band", "summary"):
        assert d[key] == cli[key], key
    with pytest.raises(ValueError, match="`alpha` = 2"):
        bv.diagnose(np.zeros(12_000) + np.random.default_rng(0).normal(size=12_000), 12_000.0, 1797.0, "6205", alpha=2.0)
    with pytest.raises(ValueError, match="prewhitening"):
        bv.diagnose(np.zeros(1000), fs=12_000.0, rpm=1797.0, prewhitening="whiten")


def test_diagnose_a_run_up_over_orders():
    # A 1500 -> 2100 rpm run-up (+-17 %) with an outer-race spall: over shaft orders
    # (shaft_angle given) the outer race, its counted harmonics within 0.1 % of
    # h x BPFO's order (3.5848 for the 6205, fault_frequencies at 60 rpm = 1 Hz);
    # over frequency at the mean speed the comb is smeared and not found.
    fs = 12_000.0
    sim = bv.simulate(bearing="6205", faults=[{"race": "outer", "defect_deg": 270.0}],
                      rpm=1500.0, rpm_end=2100.0, duration_s=2.0, fs=fs, seed=3)
    d = bv.diagnose(sim["ay"], fs=fs, rpm=None, shaft_angle=sim["shaft_angle"])
    assert d["verdict"] == "outer", d["summary"]
    assert "orders" in d["domain"]
    assert d["rpm"] == pytest.approx(1800.0, rel=1e-3)
    bpfo = bv.fault_frequencies("6205", 60.0)["bpfo"]
    outer = next(e for e in d["evidence"] if e["kind"] == "outer")
    counted = [h for h in outer["harmonics"] if h["detected"] and h.get("discounted") is None and h.get("shared_with") is None]
    assert len(counted) >= 2
    for h in counted:
        assert h["frequency_hz"] == pytest.approx(h["order"] * bpfo, rel=1e-3)
    assert bv.diagnose(sim["ay"], fs=fs, rpm=1800.0)["verdict"] != "outer"
    with pytest.raises(ValueError, match="rpm"):
        bv.diagnose(sim["ay"], fs=fs, rpm=None)
    with pytest.raises(ValueError):
        bv.diagnose(sim["ay"], fs=fs, rpm=None, shaft_angle=sim["shaft_angle"][:-5])
    with pytest.raises(ValueError, match="1-D"):
        bv.diagnose(sim["ay"], fs=fs, rpm=None, shaft_angle=np.zeros((2, 3)))


def test_read_record_errors():
    with pytest.raises(FileNotFoundError, match="nowhere.npz"):
        bv.read_record("/nowhere.npz")
    with pytest.raises(ValueError, match="extension"):
        bv.read_record("/tmp/file.xyz")


def test_simulate_outer_race_shows_bpfo_and_meta():
    fs, rpm = 12_000.0, 1797.0
    sim = bv.simulate(
        bearing="6205",
        faults=[{"race": "outer", "defect_deg": 270.0}],
        rpm=rpm,
        duration_s=1.1,
        fs=fs,
        seed=7,
    )
    t, ay = sim["t"], sim["ay"]
    assert t.shape == ay.shape == sim["ax"].shape == (int(1.1 * fs) + 1,)
    np.testing.assert_allclose(t, np.arange(len(t)) / fs, rtol=0, atol=1e-12)
    meta = json.loads(sim["meta"])
    assert meta["fault"] == "outer" and meta["seed"] == 7 and meta["rpm"] == rpm
    assert meta["faults"][0]["defect_deg"] == 270.0 and meta["sample_rate_hz"] == fs
    assert meta["bearing"] == "cwru_6205" and meta["generator"].startswith("bearing-vibration ")
    # Kinematic BPFO (CWRU multiple 3.5848 x shaft) is the largest envelope line.
    f, a = bv.envelope_spectrum(ay[1200:], fs, band=(1000.0, 5000.0))
    peak = f[np.argmax(a[f < 500.0])]
    assert abs(peak - 3.5848 * rpm / 60.0) <= 1.0 + 0.01 * peak
    # Same arguments, same record.
    again = bv.simulate(bearing="6205", faults=[{"race": "outer", "defect_deg": 270.0}], rpm=rpm, duration_s=1.1, fs=fs, seed=7)
    assert np.array_equal(again["ay"], ay) and again["meta"] == sim["meta"]


def test_simulate_takes_the_fan_end_6203():
    sim = bv.simulate(bearing="6203", faults=[{"race": "outer", "defect_deg": 270.0}], duration_s=0.05)
    meta = json.loads(sim["meta"])
    assert meta["bearing"] == "cwru_6203" and "sensor" not in sim
    # the 6203's 8 balls: ball 8 does not exist, ball 7 does
    with pytest.raises(ValueError, match="ball"):
        bv.simulate(bearing="6203", faults=[{"race": "ball", "ball": 8, "defect_deg": 0.0}], duration_s=0.05)
    bv.simulate(bearing="6203", faults=[{"race": "ball", "ball": 7, "defect_deg": 0.0}], duration_s=0.02)


def test_simulate_rejects_bad_arguments():
    # Errors name the Python keyword, not the Rust parameter it sets (`shaft_rpm`).
    with pytest.raises(ValueError, match="`rpm` = -1"):
        bv.simulate(rpm=-1.0, duration_s=0.05)
    with pytest.raises(ValueError, match="`fs` = -5"):
        bv.simulate(fs=-5.0, duration_s=0.05)
    with pytest.raises(ValueError, match="unknown variant `cage`"):
        bv.simulate(faults=[{"race": "cage", "defect_deg": 0.0}], duration_s=0.05)
    with pytest.raises(ValueError, match="`ball` = 2"):
        bv.simulate(faults=[{"race": "inner", "ball": 2, "defect_deg": 0.0}], duration_s=0.05)
    with pytest.raises(ValueError, match="ball"):  # the 6205 has 9 balls, 0..8
        bv.simulate(faults=[{"race": "ball", "ball": 9, "defect_deg": 0.0}], duration_s=0.05)
    with pytest.raises(ValueError, match="slip_percent"):
        bv.simulate(slip_percent=20.0, duration_s=0.05)
    with pytest.raises(ValueError, match="`rpm_end` = NaN"):
        bv.simulate(rpm_end=float("nan"), duration_s=0.05)
    with pytest.raises(ValueError, match="unknown field `angle`"):
        bv.simulate(faults=[{"race": "outer", "angle": 0.0}], duration_s=0.05)
    with pytest.raises(ValueError, match="known presets"):
        bv.simulate(bearing="6309", duration_s=0.05)
    with pytest.raises(ValueError, match="depth"):
        bv.simulate(faults=[{"race": "outer", "defect_deg": 0.0, "defect_depth_m": -1.0}], duration_s=0.05)
    with pytest.raises(ValueError, match="seed"):
        bv.simulate(seed=-1, duration_s=0.05)
    with pytest.raises(TypeError):
        bv.simulate(fs="fast", duration_s=0.05)


@pytest.mark.parametrize(
    "call, message, rust_name",
    [
        (lambda: bv.simulate(rolling_elements="bogus", duration_s=0.05),
         "`rolling_elements` = bogus is unknown: expected one of inertial, quasi_static", None),
        (lambda: bv.simulate(preset="cwru_rug", duration_s=0.05), "`preset` = cwru_rug is unknown", None),
        (lambda: bv.simulate(preset="cwru_rig", bearing="6203", duration_s=0.05),
         "`bearing` = 6203 with `preset` = cwru_rig: preset cwru_rig is the 6205", None),
        (lambda: bv.simulate(preset="cwru_rig", faults=[{"race": "outer", "defect_deg": 0.0, "defect_length_m": 1e-3}],
                             duration_s=0.05),
         "`faults` = faults[0].defect_length_m without `shape` with `preset` = cwru_rig", None),
        (lambda: bv.simulate(preset="cwru_rig", cwru_size=-0.007, duration_s=0.05), "`cwru_size` = -0.007", "size_in"),
        (lambda: bv.simulate(rpm=-5.0, duration_s=0.05), "`rpm` = -5", "shaft_rpm"),
        (lambda: bv.diagnose(np.zeros(1000), fs=12_000.0, rpm=1797.0, prewhitening="whiten"),
         "`prewhitening` = whiten is unknown: expected one of none, cepstrum, drs", None),
        (lambda: bv.diagnose(np.zeros(1000), fs=12_000.0, rpm=None),
         "`rpm` = None with `shaft_angle` = None", None),
    ],
)
def test_value_errors_name_the_python_parameter_and_value(call, message, rust_name):
    # The typed errors of the front end (unknown names, combinations, parameters) reach
    # Python as ValueErrors naming the keyword as the caller spelled it, and its value.
    with pytest.raises(ValueError, match=re.escape(message)) as e:
        call()
    if rust_name is not None:
        assert f"`{rust_name}`" not in str(e.value)


def test_simulate_shaft_angle_is_the_integral_of_the_speed():
    # Constant speed: theta = 2 pi rpm/60 t; linear ramp w0 -> w1 over T:
    # theta = w0 t + (w1 - w0) t^2 / (2 T).
    fs, T = 12_000.0, 0.2
    const = bv.simulate(rpm=1797.0, duration_s=T, fs=fs)
    t = const["t"]
    assert const["shaft_angle"].shape == t.shape
    np.testing.assert_allclose(const["shaft_angle"], 2 * np.pi * 1797.0 / 60.0 * t, rtol=1e-9, atol=1e-9)
    ramp = bv.simulate(rpm=1500.0, rpm_end=1800.0, duration_s=T, fs=fs)
    w0, w1 = 2 * np.pi * 1500.0 / 60.0, 2 * np.pi * 1800.0 / 60.0
    np.testing.assert_allclose(ramp["shaft_angle"], w0 * t + (w1 - w0) * t**2 / (2 * T), rtol=1e-9, atol=1e-9)
    meta = json.loads(ramp["meta"])
    assert (meta["rpm"], meta["rpm_end"]) == (1500.0, 1800.0)
    assert meta["scenario"]["speed_profile_rad_s"] is not None
    assert json.loads(const["meta"])["rpm_end"] is None


def test_simulate_inner_race_shows_bpfi():
    fs, rpm = 12_000.0, 1797.0
    sim = bv.simulate(faults=[{"race": "inner", "defect_deg": 270.0}], rpm=rpm, duration_s=1.1, fs=fs)
    meta = json.loads(sim["meta"])
    assert meta["fault"] == "inner" and meta["scenario"]["faults"] == ["inner"]
    # Kinematic BPFI: CWRU's multiple 5.4152 x shaft (162.2 Hz). An inner-race spall turns
    # through the load zone once per revolution, so its envelope line comes with sidebands
    # at BPFI + k shaft (Randall & Antoni, MSSP 25 (2011), sec. 2): the strongest line
    # between 100 and 400 Hz is on that comb (|k| <= 3), and BPFI itself is the largest
    # line within +-10 Hz of it.
    f, a = bv.envelope_spectrum(sim["ay"][1200:], fs, band=(1000.0, 5000.0))
    shaft, bpfi = rpm / 60.0, 5.4152 * rpm / 60.0
    win = (f > 100.0) & (f < 400.0)
    peak = f[win][np.argmax(a[win])]
    assert min(abs(peak - (bpfi + k * shaft)) for k in range(-3, 4)) <= 1.0 + 0.01 * peak
    near = np.abs(f - bpfi) <= 10.0
    assert abs(f[near][np.argmax(a[near])] - bpfi) <= 1.0 + 0.01 * bpfi


def test_simulate_several_faults_slip_and_seed():
    base = dict(rpm=1797.0, duration_s=0.15, fs=12_000.0)
    faults = [{"race": "inner", "defect_deg": 0.0}, {"race": "ball", "ball": 3, "defect_deg": 180.0}]
    two = bv.simulate(faults=faults, **base)
    meta = json.loads(two["meta"])
    assert meta["fault"] == "inner+ball"
    assert [d["race"] for d in meta["scenario"]["defects"]] == ["inner", "ball"]
    assert meta["scenario"]["defects"][1]["ball"] == 3 and meta["faults"][1]["ball"] == 3
    healthy = bv.simulate(**base)
    assert not np.array_equal(two["ay"], healthy["ay"])
    # No slip: the seed changes nothing. With slip: the same seed gives the same bits,
    # another seed another record.
    assert np.array_equal(bv.simulate(seed=1, **base)["ay"], bv.simulate(seed=2, **base)["ay"])
    a = bv.simulate(slip_percent=1.0, seed=1, faults=faults, **base)
    b = bv.simulate(slip_percent=1.0, seed=1, faults=faults, **base)
    c = bv.simulate(slip_percent=1.0, seed=2, faults=faults, **base)
    assert np.array_equal(a["ay"], b["ay"]) and a["meta"] == b["meta"]
    assert not np.array_equal(a["ay"], c["ay"])
    m = json.loads(a["meta"])
    assert (m["slip_percent"], m["seed"], m["scenario"]["slip_percent"]) == (1.0, 1, 1.0)
