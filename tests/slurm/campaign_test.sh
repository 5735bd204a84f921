#!/usr/bin/env bash
# Slurm.CampaignShardsMergeAndResubmitOnlyTheFailedShard — the smoke campaign as a job array on a
# real single-node Slurm cluster (tools/slurm/cluster.sh): 4 shards through tools/slurm/submit.sh,
# merged with `faultline merge`, equal to a one-process run (ordering and wall times excepted); then
# one shard is made to fail, merge reports its episodes missing, `submit.sh --only-failed`
# resubmits that shard alone and the campaign completes.
#
# How a shard is made to fail: its results file path is occupied by a directory, so faultline
# cannot append to it (exit 1, a .failed marker). File modes would not do: jobs run as root.
#
# Usage: campaign_test.sh FAULTLINE   (the built program; ctest passes it)
# Needs root and Debian's slurmctld, slurmd, slurm-client, munge and jq; FAILS, never skips, without.
# The cluster is always stopped and the temp dir removed at exit (trap), also on failure; a watchdog
# ends the test after FAULTLINE_SLURM_TEST_DEADLINE seconds (default 170) with the cleanup still run.
# Exit codes: 0 pass, 1 fail (the cluster's logs and the jobs' output are printed).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../.." && pwd)
cluster=$root/tools/slurm/cluster.sh
task=$root/tools/slurm/array_task.sh
submit=$root/tools/slurm/submit.sh
smoke=$root/scenarios/campaigns/smoke.yaml
readonly EPISODES=8 SHARDS=4
readonly JOB_TIMEOUT=90  # seconds for one array to leave the queue
readonly TEST_DEADLINE=${FAULTLINE_SLURM_TEST_DEADLINE:-170}
t0=$SECONDS

say() { echo "[slurm-campaign +$((SECONDS - t0))s] $*"; }
fail() {
  echo "[slurm-campaign +$((SECONDS - t0))s] FAIL: $*" >&2
  exit 1
}

