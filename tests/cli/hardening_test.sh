#!/usr/bin/env bash
# The bad-input table of the CLI: hardening_test.sh HSCOT_BINARY CLASS. One case per class of hostile input; each
# asserts exit status 2, one printable line on stderr naming the file or option and the place, and no output left.
set -uo pipefail
hscot=$1
class=$2
test_name="hardening $class"
source "$(dirname "$0")/cli_common.sh"

# expect_nothing_at PATH: the failed command left no file there.
expect_nothing_at() { [ ! -e "$1" ] || fail "a failed command left $1"; }

# peak_rss_mb ARGS...: runs hscot ARGS (any exit status) and prints its peak resident memory in MB.
peak_rss_mb() {
  /usr/bin/python3 - "$hscot" "$@" <<'PY'
import resource, subprocess, sys
subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss // 1024)
PY
}

# bounded ARGS...: hscot ARGS killed after 10 s (exit status 124), for expect_error on files that could block or never
# end: hscot=bounded expect_error ...
bounded() { timeout 10 "$binary" "$@"; }
binary=$hscot

# mdp_json FILE EXTRA: a valid 2-state MDP file with the JSON members EXTRA (", key: value" …) added at the end.
mdp_json() {
  cat >"$1" <<JSON
{"format": "hscot-mdp", "version": 1, "num_states": 2, "num_actions": 1, "gamma": 0.9,
 "features": [[0.0], [1.0]], "terminals": [1], "true_reward": [1.0],
 "transitions": [[[[1, 1.0]]], [[[1, 1.0]]]]$2}
JSON
}

# Under the sanitizers (HSCOT_SANITIZED=ON, set by tests/CMakeLists.txt) no virtual-memory limit is set (ASan's shadow
# memory needs terabytes of address space) and peak memory is not compared (ASan's own is part of it).
sanitized=0
[ "${HSCOT_SANITIZED:-OFF}" = ON ] && sanitized=1

# limited ARGS...: hscot ARGS with at most 4 GB of virtual memory (none under the sanitizers), killed after 60 s:
# hscot=limited expect_error ...
limited() {
  if [ "$sanitized" = 1 ]; then
    timeout 60 "$binary" "$@"
  else
    (ulimit -v 4000000 && exec timeout 60 "$binary" "$@")
  fi
}

# run_bounded SECONDS ARGS...: runs hscot ARGS with at most 4 GB of virtual memory (none under the sanitizers), killed
# after SECONDS; prints its exit status (124: still running when killed) and peak resident memory in MB; stderr goes
# to $work/err.
run_bounded() {
  local seconds=$1; shift
  /usr/bin/python3 - "$seconds" "$([ "$sanitized" = 1 ] && echo 0 || echo 4000000)" "$work/err" "$binary" "$@" <<'PY'
import resource, subprocess, sys
seconds, limit_kb, err, argv = float(sys.argv[1]), int(sys.argv[2]), sys.argv[3], sys.argv[4:]
def limit():
    if limit_kb > 0:
        resource.setrlimit(resource.RLIMIT_AS, (limit_kb * 1024, limit_kb * 1024))
with open(err, "wb") as stderr:
    try:
        status = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=stderr, preexec_fn=limit,
                                timeout=seconds).returncode
    except subprocess.TimeoutExpired:
        status = 124
print(status, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss // 1024)
PY
}

# expect_refusal START END ARGS...: hscot ARGS (memory-limited) refused with one line that starts with START (after
# "hscot: error: ") and holds END.
expect_refusal() {
  local start=$1 end=$2; shift 2
  hscot=limited expect_error "hscot: error: $start" "$@"
  grep -qF -- "$end" "$work/err" || fail "hscot $*: stderr '$(cat "$work/err")' lacks '$end'"
}

# small_sweep FILE: 12 cells (4 modalities × 3 seeds), HSCOT and uniform.
small_sweep() {
  write_small_sweep "$1" $'methods = ["hscot", "uniform"]\nuniform_trials = 2' \
    '[["demonstration"], ["comparison"], ["estop"], ["correction"]]' '[1, 2, 3]'
}

case $class in
  overflow)
    # Features near the largest double: the reward Φw overflows; no "converged" infinity.
    cat >"$work/huge.json" <<'JSON'
{"format": "hscot-mdp", "version": 1, "num_states": 2, "num_actions": 1, "gamma": 0.9,
 "features": [[1.5e308], [1.0]], "terminals": [1], "true_reward": [10.0],
 "transitions": [[[[1, 1.0]]], [[[1, 1.0]]]]}
JSON
    expect_error "the reward Φw of state 0 is inf" solve "$work/huge.json"
    # Finite rewards whose values overflow: state 0 loops on itself at r = 1.5e308 with γ = 0.999.
    cat >"$work/values.json" <<'JSON'
{"format": "hscot-mdp", "version": 1, "num_states": 2, "num_actions": 1, "gamma": 0.999,
 "features": [[1.5e308], [1.0]], "terminals": [1], "true_reward": [1.0], "start_distribution": [1.0, 0.0],
 "transitions": [[[[0, 1.0]]], [[[1, 1.0]]]]}
