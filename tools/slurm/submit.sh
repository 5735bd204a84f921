#!/usr/bin/env bash
# submit.sh — submit a faultline campaign to Slurm as a job array of N shards (campaign.sbatch).
#
# Usage:
#   tools/slurm/submit.sh [options] CAMPAIGN.yaml OUT_DIR N [-- faultline campaign options...]
#     Submits --array=0-(N-1); task I runs shard I/N into OUT_DIR/episodes.shard-I-of-N.jsonl.
#     Prints the job id on stdout (nothing else), progress on stderr.
#   tools/slurm/submit.sh --only-failed [options] CAMPAIGN.yaml OUT_DIR N [-- ...]
#     Submits only the shards that are not complete: no OUT_DIR/markers/task-I.done marker
#     (array_task.sh writes it when faultline exited 0) or fewer complete lines in the shard's
#     results file than the shard has episodes (read from OUT_DIR/campaign.json). Prints the job id,
#     or nothing (exit 0) when every shard is complete. Pass the same campaign options as the first
#     time: they are part of the campaign's identity (faultline refuses a mismatch).
#   After the jobs: faultline merge OUT_DIR --out MERGED_DIR (checks every episode is there once).
#
# Options:
#   --faultline PATH    the faultline program (default: $FAULTLINE, else `faultline` on PATH)
#   --cpus N            CPUs per task (default 1; pass `-- --jobs N` to use them)
#   --time MINUTES      time limit per task (default: the partition's)
#   --dry-run           print the sbatch command line on stderr and the array spec on stdout; submit nothing
#   --sbatch ARG        an extra sbatch argument (repeatable), e.g. --sbatch --partition=debug
# SLURM_CONF must point at the cluster (tools/slurm/cluster.sh start prints the export line).
# Exit codes: 0 submitted (or nothing to submit), 1 sbatch failed, 2 usage error.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
die() {
  echo "submit.sh: error: $*" >&2
  exit 2
}

only_failed=0 dry=0 cpus=1 time_min='' faultline=${FAULTLINE:-}
extra_sbatch=()
while (($#)); do
  case $1 in
    --only-failed) only_failed=1 ;;
    --dry-run) dry=1 ;;
    --faultline) (($# >= 2)) || die "--faultline needs a path"; faultline=$2; shift ;;
    --cpus) (($# >= 2)) || die "--cpus needs a number"; cpus=$2; shift ;;
    --time) (($# >= 2)) || die "--time needs minutes"; time_min=$2; shift ;;
    --sbatch) (($# >= 2)) || die "--sbatch needs an argument"; extra_sbatch+=("$2"); shift ;;
    -h | --help) sed -n '2,/^set -euo/p' "$0" | sed -e '/^set -euo/d' -e 's/^# \{0,1\}//' >&2; exit 0 ;;
    -*) die "unknown option '$1' (see --help)" ;;
    *) break ;;
  esac
  shift
done
(($# >= 3)) || die "usage: submit.sh [--only-failed] [options] CAMPAIGN.yaml OUT_DIR N [-- faultline options]"
campaign=$1 out=$2 shards=$3
shift 3
if (($#)); then
  [[ $1 == -- ]] || die "unexpected argument '$1' (faultline options go after --)"
  shift
fi
[[ $shards =~ ^[1-9][0-9]*$ ]] || die "N must be a positive integer, got '$shards'"
[[ $cpus =~ ^[1-9][0-9]*$ ]] || die "--cpus must be a positive integer, got '$cpus'"
[[ -z $time_min || $time_min =~ ^[1-9][0-9]*$ ]] || die "--time must be minutes, got '$time_min'"
[[ -f $campaign ]] || die "campaign file '$campaign' not found"
if [[ -z $faultline ]]; then faultline=$(command -v faultline) || die "no faultline on PATH (use --faultline)"; fi
[[ -x $faultline ]] || die "faultline program '$faultline' is not executable"
campaign=$(realpath -- "$campaign")
faultline=$(realpath -- "$faultline")
out=$(realpath -m -- "$out")
mkdir -p "$out/slurm" || die "cannot create $out/slurm"

# shard_complete I: the task's marker exists and its results file holds all of its episodes.
shard_complete() {
  local i=$1 episodes file lines expected
  [[ -e $out/markers/task-$i.done ]] || return 1
  [[ -f $out/campaign.json ]] || return 1
  episodes=$(sed -n 's/^ *"episodes": *\([0-9][0-9]*\),\{0,1\}$/\1/p' "$out/campaign.json" | head -n1)
  [[ -n $episodes ]] || return 1
  file=$out/episodes.shard-$i-of-$shards.jsonl
  ((shards > 1)) || file=$out/episodes.jsonl
  [[ -f $file ]] || return 1
  lines=$(wc -l <"$file")  # complete lines (a truncated last line has no newline)
  expected=$(((episodes - i + shards - 1) / shards))
  ((i < episodes)) || expected=0
  ((lines >= expected))
}

if ((only_failed)); then
  todo=()
  for ((i = 0; i < shards; i++)); do
    shard_complete "$i" || todo+=("$i")
  done
  if ((${#todo[@]} == 0)); then
    echo "submit.sh: all $shards shards of $out are complete; nothing to submit" >&2
    exit 0
  fi
  array=$(IFS=,; echo "${todo[*]}")
  echo "submit.sh: incomplete shards: $array" >&2
else
  array=0-$((shards - 1))
fi

cmd=(sbatch --parsable --array="$array" --job-name="faultline-$(basename "$campaign" .yaml)"
  --cpus-per-task="$cpus" --chdir="$out" --output="$out/slurm/slurm-%A_%a.out")
[[ -z $time_min ]] || cmd+=(--time="$time_min")
cmd+=("${extra_sbatch[@]}" "$here/campaign.sbatch" "$faultline" "$campaign" "$out" "$shards" "$@")
if ((dry)); then
  echo "submit.sh: would run: ${cmd[*]}" >&2
  echo "$array"
  exit 0
fi
[[ -n ${SLURM_CONF:-} ]] || echo "submit.sh: warning: SLURM_CONF is not set; sbatch reads /etc/slurm/slurm.conf" >&2
job=$(FAULTLINE_SLURM_DIR=$here timeout 30 "${cmd[@]}") || { echo "submit.sh: sbatch failed" >&2; exit 1; }
job=${job%%;*}
echo "submit.sh: submitted job $job (--array=$array) for $campaign into $out" >&2
echo "$job"
