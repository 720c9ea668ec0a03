#!/usr/bin/env bash
# End-to-end tests of the hscot CLI: cli_test.sh HSCOT_BINARY CASE. Each case exits non-zero on failure.
set -uo pipefail
hscot=$1
case_name=$2
test_name=$case_name
source "$(dirname "$0")/cli_common.sh"

case $case_name in
  help)
    "$hscot" --help | grep -q "demo" || fail "--help does not list demo"
    "$hscot" --version | grep -qE '^hscot [0-9]+\.[0-9]+\.[0-9]+$' || fail "--version"
    "$hscot" env --help >/dev/null || fail "env --help"
    ;;
  env-list)
    out=$("$hscot" env list) || fail "env list failed"
    for name in gridworld lavaworld lavaworld-open lavagap-s5 lavacrossing-s11n5 two-mdp; do
      grep -q "^$name " <<<"$out" || fail "env list lacks $name"
    done
    ;;
  env-show)
    out=$("$hscot" env show two-mdp) || fail "env show two-mdp failed"
    # MDP 1's policy row 0: s0 DOWN, s1 RIGHT (a red cell), terminal; row 1: RIGHT RIGHT UP.
    grep -q '^1v 0> B$' <<<"$out" || fail "two-mdp policy row 0 wrong: $out"
    grep -q '^1> 1> 1^$' <<<"$out" || fail "two-mdp policy row 1 wrong: $out"
    grep -q 'w\* = \[-0.970143, -0.242536\]' <<<"$out" || fail "w* missing"
    "$hscot" env show lavacrossing-s9n1 --index 3 --seed 5 | grep -q 'facing up' || fail "oriented policy picture"
    ;;
  export-import)
    "$hscot" env export lavaworld --seed 1340 --index 7 --out "$work/a.json" >/dev/null || fail "export"
    "$hscot" env export lavaworld --seed 1340 --index 7 --out "$work/b.json" >/dev/null || fail "export again"
    cmp -s "$work/a.json" "$work/b.json" || fail "same seed exported different bytes"
    "$hscot" env export lavaworld --seed 1341 --index 7 --out "$work/c.json" >/dev/null || fail "export other seed"
    ! cmp -s "$work/a.json" "$work/c.json" || fail "different seeds exported the same layout"
    "$hscot" env import "$work/a.json" | grep -q '^valid$' || fail "import"
    "$hscot" solve "$work/a.json" | grep -q 'converged' || fail "solve FILE.json"
    ;;
  solve)
    out=$("$hscot" solve gridworld --index 4 --actions) || fail "solve"
    grep -q 'value iteration: converged' <<<"$out" || fail "solve summary: $out"
    [ "$(grep -c '^[0-9]' <<<"$out")" -eq 36 ] || fail "--actions should list 36 states"
    ;;
  demo-determinism)
    "$hscot" demo --family gridworld --family lavagap-s6 --threads 1 --out "$work/one" >/dev/null || fail "demo 1 thread"
    "$hscot" demo --family gridworld --family lavagap-s6 --threads 2 --out "$work/two" >/dev/null || fail "demo 2 threads"
    cmp -s "$work/one/summary.json" "$work/two/summary.json" || fail "demo output depends on the thread count"
    grep -q '"seed": 1337' "$work/one/summary.json" || fail "root seed not recorded"
    ;;
  feedback)
    cat >"$work/small.toml" <<'TOML'
[environment]
family = "lavaworld"
seed = 1340
[feedback]
modalities = ["demonstration", "comparison", "estop", "correction"]
trajs_per_state = 10
max_horizon = 40
total_budget = 200
TOML
    out=$("$hscot" feedback "$work/small.toml" --threads 1 --out "$work/one.json") || fail "feedback (1 thread)"
    grep -q '^|U| = ' <<<"$out" || fail "feedback summary lacks |U|: $out"
    grep -q '^comparison ' <<<"$out" || fail "feedback summary lacks the comparison row"
    "$hscot" feedback "$work/small.toml" --threads 2 --out "$work/two.json" >/dev/null || fail "feedback (2 threads)"
    cmp -s "$work/one.json" "$work/two.json" || fail "feedback JSON depends on the thread count"
    grep -q '"seed":1340' "$work/one.json" || fail "root seed not recorded"
    printf '[feedback]\ntrajs_per_stat = 3\n' >"$work/typo.toml"
    expect_error "unknown key 'feedback.trajs_per_stat'" feedback "$work/typo.toml"
    printf '[feedback]\nmodalities = ["demo"]\n' >"$work/badmodality.toml"
    expect_error 'unknown modality "demo"' feedback "$work/badmodality.toml" --out "$work/none.json"
    [ ! -e "$work/none.json" ] || fail "a failed feedback run left an output file"
    expect_error "no such file" feedback "$work/missing.toml"
    ;;
  run)
    cat >"$work/cell.toml" <<'TOML'
[cell]
name = "small"
[environment]
family = "gridworld"
count = 10
heldout_fraction = 0.3
[feedback]
modalities = ["demonstration", "comparison"]
trajs_per_state = 8
max_horizon = 40
total_budget = 100
[teaching]
methods = ["hscot", "uniform", "scot-largest"]
uniform_trials = 3
TOML
    out=$("$hscot" run "$work/cell.toml" --threads 1 --seed 1340 --out "$work/one") || fail "run (1 thread)"
    grep -q '^hscot ' <<<"$out" || fail "run table lacks the hscot row: $out"
    grep -q '^uniform ' <<<"$out" || fail "run table lacks the uniform row"
    [ -s "$work/one/small/seed_1340.json" ] || fail "run wrote no result file"
    [ -s "$work/one/small/seed_1340.timings.json" ] || fail "run wrote no timings file"
    "$hscot" run "$work/cell.toml" --threads 2 --seed 1340 --out "$work/two" >/dev/null || fail "run (2 threads)"
    cmp -s "$work/one/small/seed_1340.json" "$work/two/small/seed_1340.json" || fail "run JSON depends on the thread count"
    grep -q '"seed":1340' "$work/one/small/seed_1340.json" || fail "seed not recorded"
    # --trajectories seeds: the same file without the trajectories' states and actions (a sweep too).
    grep -q '"trajectory_record":"once","trajectories":\[{"environment"' "$work/one/small/seed_1340.json" ||
      fail "the result file lacks its trajectory table"
    "$hscot" run "$work/cell.toml" --threads 1 --seed 1340 --out "$work/lean" --trajectories seeds >/dev/null ||
      fail "run --trajectories seeds"
    grep -q '"trajectory_record":"seeds"' "$work/lean/small/seed_1340.json" || fail "--trajectories seeds not recorded"
    grep -q '"seed":[0-9]*,"states"' "$work/one/small/seed_1340.json" || fail "the trajectory table lacks states"
    ! grep -q '"seed":[0-9]*,"states"' "$work/lean/small/seed_1340.json" || fail "--trajectories seeds kept states"
    [ "$(stat -c %s "$work/lean/small/seed_1340.json")" -lt "$(stat -c %s "$work/one/small/seed_1340.json")" ] ||
      fail "--trajectories seeds did not make the file smaller"
    expect_error "--trajectories: bogus not in {once,seeds}" run "$work/cell.toml" --trajectories bogus --out "$work/none"
    printf '[teaching]\nmethods = ["hscot", "random"]\n' >"$work/badmethod.toml"
    expect_error 'teaching.methods: unknown method "random"' run "$work/badmethod.toml" --out "$work/none"
    [ ! -e "$work/none" ] || fail "a failed run left output"
    printf '[learner]\nobjectiv = "max-margin"\n' >"$work/typo.toml"
    expect_error "unknown key 'learner.objectiv'" run "$work/typo.toml"
    expect_error "no such file" run "$work/missing.toml"
    # A [sweep] that selects one cell runs as a sweep: one seed, an empty [sweep] table, an include of one cell file.
    sed '/^\[cell\]/,+1d' "$work/cell.toml" >"$work/base.toml"
    { cat "$work/base.toml"; printf '[sweep]\nseeds = [1341]\n'; } >"$work/one-seed.toml"
    { cat "$work/base.toml"; printf '[sweep]\n'; } >"$work/empty-sweep.toml"
    printf '[sweep]\ninclude = ["base.toml"]\n' >"$work/include-one.toml"
    for sweep in one-seed empty-sweep include-one; do
      "$hscot" run "$work/$sweep.toml" --threads 2 --quiet --out "$work/$sweep" >"$work/$sweep.log" 2>&1 ||
        fail "a one-cell sweep ($sweep) failed: $(tail -2 "$work/$sweep.log")"
      [ "$(find "$work/$sweep" -name 'seed_*.json' ! -name '*.timings.json' | wc -l)" -eq 1 ] ||
        fail "the one-cell sweep $sweep wrote $(find "$work/$sweep" -name 'seed_*.json' ! -name '*.timings.json' | wc -l) result files"
      [ -s "$work/$sweep/summary.csv" ] || fail "the one-cell sweep $sweep wrote no summary"
    done
    [ -s "$work/one-seed/gridworld-demonstration+comparison/seed_1341.json" ] || fail "the one-seed sweep missed its seed"
    ;;
  sweep-kill)
    # A sweep killed with SIGKILL midway and restarted gives the same result files as an uninterrupted one.
    cat >"$work/sweep.toml" <<'TOML'