JSON
    expect_error "overflow a double" solve "$work/values.json"
    # A finite β too large to compute with is refused where the config is read.
    printf '[feedback]\nmodalities = ["estop"]\n[feedback.beta]\nestop = 1e308\n' >"$work/beta.toml"
    expect_error "beta.toml: feedback.beta.estop: β must be in (0, 1e+09]" run "$work/beta.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    # Teacher models, learner chains and sweep axes: the same one-line errors, nothing written.
    printf '[feedback.teacher]\ncomparison = "mistake:1.5"\n' >"$work/teacher.toml"
    expect_error "teacher.toml: feedback.teacher.comparison: mistake: p must be in [0, 1); got 1.5" run "$work/teacher.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    # Queries: numbers out of range and unknown names are refused before anything is read or written.
    expect_error "--batch: 0 is out of range [1, 10000]" queries next "$work/pool" --batch 0
    expect_error "--batch: -3 is out of range [1, 10000]" queries next "$work/pool" --batch -3
    expect_error "--run: 99999999999 is out of range" queries export "$work/r.json" --run 99999999999 --out "$work/q"
    expect_error "--questions: 0 is out of range" queries benchmark "$work/beta.toml" --questions 0 --out "$work/q"
    expect_error "--seed: -1 is out of range" answers simulate "$work/q" --seed -1 --out "$work/a.json"
    expect_error "unknown learner" answers import "$work/q" "$work/a.json" --learner best --out "$work/l.json"
    expect_nothing_at "$work/q"
    [ ! -e "$work/a.json" ] && [ ! -e "$work/l.json" ] || fail "a refused queries command wrote a file"
    printf '[learner]\nobjective = "bayesian"\nsamples = 600000\nchains = 4\n' >"$work/chains.toml"
    expect_error "chains.toml: learner.samples: samples × chains = 600000 × 4 exceeds 1000000" run "$work/chains.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    printf '[sweep]\nteachers = ["rational", "careless:1"]\n' >"$work/axes.toml"
    expect_error "axes.toml: sweep.teachers: unknown teacher model \"careless:1\"" run "$work/axes.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    ;;
  silent-acceptance)
    for seed in -1 18446744073709551616 1.5 ''; do
      expect_error "--seed" env show gridworld --seed "$seed"
    done
    expect_error "--threads: 5000 is out of range [0, 4096]" run --threads 5000 --out "$work/r"
    expect_error "--out: the path is empty" run --out ''
    expect_nothing_at "$work/r"
    mdp_json "$work/typo.json" ', "terminal": [1]'
    expect_error "typo.json: document: unknown key \"terminal\"" env import "$work/typo.json"
    mdp_json "$work/twice.json" ', "gamma": 0.5'
    expect_error "twice.json: document: duplicate key \"gamma\"" env import "$work/twice.json"
    sed 's/\[\[\[1, 1.0\]\]\], \[\[\[1, 1.0\]\]\]\]/[[[4294967297, 1.0]]], [[[1, 1.0]]]]/' "$work/typo.json" |
      sed 's/, "terminal": \[1\]//' >"$work/wide.json"
    expect_error "wide.json: transitions[0][0][0][0]: state 4294967297 is out of range [0, 2)" env import "$work/wide.json"
    mdp_json "$work/index.json" ', "index": 4294967296'
    expect_error "index.json: index: 4294967296 is out of range" env import "$work/index.json"
    mdp_json "$work/nested.json" ', "labels": [[0, 0, -1], [1, 0, -1]], "x": {"a": 1, "a": 2}'
    expect_error "nested.json: x: duplicate key \"a\"" env import "$work/nested.json"
    # A value's error names the value and the accepted form; a repeated key or name is an error, not "the last wins".
    small_sweep "$work/sweep.toml"
    expect_error "--seeds '-1': '-1' is not a seed or a range of seeds (expected integers in [0, 2^64 - 1]" \
      run "$work/sweep.toml" --seeds -1 --out "$work/r"
    expect_error "--seeds '1,,2': '' is not a seed or a range" run "$work/sweep.toml" --seeds 1,,2 --out "$work/r"
    expect_nothing_at "$work/r"
    expect_error "--set: 'size' is set twice ('size=5', then 'size=7')" env show gridworld --set size=5 --set size=7
    # Valid input is not refused: a family of more than ten colours is shown without its ASCII layout.
    shown=$("$hscot" env show gridworld --set colors=11 2>&1) || fail "env show --set colors=11 failed: $shown"
    grep -q "layout not drawn: its colours go beyond 9" <<<"$shown" || fail "env show --set colors=11: $shown"
    grep -q "optimal policy under w\*" <<<"$shown" || fail "env show --set colors=11 drew no policy: $shown"
    # One rule per value, whichever way it arrives: γ and slip of layout texts, an all-zero w*.
    printf '0120\n01A1\n' >"$work/room.txt"
    expect_error "--gamma: 1 is out of range [0, 1)" env show "$work/room.txt" --gamma 1
    expect_error "--slip: 0.5 is out of range [0, 0.5)" env show "$work/room.txt" --slip 0.5
    printf '[environment]\nfamily = "files"\npaths = ["room.txt"]\ngamma = 1.0\n' >"$work/gamma.toml"
    expect_error "gamma.toml: environment.gamma: 1 is out of range [0, 1)" run "$work/gamma.toml" --out "$work/r"
    expect_error "--true-reward: is all zeros: no reward direction" solve gridworld --true-reward 0,0,0,0
    printf '[environment]\ntrue_reward = [0, 0, 0, 0]\n' >"$work/zero.toml"
    expect_error "zero.toml: environment.true_reward: is all zeros: no reward direction" run "$work/zero.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    expect_error "--strategies: 'random' is given twice" \
      queries benchmark "$work/sweep.toml" --strategies random,max-min,random --out "$work/q"
    expect_nothing_at "$work/q"
    ;;
  output-after-error)
    small_sweep "$work/sweep.toml"
    expect_error "--array 1000000: more array tasks than the 12 selected cells" \
      slurm "$work/sweep.toml" --out "$work/cluster" --array 1000000
    expect_nothing_at "$work/cluster/slurm/sweep.sbatch"
    expect_error "--array: 1000000000 is out of range [1, 1000000]" \
      slurm "$work/sweep.toml" --out "$work/cluster" --array 1000000000
    expect_error "--array: 0 is out of range" slurm "$work/sweep.toml" --out "$work/cluster" --array 0
    expect_error "--cpus: 99999 is out of range" slurm "$work/sweep.toml" --out "$work/cluster" --cpus 99999
    expect_nothing_at "$work/cluster"
    ;;
  memory)
    # A small file declaring a million actions: the error comes before anything is allocated for them.
    # (S × A = 10⁹ successor lists, 24 GB, were allocated before the per-state counts were compared.)
    printf '{"format": "hscot-mdp", "version": 1, "num_states": 1000, "num_actions": 1000000, "gamma": 0.9, "features": [%s[0.0]], "transitions": [%s[]]}\n' \
      "$(printf '[0.0],%.0s' $(seq 1 999))" "$(printf '[],%.0s' $(seq 1 999))" >"$work/actions.json"
    expect_error "actions.json: transitions[0]: 0 actions, expected num_actions = 1000000" env import "$work/actions.json"
    # One long features row among short ones: the S × d matrix is not allocated from the first row's length.
    printf '{"format": "hscot-mdp", "version": 1, "num_states": 3000, "num_actions": 1, "gamma": 0.9, "features": [[%s0.0]%s], "transitions": []}\n' \
      "$(printf '0.0,%.0s' $(seq 1 2999))" "$(printf ',[0.0]%.0s' $(seq 1 2999))" >"$work/rows.json"
    expect_error "rows.json: features[1]: 1 entries, expected 3000 like features[0]" env import "$work/rows.json"
    for file in actions rows; do
      rss=$(peak_rss_mb env import "$work/$file.json")
      [ "$rss" -lt 400 ] || fail "env import $file.json peaked at $rss MB"
    done
    small_sweep "$work/sweep.toml"
    out=$("$hscot" run "$work/sweep.toml" --shard 0/100000000 --only 'gridworld-estop' --seeds 1 --out "$work/s") ||
      fail "a shard of a huge shard count"
    grep -q "shard 0/100000000: 1 of 1 selected cells" <<<"$out" || fail "shard 0/100000000: $out"
    rss=$(peak_rss_mb run "$work/sweep.toml" --shard 5/100000000 --out "$work/s2")
    [ "$rss" -lt 400 ] || fail "--shard 5/100000000 peaked at $rss MB"
    # An endless file: refused from its stat(), before one byte is read (it was read until memory ran out).
    hscot=bounded expect_error "/dev/zero: not a regular file (a character device)" \
      answers import "$work/q" /dev/zero --out "$work/l.json"
    hscot=bounded expect_error "/dev/zero: not a regular file (a character device)" run /dev/zero --out "$work/r"
    hscot=bounded expect_error "/dev/zero: not a regular file (a character device)" env import /dev/zero
    rss=$(peak_rss_mb answers import "$work/q" /dev/zero --out "$work/l.json")
    [ "$rss" -lt 100 ] || fail "answers import /dev/zero peaked at $rss MB"
    # A file above the 256 MiB an input file may have: refused before it is read (a sparse file: no disk used).
    truncate -s 300M "$work/huge.json"
    expect_error "huge.json: 314572800 bytes, more than the 268435456 bytes (256 MiB) an input file may have" \
      answers import "$work/q" "$work/huge.json" --out "$work/l.json"
    rss=$(peak_rss_mb env import "$work/huge.json")
    [ "$rss" -lt 100 ] || fail "env import of a 300 MB file peaked at $rss MB"
    expect_nothing_at "$work/l.json"
    ;;
  cost)
    # Small configs within every documented maximum that asked for gigabytes or minutes (the run allocated 2.7 GB in
    # 5 s, or ran for minutes, before it was bounded): each is refused from its cost estimate before anything is
    # allocated, with one line naming the file, the key and the option that raises the limit; nothing is written.
    memory_end="more than the 2 GiB a run may use (raise it with --max-memory GIB)"
    work_end="more than the 1e+11 a run may do (raise it with --max-work STEPS)"
    printf '[environment]\nfamily = "gridworld"\n[feedback]\nmodalities = ["comparison"]\ntotal_budget = 100000000\n' \
      >"$work/budget.toml"
    printf '[feedback]\nmodalities = ["comparison"]\n[teaching]\nmethods = ["hscot", "uniform"]\nuniform_trials = 1000000\n' \
      >"$work/trials.toml"
    printf '[feedback]\nmodalities = ["comparison"]\ntrajs_per_state = 1000000\nmax_horizon = 100\n' >"$work/pool.toml"
    printf '[feedback]\nmodalities = ["correction"]\ncorrection_trials = 100000000\n' >"$work/corrections.toml"
    expect_refusal "$work/budget.toml: feedback.total_budget: 1e+08: about " "$memory_end" run "$work/budget.toml" --out "$work/r"
    expect_refusal "$work/trials.toml: teaching.uniform_trials: 1e+06: about " "$memory_end" run "$work/trials.toml" --out "$work/r"
    expect_refusal "$work/pool.toml: feedback.trajs_per_state: 1e+06: about " "$memory_end" \
      run "$work/pool.toml" --threads 2 --out "$work/r"
    expect_refusal "$work/pool.toml: feedback.trajs_per_state: 1e+06: about " "$work_end" \
      run "$work/pool.toml" --threads 1 --max-memory 8 --out "$work/r"
    expect_refusal "$work/corrections.toml: feedback.correction_trials: 1e+08: about " "$work_end" \
      run "$work/corrections.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    if [ "$sanitized" = 0 ]; then
      for file in budget trials pool corrections; do
        read -r status rss < <(run_bounded 60 run "$work/$file.toml" --threads 2 --out "$work/r")
        [ "$status" -eq 2 ] && [ "$rss" -lt 100 ] || fail "run $file.toml: exit $status, peak $rss MB"
      done
    fi
    # Every command that runs a config, and a sweep, refuses before it writes anything.
    expect_refusal "$work/budget.toml: feedback.total_budget: 1e+08: about " "$memory_end" feedback "$work/budget.toml"
    expect_refusal "$work/budget.toml: feedback.total_budget: 1e+08: about " "$memory_end" \
      feedback "$work/budget.toml" --out "$work/f.json"
    [ ! -e "$work/f.json" ] || fail "a refused feedback run wrote its file"
    expect_refusal "$work/budget.toml: feedback.total_budget: 1e+08: about " "$memory_end" \
      queries export "$work/budget.toml" --out "$work/q"
    expect_refusal "$work/budget.toml: feedback.total_budget: 1e+08: about " "$memory_end" \
      analyze blind-spots "$work/budget.toml" --out "$work/a"
    { cat "$work/trials.toml"; printf '[sweep]\nseeds = [1, 2]\n'; } >"$work/sweep.toml"
    expect_refusal "$work/sweep.toml: teaching.uniform_trials: 1e+06: about " "$memory_end" run "$work/sweep.toml" --out "$work/r"
    expect_refusal "$work/sweep.toml: teaching.uniform_trials: 1e+06: about " "$memory_end" \
      slurm "$work/sweep.toml" --out "$work/cluster"
    expect_refusal "$work/sweep.toml: teaching.uniform_trials: 1e+06: about " "$memory_end" \
      queries benchmark "$work/sweep.toml" --out "$work/q"
    expect_nothing_at "$work/r"
    expect_nothing_at "$work/q"
    expect_nothing_at "$work/a"
    expect_nothing_at "$work/cluster"

    # 100,000 layouts of which 5 are used: only the 5 are made (it took 1.1 GB), and they are the first 5 of the
    # family: for GridWorld, whose members are independent of K, the same cell as a family of 5 layouts.
    printf '[environment]\nfamily = "gridworld"\nlayouts = 100000\ncount = 5\n[teaching]\nuniform_trials = 2\n' \
      >"$work/layouts.toml"
    printf '[environment]\nfamily = "gridworld"\nlayouts = 5\n[teaching]\nuniform_trials = 2\n' >"$work/five.toml"
    read -r status rss < <(run_bounded 60 run "$work/layouts.toml" --out "$work/many")
    [ "$status" -eq 0 ] || fail "layouts = 100000, count = 5: exit $status ($(cat "$work/err"))"
    [ "$sanitized" = 1 ] || [ "$rss" -lt 150 ] || fail "layouts = 100000, count = 5 peaked at $rss MB"
    "$hscot" run "$work/five.toml" --out "$work/five" >/dev/null || fail "layouts = 5"
    /usr/bin/python3 - "$work/many/gridworld-demonstration/seed_1337.json" "$work/five/gridworld-demonstration/seed_1337.json" <<'PY' || fail "count = 5 of 100000 layouts is not the family of 5"
