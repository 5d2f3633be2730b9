"""The sim-to-real check (python/examples/sim_to_real.py): its envelope features on a
synthetic amplitude-modulated signal whose modulation frequency is known, the
nearest-centroid classifier on points whose nearest centroid is known, and a tiny
end-to-end run (8 short simulated records) evaluated on every real record."""

from __future__ import annotations

import importlib.util
import sys

import numpy as np
import pytest

import bearing_vibration as bv

from conftest import REPO

_path = REPO / "python" / "examples" / "sim_to_real.py"
_spec = importlib.util.spec_from_file_location("sim_to_real", _path)
s2r = importlib.util.module_from_spec(_spec)
sys.modules["sim_to_real"] = s2r
_spec.loader.exec_module(s2r)


@pytest.mark.parametrize("family", ["bpfo", "bpfi", "two_bsf"])
def test_features_peak_at_the_modulated_family(family):
    # A 3 kHz carrier (inside the band) amplitude-modulated at one fault frequency: that
    # family's first harmonic is the largest feature, and the unit cancels.
    fs, rpm = 12_000.0, 1797.0
    f_mod = bv.fault_frequencies("6205", rpm=rpm)[family]
    t = np.arange(12_000) / fs
    rng = np.random.default_rng(3)
    x = (1.0 + 0.5 * np.cos(2 * np.pi * f_mod * t)) * np.cos(2 * np.pi * 3000.0 * t)
    x += 0.05 * rng.standard_normal(t.size)
    feats = s2r.features(x, fs, rpm)
    assert feats.shape == (len(s2r.FAMILIES) * s2r.HARMONICS,)
    first = s2r.FAMILIES.index(family) * s2r.HARMONICS
    assert int(np.argmax(feats)) == first
    np.testing.assert_allclose(s2r.features(9.81 * x, fs, rpm), feats, rtol=1e-9, atol=1e-12)


def test_nearest_centroid_assigns_the_nearest_class():
    X = np.array([[0.0, 0.0], [0.0, 2.0], [10.0, 0.0], [10.0, 2.0]])
    m = s2r.NearestCentroid().fit(X, ["none", "none", "outer", "outer"])
    # standardised: mean (5, 1), std (5, 1); centroids (-1, 0) and (1, 0)
    np.testing.assert_allclose(m.centroids, [[-1.0, 0.0], [1.0, 0.0]])
    assert m.predict(np.array([[4.0, 100.0], [6.0, -50.0]])) == ["none", "outer"]


TINY = {
    "name": "sim_to_real_tiny",
    "master_seed": 3,
    "records_per_shard": 4,
    "signal": {"record_s": 0.5, "settle_s": 0.05, "sample_rate_hz": 12_000.0},
    "group": [
        {"label": "normal", "fault": "none", "rpm": [1797, 1730]},
        *[
            {"label": f, "fault": f, "rpm": [1797, 1730], "defect_deg": 270.0,
             "defect_length_m": 5.334e-4, "defect_depth_m": 2.794e-4, "edge_radius_m": 5e-5}
            for f in ("outer", "inner", "ball")
        ],
    ],
}


def test_ses_orders_peaks_at_the_modulation_order():
    # a 3 kHz carrier amplitude-modulated at BPFO: the largest ses_orders value is at the
    # order nearest BPFO / f_r (docs/dataset.md, protocol), and the unit cancels
    fs, rpm = 12_000.0, 1797.0
    lines = bv.fault_frequencies("6205", rpm=rpm)
    t = np.arange(12_000) / fs
    rng = np.random.default_rng(5)
    x = (1.0 + 0.5 * np.cos(2 * np.pi * lines["bpfo"] * t)) * np.cos(2 * np.pi * 3000.0 * t)
    x += 0.05 * rng.standard_normal(t.size)
    v = s2r.ses_orders(x, fs, rpm)
    assert v.shape == s2r.ORDERS.shape
    order = lines["bpfo"] / lines["shaft"]
    # within the half-width plus one bin of the 1-s spectrum (1 Hz), which neighbouring
    # orders share
    reach = s2r.ORDER_HALF_WIDTH + 1.0 / lines["shaft"]
    assert abs(s2r.ORDERS[int(np.argmax(v))] - order) <= reach
    np.testing.assert_allclose(s2r.ses_orders(9.81 * x, fs, rpm), v, atol=1e-9)
    with pytest.raises(ValueError, match="rpm"):
        s2r.ses_orders(x, fs, -1.0)


