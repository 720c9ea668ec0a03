#!/usr/bin/env bash
# Installs the build tree's Python package into a fresh virtual environment with scripts/install-python.sh and
# runs a small teaching pipeline from outside the source tree. Usage: install_test.sh SOURCE_DIR BUILD_DIR PYTHON
set -euo pipefail
source_dir=$1 build_dir=$2 python=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$python" -m venv --system-site-packages --without-pip "$work/env"
VIRTUAL_ENV="$work/env" PATH="$work/env/bin:$PATH" "$source_dir/scripts/install-python.sh" --build-dir "$build_dir"
cd "$work"
"$work/env/bin/python" - <<'PY'
import hscot, numpy as np
assert "/env/" in hscot.__file__, hscot.__file__
family = hscot.gridworld_family(seed=3, num_layouts=4)
solved = hscot.solve_family(family)
settings = hscot.feedback_settings({"modalities": ["demonstration"]})
candidates = hscot.generate_candidates(family, solved, [0, 1, 2], settings, 3)
universe = hscot.build_universe(candidates)
teaching = hscot.teach_hscot(candidates, universe)
learned = hscot.learn_reward(hscot.teaching_rows(teaching, candidates))
assert learned.consistent and teaching.complete
print("venv install ok:", hscot.__file__, len(teaching), "atoms")
PY