(($# == 1)) || fail "usage: campaign_test.sh FAULTLINE"
faultline=$(realpath -- "$1")
[[ -x $faultline ]] || fail "faultline program '$1' is not executable"
missing=()
for b in munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol scancel jq; do
  command -v "$b" >/dev/null || missing+=("$b")
done
((${#missing[@]} == 0)) || fail "programs not installed: ${missing[*]} (Debian: slurmctld slurmd slurm-client munge jq)"
[[ $(id -u) -eq 0 ]] || fail "must run as root (slurmd runs jobs as their owner)"

# Short path under /tmp (munge's socket path limit); o+x for munged.
work=$(mktemp -d /tmp/faultline-slc.XXXXXX)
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
    for f in "$state"/log/*.log "$work"/run/slurm/*.out "$work"/*.err; do
      [[ -s $f ]] || continue
      echo "----- $f (last 20 lines) -----" >&2
      tail -n 20 "$f" >&2 || true
    done
  fi
  say "cleanup: stopping the cluster and removing $work"
  if [[ -d $state ]] && ! "$cluster" stop "$state" --clean; then
    echo "[slurm-campaign] cleanup: cluster.sh stop failed" >&2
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
start_watchdog "[slurm-campaign]" "$TEST_DEADLINE"
watchdog=$!

wait_job() {
  "$task" wait "$1" "$JOB_TIMEOUT" || fail "job $1 did not finish within ${JOB_TIMEOUT}s"
}

# Records without wall_time_s and worker (pool-dependent), one per line in file order (keys are
# sorted by the writer, so the text is canonical; compared as text so 64-bit seeds are compared
# exactly).
canonical() { sed -E 's/"wall_time_s":[^,}]*,?//; s/"worker":\{[^}]*\},?//' "$1"; }

# merged_ok DIR: merged records equal the reference and are sorted 0..EPISODES-1.
merged_ok() {
  local dir=$1
  [[ $(jq -c .episode "$dir/episodes.jsonl" | tr '\n' ' ') == "$(seq -s ' ' 0 $((EPISODES - 1))) " ]] ||
    fail "merged episodes are not 0..$((EPISODES - 1)) in order: $(jq -c .episode "$dir/episodes.jsonl" | tr '\n' ' ')"
  diff <(canonical "$work/ref/episodes.jsonl") <(canonical "$dir/episodes.jsonl") >"$work/diff.txt" ||
    fail "merged records differ from the one-process run: $(head -c 2000 "$work/diff.txt")"
}

say "starting a single-node cluster in $state"
start_out=$("$cluster" start "$state") || fail "cluster.sh start failed"
eval "$start_out"
[[ ${SLURM_CONF:-} == "$state/slurm.conf" ]] || fail "SLURM_CONF is '${SLURM_CONF:-}'"

# ---- 1. the reference: one process ----
"$faultline" campaign "$smoke" --out "$work/ref" --episodes "$EPISODES" --jobs 1 2>"$work/ref.err" ||
  fail "one-process campaign failed: $(tail -n 5 "$work/ref.err")"
say "one-process run: $(wc -l <"$work/ref/episodes.jsonl") records"

# ---- 2. four shards as a job array, merged ----
run=$work/run
job=$("$submit" --faultline "$faultline" "$smoke" "$run" "$SHARDS" -- --episodes "$EPISODES" 2>"$work/submit1.err") ||
  fail "submit.sh failed: $(cat "$work/submit1.err")"
say "submitted array job $job ($SHARDS shards), waiting"
wait_job "$job"
[[ -z $("$task" missing "$run/markers" 0-$((SHARDS - 1))) ]] ||
  fail "tasks without .done: $("$task" missing "$run/markers" 0-$((SHARDS - 1)))"
for ((i = 0; i < SHARDS; i++)); do
  shard_file=$run/episodes.shard-$i-of-$SHARDS.jsonl
  [[ -f $shard_file ]] || fail "shard $i wrote no $shard_file"
  bad=$(jq -c ".episode | select(. % $SHARDS != $i)" "$shard_file")
  [[ -z $bad ]] || fail "shard $i holds episodes of other shards: $bad"
done
"$faultline" merge "$run" --out "$work/merged" 2>"$work/merge1.err" || fail "merge failed: $(cat "$work/merge1.err")"
merged_ok "$work/merged"
say "merged $EPISODES episodes equal the one-process run"
[[ -z $("$submit" --only-failed --dry-run --faultline "$faultline" "$smoke" "$run" "$SHARDS" -- --episodes "$EPISODES" 2>/dev/null) ]] ||
  fail "--only-failed finds incomplete shards in a complete campaign"

# ---- 3. shard 2 fails ----
rm -f "$run/episodes.shard-2-of-$SHARDS.jsonl"
mkdir "$run/episodes.shard-2-of-$SHARDS.jsonl"  # occupies the results path: faultline cannot append
job=$(sbatch --parsable --array=2 --chdir="$run" --output="$run/slurm/slurm-%A_%a.out" \
  --export=ALL,FAULTLINE_SLURM_DIR="$root/tools/slurm" "$root/tools/slurm/campaign.sbatch" \
  "$faultline" "$smoke" "$run" "$SHARDS" --episodes "$EPISODES") || fail "sbatch of shard 2 failed"
job=${job%%;*}
say "resubmitted shard 2 into an unwritable results path as job $job, waiting"
wait_job "$job"
[[ -f $run/markers/task-2.failed ]] || fail "shard 2 did not fail (no task-2.failed marker)"
[[ $("$task" missing "$run/markers" 0-$((SHARDS - 1))) == 2 ]] || fail "markers: '$("$task" missing "$run/markers" 0-$((SHARDS - 1)))' not done, expected 2"
rmdir "$run/episodes.shard-2-of-$SHARDS.jsonl"
if "$faultline" merge "$run" --out "$work/merged2" 2>"$work/merge2.err"; then
  fail "merge succeeded with shard 2 missing"
fi
grep -q "missing episodes 2, 6 (2 of $EPISODES)" "$work/merge2.err" || fail "merge did not name episodes 2, 6: $(cat "$work/merge2.err")"
say "merge reports: $(cat "$work/merge2.err")"

# ---- 4. resubmit only the failed shard ----
dry=$("$submit" --only-failed --dry-run --faultline "$faultline" "$smoke" "$run" "$SHARDS" -- --episodes "$EPISODES" 2>/dev/null)
[[ $dry == 2 ]] || fail "--only-failed would submit '$dry', expected 2"
job=$("$submit" --only-failed --faultline "$faultline" "$smoke" "$run" "$SHARDS" -- --episodes "$EPISODES" 2>"$work/submit2.err") ||
  fail "submit.sh --only-failed failed: $(cat "$work/submit2.err")"
[[ -n $job ]] || fail "submit.sh --only-failed submitted nothing"
grep -q -- "--array=2)" "$work/submit2.err" || fail "submit.sh did not submit --array=2 alone: $(cat "$work/submit2.err")"
say "resubmitted only shard 2 as job $job, waiting"
wait_job "$job"
[[ -z $("$task" missing "$run/markers" 0-$((SHARDS - 1))) ]] || fail "after the resubmission some shards are still not done"
"$faultline" merge "$run" --out "$work/merged3" 2>"$work/merge3.err" || fail "final merge failed: $(cat "$work/merge3.err")"
merged_ok "$work/merged3"
[[ -f $work/merged3/report.md ]] || fail "merge wrote no report"
say "campaign complete after resubmitting shard 2; all checks passed in $((SECONDS - t0))s"
