#!/usr/bin/env bash
# array_task.sh — per-task success markers for Slurm job arrays, and the two helpers that use them.
# The cluster from cluster.sh has no slurmdbd, so sacct does not work and a finished task's exit
# code is gone once slurmctld purges the job (MinJobAge). Each task therefore records its own
# outcome: a `.done` marker is written (atomically) only when the task's command exits 0, so a task
# that failed, was killed, timed out or never ran has no `.done`, and `missing` lists it for a
# resubmission of just those indices.
#
# Usage:
#   sbatch --array=0-3 [sbatch options] tools/slurm/array_task.sh run MARKER_DIR -- CMD [ARG...]
#       Runs CMD (with SLURM_ARRAY_TASK_ID etc. in its environment). First removes the task's old
#       markers; then on exit 0 writes MARKER_DIR/task-<ID>.done (temp file, fsync, rename, fsync
#       of the directory), on a non-zero exit writes MARKER_DIR/task-<ID>.failed holding the exit
#       code. Exits with CMD's exit code. MARKER_DIR is created if needed; it must be an absolute
#       path (the job runs in the submission directory, but be explicit).
#   tools/slurm/array_task.sh missing MARKER_DIR FIRST-LAST
#       Prints, comma-separated on one line, the indices in FIRST..LAST without a .done marker
#       (ready for `sbatch --array=...`); prints nothing when every task is done.
#   tools/slurm/array_task.sh wait JOBID TIMEOUT_SECONDS
#       Polls squeue (SLURM_CONF must point at the cluster) until no task of JOBID is pending or
#       running. Bounded: gives up after TIMEOUT_SECONDS.
#
# Exit codes: run: CMD's exit code (2 when not inside a Slurm array task or bad arguments);
#   missing: 0 (2 on bad arguments); wait: 0 when the job has left the queue, 1 on timeout or when
#   squeue keeps failing, 2 on bad arguments.
set -euo pipefail

die() {
  echo "array_task.sh: error: $*" >&2
  exit 2
}

write_marker() { # write_marker PATH TEXT: atomic and durable
  local path=$1 text=$2 tmp
  tmp=$(mktemp "${path%/*}/.${path##*/}.XXXXXX")
  printf '%s\n' "$text" >"$tmp"
  sync "$tmp"
  mv -f "$tmp" "$path"
  sync "${path%/*}"
}

cmd_run() {
  if (($# < 3)) || [[ $2 != -- ]]; then die "usage: array_task.sh run MARKER_DIR -- CMD [ARG...]"; fi
  local dir=$1 id=${SLURM_ARRAY_TASK_ID:-} rc=0
  shift 2
  [[ $dir == /* ]] || die "MARKER_DIR must be an absolute path, got '$dir'"
  [[ $id =~ ^[0-9]+$ ]] || die "SLURM_ARRAY_TASK_ID is not set: run this as an sbatch --array job"
  mkdir -p "$dir" || die "cannot create marker dir $dir"
  rm -f "$dir/task-$id.done" "$dir/task-$id.failed"
  echo "array_task.sh: job ${SLURM_ARRAY_JOB_ID:-?} task $id on ${SLURMD_NODENAME:-?}: $*"
  "$@" || rc=$?
  local info end
  end=$(date -u +%Y-%m-%dT%H:%M:%SZ)
  info="job=${SLURM_ARRAY_JOB_ID:-?} task=$id exit=$rc end=$end"
  if ((rc == 0)); then
    write_marker "$dir/task-$id.done" "$info"
  else
    write_marker "$dir/task-$id.failed" "$info"
    echo "array_task.sh: task $id failed with exit code $rc" >&2
  fi
  return "$rc"
}

cmd_missing() {
  (($# == 2)) || die "usage: array_task.sh missing MARKER_DIR FIRST-LAST"
  local dir=$1 range=$2 i out=()
  [[ $range =~ ^([0-9]+)-([0-9]+)$ ]] || die "range must be FIRST-LAST, got '$range'"
  local first=${BASH_REMATCH[1]} last=${BASH_REMATCH[2]}
  ((first <= last)) || die "empty range '$range'"
  for ((i = first; i <= last; i++)); do
    [[ -e $dir/task-$i.done ]] || out+=("$i")
  done
  local IFS=,
  echo "${out[*]}"
}

cmd_wait() {
  (($# == 2)) || die "usage: array_task.sh wait JOBID TIMEOUT_SECONDS"
  local job=$1 limit=$2 out err rc
  [[ $job =~ ^[0-9]+$ ]] || die "JOBID must be a number, got '$job'"
  [[ $limit =~ ^[0-9]+$ ]] || die "TIMEOUT_SECONDS must be a number, got '$limit'"
  [[ -n ${SLURM_CONF:-} ]] || die "SLURM_CONF is not set (eval the line cluster.sh start prints)"
  local deadline=$((SECONDS + limit))
  err=$(mktemp)
  while :; do
    rc=0
    out=$(timeout 10 squeue -h -j "$job" -o %T 2>"$err") || rc=$?
    if ((rc == 0)) && [[ -z $out ]]; then
      rm -f "$err"
      return 0
    fi
    if ((rc != 0)) && grep -q 'Invalid job id' "$err"; then # already purged: finished long ago
      rm -f "$err"
      return 0
    fi
    if ((SECONDS >= deadline)); then
      echo "array_task.sh: job $job still queued after ${limit}s (states: $(echo "$out" | sort | uniq -c | tr -s ' \n' ' ')) $(cat "$err")" >&2
      rm -f "$err"
      return 1
    fi
    sleep 0.5
  done
}

(($# >= 1)) || die "usage: array_task.sh run|missing|wait ... (see the comment at the top)"
sub=$1
shift
case $sub in
  run) cmd_run "$@" ;;
  missing) cmd_missing "$@" ;;
  wait) cmd_wait "$@" ;;
  *) die "unknown command '$sub' (run, missing or wait)" ;;
esac
