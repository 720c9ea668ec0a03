#!/usr/bin/env bash
# scripts/setup.sh PRESET [TARGET...] — make this machine ready to build hscot, then configure and build the CMake
# preset (release, debug or asan): every target, or only the TARGETs named (e.g. hscot_cli, the binary). As root on Debian it installs the missing packages with apt-get; as another user it
# prints the exact apt-get line and stops. Rebuilds are incremental.
set -euo pipefail
preset=${1:-release}
shift || true
targets=("$@")
cd "$(dirname "$0")/.."

# Debian (bookworm) packages hscot builds and tests with. The main job (scripts/run.sh: the release binary alone and
# its figures) needs only the first group (the binary links cpp-httplib and SQLite for `hscot queries serve`); every
# other build also needs the second (tests, benchmarks, the Python module, the Slurm tests).
packages=(
  g++ cmake ninja-build pkg-config
  libeigen3-dev nlohmann-json3-dev libfmt-dev libcli11-dev libtomlplusplus-dev coinor-libclp-dev
  libcpp-httplib-dev libsqlite3-dev
  python3-matplotlib python3-numpy
)
main_job_only=false
if [ "$preset" = release ] && [ "${targets[*]}" = hscot_cli ]; then
  main_job_only=true
else
  packages+=(
    libgtest-dev libbenchmark-dev libglpk-dev libcdd-dev
    python3-dev python3-venv pybind11-dev python3-pytest
    slurm-wlm munge
  )
fi
# The test preset (debug) also drives the answering page of `hscot queries export` in a real headless browser
# (tests/queries/browser_test.py): Debian's Chromium, its driver and Selenium.
if [ "$preset" = debug ]; then
  packages+=(chromium chromium-driver python3-selenium)
fi
# The asan preset builds with clang, whose libFuzzer and sanitizer runtimes are in libclang-rt-14-dev (the fuzz targets
# of fuzz/, docs/development.md); the other presets build with g++.
if [ "$preset" = asan ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [ "$status" = "install ok installed" ] || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update
    apt-get install -y --no-install-recommends "${missing[@]}"
  else
    echo "setup: hscot needs these Debian packages; install them as root, then rerun:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
fi

# Configure once, and afresh (a new cache) when CMakePresets.json changed since, e.g. the compiler of a preset. The
# main job's build configures without the tests (their packages are not installed); any later full build of the
# same preset turns them back on.
tests=ON
$main_job_only && tests=OFF
cache="build/$preset/CMakeCache.txt"
if [ ! -f "$cache" ]; then
  cmake --preset "$preset" -DHSCOT_BUILD_TESTS=$tests
elif [ CMakePresets.json -nt "$cache" ]; then
  cmake --preset "$preset" --fresh -DHSCOT_BUILD_TESTS=$tests
elif ! $main_job_only && grep -q '^HSCOT_BUILD_TESTS:BOOL=OFF' "$cache"; then
  cmake --preset "$preset" -DHSCOT_BUILD_TESTS=ON
fi
if [ ${#targets[@]} -gt 0 ]; then
  cmake --build --preset "$preset" -j "$(nproc)" --target "${targets[@]}"
else
  cmake --build --preset "$preset" -j "$(nproc)"
fi
