#!/usr/bin/env bash
# Slurm.SingleNodeClusterRunsAJobArray — a real single-node Slurm cluster (tools/slurm/cluster.sh)
# runs a job array, a failed task is found from its missing .done marker (there is no slurmdbd, so
# no sacct) and only that index is resubmitted.
#
# Steps: start a cluster in a mktemp dir; start again (must say "already running"); run
# --array=0-3 (each task writes its SLURM_ARRAY_TASK_ID to a file); run --array=0-3 where task 2
# exits 3; check sacct does not work, find the failed index with `array_task.sh missing`, resubmit
# only it and check completion; stop (status must then say not running). The cluster is always
# stopped and the temp dir removed at exit (trap), also on failure or Ctrl-C.
#
# Needs root and Debian's slurmctld, slurmd, slurm-client and munge (tools/setup.sh installs them):
# when they are absent the test FAILS with a message saying so; it never skips.
# Exit codes: 0 pass, 1 fail (the cluster's log tails and the jobs' output are printed).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
cluster=$root/tools/slurm/cluster.sh
task=$root/tools/slurm/array_task.sh
readonly JOB_TIMEOUT=45     # seconds for one 4-task array to leave the queue
readonly TEST_DEADLINE=${FAULTLINE_SLURM_TEST_DEADLINE:-120}  # seconds for the whole test; then a watchdog ends it (cleanup still runs)
t0=$SECONDS

say() { echo "[slurm-test +$((SECONDS - t0))s] $*"; }
fail() {
  echo "[slurm-test +$((SECONDS - t0))s] FAIL: $*" >&2
  exit 1
}

missing=()
for b in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol scancel; do
  command -v "$b" >/dev/null || missing+=("$b")