[environment]
family = "gridworld"
count = 8
heldout_fraction = 0.25
[feedback]
trajs_per_state = 10
max_horizon = 40
total_budget = 80
[teaching]
methods = ["hscot", "uniform"]
uniform_trials = 3
[sweep]
modalities = [["demonstration"], ["comparison"], ["estop"], ["correction"]]
seeds = [1, 2, 3]
TOML
    "$hscot" run "$work/sweep.toml" --threads 2 --quiet --out "$work/whole" >/dev/null || fail "uninterrupted sweep"
    "$hscot" run "$work/sweep.toml" --threads 1 --quiet --out "$work/killed" >/dev/null &
    pid=$!
    for _ in $(seq 1 600); do  # wait for the first finished cell, then kill
      [ -n "$(find "$work/killed" -name 'seed_*.json' ! -name '*.timings.json' 2>/dev/null | head -1)" ] && break
      sleep 0.05
    done
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    finished=$(find "$work/killed" -name 'seed_*.json' ! -name '*.timings.json' | wc -l)
    [ "$finished" -lt 12 ] || fail "the sweep finished before it could be killed"
    out=$("$hscot" run "$work/sweep.toml" --threads 2 --quiet --out "$work/killed") || fail "restarted sweep"
    grep -q "already finished (skipped)" <<<"$out" || fail "restart did not report skipped cells: $out"
    for f in $(cd "$work/whole" && find . -name 'seed_*.json' ! -name '*.timings.json'); do
      cmp -s "$work/whole/$f" "$work/killed/$f" || fail "$f differs after kill and restart"
    done
    [ "$(find "$work/killed" -name 'seed_*.json' ! -name '*.timings.json' | wc -l)" -eq 12 ] || fail "cells missing after restart"
    "$hscot" report "$work/killed" >/dev/null || fail "report"
    [ -s "$work/killed/summary.csv" ] && [ -s "$work/killed/report.md" ] || fail "report files missing"
    expect_error "no cell of the sweep matches" run "$work/sweep.toml" --only 'lava*' --out "$work/none"
    mkdir "$work/empty"
    expect_error "holds no result file" report "$work/empty"
    expect_error "no such folder" report "$work/missing"
    ;;
  shard)
    # A sweep run as 3 shards into one folder (concurrently) gives the same result files and manifest as an unsharded
    # run; a partial set of shards is reported with its missing cells.
    write_small_sweep "$work/sweep.toml" 'methods = ["hscot", "uniform"]
