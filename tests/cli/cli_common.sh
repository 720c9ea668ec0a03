# Shared by the CLI test scripts (sourced after setting hscot, the binary, and test_name): a scratch folder removed at
# exit, fail, and expect_error.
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
