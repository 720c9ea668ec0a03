#!/usr/bin/env bash
# The fuzz tests (fuzz/CMakeLists.txt; docs/development.md, "Fuzzing").
#
# fuzz/fuzz_test.sh replay BINARY FUZZ_DIR TARGET
#   Runs every file of FUZZ_DIR/corpus/TARGET/ and FUZZ_DIR/regressions/TARGET/ once through BINARY, a libFuzzer
#   binary or one linked with ReplayMain.cpp (both take inputs as file arguments and stop at the first finding).
# fuzz/fuzz_test.sh fuzz BINARY FUZZ_DIR TARGET WORK_DIR SECONDS
#   Fuzzes for SECONDS with libFuzzer, starting from those inputs and WORK_DIR/corpus/TARGET/ (where the new inputs
#   go: the repository is only read), inputs of at most 4096 bytes, 10 s and 2 GB each; a finding is written to
#   WORK_DIR/artifacts/TARGET/. Fails on a crash, a leak, a timeout or running out of memory.
set -euo pipefail
mode=$1 binary=$2 fuzz_dir=$3 target=$4

folders=()
for folder in "$fuzz_dir/corpus/$target" "$fuzz_dir/regressions/$target"; do
  if [ -d "$folder" ]; then folders+=("$folder"); fi
done
if [ ${#folders[@]} -eq 0 ]; then
  echo "fuzz_test.sh: no inputs for $target under $fuzz_dir/corpus or $fuzz_dir/regressions" >&2
  exit 1
fi

case $mode in
  replay)
    files=()
    while IFS= read -r -d '' file; do files+=("$file"); done < <(find "${folders[@]}" -type f -print0 | sort -z)
    echo "fuzz_test.sh: replaying ${#files[@]} inputs of $target"
    exec "$binary" "${files[@]}"
    ;;
  fuzz)
    work=$5 seconds=$6
    mkdir -p "$work/corpus/$target" "$work/artifacts/$target"
    exec "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 -print_final_stats=1 \
      -artifact_prefix="$work/artifacts/$target/" "$work/corpus/$target" "${folders[@]}"
    ;;
  *)
    echo "fuzz_test.sh: unknown mode '$mode' (replay or fuzz)" >&2
    exit 2
    ;;
esac