uniform_trials = 2'
    results() { (cd "$1" && find . -name 'seed_*.json' ! -name '*.timings.json' | sort); }
    "$hscot" run "$work/sweep.toml" --threads 2 --quiet --out "$work/whole" >/dev/null || fail "unsharded sweep"
    pids=()
    for i in 0 1 2; do
      "$hscot" run "$work/sweep.toml" --shard "$i/3" --threads 1 --quiet --out "$work/sharded" >"$work/shard$i.out" &
      pids+=($!)
    done
    for pid in "${pids[@]}"; do wait "$pid" || fail "a shard failed: $(cat "$work"/shard*.out)"; done
    grep -q '^hscot run: shard 1/3: 2 of 6 selected cells' "$work/shard1.out" ||
      fail "shard header: $(cat "$work/shard1.out")"
    ! grep -q 'held-out' "$work/shard0.out" || fail "a shard printed the aggregate table"
    [ "$(results "$work/whole")" = "$(results "$work/sharded")" ] || fail "shards wrote other cells than the sweep"
    [ "$(results "$work/whole" | wc -l)" -eq 6 ] || fail "the sweep should have 6 cells"
    for f in $(results "$work/whole"); do
      cmp -s "$work/whole/$f" "$work/sharded/$f" || fail "$f differs between the sharded and the unsharded run"
    done
    cmp -s "$work/whole/sweep-cells.txt" "$work/sharded/sweep-cells.txt" || fail "the shards' manifest differs"
    # Each cell in exactly one shard: the three shards computed 6 cells in all; a rerun skips them.
    computed=$(cat "$work"/shard*.out | awk '/cells computed/ {n += $1} END {print n}')
    [ "$computed" -eq 6 ] || fail "the shards computed $computed cells, expected 6"
    out=$("$hscot" run "$work/sweep.toml" --shard 2/3 --quiet --out "$work/sharded") || fail "shard rerun"
    grep -q '^0 cells computed, 2 already finished' <<<"$out" || fail "a rerun shard recomputed cells: $out"
    grep -q 'all 6 selected cells are in' <<<"$out" || fail "rerun shard should see every cell: $out"
    out=$("$hscot" report "$work/sharded") || fail "report of the shards"
    ! grep -q 'missing' <<<"$out" || fail "report of every shard names missing cells: $out"
    # Only shard 0 of 3: the report aggregates it and names the cells of shards 1 and 2.
    out=$("$hscot" run "$work/sweep.toml" --shard 0/3 --quiet --out "$work/partial") || fail "shard 0 alone"
    grep -q '^2 of the 6 selected cells are in' <<<"$out" || fail "shard 0 summary: $out"
    out=$("$hscot" report "$work/partial") || fail "report of a partial set of shards"
    grep -q '^hscot report: 2 result files' <<<"$out" || fail "partial report counts: $out"
    grep -q '^4 expected cells are missing:' <<<"$out" || fail "partial report does not count the missing cells: $out"
    for f in $(comm -23 <(results "$work/whole") <(results "$work/partial")); do
      cell=$(basename "$(dirname "$f")"); seed=$(basename "$f" .json); seed=${seed#seed_}
      grep -qF " $cell seed $seed;" <<<"$out" || fail "report does not name missing $cell seed $seed: $out"
      grep -qF "$cell seed $seed" "$work/partial/report.md" || fail "report.md does not name missing $cell seed $seed"
    done
    # More shards than cells: an empty shard succeeds and says so.
    out=$("$hscot" run "$work/sweep.toml" --shard 7/8 --quiet --out "$work/empty") || fail "empty shard failed"
    grep -q 'shard 7/8 has no cells' <<<"$out" || fail "empty shard does not say so: $out"
    cmp -s "$work/whole/sweep-cells.txt" "$work/empty/sweep-cells.txt" || fail "empty shard's manifest differs"
    expect_error "--shard: expected I/N with 0 <= I < N, got '3/3'" run "$work/sweep.toml" --shard 3/3 \
      --out "$work/none"
    expect_error "--shard: expected I/N with 0 <= I < N, got 'x'" run "$work/sweep.toml" --shard x --out "$work/none"
    expect_error "got '1/0'" run "$work/sweep.toml" --shard 1/0 --out "$work/none"
    expect_error "got '-1/2'" run "$work/sweep.toml" --shard=-1/2 --out "$work/none"
    expect_error "got '1/2/3'" run "$work/sweep.toml" --shard 1/2/3 --out "$work/none"
    [ ! -e "$work/none" ] || fail "a bad --shard left output"
    expect_error "select seeds of a sweep with --seeds" run "$work/sweep.toml" --shard 0/2 --seed 3 --out "$work/none"
    expect_error "--shard needs a sweep CONFIG" run --shard 0/2 --out "$work/none"
    expect_error "no cell of the sweep matches" run "$work/sweep.toml" --shard 0/2 --only 'lava*' --out "$work/none"
    ;;
  slurm)
    # hscot slurm writes an sbatch job array; the script, run by hand as Slurm would run each task, fills the folder.
    write_small_sweep "$work/sweep.toml" 'methods = ["hscot"]'
    out=$(cd "$work" && "$hscot" slurm sweep.toml --out res --seeds 1 --array 3 --cpus 2 --time 0:30:00 \
      --partition debug) || fail "slurm"
    script="$work/res/slurm/sweep.sbatch"
    [ -s "$script" ] || fail "slurm wrote no script: $out"
    grep -qF "submit with: sbatch $script" <<<"$out" || fail "slurm does not print the sbatch command: $out"
    for line in '#SBATCH --array=0-2' '#SBATCH --cpus-per-task=2' '#SBATCH --time=0:30:00' '#SBATCH --partition=debug' \
      "#SBATCH --output=$work/res/slurm/shard-%a-%A.out" '#SBATCH --job-name=hscot-sweep'; do
      grep -qxF -- "$line" "$script" || fail "script lacks '$line': $(cat "$script")"
    done
    grep -qF "exec '$hscot' run '$work/sweep.toml'" "$script" ||
      fail "script does not run this binary on the absolute config"
    grep -qF -- "--out '$work/res'" "$script" || fail "script lacks the absolute results folder"
    grep -qF -- "--threads 2 --quiet --seeds '1'" "$script" || fail "script lacks --threads/--seeds"
    bash -n "$script" || fail "the script is not valid bash"
    (cd / && env -u SLURM_ARRAY_TASK_ID bash "$script" >/dev/null 2>"$work/noid.err") &&
      fail "script ran without a task id"
    grep -q 'submit this script with sbatch' "$work/noid.err" || fail "no task id: $(cat "$work/noid.err")"
    for i in 0 1 2; do
      (cd / && SLURM_ARRAY_TASK_ID=$i bash "$script" >"$work/task$i.out") ||
        fail "task $i failed: $(cat "$work/task$i.out")"
    done
    [ "$(find "$work/res" -name 'seed_1.json' | wc -l)" -eq 3 ] || fail "the array tasks did not write 3 cells"
    out=$("$hscot" report "$work/res") || fail "report of the array tasks"
    ! grep -q 'missing' <<<"$out" || fail "cells missing after every task ran: $out"
    # Defaults: one shard per cell up to 32, 1 CPU, 1:00:00, no partition.
    "$hscot" slurm "$work/sweep.toml" --out "$work/defaults" >/dev/null || fail "slurm with defaults"
    for line in '#SBATCH --array=0-5' '#SBATCH --cpus-per-task=1' '#SBATCH --time=1:00:00'; do
      grep -qxF -- "$line" "$work/defaults/slurm/sweep.sbatch" || fail "default script lacks '$line'"
    done
    ! grep -q -- '--partition' "$work/defaults/slurm/sweep.sbatch" || fail "default script names a partition"
    # --submit: sbatch missing, sbatch failing, sbatch succeeding (stand-ins on PATH).
    mkdir -p "$work/nobin" "$work/failbin" "$work/okbin"
    printf '#!/bin/sh\nPATH=%s exec %s "$@"\n' "$work/nobin" "$hscot" >"$work/hscot-nobin"
    chmod +x "$work/hscot-nobin"
    hscot="$work/hscot-nobin" expect_error "sbatch not found on PATH" \
      slurm "$work/sweep.toml" --out "$work/sub" --submit
    printf '#!/bin/sh\necho "sbatch: error: invalid partition specified: nope" >&2\nexit 1\n' >"$work/failbin/sbatch"
    printf '#!/bin/sh\n[ "$1" = --parsable ] && [ -s "$2" ] || exit 3\necho "4242;cluster"\n' >"$work/okbin/sbatch"
    chmod +x "$work/failbin/sbatch" "$work/okbin/sbatch"
    PATH="$work/failbin:$PATH" expect_error "failed (sbatch: error: invalid partition specified: nope)" \
      slurm "$work/sweep.toml" --out "$work/sub" --submit
    out=$(PATH="$work/okbin:$PATH" "$hscot" slurm "$work/sweep.toml" --out "$work/sub" --submit) || fail "submit"
    grep -q '^submitted job array 4242 (6 tasks)' <<<"$out" || fail "submit does not print the job id: $out"
    # Bad options: one line each, no script.
    expect_error "--array: 0 is out of range [1, 1000000]" slurm "$work/sweep.toml" --out "$work/bad" --array 0
    expect_error "--array: -2 is out of range [1, 1000000]" slurm "$work/sweep.toml" --out "$work/bad" --array=-2
    expect_error "--cpus: 0 is out of range [1, 4096]" slurm "$work/sweep.toml" --out "$work/bad" --cpus 0
    expect_error "--time: expected a positive limit" slurm "$work/sweep.toml" --out "$work/bad" --time 1h
    expect_error "--time: expected a positive limit" slurm "$work/sweep.toml" --out "$work/bad" --time 0
    expect_error "--partition: 'a b' is not a partition name" \
      slurm "$work/sweep.toml" --out "$work/bad" --partition 'a b'
    expect_error "which an #SBATCH line cannot hold" slurm "$work/sweep.toml" --out "$work/bad dir"
    expect_error "no cell of the sweep matches" slurm "$work/sweep.toml" --out "$work/bad" --only 'lava*'
    expect_error "no such file" slurm "$work/missing.toml" --out "$work/bad"
    expect_error "see hscot --help" slurm "$work/sweep.toml"
    [ ! -e "$work/bad" ] && [ ! -e "$work/bad dir" ] || fail "a failed slurm command left output"
    ;;
  bad-input)
    expect_error "unknown environment 'nowhere'" env show nowhere
    expect_error "no such file" env import "$work/missing.json"
    echo '{"format": "hscot-mdp",' >"$work/broken.json"
    expect_error "invalid JSON" env import "$work/broken.json"
    cat >"$work/bad-rows.json" <<'JSON'
{"format": "hscot-mdp", "version": 1, "num_states": 2, "num_actions": 1, "gamma": 0.9,
 "features": [[0.0], [1.0]], "terminals": [1],
 "transitions": [[[[0, 0.3], [1, 0.4]]], [[[1, 1.0]]]]}
JSON
    expect_error "sum to 0.7" env import "$work/bad-rows.json"
    # State labels off the grid are rejected where the file is read, by env import and env show alike (no crash).
    cat >"$work/bad-label.json" <<'JSON'
{"format": "hscot-mdp", "version": 1, "num_states": 2, "num_actions": 1, "gamma": 0.9,
 "features": [[0.0], [1.0]], "terminals": [1], "labels": [[0, 0, -1], [-4, 0, 9]],
 "transitions": [[[[1, 1.0]]], [[[1, 1.0]]]]}
JSON
    expect_error "labels[1][0]: -4 is out of range [0, 65535]" env import "$work/bad-label.json"
    expect_error "labels[1][0]: -4 is out of range [0, 65535]" env show "$work/bad-label.json"
    sed 's/\[-4, 0, 9\]/[1, 0, 9]/' "$work/bad-label.json" >"$work/bad-direction.json"
    expect_error "labels[1][2]: 9 is out of range [-1, 3]" env show "$work/bad-direction.json"
    sed 's/\[-4, 0, 9\]/[60000, 60000, -1]/; s/"terminals"/"true_reward": [1.0], "terminals"/' "$work/bad-label.json" \
      >"$work/huge-grid.json"
    # Valid, only too wide to draw: shown without its policy, which is named as not drawn.
    shown=$("$hscot" env show "$work/huge-grid.json" 2>&1) || fail "env show of a wide grid: $shown"
    grep -q "(optimal policy not drawn: the state labels span a 60001 × 60001 grid, more than 4000000 cells" \
      <<<"$shown" || fail "env show of a wide grid: $shown"
    expect_error "--index 50 is out of range" env show gridworld --index 50
    expect_error "see hscot --help" env show
    expect_error "see hscot --help" solve gridworld --epsilon -1
    expect_error "see hscot --help" frobnicate
    # A failed export leaves no file.
    : >"$work/plainfile"
    expect_error "plainfile" env export two-mdp --out "$work/plainfile/out.json"
    [ ! -e "$work/plainfile/out.json" ] || fail "a failed export left a file"
    ;;
  tabular)
    # Tabular features (environment.features = "state"): a 5×5 GridWorld cell with d = 25, the same bytes at one and
    # two threads, the key recorded; bad values and members that share no states are one-line errors.
    cat >"$work/tab.toml" <<'TOML'
