#!/usr/bin/env bash
# Builds the fuzz targets of the `asan` preset (clang-14, libFuzzer + ASan + UBSan; build
# preset `fuzz`: the targets link no Bullet, OSMesa or PCL, the scenario, campaign and URDF
# readers build without them, though the tree configures the simulator) and runs each
# fuzz target of tests/fuzz for a bounded time on a copy of its seed corpus
# (tests/fuzz/corpus/<target>/ plus the kept crashes, tests/fuzz/regressions/<target>/).
# Prints each target's number of executions (libFuzzer's stat::number_of_executed_units).
#
# Any crash fails the script: a sanitizer report, an uncaught exception other than the
# reader's documented refusal, a broken round trip (abort), a hang beyond -timeout or an
# input that takes more than -rss_limit_mb. The crashing input is saved as
# tests/fuzz/regressions/<target>/<crash|timeout|oom|leak>-<sha1>: fix the reader, add a unit
# test, and commit the input with the fix; fuzz_regression_test replays it in every normal
# build from then on. The run's corpus and log stay in build/asan/runs/<target>/.
#
# Usage: tools/fuzz.sh [seconds per target (default 20)]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
# tests/fuzz/CMakeLists.txt FUZZ_TARGETS
targets=(params_yaml trace_file episode_record scenario_yaml campaign_yaml urdf_model)

tools/setup.sh --fuzz
cmake --preset asan >/dev/null
cmake --build --preset fuzz

failed=()
for t in "${targets[@]}"; do
  run="build/asan/runs/$t"
  rm -rf "$run"
  mkdir -p "$run/corpus" "$run/artifacts"
  cp tests/fuzz/corpus/"$t"/* "$run/corpus/"
  rm -f "$run/corpus/README.md"
  if [[ -d "tests/fuzz/regressions/$t" ]]; then
    cp tests/fuzz/regressions/"$t"/* "$run/corpus/" 2>/dev/null || true
  fi
  rc=0
  "build/asan/tests/fuzz/${t}_fuzz" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -print_final_stats=1 -artifact_prefix="$run/artifacts/" "$run/corpus" >"$run/log" 2>&1 || rc=$?
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$run/log" | tail -1)
  if ((rc == 0)); then
    echo "fuzz: $t: ${execs:-?} executions in ${seconds} s, no crash"
  else
    failed+=("$t")
    mkdir -p "tests/fuzz/regressions/$t"
    cp "$run"/artifacts/* "tests/fuzz/regressions/$t/" 2>/dev/null || true
    echo "fuzz: $t: FAILED (exit $rc) after ${execs:-?} executions; input kept in tests/fuzz/regressions/$t/" >&2
    grep -m1 -A25 -E "ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|terminate called|==ERROR" \
      "$run/log" >&2 || tail -40 "$run/log" >&2
  fi
done
if ((${#failed[@]})); then
  echo "fuzz: crashes in: ${failed[*]} (logs in build/asan/runs/<target>/log)" >&2
  exit 1
fi
