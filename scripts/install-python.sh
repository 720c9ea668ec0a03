#!/usr/bin/env bash
# scripts/install-python.sh [--build-dir DIR] — install the Python package hscot (with its compiled module) into the
# active virtual environment, or, when none is active, into the user site of Debian's /usr/bin/python3.
# Without --build-dir it first sets up and builds the release preset (scripts/setup.sh release). A virtual
# environment must be made from /usr/bin/python3 (the module is built for it) and see Debian's numpy:
#   /usr/bin/python3 -m venv --system-site-packages ENV && . ENV/bin/activate && scripts/install-python.sh
set -euo pipefail
cd "$(dirname "$0")/.."
build=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build=${2:?--build-dir needs a folder}; shift 2 ;;
    *) echo "install-python: unknown argument '$1' (usage: scripts/install-python.sh [--build-dir DIR])" >&2; exit 2 ;;
  esac
done
if [ -z "$build" ]; then
  scripts/setup.sh release
  build=build/release
fi
if [ ! -d "$build/python/hscot" ]; then
  echo "install-python: $build has no Python module (is pybind11-dev installed? see docs/python.md)" >&2
  exit 1
fi

if [ -n "${VIRTUAL_ENV:-}" ]; then
  python="$VIRTUAL_ENV/bin/python"
  site=$("$python" -c 'import sysconfig; print(sysconfig.get_path("platlib"))')
else
  python=/usr/bin/python3
  site=$("$python" -m site --user-site)
fi
mkdir -p "$site"
cmake --install "$build" --component python --prefix "$site" >/dev/null
# Check from outside the source tree that the installed package and its compiled module import.
(cd / && "$python" -c 'import hscot, hscot._hscot; print(f"installed hscot {hscot.__version__} in {hscot.__path__[0]}")')