[environment]
family = "gridworld"
size = 5
count = 8
features = "state"
[feedback]
modalities = ["comparison"]
trajs_per_state = 6
max_horizon = 30
total_budget = 200
[teaching]
methods = ["hscot", "uniform", "hscot-implication", "scot-largest", "scot-random"]
uniform_trials = 2
TOML
    out=$("$hscot" run "$work/tab.toml" --threads 1 --out "$work/t1") || fail "tabular run (1 thread)"
    grep -q '^hscot ' <<<"$out" || fail "tabular run table lacks the hscot row: $out"
    "$hscot" run "$work/tab.toml" --threads 2 --out "$work/t2" >/dev/null || fail "tabular run (2 threads)"
    cmp -s "$work/t1/gridworld-comparison/seed_1337.json" "$work/t2/gridworld-comparison/seed_1337.json" ||
      fail "the tabular result depends on the thread count"
    grep -q '"features":"state"' "$work/t1/gridworld-comparison/seed_1337.json" || fail "features not recorded"
    "$hscot" env show gridworld --set size=5 --features state | grep -q 'd = 25 features (x0y0, x1y0' ||
      fail "env show --features state"
    sed 's/features = "state"/features = "cells"/' "$work/tab.toml" >"$work/bad-kind.toml"
    expect_error "bad-kind.toml: environment.features: unknown feature kind 'cells' (known: family, state)" \
      run "$work/bad-kind.toml" --out "$work/none"
    mkdir -p "$work/unlabelled"
    cat >"$work/unlabelled/a.json" <<'JSON'
{"format": "hscot-mdp", "version": 1, "num_states": 2, "num_actions": 1, "gamma": 0.9, "true_reward": [1.0],
 "features": [[0.0], [1.0]], "terminals": [1], "transitions": [[[[1, 1.0]]], [[[1, 1.0]]]]}
JSON
    cat >"$work/unlabelled/b.json" <<'JSON'
{"format": "hscot-mdp", "version": 1, "num_states": 3, "num_actions": 1, "gamma": 0.9, "true_reward": [1.0],
 "features": [[0.0], [0.5], [1.0]], "terminals": [2], "transitions": [[[[2, 1.0]]], [[[2, 1.0]]], [[[2, 1.0]]]]}
JSON
    printf '[environment]\nfamily = "files"\npaths = ["unlabelled"]\nfeatures = "state"\n' >"$work/apart.toml"
    expect_error 'apart.toml: environment.features: "state" matches unlabelled members'"'"' states by index, but member 1 has 3 states' \
      run "$work/apart.toml" --out "$work/none"
    [ ! -e "$work/none" ] || fail "a failed run left output"
    ;;
  own-families)
    # Cells on the user's own environments; checks of the result files use Debian's python3.
    small_feedback='[feedback]
modalities = ["demonstration", "comparison"]
trajs_per_state = 2
max_horizon = 25
total_budget = 80
[teaching]
uniform_trials = 2'
    # (a) A parameterised GridWorld: 10x10, 8 colours, 100 layouts (comparisons and HSCOT only, to stay fast).
    a_body='[feedback]
modalities = ["comparison"]
trajs_per_state = 2
max_horizon = 25
total_budget = 80
[teaching]
methods = ["hscot"]'
    printf '[environment]\nfamily = "gridworld"\nsize = 10\ncolors = 8\nlayouts = 100\n%s\n' "$a_body" >"$work/a.toml"
    "$hscot" run "$work/a.toml" --out "$work/ra" --quiet >/dev/null || fail "run (a)"
    /usr/bin/python3 - "$work/ra/gridworld-comparison/seed_1337.json" <<'PY' || fail "result (a)"
import json, sys
r = json.load(open(sys.argv[1]))
e = r["config"]["environment"]
assert e["kind"] == "gridworld" and e["parameters"]["size"] == 10 and e["parameters"]["colors"] == 8, e
assert e["parameters"]["layouts"] == 100 and len(r["layouts"]) == 100 and len(r["true_reward"]) == 8
assert len(r["layouts"][0].splitlines()) == 10 and len(r["methods"]["hscot"]["result"]["learner"]["weights"]) == 8
assert r["methods"]["hscot"]["summary"]["mean_exact_coverage"] == 1.0
PY
    # The parameters are in the config hash: another size is another cell result.
    printf '[environment]\nfamily = "gridworld"\nsize = 9\ncolors = 8\nlayouts = 100\n%s\n' "$a_body" >"$work/a9.toml"
    out=$("$hscot" run "$work/a9.toml" --out "$work/ra") || fail "run (a, size 9)"
    grep -q '"size":9' "$work/ra/gridworld-comparison/seed_1337.json" || fail "a changed parameter was skipped as done: $out"

    # (b) 12 exported, then edited, MDP JSON files in a folder.
    "$hscot" env export gridworld --set layouts=12 --seed 5 --all --out "$work/envs/mine" >/dev/null || fail "export --all"
    [ "$(ls "$work/envs/mine" | wc -l)" -eq 12 ] || fail "export --all wrote $(ls "$work/envs/mine" | wc -l) files"
    /usr/bin/python3 - "$work/envs/mine" <<'PY' || fail "edit"
import json, pathlib, sys
for path in sorted(pathlib.Path(sys.argv[1]).glob("*.json")):
    doc = json.loads(path.read_text())
    doc["name"] = "edited-" + path.stem
    doc["features"][0] = [0.5, 0.5, 0.0, 0.0]   # a mixed cell in the corner of every layout
    path.write_text(json.dumps(doc))
PY
    printf '[environment]\nfamily = "files"\nname = "mine"\npaths = ["envs/mine"]\nheldout_fraction = 0.25\n%s\n' \
      "$small_feedback" >"$work/b.toml"
    "$hscot" run "$work/b.toml" --out "$work/rb" --quiet >/dev/null || fail "run (b)"
    /usr/bin/python3 - "$work/rb/mine-demonstration+comparison/seed_1337.json" <<'PY' || fail "result (b)"
import json, sys
r = json.load(open(sys.argv[1]))
e = r["config"]["environment"]
assert r["config"]["family"] == "mine" and e["kind"] == "files", e
assert [f["source"] for f in e["files"]] == [f"envs/mine/gridworld-{i:02}.json" for i in range(12)], e["files"]
assert all(len(f["digest"]) == 16 for f in e["files"]) and len(r["layouts"]) == 12
assert len(r["training_environments"]) == 9 and len(r["heldout_environments"]) == 3
assert r["methods"]["hscot"]["summary"]["mean_exact_coverage"] == 1.0
PY
    printf '[environment]\nfamily = "files"\npaths = ["envs/mine"]\n[feedback]\ntrajs_per_state = 2\nmax_horizon = 25\n' \
      >"$work/b-feedback.toml"
    "$hscot" feedback "$work/b-feedback.toml" --out "$work/fb.json" >/dev/null || fail "feedback on files"
    grep -q '"kind":"files"' "$work/fb.json" || fail "feedback record"
    "$hscot" report "$work/rb" >/dev/null || fail "report on files"
    # The result holds its members: it is exported and analysed from any working directory, and after the files
    # moved, with the same questions (queries.json records no path of the working directory).
    result_b="$work/rb/mine-demonstration+comparison/seed_1337.json"
    (cd / && "$hscot" queries export "$result_b" --out "$work/qb-root" >/dev/null) || fail "export (b) from /"
    (cd / && "$hscot" analyze blind-spots "$result_b" --out "$work/bs-root" >/dev/null) || fail "blind spots (b) from /"
    mv "$work/envs" "$work/envs-moved"
    (cd "$work" && "$hscot" queries export "$result_b" --out "$work/qb-moved" >/dev/null) ||
      fail "export (b) after its files moved"
    mv "$work/envs-moved" "$work/envs"
    cmp "$work/qb-root/queries.json" "$work/qb-moved/queries.json" || fail "export (b): other questions after a move"
    /usr/bin/python3 - "$result_b" "$work/edited.json" <<'PY' || fail "edit a member"
import json, sys
r = json.load(open(sys.argv[1]))
assert len(r["config"]["environment"]["members"]) == 12 and len(r["config"]["environment"]["members_digest"]) == 16
r["config"]["environment"]["members"][3]["features"][0] = [0.25, 0.25, 0.25, 0.25]
json.dump(r, open(sys.argv[2], "w"))
PY
    expect_error "edited.json: config.environment.members: its digest is not members_digest" \
      queries export "$work/edited.json" --out "$work/qb-edited"
    ls "$work/rb/figures/" | grep -q '^maps_mine-demonstration+comparison_seed1337.png$' || fail "no teaching map: $(ls "$work/rb/figures")"
    # A family file of the same folder gives the same members.
    "$hscot" env pack "$work/envs/mine" --out "$work/mine.json" >/dev/null || fail "pack"
    "$hscot" env import "$work/mine.json" | grep -q '^valid$' || fail "import pack"

    # (c) Minigrid pprint_grid texts in a folder.
    mkdir -p "$work/rooms"
    for seed in 1 2 3 4 5 6; do
      "$hscot" env export lavagap-s6 --seed "$seed" --index 0 --out "$work/room.json" >/dev/null || fail "export room"
      /usr/bin/python3 - "$work/room.json" "$work/rooms/room-$seed.txt" <<'PY' || fail "to pprint_grid"
