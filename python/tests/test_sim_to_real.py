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
    "signal": {"duration_s": 0.5, "settle_s": 0.05, "sample_rate_hz": 12_000.0},
    "group": [
        {"label": "normal", "fault": "none", "rpm": [1797, 1730]},
        *[
            {"label": f, "fault": f, "rpm": [1797, 1730], "defect_deg": 270.0,
             "defect_length_m": 5.334e-4, "defect_depth_m": 2.794e-4, "edge_radius_m": 5e-5}
            for f in ("outer", "inner", "ball")
        ],
    ],
}


def test_tiny_sim_to_real_run(tmp_path, cwru_dir):
    X, y = s2r.simulated_set(TINY, tmp_path / "sim", progress=False)
    assert X.shape == (8, 12) and y == ["none"] * 2 + ["outer"] * 2 + ["inner"] * 2 + ["ball"] * 2
    assert np.all(np.isfinite(X))
    model = s2r.NearestCentroid().fit(X, y)
    records = s2r.real_records(cwru_dir.parent)
    names = {r[0] for r in records}
    assert "cwru/1797_OR_at6_7_DE12.npz" in names and "cwru/1797_Normal.npz" in names
    normal = next(r for r in records if r[0] == "cwru/1797_Normal.npz")
    assert len(normal[3]) == -(-len(bv.read_record(cwru_dir / "1797_Normal.npz", "DE")) // 4)
    result = s2r.evaluate(model, records)
    for r in result["records"]:
        x = next(rec[3] for rec in records if rec[0] == r["name"])
        assert r["segments"] == len(x) // s2r.SEGMENT and sum(r["votes"].values()) == r["segments"]
        assert 0 <= r["correct"] <= r["segments"] and r["vote"] in s2r.CLASSES
    summary = s2r.report(result, 1.0, len(y))
    assert summary["all"]["records"] == len(records)
    assert 0.0 <= summary["all"]["segment_accuracy"] <= 1.0