import json, sys
many, five = (json.load(open(path)) for path in sys.argv[1:])
assert many["config"]["environment"]["parameters"]["layouts"] == 100000
differ = sorted(key for key in many if many[key] != five.get(key))
assert differ == ["config", "config_hash"], differ
PY

    # Every documented maximum, alone in a small cell, is refused before anything is allocated or stays within the
    # limit (run under the 4 GB of virtual memory, for at most 3 s: a cell still running then is within it so far).
    base=$'[environment]\nfamily = "gridworld"\ncount = 8\nheldout_fraction = 0.25\n[feedback]\nmodalities = ["demonstration", "comparison", "estop", "correction", "ranking"]\ntrajs_per_state = 6\nmax_horizon = 30\ntotal_budget = 60\n[teaching]\nmethods = ["hscot", "uniform"]\nuniform_trials = 2\n'
    for maximum in "environment size 100" "environment colors 64" "environment layouts 100000" \
                   "environment count 1000000" "environment gamma 0.999999" "environment slip 0.49" \
                   "feedback trajs_per_state 3333333" "feedback max_horizon 16666666" \
                   "feedback total_budget 100000000" "feedback correction_trials 100000000" \
                   "feedback.demonstration count 100000000" "feedback.demonstration length 100000000" \
                   "feedback.ranking size 8" "teaching uniform_trials 1000000" "teaching cover_multiplicity 99" \
                   "learner burn_in 1000000" "learner chains 64"; do
      read -r table key value <<<"$maximum"
      /usr/bin/python3 - "$table" "$key" "$value" "$base" >"$work/max.toml" <<'PY'
