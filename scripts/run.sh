#!/usr/bin/env bash
# scripts/run.sh [ARGS...] — set up, build (release) and run hscot's main job: `hscot demo ARGS...`.
# Output: a table on stdout and results/demo/summary.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh release >&2  # set-up and build progress on stderr; the job's output on stdout
exec build/release/bin/hscot demo "$@"
