"""The dataset engine from Python: shard splits, a Dask LocalCluster with 2 workers and a
run killed mid-way then resumed all give the same bytes (SHA-256 of every file) as one
uninterrupted process; the files read back with NumPy and pyarrow."""

from __future__ import annotations

import hashlib
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

import bearing_vibration as bv
from bearing_vibration import dataset

from conftest import REPO

# Short records so that a test takes seconds; two groups, a grid and two distributions.
SPEC = {
    "name": "pytest",
    "master_seed": 11,
    "records_per_shard": 3,
    "signal": {"record_s": 0.1, "settle_s": 0.02, "sample_rate_hz": 4000.0, "channels": ["ax", "ay"]},
    "group": [
        {"label": "normal", "fault": "none", "rpm": {"uniform": [1500, 1800]}, "repeats": 4},
        {
            "label": "outer",
            "fault": "outer",
            "rpm": [1797, 1730],
            "defect_deg": [0, 270, 90],
            "load_n": {"normal": [1000, 50]},
            "shape": "rectangular",
            "defect_length_m": 3.556e-4,
            "defect_depth_m": 2.794e-4,
        },
    ],
}
N_RECORDS = 4 + 2 * 3


def digest(folder: Path) -> dict:
    """SHA-256 of every file in the folder (hidden temporary files included)."""
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir())}


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("reference")
    s = dataset.generate(SPEC, out, progress=False)
    assert s["records_written"] == N_RECORDS and s["complete"]
    return digest(out)


def test_layout_and_content(tmp_path, reference):
    out = tmp_path / "ds"
    dataset.generate(SPEC, out, progress=False)
    assert digest(out) == reference
    info = dataset.info(SPEC)
    assert (info["n_records"], info["n_shards"], info["samples_per_record"]) == (N_RECORDS, 4, 400)
    assert sorted(reference) == sorted(["dataset.json", "metadata.parquet"] + info["shard_files"])
    ids = []
    for name in info["shard_files"]:
        z = np.load(out / name)
        assert z.files == ["id", "ax", "ay"]
        assert z["ay"].dtype == np.float32 and z["ay"].shape == (len(z["id"]), 400)
        assert np.all(np.isfinite(z["ay"]))
        ids.extend(z["id"].tolist())
    assert ids == list(range(N_RECORDS))

    pq = pytest.importorskip("pyarrow.parquet")
    t = pq.read_table(out / "metadata.parquet").to_pylist()
    assert [r["id"] for r in t] == ids
    assert [r["label"] for r in t] == ["normal"] * 4 + ["outer"] * 6
    assert all(r["defect_deg"] is None and r["shape"] is None for r in t[:4])
    assert [r["defect_deg"] for r in t[4:]] == [0.0, 270.0, 90.0] * 2
    assert [r["rpm"] for r in t[4:]] == [1797.0] * 3 + [1730.0] * 3
    assert all(1500 <= r["rpm"] < 1800 for r in t[:4]) and len({r["rpm"] for r in t[:4]}) == 4
    assert all(r["edge_radius_m"] is None for r in t)  # rectangular pits have no edge radius
    for r in t:
        f = r["shaft_hz"]
        assert f == pytest.approx(r["rpm"] / 60.0, rel=1e-12)
        assert r["bpfo_hz"] / f == pytest.approx(3.5848, abs=2e-3)  # CWRU's multiple
        assert (r["shard"], r["row"]) == divmod(r["id"], 3)


def test_shards_run_separately_equal_one_run(tmp_path, reference):
    out = tmp_path / "split"
    a = dataset.generate(SPEC, out, shard="0/2", progress=False)
    assert not a["complete"] and not (out / "metadata.parquet").exists()
    b = dataset.generate(SPEC, out, shard=(1, 2), progress=False)
    assert b["complete"] and a["shards_written"] + b["shards_written"] == 4
    assert digest(out) == reference
    # A rerun has nothing to do.
    again = dataset.generate(SPEC, out, progress=False)
    assert again["records_written"] == 0 and again["shards_skipped"] == 4


def test_the_spec_file_and_the_dict_give_the_same_dataset(tmp_path, reference):
    path = tmp_path / "spec.json"
    import json

    path.write_text(json.dumps(SPEC))
    dataset.generate(path, tmp_path / "from-file", progress=False)
    assert digest(tmp_path / "from-file") == reference


def test_a_dask_local_cluster_with_two_workers_gives_the_same_bytes(tmp_path, reference):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        s = dataset.generate(SPEC, tmp_path / "dask", client=client, progress=False)
    assert s["complete"] and s["shards_written"] == 4 and s["workers"] == 2
    assert digest(tmp_path / "dask") == reference