import sys
table, key, value, base = sys.argv[1:]
lines, current, done = [], None, False
for line in base.splitlines():
    if line.startswith("["):
        if current == table and not done:
            lines.append(f"{key} = {value}")
            done = True
        current = line[1:-1]
    elif current == table and line.split(" = ")[0] == key:
        line, done = f"{key} = {value}", True
    lines.append(line)
if current == table and not done:
    lines.append(f"{key} = {value}")
    done = True
if not done:
    lines += [f"[{table}]", f"{key} = {value}"]
print("\n".join(lines))
PY
      read -r status rss < <(run_bounded 3 run "$work/max.toml" --threads 2 --out "$work/m")
      case $status in
        2)
          [ "$(wc -l <"$work/err")" -eq 1 ] || fail "$maximum: $(cat "$work/err")"
          ! grep -q "out of memory" "$work/err" || fail "$maximum ran out of memory: $(cat "$work/err")"
          [ "$sanitized" = 1 ] || [ "$rss" -lt 200 ] || fail "$maximum was refused after $rss MB" ;;
        0 | 124) [ "$sanitized" = 1 ] || [ "$rss" -le 2048 ] || fail "$maximum peaked at $rss MB" ;;
        *) fail "$maximum: exit status $status ($(head -c 300 "$work/err"))" ;;
      esac
      rm -rf "$work/m"
    done

    # The limits move with their options: a cell slightly over the memory limit (its recorded trajectories may be as
    # long as the horizon) runs with --max-memory above its estimate; lower limits refuse a small cell.
    printf '[environment]\nfamily = "gridworld"\ncount = 4\n[feedback]\nmodalities = ["comparison"]\ntrajs_per_state = 2\nmax_horizon = 600000\ntotal_budget = 40\n[teaching]\nuniform_trials = 2\n' \
      >"$work/over.toml"
    expect_refusal "$work/over.toml: feedback.max_horizon: 600000: about 2.1" "$memory_end" run "$work/over.toml" --out "$work/r"
    out=$("$hscot" run "$work/over.toml" --estimate) || fail "--estimate"
    grep -q "^gridworld-comparison seed 1337: memory 2.1[0-9] GiB .*; over the limits$" <<<"$out" || fail "--estimate: $out"
    expect_nothing_at "$work/r"
    read -r status rss < <(run_bounded 60 run "$work/over.toml" --max-memory 2.5 --out "$work/r")
    [ "$status" -eq 0 ] || fail "--max-memory 2.5: exit $status ($(cat "$work/err"))"
    [ -s "$work/r/gridworld-comparison/seed_1337.json" ] || fail "--max-memory 2.5 wrote no result"
    [ "$sanitized" = 1 ] || [ "$rss" -lt 200 ] || fail "--max-memory 2.5 peaked at $rss MB"
    expect_refusal "$work/five.toml: " "of memory, " run "$work/five.toml" --max-memory 0.01 --out "$work/s"
    grep -qF "more than the 10.2 MiB a run may use (raise it with --max-memory GIB)" "$work/err" || fail "$(cat "$work/err")"
    expect_refusal "$work/five.toml: " "more than the 1e+03 a run may do (raise it with --max-work STEPS)" \
      run "$work/five.toml" --max-work 1000 --out "$work/s"
    expect_nothing_at "$work/s"
    expect_error "--max-memory: 0 is out of range" run "$work/five.toml" --max-memory 0
    expect_error "--max-work: 'many' is not a number" run "$work/five.toml" --max-work many
    ;;
  messages)
    mdp_json "$work/big.json" ', "seed": 1e999'
    expect_error "big.json: invalid JSON in seed: number overflow" env import "$work/big.json"
    printf '{"format": "hscot-mdp",\n "version": 1,\n "num_states": 2 2}\n' >"$work/syntax.json"
    expect_error "syntax.json: invalid JSON at line 3, column" env import "$work/syntax.json"
    mdp_json "$work/nul.json" ', "a\u0000b\r": 1'
    expect_error 'unknown key "a\x00b\r"' env import "$work/nul.json"
    expect_error "unknown environment 'no\\rwhere'" env show "$(printf 'no\rwhere')"
    expect_error "--epsilon: 1e+300 is out of range" solve gridworld --epsilon 1e300
    printf '[cell]\nname = "a\\u0000b"\n' >"$work/name.toml"
    expect_error 'name.toml: cell.name: "a\x00b" is not a valid folder name' run "$work/name.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    # Files that are not regular files, a symlink loop and a missing file: the path and the true reason, at once (a
    # FIFO without a writer would block an open(): the check is a stat() before it; bounded to 10 s all the same).
    mkfifo "$work/fifo.json"
    for command in "env import" "run" "feedback"; do
      # shellcheck disable=SC2086 # the command's words
      hscot=bounded expect_error "fifo.json: not a regular file (a FIFO)" $command "$work/fifo.json"
    done
    hscot=bounded expect_error "fifo.json: not a regular file (a FIFO)" \
      answers import "$work/q" "$work/fifo.json" --out "$work/l.json"
    hscot=bounded expect_error "/dev/null: not a regular file (a character device)" run /dev/null --out "$work/r"
    hscot=bounded expect_error "/dev/null: not a regular file (a character device)" \
      answers import "$work/q" /dev/null --out "$work/l.json"
    mkdir "$work/folder.toml"
    expect_error "folder.toml: not a regular file (a directory)" run "$work/folder.toml" --out "$work/r"
    expect_error "folder.toml: not a regular file (a directory)" \
      answers import "$work/q" "$work/folder.toml" --out "$work/l.json"
    ln -s "$work/loop-b.json" "$work/loop-a.json"
    ln -s "$work/loop-a.json" "$work/loop-b.json"
    for command in "env import" "run" "feedback"; do
      # shellcheck disable=SC2086
      expect_error "loop-a.json: too many levels of symbolic links" $command "$work/loop-a.json"
    done
    expect_error "loop-a.json: too many levels of symbolic links" \
      answers import "$work/q" "$work/loop-a.json" --out "$work/l.json"
    ! grep -q "filesystem error" "$work/err" || fail "a raw filesystem error: $(cat "$work/err")"
    expect_error "missing.json: no such file" \
      answers import "$work/q" "$work/missing.json" --out "$work/l.json"
    expect_nothing_at "$work/r"
    expect_nothing_at "$work/l.json"
    # Errors raised while a cell runs name the config, the cell and the key (they named a function: splitEnvironments,
    # coverMultiplicityFor, solveValueIteration), and the failed run leaves no output folder.
    printf '[environment]\ncount = 2\nheldout_fraction = 0.9\n' >"$work/split.toml"
    expect_error "split.toml: cell gridworld-demonstration seed 1337: environment.heldout_fraction: 0.9 of 2 environments holds out all of them" \
      run "$work/split.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    printf '[environment]\ncount = 6\n[feedback]\nmodalities = ["estop"]\ntrajs_per_state = 2\nmax_horizon = 10\ntotal_budget = 20\n[teaching]\nmethods = ["hscot-kfold"]\nexpected_mistake_rate = 0.45\n' \
      >"$work/k.toml"
    expect_error "k.toml: cell gridworld-estop seed 1337: teaching.expected_mistake_rate: no odd k ≤ 99 keeps" \
      run "$work/k.toml" --out "$work/r/deeper"
    expect_nothing_at "$work/r"
    mkdir -p "$work/members"
    cat >"$work/members/values.json" <<'JSON'
{"format": "hscot-mdp", "version": 1, "num_states": 2, "num_actions": 1, "gamma": 0.999,
 "features": [[1.5e308], [1.0]], "terminals": [1], "true_reward": [1.0], "start_distribution": [1.0, 0.0],
 "transitions": [[[[0, 1.0]]], [[[1, 1.0]]]]}
