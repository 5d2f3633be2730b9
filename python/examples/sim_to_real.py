"""Sim-to-real benchmark: train on simulated records only, test on the real CWRU records.

    python python/examples/sim_to_real.py                     # the protocol's rows (docs/dataset.md)
    python python/examples/sim_to_real.py --spec A.toml ...   # more training sets, one row each
    python python/examples/sim_to_real.py --quick             # one record per grid point
    python python/examples/sim_to_real.py --data DIR          # real records elsewhere
    python python/examples/sim_to_real.py --json              # the whole result as JSON

The protocol (training sets, test set, segments, features, classifiers, the headline) is
written down in ``docs/dataset.md``, section "Sim-to-real protocol", and was fixed before
any real-record result was looked at. In short:

1. Training sets, one row of the table each: the phenomenological generator
   (``phenomenological_set``: impulse trains at the fault frequency with 1 % jitter,
   load-zone/shaft/cage modulation, one resonance, noise), the shipped spec
   ``examples/specs/cwru_rig_like.toml`` with every distribution replaced by its centre
   (``derandomised``), the shipped spec, and every ``--spec``. The specs are generated
   (or reused: the engine skips complete shard files) with the dataset engine into
   ``target/sim_to_real/<name>``; their ``DE`` channel is the drive-end 6205, ``FE`` the
   fan-end 6203 (``ay`` when neither is written).
2. Test set: every labelled real record of ``../shared/data/cwru`` and ``cwru-extra``
   (the fault's bearing's channel) and the healthy record at both ends, in 1-s segments,
   per segment and per record (majority vote).
3. Features ``env12`` (12 envelope lines over the floor at the bearing's own fault
   frequencies) and ``ses_orders`` (the squared envelope spectrum on 0.5-12 shaft
   orders, normalised), classifiers nearest centroid (NumPy), logistic regression and
   gradient boosting (scikit-learn, fixed defaults).

The real records are the test set only: nothing here is fitted or chosen on them.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

import bearing_vibration as bv
from bearing_vibration import dataset

REPO = Path(__file__).resolve().parents[2]
SPEC = REPO / "examples" / "specs" / "cwru_rig_like.toml"
CLASSES = ("none", "outer", "inner", "ball")
BEARINGS = ("6205", "6203")            # drive end, fan end
CHANNEL = {"6205": "DE", "6203": "FE"}
FAMILIES = ("ftf", "bpfo", "bpfi", "two_bsf")
BAND_HZ = (2000.0, 5000.0)   # the demodulation band of python/README.md's example
HARMONICS = 3
TOLERANCE = 0.02             # CWRU: the speed drifts by a few rpm (README of the data)
FLOOR_HZ = (5.0, 500.0)
ORDERS = np.round(np.arange(0.5, 12.0 + 1e-9, 0.05), 10)   # ses_orders' axis, shaft orders
ORDER_HALF_WIDTH = 0.025
FS = 12_000.0
SEGMENT = 12_000             # 1 s at 12 kHz, the length of a simulated record
REAL_RPM = 1797.0            # the READMEs' nominal speed of every shared record
FEATURE_SETS = ("env12", "ses_orders")
CLASSIFIERS = ("nearest_centroid", "logistic_regression", "gradient_boosting")
HEADLINE = ("ses_orders", "logistic_regression")

# Real records: the DE12 files have the fault in the drive-end 6205 (channel DE), the FE
# files in the fan-end 6203 (channel FE); the label is the name's second part.
LABELS = {"OR": "outer", "IR": "inner", "B": "ball", "Normal": "none"}


# ---------------------------------------------------------------------------- features

def features(x: np.ndarray, fs: float, rpm: float, bearing: str = "6205") -> np.ndarray:
    """``env12``: the envelope features of one signal, ``len(FAMILIES) * HARMONICS``
    values, log10 of line / floor (docs/dataset.md, protocol)."""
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


_SOS: Dict[float, np.ndarray] = {}


def ses_orders(x: np.ndarray, fs: float, rpm: float) -> np.ndarray:
    """``ses_orders``: the squared envelope spectrum read on ``ORDERS`` (shaft orders),
    each value the largest bin within +-``ORDER_HALF_WIDTH`` orders (at least the nearest
    bin), divided by their mean, log10 (docs/dataset.md, protocol). Units and gain
    cancel."""
    from scipy.signal import butter, hilbert, sosfiltfilt

    x = np.asarray(x, dtype=np.float64)
    if x.ndim != 1 or x.size < 16:
        raise ValueError(f"ses_orders: a 1-D signal of >= 16 samples is needed, got shape {x.shape}")
    if not rpm > 0.0:
        raise ValueError(f"ses_orders: rpm = {rpm}, must be > 0")
    if fs not in _SOS:
        _SOS[fs] = butter(4, BAND_HZ, btype="bandpass", fs=fs, output="sos")
    y = sosfiltfilt(_SOS[fs], x)
    env = np.abs(hilbert(y)) ** 2
    env -= env.mean()
    spec = np.abs(np.fft.rfft(env * np.hanning(env.size))) ** 2
    df = fs / env.size
    fr = rpm / 60.0
    lo = np.floor(((ORDERS - ORDER_HALF_WIDTH) * fr) / df + 0.5).astype(int)
    hi = np.floor(((ORDERS + ORDER_HALF_WIDTH) * fr) / df + 0.5).astype(int)
    hi = np.maximum(hi, lo)
    if hi[-1] >= spec.size:
        raise ValueError(f"ses_orders: order {ORDERS[-1]} at {rpm} rpm exceeds fs/2 = {fs / 2}")
    v = np.array([spec[a:b + 1].max() for a, b in zip(lo, hi)])
    m = v.mean()
    if not m > 0.0:
        raise ValueError("ses_orders: the squared envelope spectrum is zero: a constant signal?")
    return np.log10(v / m + 1e-12)


def featurise(fset: str, x: np.ndarray, fs: float, rpm: float, bearing: str) -> np.ndarray:
    """The feature vector of set ``fset`` (one of ``FEATURE_SETS``)."""
    if fset == "env12":
        return features(x, fs, rpm, bearing)
    if fset == "ses_orders":
        return ses_orders(x, fs, rpm)
    raise ValueError(f"feature set {fset!r}: must be one of {FEATURE_SETS}")


# ------------------------------------------------------------------------- classifiers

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


class _Sklearn:
    """A scikit-learn classifier behind the same ``fit``/``predict`` (labels as str)."""

    def __init__(self, model):
        self.model = model

    def fit(self, X: np.ndarray, y: Sequence[str]) -> "_Sklearn":
        self.model.fit(X, np.asarray(y))
        return self

    def predict(self, X: np.ndarray) -> List[str]:
        return [str(c) for c in self.model.predict(np.atleast_2d(X))]


def classifier(name: str):
    """A fresh classifier of ``CLASSIFIERS`` with the protocol's fixed hyper-parameters."""
    if name == "nearest_centroid":
        return NearestCentroid()
    if name == "logistic_regression":
        from sklearn.linear_model import LogisticRegression
        from sklearn.pipeline import make_pipeline
        from sklearn.preprocessing import StandardScaler

        return _Sklearn(make_pipeline(StandardScaler(), LogisticRegression(C=1.0, max_iter=2000)))
    if name == "gradient_boosting":
        from sklearn.ensemble import HistGradientBoostingClassifier

        return _Sklearn(HistGradientBoostingClassifier(random_state=0))
    raise ValueError(f"classifier {name!r}: must be one of {CLASSIFIERS}")


