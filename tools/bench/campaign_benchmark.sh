#!/usr/bin/env bash
# Campaign throughput and memory (issues 6 and 14): runs scenarios/campaigns/throughput.yaml
# (the transport scenario, full perception) at --jobs 1 and then --jobs 2 into scratch folders
# and prints episodes/hour/core, the 2-job speed-up, each worker's resident size after its
# first, 100th and last episode (the report's Memory table) and where the time went (the
# report's Profile table, from the --jobs 1 run, which runs with --profile).
#   tools/bench/campaign_benchmark.sh [BUILD_DIR] [EPISODES] [BASELINE_TREE]
#       (defaults: build/default, 40, none)
#   MEMORY_ONLY=1 tools/bench/campaign_benchmark.sh build/default 1000   # --jobs 1 only
# With BASELINE_TREE (another checkout, e.g. an older commit's, built with its
# build/default/tools/faultline), the --jobs 1 runs alternate between it and this build,
# ROUNDS times (default 2), each on fault-free transport episodes of its own tree's
# throughput campaign (its scenario and parameters, as that build shipped them), and the
# script prints the episode-rate ratio: both see the same machine load. Run it on an otherwise idle machine: both jobs share the cores with
# anything else running.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${1:-$root/build/default}
episodes=${2:-40}
baseline_tree=${3:-}
faultline=$build/tools/faultline
[[ -x $faultline ]] || { echo "campaign_benchmark: no $faultline (build first)" >&2; exit 2; }
baseline=${baseline_tree:+$baseline_tree/build/default/tools/faultline}
[[ -z $baseline || -x $baseline ]] || { echo "campaign_benchmark: no $baseline (build the baseline tree)" >&2; exit 2; }
command -v jq >/dev/null || { echo "campaign_benchmark: needs jq (tools/setup.sh installs it)" >&2; exit 2; }
work=$(mktemp -d "${TMPDIR:-/tmp}/faultline-bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

run() {  # run PROGRAM CAMPAIGN OUT JOBS [ARGS...] -> seconds
  local program=$1 campaign=$2 out=$3 jobs=$4 start end
  shift 4
  start=$(date +%s.%N)
  "$program" campaign "$campaign" --out "$out" --episodes "$episodes" --jobs "$jobs" "$@" >/dev/null 2>"$out.log" ||
    { cat "$out.log" >&2; exit 1; }
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }'
}

table() {  # table DIR HEADING: one section's table of the report
  sed -n "/^## $2/,/^## /p" "$1/report.md" | sed -n '/^|/p'
}

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
campaign=$root/scenarios/campaigns/throughput.yaml
t1=$(run "$faultline" "$campaign" "$work/j1" 1 --profile)
awk -v n="$episodes" -v t="$t1" 'BEGIN { printf "--jobs 1: %d episodes in %.1f s = %.0f episodes/hour/core\n", n, t, n * 3600 / t }'
table "$work/j1" Memory
echo "where the time went (--jobs 1, per episode and per perception tick):"
table "$work/j1" Profile
if [[ ${MEMORY_ONLY:-0} != 1 ]]; then
  t2=$(run "$faultline" "$campaign" "$work/j2" 2)
  awk -v n="$episodes" -v t="$t2" -v t1="$t1" 'BEGIN {
    printf "--jobs 2: %d episodes in %.1f s = %.0f episodes/hour/core; speed-up over --jobs 1: %.2fx\n", n, t, n * 3600 / t / 2, t1 / t }'
  table "$work/j2" Memory
  if diff <(jq -c 'del(.wall_time_s, .worker, .profile)' "$work/j1/episodes.jsonl" | sort) \
          <(jq -c 'del(.wall_time_s, .worker, .profile)' "$work/j2/episodes.jsonl" | sort) >/dev/null; then
    echo "records at --jobs 1 and --jobs 2: identical (wall times, worker and profile fields excepted)"
  else
    echo "records at --jobs 1 and --jobs 2 DIFFER" >&2
    exit 1
  fi
fi
fault_free() {  # fault_free TREE OUT: TREE's throughput campaign with fault-free episodes only
  sed -e 's|^name: .*|name: throughput_fault_free|' -e "s|\.\./|$1/scenarios/|g" -e '/^  faults:/,$d' \
      "$1/scenarios/campaigns/throughput.yaml" >"$2"
  printf '  faults:\n    none: {weight: 1}\n' >>"$2"
}
if [[ -n $baseline ]]; then
  fault_free "$baseline_tree" "$work/base.yaml"
  fault_free "$root" "$work/new.yaml"
  base_s=0 new_s=0
  for ((round = 1; round <= ${ROUNDS:-2}; ++round)); do
    b=$(run "$baseline" "$work/base.yaml" "$work/base$round" 1)
    n=$(run "$faultline" "$work/new.yaml" "$work/new$round" 1)
    echo "round $round: baseline $b s, this build $n s for $episodes fault-free episodes"
    base_s=$(awk -v a="$base_s" -v b="$b" 'BEGIN { print a + b }')
    new_s=$(awk -v a="$new_s" -v b="$n" 'BEGIN { print a + b }')
  done
  awk -v b="$base_s" -v n="$new_s" -v e="$episodes" -v r="${ROUNDS:-2}" 'BEGIN {
    printf "fault-free --jobs 1: baseline %.0f, this build %.0f episodes/hour/core: %.2fx the baseline'"'"'s rate\n",
           e * r * 3600 / b, e * r * 3600 / n, b / n }'
fi
