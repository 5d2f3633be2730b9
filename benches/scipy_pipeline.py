#!/usr/bin/env python3
"""SciPy timing of the paper's envelope-analysis pipeline, for comparison with
`cargo bench -p diagnostics --bench diagnostics` (benches/diagnostics.rs).

Same record and steps as the Rust bench: the first 121 991 samples of the DE
channel of 1797_OR_at6_7_DE12.npz (CWRU, 12 kHz) — or, if the data folder is
absent, the same synthetic signal — then
  butter(4, [2000, 4000], 'bandpass', fs=12000, output='sos')
  sosfiltfilt (default odd padding) -> hilbert -> |.| -> mean removed ->
  rfft -> one-sided amplitude 2|X|/N (DC and Nyquist not doubled).

Usage: python3 benches/scipy_pipeline.py [DATA_DIR]   (default ../shared/data/cwru,
or $CWRU_DATA_DIR). Prints the best and median of repeated runs in ms.
"""
import os
import sys
import timeit

import numpy as np
import scipy
import scipy.signal as sig

N = 121_991
FS = 12_000.0
HERE = os.path.dirname(os.path.abspath(__file__))


def load():
    d = sys.argv[1] if len(sys.argv) > 1 else os.environ.get(
        "CWRU_DATA_DIR", os.path.join(HERE, "..", "..", "shared", "data", "cwru"))
    path = os.path.join(d, "1797_OR_at6_7_DE12.npz")
    if os.path.isfile(path):
        return np.load(path)["DE"][:N, 0].astype(float), path
    # Same synthetic signal as benches/diagnostics.rs.
    t = np.arange(N) / FS
    tau = np.mod(t, 1.0 / 107.36)
    x = np.exp(-800.0 * tau) * np.sin(2 * np.pi * 3000.0 * tau) + 0.1 * np.sin(0.37 * np.arange(N))
    return x, "synthetic (data folder absent)"


def pipeline(x):
    sos = sig.butter(4, [2000.0, 4000.0], btype="bandpass", fs=FS, output="sos")
    y = sig.sosfiltfilt(sos, x)
    env = np.abs(sig.hilbert(y))
    env = env - env.mean()
    a = 2.0 * np.abs(np.fft.rfft(env)) / len(env)
    a[0] /= 2.0
    if len(env) % 2 == 0:
        a[-1] /= 2.0
    return a


def main():
    x, src = load()
    pipeline(x)  # warm-up
    runs = timeit.repeat(lambda: pipeline(x), number=1, repeat=30)
    runs = np.array(runs) * 1e3
    print(f"scipy {scipy.__version__}, numpy {np.__version__}; signal: {src}, n = {len(x)}")
    print(f"pipeline (butter + sosfiltfilt + hilbert + envelope spectrum): "
          f"best {runs.min():.2f} ms, median {np.median(runs):.2f} ms")
    for name, f in [
        ("  sosfiltfilt", lambda: sig.sosfiltfilt(
            sig.butter(4, [2000.0, 4000.0], btype="bandpass", fs=FS, output="sos"), x)),
        ("  hilbert", lambda: sig.hilbert(x)),
    ]:
        r = np.array(timeit.repeat(f, number=1, repeat=20)) * 1e3
        print(f"{name}: best {r.min():.2f} ms, median {np.median(r):.2f} ms")


if __name__ == "__main__":
    main()
