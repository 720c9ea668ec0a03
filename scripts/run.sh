#!/usr/bin/env bash
# scripts/run.sh [ARGS...] — set up, build (release) and run hscot's main job: `hscot run ARGS...`, by default the
# paper's GridWorld demonstration cell (HSCOT against uniform teaching; docs/run.md).
# Output: a table on stdout and results/<cell>/seed_<S>.json.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh release >&2  # set-up and build progress on stderr; the job's output on stdout
exec build/release/bin/hscot run "$@"
