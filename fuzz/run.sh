#!/usr/bin/env bash
# Builds the fuzz targets with Clang, libFuzzer, ASan and UBSan (build-fuzz/) and runs
# each for FUZZ_SECONDS (default 60) from a seed corpus of the bundled ship files and the
# bad-input cases. A crash, sanitizer report, uncaught exception or timeout fails.
# Needs: apt-get install clang libclang-rt-14-dev
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-fuzz}
SECONDS_PER_TARGET=${FUZZ_SECONDS:-60}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DSHIPMAN_FUZZ=ON -DSHIPMAN_SANITIZE=ON -DSHIPMAN_BUILD_TESTS=OFF >/dev/null
cmake --build "$BUILD_DIR" --parallel --target fuzz_ship_file
corpus="$BUILD_DIR/corpus/ship_file"
mkdir -p "$corpus"
cp data/ships/*.toml tests/cli/bad/*.toml "$corpus"/
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=detect_leaks=1
log="$BUILD_DIR/fuzz_ship_file.log"
status=0
"$BUILD_DIR/fuzz/fuzz_ship_file" "$corpus" -max_total_time="$SECONDS_PER_TARGET" -timeout=10 \
    -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="$BUILD_DIR/" >"$log" 2>&1 || status=$?
grep -E "stat::number_of_executed_units|stat::peak_rss_mb|DONE" "$log" || true
if [ "$status" -ne 0 ]; then
  echo "fuzz/run.sh: fuzz_ship_file failed (exit $status); the end of $log:" >&2
  tail -60 "$log" >&2
  exit "$status"
fi
echo "fuzz/run.sh: fuzz_ship_file: no crash in ${SECONDS_PER_TARGET} s"
