#!/usr/bin/env bash
# A real Slurm run of a sweep: slurm_test.sh HSCOT_BINARY SWEEP_CONFIG.
#
# Starts a one-node Slurm cluster on localhost in a temporary folder (its own slurm.conf, ports, state, spool, pid
# and log files; munged too when none is running), submits the sweep with `hscot slurm CONFIG --out DIR --array 3
# --submit`, waits for the job array, checks that every task succeeded, that the merged results equal a local
# `hscot run` of the same sweep byte for byte, and runs `hscot report` on them. A trap stops the daemons this script
# started, and only those, and removes the temporary folder. Exits 77 (skipped) with one line saying why when it
# cannot run: not root, Slurm or munge missing, or the daemons do not start.
set -uo pipefail
hscot=$1
config=$2
skip() { echo "SKIP [cluster.slurm]: $*"; exit 77; }
fail() { echo "FAIL [cluster.slurm]: $*" >&2; exit 1; }
now() { date +%s.%N; }
seconds() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f", b - a }'; }

[ "$(id -u)" -eq 0 ] || skip "needs root (a one-node cluster with SlurmUser=root)"
for tool in slurmctld slurmd munged sbatch squeue sinfo scontrol scancel munge unmunge; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool not found (Debian packages slurm-wlm and munge)"
done
[ -x "$hscot" ] || fail "no hscot binary at $hscot"
[ -s "$config" ] || fail "no sweep config at $config"

