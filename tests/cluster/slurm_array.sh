#!/usr/bin/env bash
# A real single-node Slurm cluster on localhost, owned by this test: munged,
# slurmctld and slurmd run as child processes with their own key, sockets,
# ports, state and logs in a temporary directory (nothing of the system's).
#
#  1. experiments/cluster/slurm_array.sh as a job array of 4 shards (-c 1 on
#     a node with $(nproc) CPUs), the merge as an afterok job; the merged
#     results.csv equals a single-machine run in every non-timing column.
#  2. A rerun of a finished shard through slurm_array.sh exits 0.
#  3. Preemption: one task of a slower array is cancelled in the middle of
#     its shard, that index is resubmitted, it resumes from its partial rows
#     (manifest resumed_from > 0), and the merge is still identical.
#
# Usage: slurm_array.sh SARBENCH SOURCE_DIR
# Exit 77 (skipped) when the daemons cannot run here, with the reason.
set -uo pipefail
sarbench="$(realpath "$1")"
src="$(realpath "$2")"
deadline=$((SECONDS + ${SARBENCH_SLURM_TIMEOUT:-240}))

skip() { echo "SKIPPED: $*"; exit 77; }
fail() {
  echo "FAIL: $*"
  for f in "$work"/log/*.log "$work"/jobs/*.out; do
    [ -f "$f" ] && { echo "--- $f (last lines)"; tail -n 15 "$f"; }
  done
  exit 1
}

for tool in munged slurmctld slurmd sbatch squeue scancel scontrol sinfo python3; do
  command -v "$tool" >/dev/null 2>&1 || PATH="$PATH:/usr/sbin" command -v "$tool" >/dev/null 2>&1 ||
    skip "$tool not found (Debian packages slurm-wlm, munge: .ci/setup test installs them)"
done
export PATH="$PATH:/usr/sbin"
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to launch jobs (running as $(id -un))"

work="$(mktemp -d /tmp/sarbench-slurm.XXXXXX)"
chmod 0700 "$work"
pids=()
cleanup() {
  # Jobs still queued or running in this test's cluster (after a failure):
  # cancel them first, so that no job step outlives slurmd.
  if [ -n "${SLURM_CONF:-}" ] && [ "${#pids[@]}" -ge 3 ]; then
    jobs_left="$(squeue -h -o %A 2>/dev/null)"
    if [ -n "$jobs_left" ]; then
      scancel $jobs_left 2>/dev/null
      for _ in $(seq 40); do [ -z "$(squeue -h -o %A 2>/dev/null)" ] && break; sleep 0.25; done
    fi
  fi
  # Only the daemons this test started, by their process id.
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for _ in $(seq 50); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

mkdir -p "$work"/{munge,state,spool,log,run,jobs,res}
chmod 0700 "$work"/munge

# --- munge: own key, socket, pid, seed and log
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 0600 "$work/munge/munge.key"
socket="$work/munge/munge.socket"
munged --foreground --force --socket="$socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" \
  --seed-file="$work/munge/munged.seed" >"$work/log/munged.stderr" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; kill -0 "${pids[0]}" 2>/dev/null || break; sleep 0.1; done
[ -S "$socket" ] || skip "munged did not start: $(tail -n 2 "$work/log/munged.stderr" "$work/log/munged.log" 2>/dev/null | tr '\n' ' ')"

# --- slurm.conf: one node, this host, on free loopback ports
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
node="$(hostname -s)"
cpus="$(nproc)"
export SLURM_CONF="$work/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=sarbenchtest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool/slurmd
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
SchedulerParameters=bf_interval=1
MpiDefault=none
SwitchType=switch/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
MinJobAge=600
KillWait=5
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=256 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

slurmctld -D -i -f "$SLURM_CONF" >"$work/log/slurmctld.stderr" 2>&1 &
pids+=($!)
slurmd -D -f "$SLURM_CONF" -N "$node" >"$work/log/slurmd.stderr" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 300); do
  for i in 1 2; do
    kill -0 "${pids[$i]}" 2>/dev/null ||
      skip "$( [ "$i" = 1 ] && echo slurmctld || echo slurmd) exited at start-up: $(tail -n 3 "$work"/log/slurm*.stderr "$work"/log/slurm*.log 2>/dev/null | grep -i -m 3 'error\|fatal' | tr '\n' ' ')"
  done
  state="$(sinfo -h -n "$node" -o %t 2>/dev/null)"
  case "$state" in idle*|mix*|alloc*) up=1; break ;; esac
  sleep 0.2
done
[ "$up" -eq 1 ] || fail "the node did not become idle (state '${state:-?}')"
echo "cluster up: node $node, $cpus CPUs, slurmctld port $ctld_port, slurmd port $slurmd_port (${SECONDS} s)"

export SARBENCH="$sarbench"
cd "$work/jobs"
array_script="$src/experiments/cluster/slurm_array.sh"

# Job state and exit code from slurmctld (no accounting database here).
job_field() { scontrol -o show job "$1" 2>/dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -n 1; }
# Waits until every job id given has left the queue, within the deadline.
wait_gone() {
  local queued
  while [ "$SECONDS" -lt "$deadline" ]; do
    queued="$(squeue -h -j "$(IFS=,; echo "$*")" -o '%i %r' 2>/dev/null)"
    [ -z "$queued" ] && return 0
    # A dependency on a task that failed: it would wait forever.
    if grep -q DependencyNeverSatisfied <<<"$queued"; then
      squeue
      fail "a job's dependency can never be satisfied (a job it waits for failed)"
    fi
    sleep 0.5
  done
  squeue
  fail "jobs $* still queued at the deadline"
}
expect_ok() {  # JOB_ID WHAT
  local st rc
  st="$(job_field "$1" JobState)"
  rc="$(job_field "$1" ExitCode)"
  [ "$st" = COMPLETED ] && [ "$rc" = "0:0" ] || fail "$2: job $1 ended $st, exit code $rc"
}
# results.csv without the timing column.
strip() {
  python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
t = rows[0].index("plan_time_ms")
csv.writer(sys.stdout, lineterminator="\n").writerows(r[:t] + r[t + 1:] for r in rows)
PY
}
same_as_single() {  # MERGED_CSV SINGLE_CSV WHAT
  strip "$1" >"$work/a.csv" || fail "$3: cannot read $1"
  strip "$2" >"$work/b.csv" || fail "$3: cannot read $2"
  cmp -s "$work/a.csv" "$work/b.csv" || { diff "$work/a.csv" "$work/b.csv" | head; fail "$3: merged results differ from the single run"; }
  echo "$3: $(($(wc -l <"$work/a.csv") - 1)) rows identical to the single-machine run"
}

# --- 1. the coverage sweep as a 4-task array, then the merge
sweep=("$src/scenarios/coverage_sweep.json")
out="$work/res/coverage"
jid="$(sbatch --parsable -c 1 --array=1-4 --output="$work/jobs/cov-%A_%a.out" "$array_script" "${sweep[@]}" "$out")" ||
  fail "sbatch of the array failed"
mid="$(sbatch --parsable -c 1 --dependency=afterok:"$jid" --output="$work/jobs/cov-merge-%j.out" \
  --wrap "'$sarbench' merge '$out'/shard-* --out '$out/merged' --force")" || fail "sbatch of the merge failed"
"$sarbench" run "${sweep[@]}" --out "$work/res/coverage-single" --jobs 1 -q >/dev/null 2>&1 || fail "single run"
wait_gone "$jid" "$mid"
for k in 1 2 3 4; do expect_ok "${jid}_$k" "array task $k"; done
expect_ok "$mid" "merge job"
same_as_single "$out/merged/results.csv" "$work/res/coverage-single/results.csv" "4-shard array"
echo "array and merge done (${SECONDS} s)"

# --- 2. rerunning a finished shard (a requeue, or the whole array again) exits 0
before="$(md5sum <"$out/shard-2/results.csv")"
rid="$(sbatch --parsable -c 1 --array=2 --output="$work/jobs/rerun-%A_%a.out" "$array_script" "${sweep[@]}" "$out" 4)" ||
  fail "sbatch of the rerun failed"
mid2="$(sbatch --parsable -c 1 --dependency=afterok:"$rid" --output="$work/jobs/rerun-merge-%j.out" \
  --wrap "'$sarbench' merge '$out'/shard-* --out '$out/merged' --force")" || fail "sbatch of the merge rerun failed"
wait_gone "$rid" "$mid2"
expect_ok "${rid}_2" "rerun of finished shard 2"
expect_ok "$mid2" "merge rerun with --force"
grep -q "already complete" "$work/jobs/rerun-${rid}_2.out" || fail "the rerun did not say the shard was complete"
[ "$(md5sum <"$out/shard-2/results.csv")" = "$before" ] || fail "the rerun changed shard 2's results"
same_as_single "$out/merged/results.csv" "$work/res/coverage-single/results.csv" "merge rerun"

# --- 3. preemption: cancel task 1 mid-shard, resubmit index 1, it resumes
reach=("$src/tests/data/resume_reach.json" --seeds 1500)
out="$work/res/reach"
jid="$(sbatch --parsable -c 1 --array=1-4 --output="$work/jobs/reach-%A_%a.out" "$array_script" "${reach[@]::1}" "$out" 4 "${reach[@]:1}")" ||
  fail "sbatch of the reach array failed"
partial="$out/shard-1/results.csv.partial"
rows_in() { [ -f "$1" ] && echo $(($(wc -l <"$1") - 1)) || echo 0; }
while [ "$SECONDS" -lt "$deadline" ] && [ "$(rows_in "$partial")" -lt 20 ]; do
  [ -f "$out/shard-1/results.csv" ] && fail "shard 1 finished before it could be cancelled; make it longer"
  sleep 0.1
done
[ "$(job_field "${jid}_1" JobState)" = RUNNING ] || fail "task 1 is not running (state $(job_field "${jid}_1" JobState))"
scancel "${jid}_1" || fail "scancel ${jid}_1"
wait_gone "${jid}_1"
[ "$(job_field "${jid}_1" JobState)" = CANCELLED ] || fail "task 1 ended $(job_field "${jid}_1" JobState), not CANCELLED"
[ -f "$out/shard-1/results.csv" ] && fail "the cancelled shard was complete anyway; make it longer"
kept="$(rows_in "$partial")"
[ "$kept" -gt 0 ] || fail "the cancelled shard kept no rows"
grep -q '"status": "interrupted"' "$out/shard-1/manifest.json" || fail "the cancelled shard's manifest is not 'interrupted'"
echo "task 1 cancelled with $kept rows kept (${SECONDS} s)"
rid="$(sbatch --parsable -c 1 --array=1 --output="$work/jobs/reach-resub-%A_%a.out" "$array_script" "${reach[@]::1}" "$out" 4 "${reach[@]:1}")" ||
  fail "sbatch of the resubmission failed"
mid="$(sbatch --parsable -c 1 --dependency=afterok:"${jid}_2:${jid}_3:${jid}_4:${rid}" --output="$work/jobs/reach-merge-%j.out" \
  --wrap "'$sarbench' merge '$out'/shard-* --out '$out/merged'")" || fail "sbatch of the reach merge failed"
"$sarbench" run "${reach[@]}" --out "$work/res/reach-single" --jobs 1 -q >/dev/null 2>&1 || fail "single reach run"
wait_gone "$jid" "$rid" "$mid"
for k in 2 3 4; do expect_ok "${jid}_$k" "reach task $k"; done
expect_ok "${rid}_1" "resubmitted task 1"
expect_ok "$mid" "reach merge"
resumed="$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["resumed_from"])' "$out/shard-1/manifest.json")"
[ "$resumed" -gt 0 ] || fail "the resubmitted task restarted instead of resuming (resumed_from $resumed)"
echo "resubmitted task 1 resumed from row $resumed"
same_as_single "$out/merged/results.csv" "$work/res/reach-single/results.csv" "preempted array"

echo "done in ${SECONDS} s"
echo "1 passed, 0 failed"
