#!/usr/bin/env python3
"""What every fixed demodulation band gives on a set of records (docs/diagnostics.md,
"The two misses"): the diagnosis of each record with `diagnose --band LO:HI --json` in
each band of the kurtogram's grid that is at least 650 Hz wide (levels 0 to 3 at 12 kHz:
1 + 2 + 3 + 4 + 6 + 8 = 24 bands, edges kept inside [60, fs/2 - 60] Hz), then one row per
band: records right, records called another fault (and which), and the verdict on the
records named with --watch.

    cargo build --release --example diagnose
    scripts/band_scan.py ../shared/data/cwru ../shared/data/cwru-extra \
        --watch 1797_IR_28_DE12 --watch 1797_OR_at12_7_FE

Standard library only. The labels come from CWRU-style names (`_B_`, `_IR_`, `_OR_`,
`Normal`), as in `diagnose --table`; records at another rate than 12 kHz are skipped.
"""
import argparse
import json
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DIAGNOSE = ROOT / "target" / "release" / "examples" / "diagnose"
FS = 12_000.0
EDGE = 60.0
LABELS = {"B": "ball", "IR": "inner", "OR": "outer"}


def grid(fs):
    """The kurtogram's bands (binary and ternary levels) at least 650 Hz wide."""
    nyquist = fs / 2
    bands = []
    for parts in (1, 2, 3, 4, 6, 8):
        width = nyquist / parts
        for i in range(parts):
            bands.append((max(i * width, EDGE), min((i + 1) * width, nyquist - EDGE)))
    return bands


def label(name):
    if "Normal" in name:
        return "none"
    return LABELS[name.split("_")[1]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folders", nargs="+", type=pathlib.Path)
    ap.add_argument("--watch", action="append", default=[], help="record stem to show")
    args = ap.parse_args()
    if not DIAGNOSE.exists():
        sys.exit(f"{DIAGNOSE} not found: cargo build --release --example diagnose")
    files = sorted(f for d in args.folders for f in d.glob("*.npz"))
    print("| band, Hz | right | another fault | " + " | ".join(args.watch) + " |")
    print("|---|---:|---|" + "---|" * len(args.watch))
    for lo, hi in grid(FS):
        right, wrong, watched = 0, [], {}
        for f in files:
            out = subprocess.run(
                [str(DIAGNOSE), str(f), "--band", f"{lo}:{hi}", "--json"],
                capture_output=True, text=True, check=True,
            )
            d = json.loads(out.stdout)
            if d["sample_rate_hz"] != FS:
                continue
            verdict, stem = d["verdict"], f.stem
            if verdict == label(stem):
                right += 1
            elif verdict != "none":
                wrong.append(f"{stem} → {verdict}")
            if stem in args.watch:
                watched[stem] = f"{verdict} ({d['grade']})"
        cells = " | ".join(watched.get(w, "–") for w in args.watch)
        print(f"| {lo:.0f}–{hi:.0f} | {right} | {', '.join(wrong) or 'none'} | {cells} |")


if __name__ == "__main__":
    main()
