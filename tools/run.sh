#!/usr/bin/env bash
# The README's main command: installs what is missing, builds, and runs the main job on
# the bundled default. Idempotent. Usage: tools/run.sh [OUT_DIR]
#
# Main job: the default fault-injection campaign (scenarios/campaigns/default.yaml:
# 240 seeded episodes over the three bundled scenarios, every fault class and the
# fault-free class) on all cores, scored into runs/default/report.md. Run again, it
# resumes: episodes already on disk are kept, missing ones are run, the report rewritten.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-runs/default}"
tools/setup.sh
cmake --preset default
cmake --build --preset default -j "$(nproc)" --target faultline   # the program only, not the test suite
# --profile: the report's Profile section gives the CPU time per episode, stage by stage.
build/default/tools/faultline campaign scenarios/campaigns/default.yaml --out "$out" --jobs "$(nproc)" --resume --profile
