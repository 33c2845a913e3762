#!/bin/bash
# A real Slurm cluster on this machine (Debian's slurm-wlm and munge): starts munged, slurmctld
# and slurmd in a scratch folder with ports of their own, submits a small sweep as a job array
# with scripts/slurm/submit.sh, waits for the dependent merge job, and checks the merged folder
# against a single-process sweep of the same jobs, file by file (timings aside). Never skips: a
# missing package or a daemon that does not start is a failure. Runs as root (the daemons' user);
# stops only the daemons it started, by the PIDs in their pid files.
#
#   tests/slurm/slurm_sweep_test.sh AUVPLAN_BINARY SOURCE_DIR
set -euo pipefail

auvplan=$(realpath "$1")
src=$(realpath "$2")
fail() { echo "FAIL: $*" >&2; exit 1; }

for tool in munged slurmctld slurmd sbatch squeue sinfo scontrol python3; do
  command -v "$tool" > /dev/null || fail "$tool is not installed (scripts/setup.sh installs slurm-wlm and munge)"
done
[[ $(id -u) == 0 ]] || fail "the single-node cluster runs its daemons as root; run as root"

scratch=$(mktemp -d /tmp/auvplan-slurm-XXXXXX)
chmod 755 "$scratch"
stop_daemons() {
  for pidfile in "$scratch/slurmd.pid" "$scratch/slurmctld.pid" "$scratch/munge/munged.pid"; do
    [[ -s $pidfile ]] || continue
    pid=$(cat "$pidfile")
    kill "$pid" 2> /dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null || true
  done
}
cleanup() {
  status=$?
  stop_daemons
  if [[ $status != 0 ]]; then
    echo "--- logs in $scratch (kept) ---" >&2
    tail -n 20 "$scratch"/*.log "$scratch"/out/logs/* 2> /dev/null >&2 || true
  else
    rm -rf "$scratch"
  fi
}
trap cleanup EXIT

# --- munge: its own key and socket -------------------------------------------------------------
mkdir -p "$scratch/munge"
chmod 700 "$scratch/munge"
dd if=/dev/urandom of="$scratch/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$scratch/munge/munge.key"
socket="$scratch/munge/munge.socket"
munged --force --socket="$socket" --key-file="$scratch/munge/munge.key" \
  --pid-file="$scratch/munge/munged.pid" --log-file="$scratch/munge.log" \
  --seed-file="$scratch/munge/munged.seed" 2> "$scratch/munged.stderr" \
  || fail "munged did not start: $(cat "$scratch/munged.stderr")"

# --- two free TCP ports for slurmctld and slurmd -------------------------------------------------
read -r ctld_port slurmd_port < <(python3 -c '
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in socks])')
host=$(hostname -s)
cpus=$(nproc)
memory=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
cluster="auvplan$$"
conf="$scratch/slurm.conf"
mkdir -p "$scratch/state" "$scratch/spool"
cat > "$conf" << CONF
ClusterName=$cluster
SlurmctldHost=$host
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$scratch/state
SlurmdSpoolDir=$scratch/spool
SlurmctldPidFile=$scratch/slurmctld.pid
SlurmdPidFile=$scratch/slurmd.pid
SlurmctldLogFile=$scratch/slurmctld.log
SlurmdLogFile=$scratch/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
MinJobAge=300
NodeName=$host CPUs=$cpus RealMemory=$memory State=UNKNOWN
PartitionName=auvplan Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$conf"
slurmctld -f "$conf" || fail "slurmctld did not start"
slurmd -f "$conf" || fail "slurmd did not start"
for _ in $(seq 120); do
  state=$(sinfo -h -n "$host" -o %T 2> /dev/null || true)
  [[ $state == idle ]] && break
  sleep 0.5
done
[[ $state == idle ]] || fail "the node did not become idle (state '$state')"

# --- a small sweep: two tiny scenarios, two algorithms, 3 runs, 3 shards ------------------------
suite="$scratch/suite"
mkdir -p "$suite"
cp "$src/scenarios/tiny-ridge.yaml" "$suite/a-ridge.yaml"
sed -e 's/^name: tiny-ridge$/name: tiny-ridge-b/' -e 's/^  seed: 3$/  seed: 4/' \
  "$src/scenarios/tiny-ridge.yaml" > "$suite/b-ridge.yaml"
sweep_args=("$suite" --algorithms amfa,ga --runs 3 --evaluations 600)
out="$scratch/out"
AUVPLAN="$auvplan" "$src/scripts/slurm/submit.sh" --shards 3 --output "$out" --wait \
  --sbatch "--chdir=$scratch" -- "${sweep_args[@]}" > "$scratch/submit.log" 2>&1 \
  || fail "the Slurm sweep failed: $(cat "$scratch/submit.log")"
grep -q "sweep array job" "$scratch/submit.log" || fail "no array job: $(cat "$scratch/submit.log")"
grep -q "merge job .* completed" "$scratch/submit.log" || fail "merge not done: $(cat "$scratch/submit.log")"
for k in 1 2 3; do
  [[ -f "$out/shard-$k/sweep.json" ]] || fail "shard $k wrote no sweep folder"
  grep -q "\"index\": $k" "$out/shard-$k/sweep.json" || fail "shard $k's manifest is not shard $k"
done
[[ -f "$out/merged/stats.csv" ]] || fail "the merge job wrote no statistics"
[[ -f "$out/merged/index.html" ]] || fail "the merge job wrote no page"

# --- the same sweep in one process ---------------------------------------------------------------
"$auvplan" sweep "${sweep_args[@]}" -o "$scratch/single" > "$scratch/single.log" 2>&1 \
  || fail "the single-process sweep failed: $(cat "$scratch/single.log")"

# Every file of the single-process folder, byte for byte in the merged one (job files up to their
# "timing" object; timings.csv and the page's own files aside).
compared=0
while IFS= read -r -d '' file; do
  rel=${file#"$scratch/single/"}
  [[ $rel == timings.csv ]] && continue
  merged="$out/merged/$rel"
  [[ -f $merged ]] || fail "$rel is missing from the merged folder"
  if [[ $rel == jobs/* ]]; then
    cmp -s <(sed '/"timing"/,$d' "$file") <(sed '/"timing"/,$d' "$merged") \
      || fail "$rel differs: $(diff <(sed '/"timing"/,$d' "$file") <(sed '/"timing"/,$d' "$merged") | head -5)"
  else
    cmp -s "$file" "$merged" || fail "$rel differs: $(diff "$file" "$merged" | head -5)"
  fi
  compared=$((compared + 1))
done < <(find "$scratch/single" -type f -print0)
[[ $compared == 20 ]] || fail "compared $compared files, expected 20 (8 tables and 12 jobs)"
# The timings say which shard ran each job.
for k in 1 2 3; do
  grep -q ",$k/3\$" "$out/merged/timings.csv" || fail "no job of shard $k/3 in timings.csv"
done
echo "PASS: Slurm array of 3 shards + dependent merge equals the single-process sweep ($compared files)"
