#!/usr/bin/env bash
# scripts/test.sh — set up, build and run every test: the debug build (warnings as errors; the C++ unit tests, the
# CLI tests, the Python module's pytest suite, the one-node Slurm test and the answering page in headless Chromium),
# then the C++ and CLI tests built with clang, AddressSanitizer + UndefinedBehaviorSanitizer, and the fuzz targets of
# fuzz/ (30 s of libFuzzer each).
# Exits non-zero if anything fails.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc)
for preset in debug asan; do
  echo "== $preset: build"
  scripts/setup.sh "$preset"
  echo "== $preset: test"
  ctest --preset "$preset" -j "$jobs"
done
echo "== all tests passed (debug and asan)"