# ---------------------------------------------------------------------- training sets

# A training set: per bearing, the list of (signal, fs, rpm) and their labels.
TrainingSet = Dict[str, Tuple[List[Tuple[np.ndarray, float, float]], List[str]]]


def load_spec(spec) -> Dict:
    """A spec file (TOML or JSON) or dict as a dict."""
    if isinstance(spec, dict):
        return spec
    path = Path(spec)
    text = path.read_text(encoding="utf-8")
    if path.suffix == ".json":
        return json.loads(text)
    import tomllib  # Python >= 3.11

    return tomllib.loads(text)


def quick_spec(spec) -> Dict:
    """The spec with one record per grid point (``repeats = 1``) under another name."""
    spec = json.loads(json.dumps(load_spec(spec)))
    spec["name"] = spec.get("name", "spec") + "_quick"
    for g in spec["group"]:
        g["repeats"] = 1
    return spec


def _centre(v):
    """The centre of a distribution (uniform: midpoint, log-uniform: geometric mean,
    normal: the mean, choice: the first value); a fixed value or grid axis unchanged."""
    if not isinstance(v, dict) or len(v) != 1:
        return v
    (kind, p), = v.items()
    if kind == "uniform":
        return 0.5 * (p[0] + p[1])
    if kind == "log_uniform":
        return float(np.sqrt(p[0] * p[1]))
    if kind == "normal":
        return p[0]
    if kind == "choice":
        return p[0]
    return v