import json, sys
rows = json.load(open(sys.argv[1]))["layout"]
cells = {"#": "WG", "L": "VR", "G": "GG", ".": "  ", ">": ">>"}
open(sys.argv[2], "w").write("\n".join("".join(cells[c] for c in row) for row in rows))
PY
    done
    "$hscot" env import "$work/rooms/room-1.txt" | grep -q 'S = 64 states' || fail "import a pprint_grid text"
    "$hscot" solve "$work/rooms/room-2.txt" --format minigrid --rules minigrid-lava | grep -q 'converged' || fail "solve a layout text"
    printf '[environment]\nfamily = "files"\nname = "rooms"\npaths = ["rooms/*.txt"]\nheldout_fraction = 0.34\n%s\n' \
      "$small_feedback" >"$work/c.toml"
    "$hscot" run "$work/c.toml" --out "$work/rc" --quiet >/dev/null || fail "run (c)"
    /usr/bin/python3 - "$work/rc/rooms-demonstration+comparison/seed_1337.json" <<'PY' || fail "result (c)"
import json, sys
r = json.load(open(sys.argv[1]))
e = r["config"]["environment"]
assert [f["source"] for f in e["files"]] == [f"rooms/room-{s}.txt" for s in range(1, 7)], e
assert r["layouts"][0].startswith("######") and len(r["true_reward"]) == 4
PY
    # Layout texts under minigrid-lava rules ((x, y, direction) states) are made again from the result's members.
    mv "$work/rooms" "$work/rooms-moved"
    (cd / && "$hscot" queries export "$work/rc/rooms-demonstration+comparison/seed_1337.json" --out "$work/qc" \
      >/dev/null) || fail "export (c) without its files"
    mv "$work/rooms-moved" "$work/rooms"
    ;;
  own-families-errors)
    "$hscot" env export gridworld --set layouts=3 --all --out "$work/grid" >/dev/null || fail "export"
    "$hscot" env export gridworld --set colors=3 --index 0 --out "$work/mixed/a.json" >/dev/null || fail "export"
    "$hscot" env export lavaworld --index 0 --out "$work/mixed/b.json" >/dev/null || fail "export"
    run_expect_error() {  # TEXT TOML-BODY: the cell fails with one line naming TEXT and writes no result
      printf '%s\n[feedback]\ntrajs_per_state = 2\nmax_horizon = 10\n' "$2" >"$work/bad.toml"
      expect_error "$1" run "$work/bad.toml" --out "$work/bad-out" --quiet
      [ ! -e "$work/bad-out" ] || fail "a failed run left $(find "$work/bad-out")"
    }
    run_expect_error 'bad.toml: environment.paths: mixed/b.json: d = 4 features, expected 3 like mixed/a.json' \
      '[environment]
family = "files"
paths = ["mixed"]'
    mkdir -p "$work/gammas"
    /usr/bin/python3 -c "
import json; d = json.load(open('$work/grid/gridworld-01.json')); d['gamma'] = 0.9
json.dump(d, open('$work/gammas/x.json', 'w'))" || fail "edit gamma"
    cp "$work/grid/gridworld-00.json" "$work/gammas/a.json"
    run_expect_error 'environment.paths: gammas/x.json: gamma = 0.9, expected 0.99 like gammas/a.json' \
      '[environment]
family = "files"
paths = ["gammas"]'
    mkdir -p "$work/empty"
    run_expect_error 'environment.paths[0] "empty": the folder holds no .json, .txt or .layout file' \
      '[environment]
family = "files"
paths = ["empty"]'
    run_expect_error 'environment.paths[0] "grid/*.txt": matches no file' \
      '[environment]
family = "files"
paths = ["grid/*.txt"]'
    mkdir -p "$work/nogoal"
    printf '#####\n#>..#\n#...#\n#####\n' >"$work/nogoal/room.txt"
    run_expect_error 'environment.paths: nogoal/room.txt: the layout has no goal cell' \
      '[environment]
family = "files"
paths = ["nogoal"]'
    run_expect_error 'environment.true_reward: 3 entries, expected d = 4' \
      '[environment]
family = "files"
paths = ["grid"]
true_reward = [1, 2, 3]'
    run_expect_error 'environment.true_reward: 3 entries, expected d = 4' \
      '[environment]
family = "lavaworld"
true_reward = [1, 2, 3]'
    mkdir -p "$work/nan"
    sed 's/"gamma": 0.99/"gamma": NaN/' "$work/grid/gridworld-00.json" >"$work/nan/a.json"
    run_expect_error 'environment.paths: nan/a.json: invalid JSON' \
      '[environment]
family = "files"
paths = ["nan"]'
    run_expect_error "bad.toml: environment.size: 0 is out of range [2, 100]" \
      '[environment]
size = 0'
    run_expect_error "bad.toml: unknown key 'environment.walls' (known: colors, count, family," \
      '[environment]
family = "gridworld"
walls = false'
    run_expect_error "bad.toml: environment.colors: expected an integer, got a string" \
      '[environment]
colors = "eight"'
    expect_error "--set sizes: unknown parameter (known: size, colors" env show gridworld --set sizes=4
    expect_error "room.txt: the layout has no goal cell" env import "$work/nogoal/room.txt"
    ;;
  golden)
    # The reduced paper sweeps (tests/data/golden/) give the result files kept beside them, byte for byte (timings
    # aside): a refactoring that moves any number fails here. After an intended change, run regenerate.sh there.
    golden=$(cd "$(dirname "$0")/../data/golden" && pwd)
    for sweep in paper:sweep.toml ref:reference-sweep.toml; do
      name=${sweep%%:*}
      "$hscot" run "$golden/${sweep#*:}" --out "$work/$name" --threads 2 --quiet >"$work/$name.log" 2>&1 ||
        fail "the $name sweep failed: $(tail -3 "$work/$name.log")"
      cmp -s "$golden/expected/$name/summary.csv" "$work/$name/summary.csv" ||
        fail "$name summary.csv differs: $(diff "$golden/expected/$name/summary.csv" "$work/$name/summary.csv" | head -5)"
      count=0
      for expected in "$golden/expected/$name"/*/seed_*.json; do
        cell=$(basename "$(dirname "$expected")")
        got="$work/$name/$cell/$(basename "$expected")"
        [ -f "$got" ] || fail "$name: $cell/$(basename "$expected") was not written"
        cmp -s "$expected" "$got" || fail "$name: $cell/$(basename "$expected") differs from tests/data/golden/expected"
        count=$((count + 1))
      done
      [ "$count" -eq 10 ] || fail "$name: $count expected result files, want 10"
      written=$(find "$work/$name" -name 'seed_*.json' ! -name '*.timings.json' | wc -l)
      [ "$written" -eq "$count" ] || fail "$name: the sweep wrote $written result files, expected $count"
    done
    ;;
  analyze)
    out=$("$hscot" analyze two-mdp --out "$work/an" --no-plots) || fail "analyze two-mdp"
    grep -q 'area: grid 400x400 0.0424 (authors 0.0424)' <<<"$out" || fail "two-mdp MDP 1 area: $out"
    grep -q 'area: grid 400x400 0.2463 (authors 0.2463)' <<<"$out" || fail "two-mdp MDP 2 area: $out"
    grep -q 'is a strict subset of' <<<"$out" || fail "gBEC_1 should be a strict subset of gBEC_2"
    [ -s "$work/an/two-mdp.json" ] && [ -s "$work/an/two-mdp.csv" ] || fail "analyze wrote no JSON/CSV"
    grep -q '"gbec1_inside_gbec2": true' "$work/an/two-mdp.json" || fail "inclusion not recorded"
    expect_error "unknown analysis 'nope'" analyze nope --out "$work/bad"
    [ ! -e "$work/bad" ] || fail "a failed analyze left output behind"
    expect_error "--repetitions: 0 is out of range [1, 65535]" analyze budget-sweep --repetitions 0 --out "$work/bad"
    ;;
  queries-people)
    # The people profile: every question of its exported teaching set and of its question pool shows paths of at
    # most feedback.segment_length steps, and asks for paths of at most that many.
    config="$(dirname "$0")/../../configs/queries/people.toml"
    L=$(sed -n 's/^segment_length = \([0-9]*\).*/\1/p' "$config")
    [ "$L" = 15 ] || fail "configs/queries/people.toml: segment_length is '$L', expected 15"
    # HSCOT may teach with one modality alone: the profile itself, then the profile with each modality alone.
    "$hscot" queries export "$config" --method hscot --out "$work/p" --no-pictures --threads 2 >/dev/null ||
      fail "export the people profile"
    exports=("$work/p/queries.json")
    for m in demonstration comparison estop correction; do
      # (Attention checks are comparisons: the other modalities alone have none to mix in.)
      sed -e "s/^modalities = .*/modalities = [\"$m\"]/" -e "s/^attention_checks = .*/attention_checks = 0/" \
        "$config" >"$work/people-$m.toml"
      "$hscot" queries export "$work/people-$m.toml" --method hscot --out "$work/p-$m" --no-pictures --threads 2 \
        >/dev/null || fail "export the people profile with $m"
      exports+=("$work/p-$m/queries.json")
    done
    /usr/bin/python3 - "$L" "${exports[@]}" <<'PY' || fail "a question of the people profile is longer than L"
