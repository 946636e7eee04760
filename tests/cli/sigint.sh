#!/usr/bin/env bash
# An interrupted run leaves the previous outputs intact, and the next run removes what it
# left beside them (docs/faults.md).
# Usage: sigint.sh SHIPMAN SHIP_FILE
set -euo pipefail
exe=$1 ship=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dir=$tmp/out
"$exe" predict "$ship" --no-imo --no-spiral --no-reverse-spiral --no-pull-out -q -o "$dir"
before=$(cd "$dir" && ls -A | sort && cat report.txt results.json | md5sum)

# A long run (tiny steps) with other outputs, interrupted while it computes. Job control
# on, or bash starts the background job with SIGINT ignored. Its histories could take up
# to 2.3 GB (docs/cli.md#work-and-memory-bounds; it uses far less): the limit is raised all the same.
set -m
SHIPMAN_MEMORY_LIMIT_GB=16 "$exe" predict "$ship" --max-step 0.01 --no-spiral --no-reverse-spiral -q -o "$dir" &
pid=$!
sleep 1
kill -INT "$pid"
status=0
wait "$pid" || status=$?
if [ "$status" -ne 130 ]; then
  echo "FAIL: expected the run to be ended by SIGINT (exit 130), found exit $status (too short a run?)"
  exit 1
fi
after=$(cd "$dir" && ls -A | sort && cat report.txt results.json | md5sum)
if [ "$before" != "$after" ]; then
  echo "FAIL: the outputs changed or a temporary file was left:"
  ls -A "$dir"
  exit 1
fi
extra=$(ls -A "$tmp" | grep -vxE 'out|\.out\.lock|\.out\.staging-.{6}' || true)
[ -z "$extra" ] || { echo "FAIL: unexpected entries beside the set: $extra"; exit 1; }
"$exe" predict "$ship" --no-imo --no-spiral --no-reverse-spiral --no-pull-out -q -o "$dir"
[ "$(ls -A "$tmp")" = "$(printf '.out.lock\nout')" ] || { echo "FAIL: the next run left: $(ls -A "$tmp")"; exit 1; }
echo "OK: interrupted run (exit $status) left the previous outputs intact; the next run cleaned up"
