#!/usr/bin/env bash
# Dataset throughput of the realistic 6205 preset (docs/dataset.md, "Throughput"):
# one-second 12 kHz records per minute with RAYON_NUM_THREADS=1 and =2 through the CLI,
# then the 2-worker / 1-worker Dask LocalCluster ratio (python/benches/dask_throughput.py,
# run with the venv of scripts/test-all when it exists).
#   scripts/throughput.sh            # 48 records per CLI run (6 shard files of 8)
#   N_SHARDS=12 scripts/throughput.sh
# Prints the load average before and after each run: on a shared machine the figures are
# lower bounds, and the CPU seconds per record (user+sys) are the load-independent figure.
set -euo pipefail
cd "$(dirname "$0")/.."
n_shards=${N_SHARDS:-6}
dir=target/throughput
mkdir -p "$dir"
# The outer-race group of examples/specs/cwru_like.toml (preset cwru_6205, 1-s records at
# 12 kHz after 0.1 s settling, CWRU sizes and positions), n_shards x 8 records.
cat > "$dir/spec.toml" <<TOML
name = "throughput"
master_seed = 1797
records_per_shard = 8
[signal]
duration_s = 1.0
settle_s = 0.1
sample_rate_hz = 12000.0
channels = ["ay"]
[[group]]
label = "outer"
fault = "outer"
preset = "cwru_6205"
rpm = { choice = [1797, 1772, 1750, 1730] }
load_n = { uniform = [800.0, 1200.0] }
defect_deg = { choice = [0.0, 270.0, 90.0] }
defect_length_m = { choice = [1.778e-4, 3.556e-4, 5.334e-4] }
defect_depth_m = 2.794e-4
shape = "edge_radius"
edge_radius_m = 5e-5
repeats = $((n_shards * 8))
TOML
cargo build --release --example dataset
bin=target/release/examples/dataset
for threads in 1 2; do
  out="$dir/cli-$threads"
  rm -rf "$out"
  echo "== RAYON_NUM_THREADS=$threads, $((n_shards * 8)) records; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  RAYON_NUM_THREADS=$threads /usr/bin/time -f "wall %e s, user %U s, sys %S s" "$bin" --spec "$dir/spec.toml" --out "$out"
  echo "   load after: $(cut -d' ' -f1-3 /proc/loadavg)"
done
if [ -x target/py-venv/bin/python ]; then
  target/py-venv/bin/python python/benches/dask_throughput.py --spec "$dir/spec.toml" --out "$dir"
else
  echo "no target/py-venv (run scripts/test-all first): Dask ratio skipped"
fi
