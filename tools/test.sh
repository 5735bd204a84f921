#!/usr/bin/env bash
# The README's test command: installs what is missing, builds with warnings as errors and
# runs the whole test suite, then the hardening builds: the suites other than the
# simulator's own, with whole episodes and a campaign through the program, under ASan +
# UBSan (tools/asan.sh, clang-14) and the six fuzz targets for 10 s each in that same tree
# (tools/fuzz.sh). Idempotent. Usage: tools/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh --fuzz
cmake --preset ci
cmake --build --preset ci -j "$(nproc)"
ctest --preset ci -j "$(nproc)" --timeout 900
tools/asan.sh
tools/fuzz.sh 10