def test_a_killed_run_resumes_to_the_same_bytes(tmp_path, reference):
    # A longer spec, so that the kill lands mid-run: 30 records, 15 shard files.
    spec = dict(SPEC, records_per_shard=2, group=[dict(SPEC["group"][0], repeats=30)])
    full = tmp_path / "full"
    dataset.generate(spec, full, progress=False)
    expected = digest(full)

    out = tmp_path / "killed"
    code = textwrap.dedent(
        f"""
        import os
        os.environ["RAYON_NUM_THREADS"] = "1"
        from bearing_vibration import dataset
        dataset.generate({spec!r}, {str(out)!r}, progress=False)
        """
    )
    proc = subprocess.Popen([sys.executable, "-c", code], cwd=REPO)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(list(out.glob("shard-*.npz"))) < 3:
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done = sorted(out.glob("shard-*.npz"))
    assert 3 <= len(done) < 15, f"the kill came too late ({len(done)} shard files)"
    assert not (out / "metadata.parquet").exists()
    # What survived the kill is complete and final.
    for p in done:
        assert expected[p.name] == hashlib.sha256(p.read_bytes()).hexdigest()
    s = dataset.generate(spec, out, progress=False)
    assert s["shards_skipped"] >= 3 and s["complete"]
    assert digest(out) == expected


def test_errors_are_clean(tmp_path):
    with pytest.raises(ValueError, match="unknown field `slip_percent`"):
        dataset.generate(dict(SPEC, slip_percent=1.0), tmp_path / "a", progress=False)
    with pytest.raises(ValueError, match="unknown variant `cage`"):
        bad = dict(SPEC, group=[dict(SPEC["group"][1], fault="cage")])
        dataset.generate(bad, tmp_path / "b", progress=False)
    with pytest.raises(ValueError, match="shard"):
        dataset.generate(SPEC, tmp_path / "c", shard="2/2")
    with pytest.raises(FileNotFoundError):
        dataset.generate(tmp_path / "missing.toml", tmp_path / "d")
    dataset.generate(SPEC, tmp_path / "e", shard="0/4", progress=False)
    with pytest.raises(ValueError, match="another dataset"):
        dataset.generate(dict(SPEC, master_seed=12), tmp_path / "e", progress=False)
    with pytest.raises(TypeError):
        dataset.generate(42, tmp_path / "f")


def test_the_shipped_spec_parses():
    info = dataset.info(REPO / "examples" / "specs" / "cwru_like.toml")
    assert info["n_records"] == 432 and info["samples_per_record"] == 12_000


# The sensor preset in a spec: a dict as a user writes it, generated by the engine from
# Python, against `simulate(preset="cwru_rig")` with the record's seed: the same simulated
# sensor signal (slip drawn from the seed) and noise of the preset's level. (The noise
# samples differ: `simulate` measures the whole run from t = 0, a dataset record the part
# after settling, as `rig::CwruRig` does; tests/dataset.rs checks the bits of `DE`
# against the rig.)
RIG_SPEC = {
    "name": "pytest_rig",
    "master_seed": 4,
    "records_per_shard": 2,
    "signal": {"record_s": 0.15, "sample_rate_hz": 12_000.0, "channels": ["DE", "sensor"], "dtype": "float64"},
    "group": [
        {"label": "outer", "fault": "outer", "preset": "cwru_rig", "defect_deg": 270.0, "cwru_size_in": 0.014},
        {"label": "normal", "fault": "none", "preset": "cwru_rig", "noise_snr_db": 3.0},
    ],
}


def test_cwru_rig_records_equal_simulate(tmp_path):
    import pyarrow.parquet as pq

    s = dataset.generate(RIG_SPEC, tmp_path, progress=False)
    assert s["complete"] and s["records_written"] == 2
    meta = pq.read_table(tmp_path / "metadata.parquet").to_pydict()
    shard = np.load(tmp_path / "shard-00000.npz")
    assert shard["DE"].shape == shard["sensor"].shape == (2, 1800)
    assert meta["preset"] == ["cwru_rig", "cwru_rig"] and meta["cwru_size_in"][0] == 0.014
    faults = ([{"race": "outer", "defect_deg": 270.0}], [])
    extra = ({"cwru_size": 0.014}, {"noise_snr_db": 3.0})
    for row in range(2):
        sim = bv.simulate(preset="cwru_rig", faults=faults[row], duration_s=0.25, seed=meta["seed"][row], **extra[row])
        np.testing.assert_array_equal(shard["sensor"][row], sim["sensor"][1200:3000])
    # the outer record's noise: the preset's density 8.954e-3 (m/s²)/√Hz, σ = ρ √(fs/2)
    noise = shard["DE"][0] * 9.80665 - shard["sensor"][0]
    assert abs(np.std(noise) / (8.954e-3 * np.sqrt(6000.0)) - 1) < 0.1  # 1800 samples: 1.7 % s.e.
    assert meta["noise_density"] == [8.954e-3, None] and meta["noise_snr_db"] == [None, 3.0]


def test_bad_cwru_rig_spec_value_is_a_value_error(tmp_path):
    bad = {**RIG_SPEC, "group": [{**RIG_SPEC["group"][0], "cwru_size_in": -0.014}]}
    with pytest.raises(ValueError, match="cwru_size_in"):
        dataset.generate(bad, tmp_path, progress=False)