def derandomised(spec) -> Dict:
    """The spec with every distribution of every group replaced by its centre
    (``_centre``; the protocol's "no randomisation" row), named ``NAME_fixed``."""
    spec = json.loads(json.dumps(load_spec(spec)))
    spec["name"] = spec.get("name", "spec") + "_fixed"
    for g in spec["group"]:
        for k, v in list(g.items()):
            g[k] = _centre(v)
    return spec


def _bearing_of(preset: Optional[str]) -> str:
    return "6203" if preset is not None and preset.endswith("_fe") else "6205"


def simulated_set(spec, out: Path, progress: bool = True) -> TrainingSet:
    """Generates (or completes) the dataset of ``spec`` in ``out``; returns its records
    per bearing (``DE``/``FE`` by the group's preset, else ``ay``) with their labels."""
    summary = dataset.generate(spec, out, progress=progress)
    if not summary["complete"]:
        raise RuntimeError(f"dataset in {out} is incomplete: {summary}")
    import pyarrow.parquet as pq

    meta = pq.read_table(out / "metadata.parquet").to_pydict()
    channels = json.loads((out / "dataset.json").read_text(encoding="utf-8"))["channels"]
    presets = meta.get("preset", [None] * len(meta["id"]))
    result: TrainingSet = {}
    shards: Dict[Tuple[int, str], np.ndarray] = {}
    for i, shard, row in zip(meta["id"], meta["shard"], meta["row"]):
        bearing = _bearing_of(presets[i])
        channel = CHANNEL[bearing] if CHANNEL[bearing] in channels else "ay"
        if (shard, channel) not in shards:
            shards[(shard, channel)] = np.load(out / f"shard-{shard:05d}.npz")[channel]
        x = np.asarray(shards[(shard, channel)][row], dtype=np.float64)
        signals, labels = result.setdefault(bearing, ([], []))
        signals.append((x, float(meta["sample_rate_hz"][i]), float(meta["rpm"][i])))
        labels.append(meta["fault"][i])
    return result


def _stribeck(psi: np.ndarray, eps: float = 0.5) -> np.ndarray:
    """Stribeck's load distribution over the angle from the load direction (rad),
    ``(1 - (1 - cos psi) / (2 eps))^1.5`` inside the load zone, 0 outside (Harris)."""
    q = 1.0 - (1.0 - np.cos(psi)) / (2.0 * eps)
    return np.clip(q, 0.0, None) ** 1.5


PHENOM_RESONANCE = (3434.0, 0.029)   # docs/identification.md step 2, 1797_OR_at6_7_DE12
PHENOM_SNR_DB = (-5.0, 10.0)
LOAD_DEG = 270.0                     # the rig's load zone: 6:00


