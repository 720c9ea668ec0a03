#!/usr/bin/env bash
# scripts/run.sh [ARGS...] — set up, build (release) and run hscot's main job. Without ARGS: a reduced paper
# experiment, both domains × the seven feedback settings × 3 seeds (42 cells; drop `--seeds` for the paper's 10,
# docs/run.md), then its report and figures. With ARGS: `hscot run ARGS...`.
# Output: the summary table on stdout; results/paper-quick/ (result files, summary.csv, report.md, figures/).
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the binary: the main job needs nothing else (its figures are drawn by python/hscot/plots from the source tree).
scripts/setup.sh release hscot_cli >&2  # set-up and build progress on stderr; the job's output on stdout
if [ $# -eq 0 ]; then
  set -- configs/paper/all.toml --seeds 1337-1339 --out results/paper-quick
fi
exec build/release/bin/hscot run "$@"
