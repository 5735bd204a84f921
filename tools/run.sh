#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main
# job on the bundled default. Idempotent. Usage: tools/run.sh
#
# Main job (until the simulator-driven campaign lands): replay every bundled
# example trace of the transport scenario through the isolator with the default
# parameters, printing the ranked candidate causes beside the recorded truth.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake --preset default
cmake --build --preset default -j "$(nproc)"
for trace in scenarios/traces/*.jsonl; do
  build/default/tools/faultline isolate --params scenarios/params/default.yaml "$trace"
  echo
done