def phenomenological_record(fault: str, bearing: str, rpm: float, rng: np.random.Generator,
                            defect_deg: float = LOAD_DEG, fs: float = FS,
                            n: int = SEGMENT) -> np.ndarray:
    """One record of the phenomenological baseline (docs/dataset.md, protocol): an
    impulse train at the fault's impact frequency with 1 % jitter, load-zone, shaft and
    cage modulation, one resonance, white noise at an SNR uniform in ``PHENOM_SNR_DB``."""
    if fault not in CLASSES:
        raise ValueError(f"fault {fault!r}: must be one of {CLASSES}")
    if not rpm > 0.0:
        raise ValueError(f"rpm = {rpm}, must be > 0")
    lines = bv.fault_frequencies(bearing, rpm=rpm)
    fr, t = lines["shaft"], np.arange(n) / fs
    s = np.zeros(n)
    if fault != "none":
        rate = {"outer": lines["bpfo"], "inner": lines["bpfi"], "ball": lines["two_bsf"]}[fault]
        fn, zeta = PHENOM_RESONANCE
        wn = 2 * np.pi * fn
        wd = wn * np.sqrt(1 - zeta ** 2)
        tail = int(10.0 / (zeta * wn) * fs) + 1
        tk, times = rng.uniform(0.0, 1.0 / rate), []
        while tk < n / fs:
            times.append(tk)
            tk += (1.0 + 0.01 * rng.standard_normal()) / rate
        times = np.asarray(times)
        phase = rng.uniform(0.0, 2 * np.pi)
        if fault == "outer":
            zone = 0.1 + 0.9 * _stribeck(np.full(times.size, np.radians(defect_deg - LOAD_DEG)))
        elif fault == "inner":
            zone = _stribeck(2 * np.pi * fr * times + phase)
        else:
            zone = _stribeck(2 * np.pi * lines["ftf"] * times + phase)
        amp = zone * (1.0 + 0.2 * np.cos(2 * np.pi * fr * times))
        for tk, a in zip(times, amp):
            k0 = int(np.ceil(tk * fs))
            k1 = min(n, k0 + tail)
            if a == 0.0 or k0 >= n:
                continue
            tau = t[k0:k1] - tk
            s[k0:k1] += a * np.exp(-zeta * wn * tau) * np.sin(wd * tau)
    p_s = float(np.mean(s ** 2))
    snr = rng.uniform(*PHENOM_SNR_DB)
    sigma = np.sqrt(p_s / 10 ** (snr / 10)) if p_s > 0.0 else 1.0
    return s + sigma * rng.standard_normal(n)


def phenomenological_set(rows: Sequence[Tuple[str, float, Optional[float]]], seed: int = 22,
                         fs: float = FS, n: int = SEGMENT) -> TrainingSet:
    """The phenomenological baseline for both bearings: one record per ``(fault, rpm,
    defect_deg)`` row (the shipped spec's records) and bearing, seeded."""
    out: TrainingSet = {}
    for b, bearing in enumerate(BEARINGS):
        signals, labels = out.setdefault(bearing, ([], []))
        for i, (fault, rpm, deg) in enumerate(rows):
            rng = np.random.default_rng([seed, b, i])
            x = phenomenological_record(fault, bearing, rpm, rng,
                                        LOAD_DEG if deg is None else deg, fs, n)
            signals.append((x, fs, rpm))
            labels.append(fault)
    return out


def spec_rows(out: Path) -> List[Tuple[str, float, Optional[float]]]:
    """``(fault, rpm, defect_deg)`` of every record of a generated dataset."""
    import pyarrow.parquet as pq

    meta = pq.read_table(out / "metadata.parquet").to_pydict()
    return list(zip(meta["fault"], meta["rpm"], meta["defect_deg"]))


# --------------------------------------------------------------------------- test set