JSON
    printf '[environment]\nfamily = "files"\nname = "big"\npaths = ["members"]\n[feedback]\nmodalities = ["estop"]\n' >"$work/files.toml"
    expect_error "files.toml: cell big-estop seed 1337: member big[0]: the values overflow a double" \
      run "$work/files.toml" --out "$work/r"
    expect_nothing_at "$work/r"
    expect_error "values.json: the values overflow a double" solve "$work/members/values.json"
    # A sweep failing in its first cell: no folder left (it held only the lock and the manifest).
    printf '[environment]\ncount = 2\nheldout_fraction = 0.9\n[sweep]\nmodalities = [["estop"]]\nseeds = [1, 2]\n' >"$work/sweep-split.toml"
    expect_error "sweep-split.toml: cell gridworld-estop seed 1: environment.heldout_fraction" \
      run "$work/sweep-split.toml" --threads 1 --out "$work/r"
    expect_nothing_at "$work/r"
    # A folder that was there is kept, whatever it holds.
    mkdir -p "$work/kept"
    expect_error "environment.heldout_fraction" run "$work/split.toml" --out "$work/kept"
    [ -d "$work/kept" ] || fail "a failed run removed a folder it did not create"
    # Documented ranges are the checked ones: size = 1 (a grid with no room) is out of range, not a later error.
    printf '[environment]\nsize = 1\n' >"$work/size.toml"
    expect_error "size.toml: environment.size: 1 is out of range [2, 100]" run "$work/size.toml" --out "$work/r"
    ;;
  concurrency)
    small_sweep "$work/sweep.toml"
    mkdir -p "$work/busy"
    # The folder's run lock held by another process (as a running sweep holds it): a second sweep refuses at once.
    exec 9>"$work/busy/.hscot-lock"
    flock -n 9 || fail "could not take the lock"
    expect_error "busy: in use by another hscot process" run "$work/sweep.toml" --out "$work/busy"
    expect_error "busy: in use by another hscot process" report "$work/busy"
    exec 9>&-
    # A real second sweep into a folder a running sweep writes: refused at once, and the first ends whole.
    "$hscot" run "$work/sweep.toml" --threads 1 --quiet --out "$work/race" >/dev/null &
    first=$!
    for _ in $(seq 1 1200); do  # until the first sweep holds the folder (its manifest is written under the lock)
      [ -e "$work/race/sweep-cells.txt" ] && break
      sleep 0.05
    done
    expect_error "race: in use by another hscot process" run "$work/sweep.toml" --quiet --out "$work/race"
    wait "$first" || fail "the first sweep failed"
    out=$("$hscot" report "$work/race") || fail "report after the race"
    grep -q "^hscot report: 12 result files" <<<"$out" && ! grep -q "missing" <<<"$out" || fail "report: $out"
    # Shards share the folder: two at once both finish, and the report then finds every cell.
    "$hscot" run "$work/sweep.toml" --shard 0/2 --quiet --out "$work/shared" >/dev/null &
    first=$!
    "$hscot" run "$work/sweep.toml" --shard 1/2 --quiet --out "$work/shared" >/dev/null || fail "shard 1/2"
    wait "$first" || fail "shard 0/2"
    out=$("$hscot" report "$work/shared") || fail "report of two shards"
    grep -q "^hscot report: 12 result files" <<<"$out" || fail "report: $out"
    ! grep -q "missing" <<<"$out" || fail "report lists missing cells: $out"
    ;;
  signals)
    small_sweep "$work/sweep.toml"
    for signal in TERM INT HUP; do
      out="$work/run-$signal"
      # setsid: a background job of a script ignores SIGINT; its own session does not.
      setsid "$hscot" run "$work/sweep.toml" --threads 1 --quiet --out "$out" >"$work/stdout" 2>"$work/stderr" &
      pid=$!
      for _ in $(seq 1 1200); do  # until the first cell is done
        [ -n "$(find "$out" -name 'seed_*.json' ! -name '*.timings.json' 2>/dev/null | head -1)" ] && break
        sleep 0.05
      done
      kill -"$signal" "$pid"
      wait "$pid"
      status=$?
      case $signal in TERM) expected=143 ;; INT) expected=130 ;; HUP) expected=129 ;; esac
      [ "$status" -eq "$expected" ] || fail "SIG$signal: exit status $status, expected $expected ($(cat "$work/stderr"))"
      grep -qE "^hscot: interrupted \(SIG$signal\): [0-9]+ of 12 cells done; rerun to resume$" "$work/stderr" ||
        fail "SIG$signal: stderr '$(cat "$work/stderr")'"
      [ -z "$(find "$out" -name '*.tmp-*')" ] || fail "SIG$signal left temporary files: $(find "$out" -name '*.tmp-*')"
      for result in $(find "$out" -name 'seed_*.json' ! -name '*.timings.json'); do
        /usr/bin/python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$result" || fail "$result is not whole"
        [ -s "${result%.json}.timings.json" ] || fail "$result has no timings file"
      done
    done
    rerun=$("$hscot" run "$work/sweep.toml" --threads 2 --quiet --out "$work/run-TERM") || fail "rerun after SIGTERM"
    grep -q "already finished (skipped)" <<<"$rerun" || fail "the rerun did not resume: $rerun"
    # SIGTERM while queries export draws its pictures: hscot stops the plotting child and waits for it, which removes
    # the picture it was writing; no temporary file is left (one used to stay behind as pictures/.qN.png.<pid>.tmp).
    result=$(find "$work/run-TERM" -name 'seed_*.json' ! -name '*.timings.json' | sort | head -1)
    setsid "$hscot" queries export "$result" --out "$work/q" >/dev/null 2>"$work/stderr" &
    pid=$!
    for _ in $(seq 1 1200); do  # until the first picture is being written
      [ -n "$(ls -A "$work/q/pictures" 2>/dev/null)" ] && break
      sleep 0.01
    done
    kill -TERM "$pid"
    wait "$pid"
    status=$?
    if [ "$status" -eq 143 ]; then
      grep -qx "hscot: interrupted (SIGTERM)" <(grep . "$work/stderr") || fail "export SIGTERM: $(cat "$work/stderr")"
      [ -z "$(find "$work/q" -name '*.tmp*')" ] || fail "SIGTERM left $(find "$work/q" -name '*.tmp*')"
    else
      [ "$status" -eq 0 ] || fail "queries export exited $status: $(cat "$work/stderr")"
    fi
    ;;
  escaping)
    # The worst names a family may have (one printable path component: anything but '/', '\' and control bytes) end
    # up in cell folders, summary.csv and report.md: HTML stays text, '|' does not split a table cell, a ',' or '"'
    # does not shift a CSV column.
    name='<b>x<b>|<svg onload=alert(1)>,"q"*_[y]'
    cat >"$work/names.toml" <<TOML
