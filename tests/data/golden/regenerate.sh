#!/usr/bin/env bash
# tests/data/golden/regenerate.sh HSCOT_BINARY: rerun the reduced sweeps and replace expected/ with their result files
# (seed_*.json and summary.csv). Only after a change that is meant to change results; say why in the commit.
set -euo pipefail
hscot=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for sweep in paper:sweep.toml ref:reference-sweep.toml; do
  name=${sweep%%:*}
  "$hscot" run "$here/${sweep#*:}" --out "$work/$name" --threads 2 --quiet >/dev/null
  rm -rf "$here/expected/$name"
  mkdir -p "$here/expected/$name"
  cp "$work/$name/summary.csv" "$here/expected/$name/"
  for cell in "$work/$name"/*/; do
    [ -f "$cell/seed_5.json" ] || continue
    mkdir -p "$here/expected/$name/$(basename "$cell")"
    cp "$cell"/seed_*.json "$here/expected/$name/$(basename "$cell")/"
    rm -f "$here/expected/$name/$(basename "$cell")"/*.timings.json
  done
done
echo "regenerated $here/expected; now run scripts/refresh-docs.sh (the docs quote the code's numbers)"