def real_records(data: Path) -> List[Tuple[str, str, str, np.ndarray]]:
    """``(name, label, bearing, signal at 12 kHz)`` of every labelled real record in
    ``data/cwru`` and ``data/cwru-extra``, and the healthy record's fan end
    (``cwru/1797_Normal.npz:FE``)."""
    from scipy.signal import resample_poly

    out = []
    for folder in ("cwru", "cwru-extra"):
        for p in sorted((data / folder).glob("*.npz")):
            parts = p.stem.split("_")
            label = LABELS.get(parts[1]) if len(parts) > 1 else None
            if label is None:
                continue
            if label == "none":  # 1797_Normal.npz: 48 kHz, both bearings healthy
                for bearing in BEARINGS:
                    x = resample_poly(bv.read_record(p, CHANNEL[bearing]), 1, 4)
                    suffix = "" if bearing == "6205" else ":FE"
                    out.append((f"{folder}/{p.name}{suffix}", label, bearing, x))
                continue
            bearing = "6203" if p.stem.endswith("_FE") else "6205"
            out.append((f"{folder}/{p.name}", label, bearing, bv.read_record(p, CHANNEL[bearing])))
    return out


def segment_features(records, fset: str, rpm: float = REAL_RPM) -> List[np.ndarray]:
    """Per record, the features ``fset`` of its 1-s segments."""
    out = []
    for _, _, bearing, x in records:
        n = len(x) // SEGMENT
        out.append(np.stack([featurise(fset, x[k * SEGMENT:(k + 1) * SEGMENT], FS, rpm, bearing)
                             for k in range(n)]))
    return out


# --------------------------------------------------------------------------- evaluate

def vote(pred: Sequence[str]) -> str:
    """Majority class, ties to the first of ``CLASSES``; ``-`` votes (no model) count
    for none of them and win only when every segment has one."""
    votes = {c: list(pred).count(c) for c in CLASSES}
    if not any(votes.values()):
        return "-"
    return max(CLASSES, key=lambda c: (votes[c], -CLASSES.index(c)))


def train_features(train: TrainingSet, fset: str) -> Dict[str, Tuple[np.ndarray, List[str]]]:
    """The training set's features ``fset`` per bearing."""
    return {b: (np.stack([featurise(fset, x, fs, rpm, b) for x, fs, rpm in sig]), list(lab))
            for b, (sig, lab) in train.items()}


def evaluate(train_X: Dict[str, Tuple[np.ndarray, List[str]]], fset: str, clf: str,
             records, test_X: List[np.ndarray]) -> Dict:
    """Trains ``clf`` (per bearing for ``ses_orders``, once on both bearings for
    ``env12``) and predicts every real segment; returns per-record rows."""
    models, train_hits, train_n = {}, 0, 0
    if fset == "env12":
        X = np.concatenate([v[0] for v in train_X.values()])
        y = sum((v[1] for v in train_X.values()), [])
        m = classifier(clf).fit(X, y)
        models = {b: m for b in BEARINGS}
        train_hits, train_n = int(np.sum(np.asarray(m.predict(X)) == np.asarray(y))), len(y)
    else:
        for b, (X, y) in train_X.items():
            models[b] = classifier(clf).fit(X, y)
            train_hits += int(np.sum(np.asarray(models[b].predict(X)) == np.asarray(y)))
            train_n += len(y)
    rows = []
    for (name, label, bearing, _), X in zip(records, test_X):
        pred = models[bearing].predict(X) if bearing in models else ["-"] * len(X)
        rows.append({"name": name, "label": label, "bearing": bearing, "segments": len(X),
                     "correct": sum(p == label for p in pred),
                     "votes": {c: pred.count(c) for c in CLASSES}, "vote": vote(pred),
                     "predicted": list(pred)})
    return {"records": rows, "train_accuracy": train_hits / max(train_n, 1), "n_train": train_n}


