#!/usr/bin/env bash
# scripts/cost-curves.sh [OUT_DIR] — regenerate the cost curves of docs/performance.md "Cost curves": builds the
# release benchmarks, runs bench/CostCurveBench.cpp (one cell per point, on one thread) and the large-family cell,
# then draws the curves and the exponent table with python/hscot/plots/costs.py.
# Output (default docs/figures/costs): costs.json (the raw benchmark), costs.md, costs_<modality>.png/.svg,
# large-family.txt (`/usr/bin/time -v` of configs/scale/gridworld-large.toml and its per-stage times).
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-docs/figures/costs}"
mkdir -p "$out"
scripts/setup.sh release hscot_bench hscot_cli >&2
build/release/bin/hscot_bench --benchmark_filter=CostCurve --benchmark_out="$out/costs.json" \
  --benchmark_out_format=json
PYTHONPATH=python /usr/bin/python3 -m hscot.plots.costs "$out/costs.json" --out "$out"
large="$(mktemp -d)"
/usr/bin/time -v build/release/bin/hscot run configs/scale/gridworld-large.toml --threads 1 --out "$large" \
  >"$out/large-family.txt" 2>&1
cat "$large"/*/seed_*.timings.json >>"$out/large-family.txt"
sed -i "s|$large|TMPDIR|g" "$out/large-family.txt"  # the scratch folder's name, not this machine's
rm -rf "$large"
echo "wrote $out/costs.md, $out/costs_*.png, $out/large-family.txt"
