# Shared by the CLI test scripts (sourced after setting hscot, the binary, and test_name): a scratch folder removed at
# exit, fail, expect_error and write_small_sweep.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

fail() { echo "FAIL [$test_name]: $*" >&2; exit 1; }

# expect_error EXPECTED_TEXT ARGS...: exit status 2, exactly one line on stderr, holding EXPECTED_TEXT and no control
# byte.
expect_error() {
  local expected=$1; shift
  "$hscot" "$@" >"$work/out" 2>"$work/err"
  local status=$?
  [ "$status" -eq 2 ] || fail "hscot $* exited $status, expected 2 (stderr: $(head -c 300 "$work/err"))"
  [ "$(wc -l <"$work/err")" -eq 1 ] || fail "hscot $* printed $(wc -l <"$work/err") lines on stderr: $(cat "$work/err")"
  grep -qF -- "$expected" "$work/err" || fail "hscot $*: stderr '$(cat "$work/err")' lacks '$expected'"
  ! LC_ALL=C grep -q '[[:cntrl:]]' <(tr -d '\n' <"$work/err") || fail "hscot $*: control bytes on stderr"
}

# write_small_sweep FILE TEACHING [MODALITIES] [SEEDS]: a sweep of 8 small GridWorld layouts with the lines TEACHING
# as its [teaching] table; by default 6 cells (3 modalities × seeds 1, 2).
write_small_sweep() {
  local modalities='[["demonstration"], ["comparison"], ["estop"]]' seeds='[1, 2]'
  [ $# -ge 3 ] && modalities=$3
  [ $# -ge 4 ] && seeds=$4
  cat >"$1" <<TOML
[environment]
family = "gridworld"
count = 8
heldout_fraction = 0.25
[feedback]
trajs_per_state = 6
max_horizon = 30
total_budget = 60
[teaching]
$2
[sweep]
modalities = $modalities
seeds = $seeds
TOML
}
