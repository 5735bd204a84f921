#!/usr/bin/env bash
# The README's test command: installs what is missing, builds with warnings as errors,
# runs the whole test suite, then the six fuzz targets for 10 s each under ASan + UBSan
# (tools/fuzz.sh; about 4 minutes with its clang build). Idempotent. Usage: tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh --fuzz
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" --timeout 900
tools/fuzz.sh 10
