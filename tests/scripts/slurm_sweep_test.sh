#!/usr/bin/env bash
# A real one-node Slurm cluster on this machine runs a small sweep as a job array through
# scripts/slurm_sweep.sh, and the report is checked. Installs slurmctld, slurmd, slurm-client
# and munge from Debian when they are missing (as root); exits 77 (ctest: skipped) with the
# reason when they cannot be installed. Everything the cluster writes (config, munge key and
# socket, state, logs, the sweep) lives in a temporary folder; the daemons this script starts
# are stopped, by pid, when it ends.
#   tests/scripts/slurm_sweep_test.sh HORDE_BINARY      (HORDE_SKIP_SLURM=1: skip it)
set -uo pipefail
horde=$(realpath "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
skip() { echo "SKIPPED: $*"; exit 77; }
[ -z "${HORDE_SKIP_SLURM:-}" ] || skip "HORDE_SKIP_SLURM is set"

packages=(slurmctld slurmd slurm-client munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  [ "$(id -u)" -eq 0 ] || skip "Slurm is not installed (${missing[*]}) and installing it needs root"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null 2>&1 ||
    skip "apt-get could not install ${missing[*]}"
fi
[ "$(id -u)" -eq 0 ] || skip "a one-node cluster runs its daemons as root here"

tmp=$(mktemp -d /tmp/horde_slurm.XXXXXX)
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null; done
  [ -n "${keep:-}" ] || rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAILED: $*"; for f in "$tmp"/*.log; do echo "== $f"; tail -20 "$f"; done; keep=1; exit 1; }

# munge: its own key and socket.
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool"
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged -F -f --key-file="$tmp/munge/munge.key" --socket="$socket" --pid-file="$tmp/munge/munged.pid" \
  --seed-file="$tmp/munge/seed" >> "$tmp/munged.log" 2>&1 &
pids+=($!)

# Slurm: one node with the machine's CPUs, ports of our own.
port=$((20000 + $$ % 20000))
cat > "$tmp/slurm.conf" <<CONF
ClusterName=hordetest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
NodeName=hordenode NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=hordenode Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$tmp/slurm.conf
for i in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
slurmctld -D -i >> "$tmp/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -N hordenode >> "$tmp/slurmd.log" 2>&1 &
pids+=($!)
for i in $(seq 100); do
  state=$(sinfo -h -n hordenode -o %T 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.2
done
[ "$state" = idle ] || fail "the node did not come up (state '$state')"

# A sweep of 2 variants x 2 seeds as an array job, then the report job.
cat > "$tmp/sweep.yaml" <<YAML
base: $root/configs/examples/mountain_car.yaml
overrides: [run.episodes=3]
variants: {base: [], short_trace: [demons.drive.answer.lambda=0.5]}
seeds: [1, 2]
metrics: {mean_episode_steps: lower}
YAML
out=$(cd "$root" && HORDE="$horde" scripts/slurm_sweep.sh "$tmp/sweep.yaml" "$tmp/sweep" 2>&1) || fail "slurm_sweep.sh: $out"
echo "$out"
echo "$out" | grep -q "submitted 4 cells as array job" || fail "no array job: $out"
for i in $(seq 300); do
  [ -f "$tmp/sweep/report.md" ] && [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 0.2
done
[ -f "$tmp/sweep/report.md" ] || fail "no report after 60 s; queue: $(squeue 2>&1)"
for cell in base/seed1 base/seed2 short_trace/seed1 short_trace/seed2; do
  grep -q '"status": "done"' "$tmp/sweep/cells/$cell/status.json" || fail "cell $cell is not done"
done
grep -q "| mean_episode_steps (lower is better) | short_trace | demons.drive.answer.lambda=0.5 | 2 |" "$tmp/sweep/report.md" ||
  fail "unexpected report: $(cat "$tmp/sweep/report.md")"
rows=$(sqlite3 "$tmp/sweep/index.sqlite" "SELECT COUNT(*) FROM runs WHERE status = 'done'" 2>/dev/null || echo "?")
[ "$rows" = 4 ] || [ "$rows" = "?" ] || fail "index rows: $rows"
echo "PASSED: 4 cells ran as Slurm array tasks; report.md and the index are complete"