def confusion(pairs: Sequence[Tuple[str, str]]) -> str:
    """A text confusion table, true classes by row (``-``: no model for the bearing)."""
    cols = CLASSES + ("-",)
    lines = ["true \\ predicted " + " ".join(f"{c:>6}" for c in cols)]
    for t in CLASSES:
        lines.append(f"{t:<17}" + " ".join(f"{sum(1 for a, b in pairs if a == t and b == p):>6}" for p in cols))
    return "\n".join(lines)


def summarise(result: Dict) -> Dict:
    """Accuracies per record and per segment (all, DE, FE, the 19 records without the
    healthy fan end), and the per-class record accuracy."""
    rows = result["records"]
    s = {"n_train": result["n_train"], "train_accuracy": result["train_accuracy"]}
    subsets = (("all", lambda r: True), ("drive_end_6205", lambda r: r["bearing"] == "6205"),
               ("fan_end_6203", lambda r: r["bearing"] == "6203"),
               ("legacy_19", lambda r: not r["name"].endswith(":FE")))
    for key, keep in subsets:
        sel = [r for r in rows if keep(r)]
        segs = sum(r["segments"] for r in sel)
        s[key] = {"records": len(sel),
                  "record_accuracy": sum(r["vote"] == r["label"] for r in sel) / max(len(sel), 1),
                  "segments": segs,
                  "segment_accuracy": sum(r["correct"] for r in sel) / max(segs, 1)}
    s["class_record_accuracy"] = {
        c: (sum(r["vote"] == c for r in rows if r["label"] == c) / max(sum(r["label"] == c for r in rows), 1))
        for c in CLASSES}
    s["min_class"] = min(s["class_record_accuracy"].values())
    s["goal_met"] = s["all"]["record_accuracy"] >= 0.85 and s["min_class"] >= 0.7
    return s


class Progress:
    """Stage lines with the elapsed wall time on stderr."""

    def __init__(self, on: bool = True):
        self.on, self.t0 = on, time.perf_counter()

    def __call__(self, msg: str) -> None:
        if self.on:
            print(f"[{time.perf_counter() - self.t0:7.1f} s] {msg}", file=sys.stderr, flush=True)

    def elapsed(self) -> float:
        return time.perf_counter() - self.t0


def run(training: Sequence[Tuple[str, Callable[[], TrainingSet]]], records,
        progress: Progress) -> List[Dict]:
    """Every (training set × feature set × classifier) result on ``records``."""
    test = {}
    for fset in FEATURE_SETS:
        progress(f"features {fset} of {len(records)} real records")
        test[fset] = segment_features(records, fset)
    out = []
    for name, make in training:
        progress(f"training set {name}: generating / loading")
        train = make()
        counts = {b: len(v[1]) for b, v in train.items()}
        progress(f"training set {name}: {counts} records per bearing")
        row = {"training_set": name, "records_per_bearing": counts, "results": {}}
        for fset in FEATURE_SETS:
            tx = train_features(train, fset)
            for clf in CLASSIFIERS:
                progress(f"  {name}: {fset} x {clf}")
                r = evaluate(tx, fset, clf, records, test[fset])
                row["results"][f"{fset}/{clf}"] = {"summary": summarise(r), "records": r["records"]}
        out.append(row)
    return out


