#!/usr/bin/env bash
# An interrupt while a large output set is being written stops the run at once: signals are
# held back only around the commit's swap, never while files are written (docs/faults.md).
# Usage: sigint_long_write.sh SHIPMAN SHIP_FILE
set -euo pipefail
exe=$1 ship=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dir=$tmp/out
# A zig-zag of 4000 s at 0.01 s steps: 400000 history rows, about 130 MB of results.json
# and 80 MB of CSV, written after the (short) computing. Job control on, or bash starts
# the background job with SIGINT ignored.
set -m
"$exe" predict "$ship" --classic --step 0.01 --maneuvers zigzag --zigzag 20/20/port/4000 --no-plots -q -o "$dir" &
pid=$!
seen=0
for _ in $(seq 1 12000); do  # up to 120 s: wait until results.json is being written
  if compgen -G "$tmp/.out.staging-*/.results.json.tmp-*" >/dev/null; then seen=1; break; fi
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.01
done
[ "$seen" = 1 ] || { echo "FAIL: never saw results.json being written"; exit 1; }
kill -INT "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq 130 ] || { echo "FAIL: expected exit 130 (ended by SIGINT), found $status"; exit 1; }
# Ended while writing: no text file of the set reached its name (held-back signals would
# have let every file be written and renamed first), and DIR was never created.
staging=$(compgen -G "$tmp/.out.staging-*" | head -1)
named=$(ls "$staging" | grep -E '^(results\.json|zigzag_.*\.csv)$' || true)
[ -z "$named" ] || { echo "FAIL: the interrupt waited for the files to be written: $named"; exit 1; }
[ ! -e "$dir" ] || { echo "FAIL: $dir exists after an interrupted first run"; exit 1; }
"$exe" predict "$ship" --maneuvers turning --turning-rudders 35 --no-plots -q -o "$dir"
[ "$(ls -A "$tmp")" = "$(printf '.out.lock\nout')" ] || { echo "FAIL: the next run left: $(ls -A "$tmp")"; exit 1; }
echo "OK: an interrupt during the writing stopped the run at once; the next run cleaned up"
