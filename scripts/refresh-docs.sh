#!/usr/bin/env bash
# scripts/refresh-docs.sh — regenerate every results table and quoted figure of README.md and docs/: build the release
# binary, run each sweep the docs quote (scripts/docs/renderers.py SWEEPS: the paper sweep, its 3-seed main job, the
# authors' as-run profile, the identifiability benchmark), timed, into results/docs/, then rewrite every generated
# block from those result folders (scripts/docs/blocks.py), and the option tables of docs/configs.md from the Python
# module's listing (scripts/docs/options.py). About 2 minutes on a 2-core machine once built.
# tests/docs/freshness_test.py then checks that no block was edited by hand and that none predates a change of the
# golden results or of its configs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh release hscot_cli hscot_python >&2
exec /usr/bin/python3 scripts/docs/refresh.py --run "$@"
