#!/usr/bin/env bash
# Builds the `asan` preset (clang-14, AddressSanitizer + UBSan, RelWithDebInfo -O1; the
# simulator without its own suites) and runs its suites: isolation, its YAML loader,
# traces, records, learned, scoring, the commands, the corpus of malformed inputs through
# the program (the simulator's commands too), the fuzz-regression replay of every corpus
# and kept input through the URDF, scenario and campaign readers, and whole episodes and a
# two-worker campaign through the program (tests/cli/program_episodes_test.cc). The same
# tree holds the libFuzzer targets (tools/fuzz.sh). Any sanitizer report aborts the test
# that caused it. Usage: tools/asan.sh
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh --fuzz
cmake --preset asan
cmake --build --preset asan -j "$(nproc)"
ctest --preset asan -j "$(nproc)" --timeout 900
