"""Dask throughput: the same dataset written by a LocalCluster of 1 worker and of 2
workers (one thread each, RAYON_NUM_THREADS=1 in every worker), records per minute and
the ratio (issue 12's goal: >= 1.8 on the 2-core machine). Each run writes a fresh
folder; both give the same bytes (checked here by SHA-256).

    python python/benches/dask_throughput.py --spec target/throughput/spec.toml --out target/throughput

Called by scripts/throughput.sh. The load average before and after each run is printed:
on a shared machine other processes take cores too and the ratio is a lower bound.
"""

from __future__ import annotations

import argparse
import hashlib
import os
import shutil
import time
from pathlib import Path

os.environ["RAYON_NUM_THREADS"] = "1"  # inherited by the worker processes

from dask import distributed  # noqa: E402

from bearing_vibration import dataset  # noqa: E402


def load() -> str:
    return " ".join(Path("/proc/loadavg").read_text().split()[:3])


def digest(folder: Path) -> dict:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.iterdir())}


def run(spec: Path, out: Path, workers: int) -> float:
    shutil.rmtree(out, ignore_errors=True)
    with distributed.LocalCluster(
        n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster, distributed.Client(cluster) as client:
        client.wait_for_workers(workers)
        before = load()
        start = time.monotonic()
        s = dataset.generate(spec, out, client=client, progress=False)
        seconds = time.monotonic() - start
    assert s["complete"], s
    rate = 60.0 * s["records_written"] / seconds
    print(f"== Dask {workers} worker(s): {s['records_written']} records in {seconds:.1f} s = "
          f"{rate:.1f} records/min; load before {before}, after {load()}")
    return rate


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", type=Path, required=True)
    ap.add_argument("--out", type=Path, required=True)
    a = ap.parse_args()
    one = run(a.spec, a.out / "dask-1", 1)
    two = run(a.spec, a.out / "dask-2", 2)
    same = digest(a.out / "dask-1") == digest(a.out / "dask-2")
    print(f"== Dask 2 workers / 1 worker: {two / one:.2f}x (goal >= 1.8); same bytes: {same}")


if __name__ == "__main__":
    main()
