#!/usr/bin/env bash
# Builds the `asan` preset (AddressSanitizer + UBSan, gcc, RelWithDebInfo) and runs its
# tests: the isolation-only build (isolation, YAML, trace, record, learned, scoring, CLI
# and fuzz-regression suites; no simulator, to keep CI time down). Any sanitizer report
# aborts the test that caused it. Usage: tools/asan.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh --isolation-only
cmake --preset asan
cmake --build --preset asan -j "$(nproc)"
ctest --preset asan -j "$(nproc)" --timeout 900