tmp=$(mktemp -d /tmp/hscot-slurm-test.XXXXXX)
started_munged=""   # pid of the munged this script started
created_key=""      # the munge key this script created
created_rundir=""   # /run/munge, when this script created it
job=""
cleanup() {
  [ -n "$job" ] && scancel "$job" >/dev/null 2>&1
  for daemon in slurmd slurmctld; do
    local pid
    pid=$(cat "$tmp/$daemon.pid" 2>/dev/null) || continue
    kill "$pid" 2>/dev/null
    for _ in $(seq 1 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  if [ -n "$started_munged" ]; then
    kill "$started_munged" 2>/dev/null
    for _ in $(seq 1 50); do kill -0 "$started_munged" 2>/dev/null || break; sleep 0.1; done
  fi
  [ -n "$created_key" ] && rm -f "$created_key"
  [ -n "$created_rundir" ] && rmdir "$created_rundir" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

log_tail() { for f in "$@"; do [ -s "$f" ] && { echo "--- tail of $f"; tail -n 15 "$f"; }; done; }

# munged: reuse a working one, else start one as user munge.
if ! munge -n 2>/dev/null | unmunge >/dev/null 2>&1; then
  if [ ! -s /etc/munge/munge.key ]; then
    mkdir -p /etc/munge
    mungekey --create --keyfile=/etc/munge/munge.key >/dev/null 2>&1 ||
      dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 status=none
    created_key=/etc/munge/munge.key
    chown munge:munge /etc/munge/munge.key && chmod 400 /etc/munge/munge.key
  fi
  [ -d /run/munge ] || created_rundir=/run/munge
  mkdir -p /run/munge && chown munge:munge /run/munge && chmod 755 /run/munge
  runuser -u munge -- munged >"$tmp/munged.out" 2>&1 || {
    cat "$tmp/munged.out"; log_tail /var/log/munge/munged.log; skip "munged did not start"; }
  started_munged=$(cat /run/munge/munged.pid 2>/dev/null)
  munge -n 2>/dev/null | unmunge >/dev/null 2>&1 || { log_tail /var/log/munge/munged.log; skip "munge does not work"; }
fi

# Two free ports (not the defaults 6817/6818, so that another Slurm on this machine is left alone).
port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
ctld_port=""
for base in 16817 26817 36817 46817; do
  port_in_use "$base" || port_in_use $((base + 1)) || { ctld_port=$base; break; }
done
[ -n "$ctld_port" ] || skip "no free pair of ports for slurmctld and slurmd"
host=$(hostname -s)
memory=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
mkdir -p "$tmp/state" "$tmp/spool"
conf=$tmp/slurm.conf
cat >"$conf" <<CONF
ClusterName=hscot-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$((ctld_port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=hscot Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$conf

slurmctld -f "$conf" >"$tmp/slurmctld.out" 2>&1 || {
  cat "$tmp/slurmctld.out"; log_tail "$tmp/slurmctld.log"; skip "slurmctld did not start"; }
slurmd -f "$conf" >"$tmp/slurmd.out" 2>&1 || {
  cat "$tmp/slurmd.out"; log_tail "$tmp/slurmd.log"; skip "slurmd did not start"; }
state=""
for _ in $(seq 1 120); do  # up to 60 s
  state=$(sinfo -h -N -n "$host" -o '%T' 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.5
done
[ "$state" = idle ] || {
  log_tail "$tmp/slurmctld.log" "$tmp/slurmd.log"; skip "node $host not idle after 60 s (state '$state')"; }
echo "slurm: node $host idle ($(nproc) CPUs, ports $ctld_port/$((ctld_port + 1)))"

# The sweep as a job array of 3 shards.
out=$tmp/results
start=$(now)
submitted=$("$hscot" slurm "$config" --out "$out" --array 3 --cpus 1 --time 10 --submit) ||
  fail "hscot slurm --submit failed"
echo "$submitted"
job=$(sed -n 's/^submitted job array \([0-9][0-9]*\) .*/\1/p' <<<"$submitted")
[ -n "$job" ] || fail "no job id in: $submitted"
finished=""
for _ in $(seq 1 360); do  # up to 180 s
  states=$(scontrol -o show job "$job" 2>/dev/null | grep -o 'JobState=[A-Z_]*')
  active='JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|REQUEUED|RESIZING)'
  if [ -n "$states" ] && ! grep -qE "$active" <<<"$states"; then
    finished=$(now)
    break
  fi
  sleep 0.5
done
[ -n "$finished" ] || {
  scontrol -o show job "$job"; log_tail "$tmp/slurmctld.log"; fail "job array $job not done after 180 s"; }
records=$(scontrol -o show job "$job")
for task in 0 1 2; do
  line=$(grep -E "ArrayTaskId=$task( |$)" <<<"$records") || fail "no record of array task $task: $records"
  grep -q 'JobState=COMPLETED' <<<"$line" && grep -q 'ExitCode=0:0' <<<"$line" || {
    cat "$out"/slurm/shard-"$task"-*.out 2>/dev/null; fail "array task $task did not succeed: $line"; }
  grep -q 'cells computed' "$out"/slurm/shard-"$task"-*.out || fail "array task $task has no log in $out/slurm"
done
slurm_time=$(seconds "$start" "$finished")

# The same sweep locally, and the results compared byte for byte.
start=$(now)
local_out=$("$hscot" run "$config" --out "$tmp/local" --threads "$(nproc)" --quiet) || fail "local hscot run failed"
local_time=$(seconds "$start" "$(now)")
local_cells=$(grep -o '[0-9.]* s$' <<<"$(grep 'cells computed' <<<"$local_out")")
results() { (cd "$1" && find . -name 'seed_*.json' ! -name '*.timings.json' | sort); }
[ -n "$(results "$tmp/local")" ] || fail "the local run wrote no result"
[ "$(results "$tmp/local")" = "$(results "$out")" ] || fail "the job array wrote other cells than the local run"
for f in $(results "$tmp/local"); do
  cmp -s "$tmp/local/$f" "$out/$f" || fail "$f differs between the Slurm and the local run"
done
cmp -s "$tmp/local/sweep-cells.txt" "$out/sweep-cells.txt" || fail "the manifests differ"
start=$(now)
report=$("$hscot" report "$out") || fail "hscot report failed"
report_time=$(seconds "$start" "$(now)")
! grep -q 'missing' <<<"$report" || fail "report names missing cells: $report"
cmp -s "$tmp/local/summary.csv" "$out/summary.csv" || fail "summary.csv differs between the Slurm and the local run"
echo "$(results "$out" | wc -l) result files identical to the local run's"
echo "wall time: Slurm job array (3 tasks of 1 CPU) ${slurm_time} s from submission to the last task, then" \
  "hscot report ${report_time} s; local hscot run ($(nproc) threads) ${local_time} s (cells ${local_cells}, the rest" \
  "its report)"
echo "ok [cluster.slurm]"
