#!/usr/bin/env bash
# campaign.sbatch — one shard of a faultline campaign per Slurm array task.
#
#   sbatch --array=0-(N-1) [sbatch options] tools/slurm/campaign.sbatch \
#       FAULTLINE CAMPAIGN.yaml OUT_DIR N [faultline campaign options, e.g. --episodes 240 --jobs 2]
#
# Array task I runs
#   FAULTLINE campaign CAMPAIGN.yaml --out OUT_DIR --shard I/N --resume [options]
# i.e. the episodes k with k % N == I, appended to OUT_DIR/episodes.shard-I-of-N.jsonl. --resume makes
# a resubmitted task continue its own file (a kill keeps every complete record), so resubmitting a
# shard never duplicates or loses an episode. The task runs under tools/slurm/array_task.sh, which
# writes OUT_DIR/markers/task-I.done only when faultline exited 0 (every index of the shard is
# recorded) and task-I.failed otherwise; tools/slurm/submit.sh --only-failed reads them.
# All paths must be absolute (submit.sh makes them so). Use submit.sh rather than this file directly.
#
# Exit code: faultline's (0 complete; 1 bad input or unwritable output; 130/143 killed), or 2 when
# the arguments are wrong or this is not an array task.
#SBATCH --job-name=faultline-campaign
set -euo pipefail

if (($# < 4)); then
  echo "campaign.sbatch: usage: sbatch --array=0-(N-1) campaign.sbatch FAULTLINE CAMPAIGN OUT_DIR N [options]" >&2
  exit 2
fi
faultline=$1 campaign=$2 out=$3 shards=$4
shift 4
for p in "$faultline" "$campaign" "$out"; do
  [[ $p == /* ]] || { echo "campaign.sbatch: '$p' is not an absolute path" >&2; exit 2; }
done
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "campaign.sbatch: N must be a positive integer, got '$shards'" >&2; exit 2; }
id=${SLURM_ARRAY_TASK_ID:-}
[[ $id =~ ^[0-9]+$ ]] || { echo "campaign.sbatch: SLURM_ARRAY_TASK_ID is not set: submit with sbatch --array" >&2; exit 2; }
((id < shards)) || { echo "campaign.sbatch: array task $id is not a shard of $shards" >&2; exit 2; }

# sbatch runs a copy of this script from the spool directory: find array_task.sh through the
# submit helper's export, else next to the original script.
task=${FAULTLINE_SLURM_DIR:-$(dirname "$(readlink -f "$0")")}/array_task.sh
exec "$task" run "$out/markers" -- "$faultline" campaign "$campaign" --out "$out" --shard "$id/$shards" --resume "$@"