done
((${#missing[@]} == 0)) || fail "Slurm/munge programs not installed: ${missing[*]}. Install the Debian packages slurmctld slurmd slurm-client munge (tools/setup.sh does)."
[[ $(id -u) -eq 0 ]] || fail "must run as root (slurmd runs jobs as their owner)"

# A short path under /tmp: munge's socket path must fit in a unix socket address.
# munged wants every directory above its socket searchable by all (mktemp makes 0700).
work=$(mktemp -d /tmp/faultline-slurm.XXXXXX)
chmod 0711 "$work"
state=$work/cluster
unset SLURM_CONF

watchdog=
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [[ -n $watchdog ]]; then kill -TERM "$watchdog" 2>/dev/null || true; fi
  if ((rc != 0)); then
    echo "===== diagnostics (test failed, rc=$rc) =====" >&2
    local f
    for f in "$state"/log/*.log "$state"/munge/munged.log "$work"/run*/slurm-*.out; do
      [[ -s $f ]] || continue
      echo "----- $f (last 20 lines) -----" >&2
      tail -n 20 "$f" >&2 || true
    done
  fi
  say "cleanup: stopping the cluster and removing $work"
  if ! "$cluster" stop "$state" --clean; then
    echo "[slurm-test] cleanup: cluster.sh stop failed" >&2
    rc=1
  fi
  rm -rf -- "$work"
  if ((rc == 0)); then say "PASS"; else say "FAILED"; fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# Watchdog (tests/slurm/watchdog.sh): the EXIT trap still runs at the deadline.
source "$(dirname "${BASH_SOURCE[0]}")/watchdog.sh"
start_watchdog "[slurm-test]" "$TEST_DEADLINE"
watchdog=$!

# The array task's command: record the index, fail on purpose while DIR/fail-<ID> exists.
cat >"$work/task.sh" <<'EOF'
#!/usr/bin/env bash
set -euo pipefail
dir=$1
id=$SLURM_ARRAY_TASK_ID
echo "$id" >"$dir/id-$id.txt"
if [[ -e $dir/fail-$id ]]; then
  echo "task $id: failing on purpose" >&2
  exit 3
fi
EOF
chmod +x "$work/task.sh"

# submit DIR ARRAY: submits the array into DIR, prints the job id.
submit() {
  local dir=$1 array=$2
  mkdir -p "$dir"
  timeout 20 sbatch --parsable --array="$array" --time=2 --job-name=faultline-test \
    --chdir="$dir" --output="$dir/slurm-%A_%a.out" \
    "$task" run "$dir/markers" -- "$work/task.sh" "$dir" | cut -d';' -f1
}

# wait_job JOBID
wait_job() {
  "$task" wait "$1" "$JOB_TIMEOUT" || fail "job $1 did not finish within ${JOB_TIMEOUT}s: $(squeue -h -j "$1" -o '%i %T %r' 2>&1 | tr '\n' ';')"
}

say "starting a single-node cluster in $state"
start_out=$("$cluster" start "$state") || fail "cluster.sh start failed (exit $?)"
[[ $start_out == "export SLURM_CONF="* ]] || fail "cluster.sh start printed '$start_out', not an export line"
eval "$start_out"
[[ ${SLURM_CONF:-} == "$state/slurm.conf" ]] || fail "SLURM_CONF is '${SLURM_CONF:-}', expected $state/slurm.conf"
say "up: $start_out ($(grep -E '^Slurm(ctld|d)Port=' "$SLURM_CONF" | tr '\n' ' '))"
node=$(sinfo -h -N -n localhost -o '%T %c') || fail "sinfo failed"
say "sinfo: node localhost $node"
[[ $node == idle* ]] || fail "node is not idle: $node"

say "start again must be a no-op"
again_err=$("$cluster" start "$state" 2>&1 >/dev/null) || fail "second cluster.sh start failed"
[[ $again_err == *"already running"* ]] || fail "second start did not say 'already running': $again_err"
"$cluster" status "$state" >/dev/null || fail "cluster.sh status exit $? while running (expected 0)"

# ---- 1. a clean array ----
run1=$work/run1
job1=$(submit "$run1" 0-3) || fail "sbatch of --array=0-3 failed"
say "submitted array job $job1 (--array=0-3), waiting"
wait_job "$job1"
for i in 0 1 2 3; do
  [[ -f $run1/id-$i.txt ]] || fail "task $i of job $job1 wrote no $run1/id-$i.txt"
  [[ $(cat "$run1/id-$i.txt") == "$i" ]] || fail "task $i wrote '$(cat "$run1/id-$i.txt")', expected '$i'"
  [[ -f $run1/markers/task-$i.done ]] || fail "task $i of job $job1 has no .done marker"
done
[[ -z $("$task" missing "$run1/markers" 0-3) ]] || fail "missing reports unfinished tasks for job $job1"
say "job $job1: all 4 tasks wrote their index and a .done marker"

# ---- 2. an array whose task 2 fails ----
run2=$work/run2
mkdir -p "$run2"
touch "$run2/fail-2"
job2=$(submit "$run2" 0-3) || fail "sbatch of the failing array failed"
say "submitted array job $job2 (--array=0-3, task 2 exits 3), waiting"
wait_job "$job2"
if sacct -n -j "$job2" >/dev/null 2>&1; then
  fail "sacct works, but the cluster is meant to have no accounting (no slurmdbd)"
fi
say "sacct is unavailable as expected: $(sacct -n -j "$job2" 2>&1 | head -n1)"
failed=$("$task" missing "$run2/markers" 0-3)
[[ $failed == 2 ]] || fail "expected exactly task 2 without .done, 'missing' says '$failed'"
[[ -f $run2/markers/task-2.failed ]] || fail "task 2 left no .failed marker"
grep -q 'exit=3' "$run2/markers/task-2.failed" || fail "task-2.failed does not hold exit=3: $(cat "$run2/markers/task-2.failed")"
# Cross-check with slurmctld while it still remembers the job (MinJobAge=300).
exit2=$(scontrol -o show job "${job2}_2" | grep -o 'ExitCode=[0-9:]*' | head -n1) || exit2=
say "detected failed index: $failed (marker: $(cat "$run2/markers/task-2.failed"); slurmctld: ${exit2:-no record})"
[[ -z $exit2 || $exit2 == ExitCode=3:0 ]] || fail "slurmctld reports $exit2 for ${job2}_2, expected ExitCode=3:0"

# ---- 3. resubmit only the failed index ----
rm -f "$run2/fail-2"
job3=$(submit "$run2" "$failed") || fail "sbatch of --array=$failed failed"
say "resubmitted only --array=$failed as job $job3, waiting"
wait_job "$job3"
[[ -z $("$task" missing "$run2/markers" 0-3) ]] || fail "after the resubmission 'missing' still says '$("$task" missing "$run2/markers" 0-3)'"
[[ ! -e $run2/markers/task-2.failed ]] || fail "the stale task-2.failed marker was not removed by the rerun"
[[ $(cat "$run2/id-2.txt") == 2 ]] || fail "rerun of task 2 wrote '$(cat "$run2/id-2.txt")'"
grep -q "job=$job3 " "$run2/markers/task-2.done" || fail "task-2.done is not from job $job3: $(cat "$run2/markers/task-2.done")"
for i in 0 1 3; do
  grep -q "job=$job2 " "$run2/markers/task-$i.done" || fail "task-$i.done should still be from job $job2"
done
say "job $job3: task 2 completed; all 4 indices of the campaign are done exactly once"

# ---- 4. stop ----
say "stopping"
"$cluster" stop "$state" || fail "cluster.sh stop failed"
status_rc=0
"$cluster" status "$state" >/dev/null || status_rc=$?
((status_rc == 3)) || fail "cluster.sh status exit $status_rc after stop (expected 3: not running)"
say "stopped; all checks passed in $((SECONDS - t0))s"
