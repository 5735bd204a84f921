#!/usr/bin/env bash
# The README's test command: installs what is missing, builds with warnings as errors,
# runs the whole test suite. Idempotent. Usage: tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" --timeout 900