import json, sys
L = int(sys.argv[1])
queries = [x for f in sys.argv[2:] for x in json.load(open(f))["queries"]]
assert {x["modality"] for x in queries} == {"demonstration", "comparison", "estop", "correction"}, queries
assert any(len(t["actions"]) == L for x in queries for t in x["trajectories"]), "no segment of L steps"
for x in queries:
    for t in x["trajectories"]:
        assert len(t["actions"]) <= L and len(t["states"]) == len(t["actions"]) + 1, (x["id"], t)
    assert x["answer"].get("max_length", 0) <= L, (x["id"], x["answer"])
    if x["modality"] == "estop":
        assert x["answer"]["last"] < L, (x["id"], x["answer"])
PY
    # A bad L is a one-line error naming the file and the key, for `hscot run` as for the export.
    for bad in 0 -3 2.5 '"15"' 151 99999999999; do
      sed "s/^segment_length = .*/segment_length = $bad/" "$config" >"$work/bad.toml"
      expect_error "bad.toml: feedback.segment_length: " run "$work/bad.toml" --out "$work/bad"
      expect_error "bad.toml: feedback.segment_length: " queries export "$work/bad.toml" --out "$work/bad"
    done
    ;;
  queries)
    # A teaching set as questions: its designed answers give back the cell's ŵ; simulated respondents answer in the
    # same format; every bad answers file is a one-line error with nothing written; a question pool asks again.
    config="$(dirname "$0")/../data/queries/gridworld.toml"
    "$hscot" run "$config" --out "$work/r" --threads 2 --quiet >/dev/null || fail "run"
    result="$work/r/gridworld-queries/seed_3.json"
    "$hscot" queries export "$result" --method hscot --out "$work/q" --no-pictures >/dev/null || fail "export"
    for f in queries.json design.json index.html; do [ -s "$work/q/$f" ] || fail "export wrote no $f"; done
    py=/usr/bin/python3
    $py - "$work" <<'PY' || fail "designed answers file"
import json, sys
w = sys.argv[1]
d = json.load(open(w + "/q/design.json"))
q = json.load(open(w + "/q/queries.json"))
assert {x["modality"] for x in q["queries"]} == {"demonstration", "comparison", "estop", "correction"}, q["queries"]
json.dump({"format": "hscot-answers", "version": 1, "export_id": d["export_id"], "answers": d["answers"]},
          open(w + "/designed.json", "w"))
PY
    "$hscot" answers import "$work/q" "$work/designed.json" --out "$work/learned.json" --threads 1 >/dev/null ||
      fail "import the designed answers"
    $py - "$work/learned.json" "$result" <<'PY' || fail "the designed answers do not teach the cell's reward"
import json, sys
learned, result = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
hscot = result["methods"]["hscot"]["result"]
assert learned["learner"]["weights"] == hscot["learner"]["weights"], (learned["learner"], hscot["learner"])
assert learned["truth"]["heldout"]["mean_regret"] == hscot["heldout"]["mean_regret"] == 0.0
assert learned["truth"]["agreement"] == 1.0 and not learned["contradictory"]
assert all(a["provenance"] == "answered" and a["consistent_with_truth"] for a in learned["answers"])
assert learned["rows"] == hscot["num_rows"], (learned["rows"], hscot["num_rows"])
PY
    for f in sim sim2; do
      "$hscot" answers simulate "$work/q" --teacher mistake:0.5 --seed 3 --out "$work/$f.json" >/dev/null || fail "simulate"
    done
    cmp -s "$work/sim.json" "$work/sim2.json" || fail "a seed does not give the same answers"
    "$hscot" answers import "$work/q" "$work/sim.json" --out "$work/l2.json" --threads 1 --no-volume >/dev/null ||
      fail "import simulated answers"
    expect_error "not a respondent model" answers simulate "$work/q" --teacher skip:0.1 --out "$work/bad.json"
    # Bad answers files: each names the problem; no LEARNED file appears.
    $py - "$work" <<'PY' || fail "writing the bad answers files"
import copy, json, sys
w = sys.argv[1]
good = json.load(open(w + "/designed.json"))
q = {x["id"]: x for x in json.load(open(w + "/q/queries.json"))["queries"]}
def write(name, doc):
    json.dump(doc, open(w + "/" + name, "w"))
def edited(change):
    doc = copy.deepcopy(good)
    change(doc)
    return doc
open(w + "/truncated.json", "w").write(json.dumps(good)[:200])
write("version.json", edited(lambda d: d.update(version=2)))
write("other.json", edited(lambda d: d.update(export_id="0123456789abcdef")))
write("duplicate.json", edited(lambda d: d["answers"].append(d["answers"][0])))
write("unknown.json", edited(lambda d: d["answers"].append({"id": "q99", "choice": "A"})))
demo = next(i for i, a in enumerate(good["answers"]) if q[a["id"]]["modality"] == "demonstration")
write("action.json", edited(lambda d: d["answers"][demo].update(action=7)))
stop = next(i for i, a in enumerate(good["answers"]) if q[a["id"]]["modality"] == "estop")
write("stop.json", edited(lambda d: d["answers"][stop].update(stop=999)))
corr = next(i for i, a in enumerate(good["answers"]) if q[a["id"]]["modality"] == "correction")
def teleport(d):
    path = d["answers"][corr]["path"]
    path["states"][1] = path["states"][0] + 3 if path["states"][0] + 3 < 30 else path["states"][0] - 3
write("teleport.json", edited(teleport))
write("kind.json", edited(lambda d: d["answers"][demo].update(choice="A")))
PY
    expect_error "truncated.json" answers import "$work/q" "$work/truncated.json" --out "$work/bad/l.json"
    expect_error "unsupported hscot-answers version 2" answers import "$work/q" "$work/version.json" \
      --out "$work/bad.json"
    expect_error "are for export 0123456789abcdef" answers import "$work/q" "$work/other.json" --out "$work/bad.json"
    expect_error "is answered twice" answers import "$work/q" "$work/duplicate.json" --out "$work/bad.json"
    expect_error "unknown query id \"q99\"" answers import "$work/q" "$work/unknown.json" --out "$work/bad.json"
    expect_error "out of range" answers import "$work/q" "$work/action.json" --out "$work/bad.json"
    expect_error "stop step 999 is out of range" answers import "$work/q" "$work/stop.json" --out "$work/bad.json"
    expect_error "breaks the dynamics" answers import "$work/q" "$work/teleport.json" --out "$work/bad.json"
    expect_error "exactly one of" answers import "$work/q" "$work/kind.json" --out "$work/bad.json"
    [ ! -e "$work/bad.json" ] && [ ! -e "$work/bad" ] || fail "a rejected answers file left output"
    cp "$work/q/queries.json" "$work/queries.orig"
    sed -i 's/"Which is better?"/"Which is worse?"/' "$work/q/queries.json"
    expect_error "does not match the contents" answers import "$work/q" "$work/designed.json" --out "$work/bad.json"
    cp "$work/queries.orig" "$work/q/queries.json"
    expect_error "has no method \"nope\"" queries export "$result" --method nope --out "$work/bad"
    expect_error "is not empty and holds no earlier export" queries export "$result" --out "$work/r"
    [ ! -e "$work/bad" ] || fail "a failed export left output"
    # A question pool: every strategy picks unanswered questions; answers accumulate across rounds.
    "$hscot" queries export "$result" --method candidates --out "$work/pool" >/dev/null || fail "export candidates"
    [ -s "$work/pool/candidates.json" ] || fail "no candidates.json"
    for strategy in random volume-removal max-min hscot-estimate; do
      "$hscot" queries next "$work/pool" --strategy "$strategy" --batch 3 --no-pictures >"$work/next" ||
        fail "next by $strategy"
      [ "$(tail -1 "$work/next" | grep -oE ' q[0-9]+' | wc -l)" -eq 3 ] ||
        fail "$strategy did not pick 3: $(cat "$work/next")"
      "$hscot" answers simulate "$work/pool" --seed 2 --out "$work/round.json" >/dev/null || fail "simulate a round"
      "$hscot" answers import "$work/pool" "$work/round.json" --out "$work/pl.json" --threads 1 --no-volume \
        >/dev/null ||
        fail "import a round ($strategy)"
      expect_error "answered in an earlier round" answers import "$work/pool" "$work/round.json" --out "$work/bad.json"
    done
    $py - "$work/pool/answered.json" "$work/pl.json" <<'PY' || fail "the pool's answers"
