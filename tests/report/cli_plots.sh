#!/usr/bin/env bash
# Usage: cli_plots.sh MODE SHIPMAN MARINER
# The plots and report.html of `shipman predict SHIP -o DIR` (issue 3, docs/plots.md).
#   outputs         every plot file is written and valid (check_plots.py)
#   html            report.html renders in headless Chromium (check_report.py)
#   driver_missing  no PLplot cairo driver: exit 3, a clear message, the text outputs complete
#   blocked         a plot's name taken by a directory: exit 3, the message names it, the
#                   text outputs complete, the previous report.html untouched
set -u
mode=$1; exe=$2; mariner=$3
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail() { printf 'FAIL: %s\n' "$1"; exit 1; }
# The reports record the date and the command line (docs/results.md section 3.0): the
# date is fixed; the COMMAND line, which differs between the runs compared, is ignored.
export SOURCE_DATE_EPOCH=1700000000
same_report() { diff -q -I '^  COMMAND ' "$1" "$2" >/dev/null; }
figures="turning_circle_35 speed_turning zigzag_20_20_starboard zigzag_10_10_starboard speed_zigzag spiral spiral_l_over_r pull_out"
text_files="report.txt results.json turning_+35.0.csv zigzag_20_20_starboard.csv zigzag_10_10_starboard.csv spiral.csv"

# The text report as printed without -o: what report.txt must hold whatever the plots do.
"$exe" predict "$mariner" >"$dir/stdout.txt" || fail "predict to stdout exited $?"

case $mode in
outputs)
  "$exe" predict "$mariner" -o "$dir/out" 2>"$dir/err" || fail "predict -o exited $?: $(cat "$dir/err")"
  for f in $figures; do
    for ext in svg png pdf; do [ -s "$dir/out/$f.$ext" ] || fail "missing $f.$ext"; done
    grep -q " $f" "$dir/err" || fail "$f not listed on stderr: $(cat "$dir/err")"
  done
  [ -s "$dir/out/report.html" ] || fail "missing report.html"
  same_report "$dir/out/report.txt" "$dir/stdout.txt" || fail "report.txt differs from the report printed"
  python3 "$here/check_plots.py" "$dir/out" \
    --expect "turning_circle_35=35° port rudder|35° starboard rudder" \
    --expect "speed_turning=35° port rudder|35° starboard rudder" \
    --expect "zigzag_20_20_starboard=heading ψ|rudder angle δ" \
    --expect "spiral=rudder stepped down (from port)|rudder stepped up (from starboard)|reverse spiral (autopilot holds r)" \
    --expect "spiral_l_over_r=rudder stepped down (from port)|rudder stepped up (from starboard)" \
    --expect "pull_out=from 20° port rudder|from 20° starboard rudder" \
    --pixels turning_circle_35 --pixels spiral || fail "plot files"
  ;;
html)
  "$exe" predict "$mariner" -o "$dir/out" -q || fail "predict -o exited $?"
  python3 "$here/check_report.py" "$dir/out" \
    --heading "Contents" --heading "Ship data" --heading "X coefficients from resistance and propeller data" \
    --heading "Coefficients and stability" --heading "Turning circles" --heading "Zig-zag maneuvers" \
    --heading "Spiral" --heading "Pull-out tests" --heading "IMO manoeuvrability criteria" \
    --heading "Warnings" || fail "report.html"
  ;;
driver_missing)
  mkdir -p "$dir/empty_drivers"
  PLPLOT_DRV_DIR="$dir/empty_drivers" "$exe" predict "$mariner" -o "$dir/out" -q 2>"$dir/err"; code=$?
  [ "$code" -eq 3 ] || fail "expected exit 3 without PLplot drivers, got $code"
  grep -q 'PLplot driver "svgcairo" is not installed (Debian package plplot-driver-cairo' "$dir/err" \
    || fail "no clear message: $(cat "$dir/err")"
  grep -q 'report.txt, results.json and the CSV histories were written' "$dir/err" || fail "does not say what was written"
  for f in $text_files; do [ -s "$dir/out/$f" ] || fail "missing $f"; done
  same_report "$dir/out/report.txt" "$dir/stdout.txt" || fail "report.txt incomplete"
  python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$dir/out/results.json" || fail "results.json not valid"
  ls "$dir/out" | grep -qE '\.(svg|png|pdf|html)$' && fail "plot files written without drivers: $(ls "$dir/out")"
  ;;
blocked)
  mkdir -p "$dir/out/spiral.png"
  echo "previous report" >"$dir/out/report.html"
  "$exe" predict "$mariner" -o "$dir/out" -q 2>"$dir/err"; code=$?
  [ "$code" -eq 3 ] || fail "expected exit 3 when spiral.png cannot be written, got $code"
  grep -q 'spiral.png' "$dir/err" || fail "the message does not name the file: $(cat "$dir/err")"
  for f in $text_files; do [ -s "$dir/out/$f" ] || fail "missing $f"; done
  same_report "$dir/out/report.txt" "$dir/stdout.txt" || fail "report.txt incomplete"
  [ "$(cat "$dir/out/report.html")" = "previous report" ] || fail "report.html was replaced though the plots failed"
  ls -a "$dir/out" | grep -q '\.tmp-' && fail "temporary file left behind: $(ls -a "$dir/out")"
  ;;
*) fail "unknown mode $mode" ;;
esac
echo "$mode ok"
