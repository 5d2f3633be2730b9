"""Sim-to-real check: train on simulated records only, test on the real CWRU records.

    python python/examples/sim_to_real.py                  # the shipped CWRU-like set (432 records)
    python python/examples/sim_to_real.py --spec examples/specs/cwru_rig_like.toml   # sensor preset (144)
    python python/examples/sim_to_real.py --quick          # one record per grid point (64 records)
    python python/examples/sim_to_real.py --data DIR ...   # real records elsewhere

1. Generates (or reuses: the engine skips complete shard files) the labelled simulated
   set of ``examples/specs/cwru_like.toml`` with the dataset engine
   (``bearing_vibration.dataset.generate``) into ``target/sim_to_real/<name>``. The
   records are the spec's ``DE`` channel when it writes one (the ``cwru_rig`` sensor
   preset: the simulated accelerometer on the housing, in g, as the real records), else
   ``ay`` (the inner race's vertical acceleration).
2. Computes envelope features of every record: the envelope spectrum
   (``bearing_vibration.envelope_spectrum``, fixed band ``BAND_HZ``) read at the first
   ``HARMONICS`` harmonics of FTF, BPFO, BPFI and 2 x BSF
   (``bearing_vibration.fault_frequencies`` at the record's speed), each the largest line
   within +-``TOLERANCE`` of the harmonic, divided by the median of the envelope
   spectrum between ``FLOOR_HZ`` (the floor), as log10. Ratios of one spectrum's lines,
   so the units (simulated m/s^2 of the inner race, measured g on the housing) and the
   gain cancel; orders of the bearing's own frequencies, so the 6203 fan-end records use
   the same features.
3. Trains a nearest-centroid classifier (labels none/outer/inner/ball) on the
   standardised features of the simulated records.
4. Tests it on 1-s segments of the real records in ``../shared/data/cwru`` and
   ``cwru-extra`` (the 48 kHz healthy record is resampled to 12 kHz), per segment and per
   record (majority of its segments), and prints the confusion table.

Why a nearest centroid in NumPy and not scikit-learn: it needs no new dependency (the
package's test environment has NumPy and SciPy), it has no hyper-parameter that could be
tuned to the real records, and with 12 features and 4 classes it is the plain baseline
that says whether the simulated features land near the measured ones at all.

The real records are the test set only: nothing here is fitted or chosen on them.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path
from typing import Dict, List, Sequence, Tuple

import numpy as np

import bearing_vibration as bv
from bearing_vibration import dataset

REPO = Path(__file__).resolve().parents[2]
SPEC = REPO / "examples" / "specs" / "cwru_like.toml"
CLASSES = ("none", "outer", "inner", "ball")
FAMILIES = ("ftf", "bpfo", "bpfi", "two_bsf")
BAND_HZ = (2000.0, 5000.0)   # the demodulation band of python/README.md's example
HARMONICS = 3
TOLERANCE = 0.02             # CWRU: the speed drifts by a few rpm (README of the data)
FLOOR_HZ = (5.0, 500.0)
FS = 12_000.0
SEGMENT = 12_000             # 1 s at 12 kHz, the length of a simulated record

# Real records: the DE12 files have the fault in the drive-end 6205 (channel DE), the FE
# files in the fan-end 6203 (channel FE); the label is the name's second part.
LABELS = {"OR": "outer", "IR": "inner", "B": "ball", "Normal": "none"}


def features(x: np.ndarray, fs: float, rpm: float, bearing: str = "6205") -> np.ndarray:
    """The envelope features of one signal (module docs): ``len(FAMILIES) * HARMONICS``
    values, log10 of line / floor."""
    f, a = bv.envelope_spectrum(np.asarray(x, dtype=np.float64), fs, band=BAND_HZ)
    lines = bv.fault_frequencies(bearing, rpm=rpm)
    floor_win = (f >= FLOOR_HZ[0]) & (f <= FLOOR_HZ[1])
    floor = float(np.median(a[floor_win]))
    if not floor > 0.0:
        raise ValueError(f"envelope spectrum floor = {floor}: a constant signal?")
    out = []
    for fam in FAMILIES:
        for h in range(1, HARMONICS + 1):
            centre = h * lines[fam]
            win = np.abs(f - centre) <= TOLERANCE * centre + (f[1] - f[0])
            out.append(np.log10(a[win].max() / floor))
    return np.asarray(out)


class NearestCentroid:
    """Nearest class centroid in the features standardised with the training set's
    mean and standard deviation (Euclidean distance)."""

    def fit(self, X: np.ndarray, y: Sequence[str]) -> "NearestCentroid":
        y = np.asarray(y)
        self.mean = X.mean(axis=0)
        self.std = X.std(axis=0)
        self.std[self.std == 0.0] = 1.0
        Z = (X - self.mean) / self.std
        self.classes = [c for c in CLASSES if np.any(y == c)]
        self.centroids = np.stack([Z[y == c].mean(axis=0) for c in self.classes])
        return self

    def predict(self, X: np.ndarray) -> List[str]:
        Z = (np.atleast_2d(X) - self.mean) / self.std
        d = ((Z[:, None, :] - self.centroids[None, :, :]) ** 2).sum(axis=2)
        return [self.classes[i] for i in d.argmin(axis=1)]


def quick_spec(path: Path) -> Dict:
    """The spec with one record per grid point (``repeats = 1``) under another name."""
    import tomllib  # Python >= 3.11

    spec = tomllib.loads(path.read_text(encoding="utf-8"))
    spec["name"] = spec.get("name", "spec") + "_quick"
    for g in spec["group"]:
        g["repeats"] = 1
    return spec


def simulated_set(spec, out: Path, progress: bool = True) -> Tuple[np.ndarray, List[str]]:
    """Generates (or completes) the dataset of ``spec`` in ``out``; returns the features
    of every record and its fault label."""
    summary = dataset.generate(spec, out, progress=progress)
    if not summary["complete"]:
        raise RuntimeError(f"dataset in {out} is incomplete: {summary}")
    import pyarrow.parquet as pq

    meta = pq.read_table(out / "metadata.parquet").to_pydict()
    channels = json.loads((out / "dataset.json").read_text(encoding="utf-8"))["channels"]
    channel = "DE" if "DE" in channels else "ay"
    X, y = [], []
    shards: Dict[int, np.ndarray] = {}
    for i, shard, row in zip(meta["id"], meta["shard"], meta["row"]):
        if shard not in shards:
            shards[shard] = np.load(out / f"shard-{shard:05d}.npz")[channel]
        X.append(features(shards[shard][row], meta["sample_rate_hz"][i], meta["rpm"][i]))
        y.append(meta["fault"][i])
    return np.asarray(X), y


def real_records(data: Path) -> List[Tuple[str, str, str, np.ndarray]]:
    """``(name, label, bearing, signal at 12 kHz)`` of every labelled real record in
    ``data/cwru`` and ``data/cwru-extra``."""
    from scipy.signal import resample_poly

    out = []
    for folder in ("cwru", "cwru-extra"):
        for p in sorted((data / folder).glob("*.npz")):
            parts = p.stem.split("_")
            label = LABELS.get(parts[1])
            if label is None:
                continue
            fan_end = p.stem.endswith("_FE")
            x = bv.read_record(p, "FE" if fan_end else "DE")
            if label == "none":  # 1797_Normal.npz: 48 kHz
                x = resample_poly(x, 1, 4)
            out.append((f"{folder}/{p.name}", label, "6203" if fan_end else "6205", x))
    return out


def evaluate(model: NearestCentroid, records, rpm: float = 1797.0) -> Dict:
    """Per-segment and per-record predictions, accuracies and confusion tables."""
    rows = []
    for name, label, bearing, x in records:
        n = len(x) // SEGMENT
        X = np.stack([features(x[k * SEGMENT:(k + 1) * SEGMENT], FS, rpm, bearing) for k in range(n)])
        pred = model.predict(X)
        votes = {c: pred.count(c) for c in CLASSES}
        rows.append({"name": name, "label": label, "bearing": bearing, "segments": n,
                     "correct": sum(p == label for p in pred), "votes": votes,
                     "vote": max(CLASSES, key=lambda c: (votes[c], -CLASSES.index(c)))})
    return {"records": rows}


def confusion(pairs: Sequence[Tuple[str, str]]) -> str:
    """A text confusion table, true classes by row."""
    head = "true \\ predicted " + " ".join(f"{c:>6}" for c in CLASSES)
    lines = [head]
    for t in CLASSES:
        lines.append(f"{t:<17}" + " ".join(f"{sum(1 for a, b in pairs if a == t and b == p):>6}" for p in CLASSES))
    return "\n".join(lines)


def report(result: Dict, train_acc: float, n_train: int) -> Dict:
    rows = result["records"]
    summary = {"n_train": n_train, "train_accuracy": train_acc}
    for subset, keep in (("all", lambda r: True), ("drive_end_6205", lambda r: r["bearing"] == "6205"),
                         ("fan_end_6203", lambda r: r["bearing"] == "6203")):
        sel = [r for r in rows if keep(r)]
        segs = sum(r["segments"] for r in sel)
        summary[subset] = {
            "records": len(sel),
            "record_accuracy": sum(r["vote"] == r["label"] for r in sel) / max(len(sel), 1),
            "segments": segs,
            "segment_accuracy": sum(r["correct"] for r in sel) / max(segs, 1),
        }
    return summary


def main(argv: Sequence[str] = ()) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", type=Path, default=SPEC)
    ap.add_argument("--out", type=Path, default=None, help="dataset folder (default target/sim_to_real/NAME)")
    ap.add_argument("--data", type=Path, default=Path(os.environ.get("CWRU_DATA_DIR", REPO.parent / "shared" / "data" / "cwru")).parent,
                    help="folder holding cwru/ and cwru-extra/ (default ../shared/data)")
    ap.add_argument("--quick", action="store_true", help="one simulated record per grid point")
    ap.add_argument("--json", action="store_true", help="print the summary as JSON")
    a = ap.parse_args(list(argv) or None)
    if not (a.data / "cwru").is_dir():
        print(f"real records not found in {a.data}/cwru (give --data or CWRU_DATA_DIR)", file=sys.stderr)
        return 2
    spec = quick_spec(a.spec) if a.quick else a.spec
    name = spec["name"] if isinstance(spec, dict) else a.spec.stem
    out = a.out or REPO / "target" / "sim_to_real" / name
    X, y = simulated_set(spec, out)
    model = NearestCentroid().fit(X, y)
    train_acc = float(np.mean(np.asarray(model.predict(X)) == np.asarray(y)))
    result = evaluate(model, real_records(a.data))
    summary = report(result, train_acc, len(y))
    if a.json:
        print(json.dumps({"summary": summary, **result}, indent=1))
        return 0
    print(f"trained on {len(y)} simulated records ({out}); accuracy on them {train_acc:.3f}")
    for r in result["records"]:
        print(f"  {r['name']:<34} {r['label']:<6} -> {r['vote']:<6} "
              f"({r['correct']}/{r['segments']} segments right; votes {r['votes']})")
    print(confusion([(r["label"], r["vote"]) for r in result["records"]]))
    for k in ("all", "drive_end_6205", "fan_end_6203"):
        s = summary[k]
        print(f"{k}: records {s['record_accuracy']:.3f} of {s['records']}, "
              f"1-s segments {s['segment_accuracy']:.3f} of {s['segments']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