[environment]
family = "gridworld"
name = '$name'
count = 4
[feedback]
trajs_per_state = 5
max_horizon = 10
total_budget = 20
[teaching]
methods = ["hscot", "uniform"]
uniform_trials = 1
[sweep]
modalities = [["estop"]]
seeds = [1, 2]
TOML
    # Shard 0 of 2 runs seed 1; seed 2 stays missing, so report.md also names a cell.
    "$hscot" run "$work/names.toml" --shard 0/2 --threads 1 --quiet --out "$work/r" >"$work/run.log" 2>&1 ||
      fail "run with a hostile family name: $(cat "$work/run.log")"
    [ -s "$work/r/$name-estop/seed_1.json" ] || fail "no result in the cell folder named after the family"
    "$hscot" report "$work/r" >"$work/report.log" 2>&1 ||
      fail "report of a hostile family name: $(cat "$work/report.log")"
    ! grep -qF '<b>' "$work/r/report.md" ||
      fail "report.md holds raw HTML: $(grep -F '<b>' "$work/r/report.md" | head -3)"
    ! grep -qF '<svg' "$work/r/report.md" || fail "report.md holds raw HTML"
    /usr/bin/python3 - "$work/r" "$name" <<'PY' || fail "report.md or summary.csv does not keep the name"
import csv, re, sys
folder, name = sys.argv[1], sys.argv[2]
escaped = "&lt;b&gt;x&lt;b&gt;\\|&lt;svg onload=alert(1)&gt;,\"q\"\\*\\_\\[y\\]"
md = open(f"{folder}/report.md", encoding="utf-8").read()
assert f"**{escaped}**" in md, "no escaped domain heading"
assert f"{escaped}-estop seed 2" in md, "the missing cell is not named, escaped"
# Every row of every table has its header's number of cells (a '\|' is not a separator).
table = []
for line in md.splitlines() + [""]:
    if line.startswith("|"):
        table.append(len(re.split(r"(?<!\\)\|", line)))
        continue
    assert len(set(table)) <= 1, f"a table's rows have {table} cells"
    table = []
rows = list(csv.DictReader(open(f"{folder}/summary.csv", newline="", encoding="utf-8")))
assert rows and all(r["domain"] == name and r["setting"] == "estop" for r in rows), rows[:2]
assert all(None not in r and len(r) == 8 for r in rows), "a row has more or fewer fields than the header"
PY
    ;;
  *)
    fail "unknown class"
    ;;
esac
echo "ok [hardening $class]"