import json, sys
answered, learned = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
ids = [a["id"] for a in answered["answers"]]
assert len(ids) == 12 == len(set(ids)) == learned["answered"], (ids, learned["answered"])
assert learned["truth"]["known"] and learned["learner"]["status"] != "empty-input"
PY
    expect_error "unknown query strategy \"best\"" queries next "$work/pool" --strategy best
    expect_error "not a question pool" queries next "$work/q"
    # The benchmark: one slot per loop, so the thread count changes no byte.
    for t in 1 2; do
      "$hscot" queries benchmark "$config" --out "$work/bench$t" --strategies random,max-min --respondents rational \
        --questions 3 --threads $t >/dev/null || fail "queries benchmark --threads $t"
    done
    cmp -s "$work/bench1/active-queries.csv" "$work/bench2/active-queries.csv" ||
      fail "the benchmark depends on threads"
    grep -q '^| max-min |' "$work/bench1/active-queries.md" || fail "no benchmark table"
    expect_error "not a respondent model" queries benchmark "$config" --out "$work/bad" --respondents skip:0.1
    ;;
  respondents)
    # Several respondents: three simulated ones imported together under each pooling (each respondent's agreement,
    # Krippendorff's α, the pooled ŵ's regret); duplicates refused; a question pool takes answers to earlier batches.
    config="$(dirname "$0")/../data/queries/gridworld.toml"
    "$hscot" run "$config" --out "$work/r" --threads 2 --quiet >/dev/null || fail "run"
    result="$work/r/gridworld-queries/seed_3.json"
    "$hscot" queries export "$result" --method hscot --out "$work/q" --no-pictures >/dev/null || fail "export"
    seed=11
    for teacher in rational boltzmann:2 mistake:0.2; do
      "$hscot" answers simulate "$work/q" --teacher "$teacher" --seed $seed --out "$work/$teacher.json" >/dev/null ||
        fail "simulate $teacher"
      seed=$((seed + 1))
    done
    for pool in all majority noise-weighted; do
      out=$("$hscot" answers import "$work/q" "$work/rational.json" "$work/boltzmann:2.json" "$work/mistake:0.2.json" \
        --pool $pool --out "$work/l-$pool.json" --threads 1 --no-volume) || fail "import three respondents ($pool)"
      echo "$out" >"$work/out-$pool.txt"
      [ "$(grep -c '^respondent "simulated .* seed 1[123]": [0-9]* answers, agreement with the design [0-9.]* ([0-9]* of [0-9]*), held-out regret alone ' <<<"$out")" -eq 3 ] ||
        fail "$pool: not three respondent lines: $out"
      grep -qE "^agreement between respondents: Krippendorff's alpha (= -?[0-9.e-]+ over [0-9]+ questions \([0-9]+ answers\)|undefined \(.*\))$" \
        <<<"$out" || fail "$pool: no alpha line: $out"
      grep -qx "pooled ($pool):" <<<"$out" && grep -qE '^held-out regret [0-9.e-]+$' <<<"$out" ||
        fail "$pool: no pooled regret: $out"
      /usr/bin/python3 - "$work/l-$pool.json" "$pool" <<'PY' || fail "$pool: LEARNED.json"
import json, sys
learned, pool = json.load(open(sys.argv[1])), sys.argv[2]
assert learned["format"] == "hscot-learned" and learned["pool"] == pool, learned.get("pool")
rs = learned["respondents"]
assert [r["name"] for r in rs] == ["simulated rational seed 11", "simulated boltzmann:2 seed 12",
                                   "simulated mistake:0.2 seed 13"], [r["name"] for r in rs]
assert rs[0]["agreement"] >= 0.75, rs[0]  # a rational respondent breaks ties at random
for r in rs:
    assert r["answers"] == r["answers_with_design"] > 0 and 0 <= r["agreement"] <= 1, r
    assert r["heldout"]["mean_regret"] >= 0 and "noise" in r, r
a = learned["agreement"]
assert a["measure"] == "krippendorff-alpha-nominal" and a["questions"] == rs[0]["answers"], a
assert a["pairable_answers"] == 3 * a["questions"], a
assert a["alpha"] is None or a["alpha"] <= 1, a
assert learned["truth"]["heldout"]["mean_regret"] >= 0
answered = 3 * rs[0]["answers"] if pool != "majority" else rs[0]["answers"]
assert learned["answered"] == answered, (learned["answered"], answered)
if pool == "majority":
    assert "ties" in learned["majority"]
if pool == "noise-weighted":
    assert learned["learner_name"] == "bayesian" and all(r["beta_scale"] > 0 for r in rs), learned["learner_name"]
if pool != "majority":
    assert {x["respondent"] for x in learned["answers"]} == {r["name"] for r in rs}
PY
    done
    # One file is still one respondent, and the output of one respondent is unchanged.
    out=$("$hscot" answers import "$work/q" "$work/rational.json" --out "$work/l1.json" --threads 1 --no-volume) ||
      fail "import one respondent"
    ! grep -q '^respondent ' <<<"$out" || fail "one respondent printed respondent lines: $out"
    grep -q '"respondents": \[' "$work/l1.json" || fail "one respondent: no respondents array"
    expect_error "is given twice" answers import "$work/q" "$work/rational.json" "$work/rational.json" \
      --out "$work/bad.json"
    cp "$work/rational.json" "$work/again.json"
    expect_error "appears twice" answers import "$work/q" "$work/rational.json" "$work/again.json" --out "$work/bad.json"
    expect_error "unknown pooling \"best\"" answers import "$work/q" "$work/rational.json" --pool best \
      --out "$work/bad.json"
    [ ! -e "$work/bad.json" ] || fail "a refused import wrote output"
    # A question pool: answers to an earlier batch are accepted after the next one was asked; the same respondent
    # answering again is an error; a second respondent may answer the same questions.
    "$hscot" queries export "$result" --method candidates --out "$work/pool" --no-pictures >/dev/null ||
      fail "export candidates"
    "$hscot" queries next "$work/pool" --strategy random --batch 3 --no-pictures >/dev/null || fail "next 1"
    "$hscot" answers simulate "$work/pool" --seed 2 --out "$work/b1.json" >/dev/null || fail "simulate batch 1"
    "$hscot" queries next "$work/pool" --strategy random --batch 3 --seed 5 --no-pictures >/dev/null || fail "next 2"
    "$hscot" answers simulate "$work/pool" --seed 2 --out "$work/b2.json" >/dev/null || fail "simulate batch 2"
    "$hscot" answers import "$work/pool" "$work/b2.json" --out "$work/p2.json" --threads 1 --no-volume >/dev/null ||
      fail "import batch 2"
    "$hscot" answers import "$work/pool" "$work/b1.json" --out "$work/p1.json" --threads 1 --no-volume >/dev/null ||
      fail "import the earlier batch 1"
    expect_error "answered in an earlier round" answers import "$work/pool" "$work/b1.json" --out "$work/bad.json"
    sed 's/"respondent": "[^"]*"/"respondent": "second"/' "$work/b1.json" >"$work/second.json"
    "$hscot" answers import "$work/pool" "$work/second.json" --out "$work/p3.json" --threads 1 --no-volume \
      >"$work/p3.txt" || fail "a second respondent"
    /usr/bin/python3 - "$work/pool/answered.json" "$work/p1.json" "$work/p3.json" <<'PY' || fail "the pool's respondents"
