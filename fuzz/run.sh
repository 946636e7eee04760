#!/usr/bin/env bash
# Builds the fuzz targets with Clang, libFuzzer, ASan and UBSan (build-fuzz/) and runs
# each for FUZZ_SECONDS (default 60) from a seed corpus of the bundled ship files and the
# bad-input cases, with a dictionary of TOML syntax and key names (fuzz/toml.dict) or of
# the command-line options (fuzz/cli.dict). Targets: the ship-file loader, the study-file
# loader, one case's study overrides, the options of predict/imo/check (main() itself;
# exit 70 aborts), and a shard's study.json as `shipman merge` reads it (seeds: real
# `shipman study --shard` outputs in fuzz/seeds/merge/; dictionary fuzz/json.dict). A
# crash, sanitizer report, uncaught exception or timeout fails.
# Needs: apt-get install clang libclang-rt-14-dev
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-fuzz}
SECONDS_PER_TARGET=${FUZZ_SECONDS:-60}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
      -DSHIPMAN_FUZZ=ON -DSHIPMAN_SANITIZE=ON -DSHIPMAN_BUILD_TESTS=OFF >/dev/null
cmake --build "$BUILD_DIR" --parallel --target fuzz_ship_file fuzz_study_file fuzz_study_overrides fuzz_cli_options \
    fuzz_merge
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=detect_leaks=1
mkdir -p "$BUILD_DIR/corpus/ship_file" "$BUILD_DIR/corpus/study_file" "$BUILD_DIR/corpus/study_overrides" \
         "$BUILD_DIR/corpus/cli_options" "$BUILD_DIR/corpus/merge"
cp fuzz/seeds/merge/*.json "$BUILD_DIR/corpus/merge"/
cp data/ships/*.toml tests/cli/bad/*.toml "$BUILD_DIR/corpus/ship_file"/
for f in examples/*/study.toml tests/study/bad/*.toml tests/study/*.toml; do
  cp "$f" "$BUILD_DIR/corpus/study_file/$(echo "$f" | tr / _)"
done
# Overrides: the inside of a case's set = { ... }; options: one argument a line.
i=0
for set in 'coefficients.NRDOT = 92.7' '"steering.rate" = "-2 deg/s"' '"maneuvers.zigzag[0].rudder_deg" = 10' \
           'options.step_s = 0.5, options.classic = true' 'approach.speed = "14 kn", power_plant.law = "diesel"' \
           '"maneuvers.turning_parameter_rudder_deg[0]" = 20' 'propeller.count = 2'; do
  printf '%s' "$set" >"$BUILD_DIR/corpus/study_overrides/seed$((i += 1))"
done
for args in '--no-spiral' $'--zigzag\n20/20/port/600\n--no-imo' $'--classic\n--step\n0.5' $'--pull-out\n20,-20' \
            $'--reverse-spiral\n-0.6,0.6,0.05' $'--spiral-dsm\n25,10,-10,-25\n--spiral-dsmd\n5,1,5' $'--rtol\n1e-6\n--json' \
            $'--turning-rudders\n35\n--turning-circle\n-20\n--max-step\n2'; do
  printf '%s' "$args" >"$BUILD_DIR/corpus/cli_options/seed$((i += 1))"
done
fail=0
for target in ship_file study_file study_overrides cli_options merge; do
  dict=fuzz/toml.dict
  [ "$target" = cli_options ] && dict=fuzz/cli.dict
  [ "$target" = merge ] && dict=fuzz/json.dict
  log="$BUILD_DIR/fuzz_$target.log"
  status=0
  "$BUILD_DIR/fuzz/fuzz_$target" "$BUILD_DIR/corpus/$target" -max_total_time="$SECONDS_PER_TARGET" -timeout=30 \
      -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 -artifact_prefix="$BUILD_DIR/$target-" -dict="$dict" >"$log" 2>&1 ||
    status=$?
  runs=$(grep -oE "stat::number_of_executed_units: *[0-9]+" "$log" | grep -oE "[0-9]+$" || echo "?")
  if [ "$status" -ne 0 ]; then
    echo "fuzz/run.sh: fuzz_$target FAILED (exit $status) after $runs executions; the end of $log:" >&2
    tail -60 "$log" >&2
    fail=1
  else
    echo "fuzz/run.sh: fuzz_$target: $runs executions in ${SECONDS_PER_TARGET} s, no crash, no sanitizer report"
  fi
done
exit "$fail"
