#!/usr/bin/env bash
# Behaviour check between two builds: runs the bundled scenarios (seeds 1-3) and every
# regression scenario under scenarios/faults/ (seeds 1-3) with both programs, and compares
# each episode record and each isolator-input trace. Records are compared without the fields
# that may differ by design: wall_time_s, and what the record schema changed between
# versions (the `schema` key; schema 1's latency.onset_to_isolation_s; schema 3's `control`).
# Traces are compared byte for byte. Exit status 0 when everything is identical.
# NEW_ARGS adds arguments to NEW's `run`: NEW_ARGS="--control oracle" checks that the oracle
# ablation reproduces a build from before closed-loop control.
#   [NEW_ARGS=...] tools/bench/compare_builds.sh OLD_FAULTLINE NEW_FAULTLINE [SEEDS...]
set -euo pipefail
cd "$(dirname "$0")/../.."
old=${1:?usage: compare_builds.sh OLD_FAULTLINE NEW_FAULTLINE [SEEDS...]}
new=${2:?usage: compare_builds.sh OLD_FAULTLINE NEW_FAULTLINE [SEEDS...]}
shift 2
seeds=("$@")
((${#seeds[@]})) || seeds=(1 2 3)
command -v jq >/dev/null || { echo "compare_builds: needs jq (tools/setup.sh installs it)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
normalise='del(.wall_time_s, .schema, .control, .latency.onset_to_isolation_s, .worker)'
runs=0 differ=0
for scenario in scenarios/transport.yaml scenarios/table.yaml scenarios/blocks_tower.yaml scenarios/faults/*.yaml; do
  for seed in "${seeds[@]}"; do
    stem=$(basename "$scenario" .yaml)_$seed
    for side in old new; do
      bin=$old extra=()
      [[ $side == new ]] && { bin=$new; read -r -a extra <<<"${NEW_ARGS:-}"; }
      "$bin" run "$scenario" --seed "$seed" --out "$work/$side.$stem.json" --trace "$work/$side.$stem.trace" \
        "${extra[@]}" 2>/dev/null
    done
    runs=$((runs + 1))
    if ! cmp -s <(jq -S "$normalise" "$work/old.$stem.json") <(jq -S "$normalise" "$work/new.$stem.json"); then
      echo "record differs: $scenario seed $seed"
      differ=$((differ + 1))
    elif ! cmp -s "$work/old.$stem.trace" "$work/new.$stem.trace"; then
      echo "trace differs: $scenario seed $seed"
      differ=$((differ + 1))
    fi
  done
done
echo "compare_builds: $runs episodes, $differ differ"
((differ == 0))
