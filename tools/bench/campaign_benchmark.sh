#!/usr/bin/env bash
# Campaign throughput and memory (issue 6): runs scenarios/campaigns/throughput.yaml (the
# transport scenario, full perception) at --jobs 1 and then --jobs 2 into scratch folders and
# prints episodes/hour/core, the 2-job speed-up and each worker's resident size after its
# first, 100th and last episode (the report's Memory table).
#   tools/bench/campaign_benchmark.sh [BUILD_DIR] [EPISODES]     (defaults: build/default, 40)
#   MEMORY_ONLY=1 tools/bench/campaign_benchmark.sh build/default 1000   # --jobs 1 only
# Run it on an otherwise idle machine: both jobs share the cores with anything else running.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build/default}
episodes=${2:-40}
faultline=$build/tools/faultline
[[ -x $faultline ]] || { echo "campaign_benchmark: no $faultline (build first)" >&2; exit 2; }
command -v jq >/dev/null || { echo "campaign_benchmark: needs jq (tools/setup.sh installs it)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/faultline-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

run() {  # run JOBS -> seconds
  local jobs=$1 start end
  start=$(date +%s.%N)
  "$faultline" campaign "$root/scenarios/campaigns/throughput.yaml" --out "$work/j$jobs" \
    --episodes "$episodes" --jobs "$jobs" >/dev/null 2>"$work/j$jobs.log" ||
    { cat "$work/j$jobs.log" >&2; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}

memory() {  # memory DIR: the report's per-worker resident-size table
  sed -n '/^| worker pid/,/^$/p' "$1/report.md"
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
t1=$(run 1)
awk -v n="$episodes" -v t="$t1" 'BEGIN { printf "--jobs 1: %d episodes in %.1f s = %.0f episodes/hour/core\n", n, t, n * 3600 / t }'
memory "$work/j1"
if [[ ${MEMORY_ONLY:-0} != 1 ]]; then
  t2=$(run 2)
  awk -v n="$episodes" -v t="$t2" -v t1="$t1" 'BEGIN {
    printf "--jobs 2: %d episodes in %.1f s = %.0f episodes/hour/core; speed-up over --jobs 1: %.2fx\n", n, t, n * 3600 / t / 2, t1 / t }'
  memory "$work/j2"
  if diff <(jq -c 'del(.wall_time_s, .worker)' "$work/j1/episodes.jsonl" | sort) \
          <(jq -c 'del(.wall_time_s, .worker)' "$work/j2/episodes.jsonl" | sort) >/dev/null; then
    echo "records at --jobs 1 and --jobs 2: identical (wall times and worker fields excepted)"
  else
    echo "records at --jobs 1 and --jobs 2 DIFFER" >&2
    exit 1
  fi
fi