def test_vote_and_centres_follow_the_protocol():
    assert s2r.vote(["outer", "inner", "inner"]) == "inner"
    assert s2r.vote(["ball", "outer"]) == "outer"  # a tie goes to the first of CLASSES
    assert s2r.vote(["-", "-"]) == "-"
    spec = {"name": "x", "group": [{"rpm": {"uniform": [1700, 1800]}, "load_n": {"log_uniform": [10, 40]},
                                    "slip_percent": {"normal": [0.05, 0.01]},
                                    "defect_deg": {"choice": [270, 0]}, "cwru_size_in": [0.007, 0.014]}]}
    g = s2r.derandomised(spec)["group"][0]
    assert g == {"rpm": 1750.0, "load_n": 20.0, "slip_percent": 0.05, "defect_deg": 270,
                 "cwru_size_in": [0.007, 0.014]}


def test_the_phenomenological_baseline_is_seeded_and_rings_at_the_fault():
    rng = lambda: np.random.default_rng([22, 0, 1])  # noqa: E731
    a = s2r.phenomenological_record("outer", "6205", 1797.0, rng())
    np.testing.assert_array_equal(a, s2r.phenomenological_record("outer", "6205", 1797.0, rng()))
    v = s2r.ses_orders(a, s2r.FS, 1797.0)
    lines = bv.fault_frequencies("6205", rpm=1797.0)
    order = lines["bpfo"] / lines["shaft"]
    near = np.abs(s2r.ORDERS - order) <= s2r.ORDER_HALF_WIDTH + 1.0 / lines["shaft"]
    assert v[near].max() > np.median(v) + 1.0  # a decade above the median order
    with pytest.raises(ValueError, match="fault"):
        s2r.phenomenological_record("crack", "6205", 1797.0, rng())


def test_tiny_sim_to_real_run(tmp_path, cwru_dir):
    train = s2r.simulated_set(TINY, tmp_path / "sim", progress=False)
    signals, labels = train["6205"]
    assert labels == ["none"] * 2 + ["outer"] * 2 + ["inner"] * 2 + ["ball"] * 2
    assert all(len(x) == 6000 and np.all(np.isfinite(x)) for x, _, _ in signals)
    rows = s2r.spec_rows(tmp_path / "sim")
    phenom = s2r.phenomenological_set(rows, n=6000)
    assert set(phenom) == {"6205", "6203"} and len(phenom["6203"][1]) == 8
    records = s2r.real_records(cwru_dir.parent)
    names = {r[0] for r in records}
    assert "cwru/1797_OR_at6_7_DE12.npz" in names and "cwru/1797_Normal.npz:FE" in names
    result = s2r.run([("tiny", lambda: train), ("phenomenological", lambda: phenom)], records,
                     s2r.Progress(False))
    assert [r["training_set"] for r in result] == ["tiny", "phenomenological"]
    for row in result:
        assert set(row["results"]) == {f"{f}/{c}" for f in s2r.FEATURE_SETS for c in s2r.CLASSIFIERS}
        for res in row["results"].values():
            s = res["summary"]
            assert s["all"]["records"] == len(records)
            assert 0.0 <= s["all"]["record_accuracy"] <= 1.0
            for r in res["records"]:
                x = next(rec[3] for rec in records if rec[0] == r["name"])
                assert r["segments"] == len(x) // s2r.SEGMENT
                assert sum(r["votes"].values()) <= r["segments"]
    # the tiny set has no 6203 records: its ses_orders models leave the fan end unanswered
    fe = [r for r in result[0]["results"]["ses_orders/logistic_regression"]["records"]
          if r["bearing"] == "6203"]
    assert fe and all(r["vote"] == "-" for r in fe)