def print_report(rows: List[Dict], verbose: bool = False) -> None:
    head = "/".join(HEADLINE)
    for row in rows:
        print(f"\n=== training set {row['training_set']} {row['records_per_bearing']}")
        print(f"{'features/classifier':<38} {'train':>6} {'records':>8} {'DE':>6} {'FE':>6} "
              f"{'legacy19':>8} {'segments':>8}  none  outer inner ball")
        for key, res in row["results"].items():
            s = res["summary"]
            c = s["class_record_accuracy"]
            print(f"{key:<38} {s['train_accuracy']:6.3f} {s['all']['record_accuracy']:8.3f} "
                  f"{s['drive_end_6205']['record_accuracy']:6.3f} {s['fan_end_6203']['record_accuracy']:6.3f} "
                  f"{s['legacy_19']['record_accuracy']:8.3f} {s['all']['segment_accuracy']:8.3f}  "
                  + " ".join(f"{c[k]:.2f}" for k in CLASSES))
        for key, res in row["results"].items():
            if key != head and not verbose:
                continue
            print(f"-- {key}: records (majority vote)")
            print(confusion([(r["label"], r["vote"]) for r in res["records"]]))
            if verbose:
                print(f"-- {key}: segments")
                print(confusion([(r["label"], p) for r in res["records"] for p in r["predicted"]]))
                for r in res["records"]:
                    print(f"  {r['name']:<36} {r['label']:<6} -> {r['vote']:<6} "
                          f"({r['correct']}/{r['segments']} segments right; votes {r['votes']})")
    print(f"\n=== summary (headline {head}, per record on all test records; goal >= 0.85, every class >= 0.7)")
    print(f"{'training set':<34} {'headline':>8} {'segments':>8} {'min class':>9}  best of six")
    for row in rows:
        s = row["results"][head]["summary"]
        best_key = max(row["results"], key=lambda k: row["results"][k]["summary"]["all"]["record_accuracy"])
        b = row["results"][best_key]["summary"]
        print(f"{row['training_set']:<34} {s['all']['record_accuracy']:8.3f} {s['all']['segment_accuracy']:8.3f} "
              f"{s['min_class']:9.2f}  {b['all']['record_accuracy']:.3f} ({best_key})")


def main(argv: Sequence[str] = ()) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--spec", type=Path, action="append", default=[],
                    help="a further training spec (one table row each; repeatable)")
    ap.add_argument("--shipped", type=Path, default=SPEC, help="the shipped spec (default cwru_rig_like.toml)")
    ap.add_argument("--out", type=Path, default=REPO / "target" / "sim_to_real",
                    help="parent folder of the generated datasets")
    ap.add_argument("--data", type=Path, default=Path(os.environ.get("CWRU_DATA_DIR", REPO.parent / "shared" / "data" / "cwru")).parent,
                    help="folder holding cwru/ and cwru-extra/ (default ../shared/data)")
    ap.add_argument("--quick", action="store_true", help="one simulated record per grid point")
    ap.add_argument("--only", choices=("all", "specs"), default="all",
                    help="'specs': only the --spec rows (no baselines, no shipped spec)")
    ap.add_argument("--json", type=Path, default=None, help="also write the whole result to this JSON file")
    ap.add_argument("--verbose", action="store_true", help="every confusion table and record")
    a = ap.parse_args(list(argv) or None)
    if not (a.data / "cwru").is_dir():
        print(f"real records not found in {a.data}/cwru (give --data or CWRU_DATA_DIR)", file=sys.stderr)
        return 2
    progress = Progress()

    def spec_set(spec) -> Callable[[], TrainingSet]:
        s = quick_spec(spec) if a.quick else load_spec(spec)
        return lambda: simulated_set(s, a.out / s["name"])

    shipped = quick_spec(a.shipped) if a.quick else load_spec(a.shipped)
    training = []
    if a.only == "all":
        def phenom() -> TrainingSet:
            simulated_set(shipped, a.out / shipped["name"])   # its records' faults, speeds, angles
            return phenomenological_set(spec_rows(a.out / shipped["name"]))

        training += [("phenomenological", phenom),
                     (f"{shipped['name']} no randomisation", spec_set(derandomised(shipped))),
                     (f"{shipped['name']} (shipped)", spec_set(shipped))]
    for p in a.spec:
        training.append((p.stem, spec_set(p)))
    progress(f"reading the real records in {a.data}")
    records = real_records(a.data)
    rows = run(training, records, progress)
    print_report(rows, a.verbose)
    if a.json:
        a.json.write_text(json.dumps(rows, indent=1), encoding="utf-8")
    print(f"\nwall time {progress.elapsed():.1f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
