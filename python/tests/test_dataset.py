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
    "signal": {"duration_s": 0.1, "settle_s": 0.02, "sample_rate_hz": 4000.0, "channels": ["ax", "ay"]},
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