import json, sys
answered, p1, p3 = (json.load(open(f)) for f in sys.argv[1:])
assert p1["answered"] == 6 and len(p1["respondents"]) == 1, p1["answered"]
assert answered["format"] == "hscot-pool-answers", answered["format"]
sheets = answered["respondents"]
assert [s.get("respondent") for s in sheets] == ["simulated rational seed 2", "second"], sheets
assert len(sheets[0]["answers"]) == 6 and len(sheets[1]["answers"]) == 3
assert p3["answered"] == 9 and len(p3["respondents"]) == 2 and p3["agreement"]["questions"] == 3, p3["agreement"]
PY
    "$hscot" queries next "$work/pool" --strategy random --batch 3 --no-pictures >/dev/null ||
      fail "next after two respondents"
    ;;
  noise)
    # A simulated respondent's noise is estimated on import (printed and in LEARNED.json); no usable answer is one
    # line saying so, not an error.
    cat >"$work/c.toml" <<'TOML'
[cell]
name = "noise"
[environment]
family = "gridworld"
count = 8
heldout_fraction = 0.25
seed = 3
[feedback]
modalities = ["comparison"]
trajs_per_state = 6
max_horizon = 30
total_budget = 120
[teaching]
methods = ["hscot"]
TOML
    "$hscot" run "$work/c.toml" --out "$work/r" --threads 2 --quiet >/dev/null || fail "run"
    for p in pool empty; do
      "$hscot" queries export "$work/r/noise/seed_3.json" --method candidates --out "$work/$p" --no-pictures \
        >/dev/null || fail "export candidates"
    done
    "$hscot" queries next "$work/pool" --strategy random --batch 50 --seed 4 --no-pictures >/dev/null || fail "next"
    "$hscot" answers simulate "$work/pool" --teacher boltzmann:0.5 --seed 4 --out "$work/a.json" >/dev/null ||
      fail "simulate"
    out=$("$hscot" answers import "$work/pool" "$work/a.json" --out "$work/l.json" --threads 1 --no-volume) ||
      fail "import simulated answers"
    grep -qE '^noise: boltzmann β = [0-9.]+ \[[0-9.]+, [0-9.]+\], mistake p = .* from [0-9]+ comparisons against the true reward$' \
      <<<"$out" || fail "no noise line: $out"
    /usr/bin/python3 - "$work/l.json" <<'PY' || fail "the noise in LEARNED.json"
import json, sys
noise = json.load(open(sys.argv[1]))["noise"]
assert noise["against"] == "true_reward" and noise["answers"] == 50 and 40 <= noise["answers_used"] <= 50, noise
b, m = noise["boltzmann"], noise["mistake"]
assert b["model"] == "boltzmann" and b["interval_low"] <= b["estimate"] <= b["interval_high"], b
assert m["model"] == "mistake" and m["interval_low"] <= m["estimate"] <= m["interval_high"], m
assert b["answers_used"] == m["answers_used"] == noise["answers_used"] and b["disagreeing"] == m["disagreeing"]
PY
    # No answer at all: the import learns nothing and says why there is no estimate, in one line.
    "$hscot" queries next "$work/empty" --strategy random --batch 5 --no-pictures >/dev/null || fail "next (empty)"
    /usr/bin/python3 - "$work/a.json" "$work/empty/queries.json" "$work/zero.json" <<'PY' || fail "zero answers file"
import json, sys
d = json.load(open(sys.argv[1]))
d["export_id"], d["answers"] = json.load(open(sys.argv[2]))["export_id"], []
json.dump(d, open(sys.argv[3], "w"))
PY
    out=$("$hscot" answers import "$work/empty" "$work/zero.json" --out "$work/l0.json" --threads 1 --no-volume) ||
      fail "import zero answers"
    [ "$(grep -c '^noise:' <<<"$out")" -eq 1 ] && grep -qx 'noise: not estimated (no comparison answered A or B)' \
      <<<"$out" || fail "zero answers: $out"
    grep -q '"unavailable": "no comparison answered A or B"' "$work/l0.json" || fail "zero answers: no reason recorded"
    ;;
  blind-spots)
    # The E-stop blind spot is named, the demonstrations close it, a result file gives the same table as its config,
    # and an edited or foreign input is a one-line error with nothing written.
    write_small_sweep "$work/s.toml" 'methods = ["hscot", "uniform", "scot-best"]
uniform_trials = 2' '[["estop"], ["demonstration", "estop"]]' '[3]'
    out=$("$hscot" analyze blind-spots "$work/s.toml" --cell gridworld-estop --out "$work/bs" --threads 2) ||
      fail "analyze blind-spots on a config"
    grep -E '^teaching +all +- +hscot .*1 \(constant shift\)' <<<"$out" >/dev/null || fail "E-stops: no constant shift: $out"
    [ "$(grep -c '^candidates *estop .*1 (constant shift)' <<<"$out")" -eq "$(grep -c '^candidates *estop' <<<"$out")" ] ||
      fail "some environment's E-stop candidates see the constant shift"
    [ -s "$work/bs/blind-spots.json" ] && [ -s "$work/bs/blind-spots.csv" ] || fail "no blind-spots files"
    out=$("$hscot" analyze blind-spots "$work/s.toml" --cell gridworld-demonstration+estop --no-candidates \
      --out "$work/bs2" --threads 1) || fail "analyze blind-spots, demonstration + E-stop"
    grep -E '^teaching +all +- +hscot +[0-9]+ +4 +0 ' <<<"$out" >/dev/null || fail "demonstration + E-stop leaves a blind direction: $out"
    # A result file: rerun, checked against the file, the same rows.
    "$hscot" run "$work/s.toml" --only gridworld-estop --out "$work/r" --threads 2 --quiet >/dev/null || fail "run"
    result="$work/r/gridworld-estop/seed_3.json"
    grep -q '"blind_spots"' "$result" || fail "the result file has no blind_spots summary"
    grep -q '"oracle_heldout_regret"' "$result" || fail "scot-best recorded no per-environment regrets"
    "$hscot" analyze blind-spots "$result" --out "$work/bs3" --threads 1 >"$work/from-result" || fail "from a result file"
    cmp -s "$work/bs/blind-spots.csv" "$work/bs3/blind-spots.csv" || fail "a result file and its config differ"
    sed 's/"heldout_fraction":0.25/"heldout_fraction":0.5/' "$result" >"$work/edited.json"
    expect_error "is not the hash of its config" analyze blind-spots "$work/edited.json" --out "$work/bad"
    [ ! -e "$work/bad" ] || fail "a failed analysis left output"
    expect_error "not a result file of hscot run" analyze blind-spots "$work/bs/blind-spots.json" --out "$work/bad"
    expect_error "has no cell \"nope\"" analyze blind-spots "$work/s.toml" --cell nope --out "$work/bad"
    expect_error "name a result file" analyze blind-spots --out "$work/bad"
    expect_error "belong to analyze blind-spots" analyze volume "$work/s.toml" --out "$work/bad"
    [ ! -e "$work/bad" ] || fail "a failed analysis left output"
    "$hscot" report "$work/r" >/dev/null || fail "report"
    grep -q "HSCOT against the best single environment (oracle), seed by seed" "$work/r/report.md" ||
      fail "the report has no oracle comparison"
    # k chosen by the expected mistake rate: the result's config, read again, still sets one way of choosing k.
    write_small_sweep "$work/k.toml" 'methods = ["hscot", "hscot-kfold"]
uniform_trials = 1
expected_mistake_rate = 0.1' '[["comparison"]]' '[3]'
    "$hscot" run "$work/k.toml" --out "$work/rk" --threads 2 --quiet >/dev/null || fail "run with expected_mistake_rate"
    kresult="$work/rk/gridworld-comparison/seed_3.json"
    grep -o '"teaching":{[^}]*}' "$kresult" | grep -q '"cover_multiplicity"' && fail "the echo sets both cover_multiplicity and expected_mistake_rate"
    "$hscot" analyze blind-spots "$kresult" --out "$work/bsk" --threads 1 >/dev/null ||
      fail "a result of a config with expected_mistake_rate is not read again"
    "$hscot" queries export "$kresult" --out "$work/qk" >/dev/null || fail "queries export of that result"
    ;;
  *)
    fail "unknown case"
    ;;
esac
echo "ok [$case_name]"
