#!/usr/bin/env bash
# Usage: outputs.sh SHIPMAN MARINER DIVERGENT
# predict -o writes every output, all parseable, with no NaN; a divergent ship is reported
# as failed (exit 4) with its other maneuvers complete; an unwritable directory fails with
# exit 3 and leaves the previous outputs intact; a directory holding what shipman did not
# write is refused (docs/faults.md).
set -u
exe=$1; mariner=$2; divergent=$3
dir=$(mktemp -d); trap 'chmod -R u+w "$dir"; rm -rf "$dir"' EXIT
fail() { printf 'FAIL: %s\n' "$1"; exit 1; }

"$exe" predict "$mariner" -o "$dir/out" -q || fail "predict exited $?"
for f in report.txt results.json turning_+35.0.csv zigzag_20_20_starboard.csv spiral.csv; do
  [ -s "$dir/out/$f" ] || fail "missing $f"
done
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d['turning_parameters'])==16; assert len(d['spiral']['steps'])==53; assert d['zigzags'][0]['first_rudder_deg']==-20" "$dir/out/results.json" || fail "results.json content"
# Whole words: "provenance" holds the letters n-a-n.
grep -qiwE 'nan|inf|infinity' "$dir/out/results.json" "$dir/out"/*.csv && fail "NaN or inf in outputs"
head -1 "$dir/out/spiral.csv" | grep -q 't \[s\],rudder \[deg\]' || fail "CSV header without units"
ls -a "$dir/out" | grep -q '\.tmp-' && fail "temporary file left behind"

# Divergent ship: exit 4, results marked failed, nothing half-written.
"$exe" predict "$divergent" -o "$dir/div" -q 2>"$dir/div.err"; code=$?
[ "$code" -eq 4 ] || fail "divergent ship: expected exit 4, got $code"
grep -q 'failed' "$dir/div.err" || fail "divergent ship: no failure message"
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert all(r['run']['status']=='failed' for r in d['turning_parameters']); assert all(r['advance_90_m'] is None for r in d['turning_parameters'])" "$dir/div/results.json" || fail "divergent results not marked failed"
grep -qiwE 'nan|inf|infinity' "$dir/div/results.json" && fail "NaN in divergent results"

# Unwritable directory: exit 3, previous outputs intact.
cp "$dir/out/report.txt" "$dir/report.before"
if [ "$(id -u)" -ne 0 ]; then
  chmod a-w "$dir/out"
  "$exe" predict "$mariner" -o "$dir/out" -q --classic 2>"$dir/err"; code=$?
  [ "$code" -eq 3 ] || fail "unwritable: expected exit 3, got $code"
  cmp -s "$dir/out/report.txt" "$dir/report.before" || fail "previous report changed"
  chmod u+w "$dir/out"
fi
# Something shipman did not write inside a previous set (a directory where spiral.csv
# goes): the set is replaced whole, so the run is refused with exit 3, the entry named,
# and nothing replaced or removed.
mkdir -p "$dir/set" && "$exe" predict "$mariner" -o "$dir/set" -q --classic --no-plots || fail "set: first run failed"
cp "$dir/set/report.txt" "$dir/set.report.before"
rm "$dir/set/spiral.csv" && mkdir -p "$dir/set/spiral.csv/keep"
"$exe" predict "$mariner" -o "$dir/set" -q --no-plots 2>"$dir/err"; code=$?
[ "$code" -eq 3 ] || fail "blocked spiral.csv: expected exit 3, got $code"
grep -q 'cannot write .*set: it holds spiral.csv/, which shipman did not write' "$dir/err" || fail "blocked spiral.csv: no clear message: $(cat "$dir/err")"
cmp -s "$dir/set/report.txt" "$dir/set.report.before" || fail "blocked spiral.csv: report.txt was replaced"
[ -d "$dir/set/spiral.csv/keep" ] || fail "blocked spiral.csv: the directory in the way was removed"
ls -A "$dir" | grep -q 'staging' && fail "blocked spiral.csv: staging directory left behind"
# A user's directory is never replaced: -o naming a directory with other files, or the
# current directory, is refused (exit 3) and leaves them.
mkdir -p "$dir/mine" && echo "my notes" >"$dir/mine/notes.txt"
"$exe" predict "$mariner" -o "$dir/mine" -q 2>"$dir/err"; code=$?
[ "$code" -eq 3 ] || fail "user directory: expected exit 3, got $code"
grep -q 'it holds notes.txt, which shipman did not write' "$dir/err" || fail "user directory: no clear message: $(cat "$dir/err")"
[ "$(cat "$dir/mine/notes.txt")" = "my notes" ] && [ "$(ls -A "$dir/mine")" = notes.txt ] || fail "user directory changed"
(cd "$dir/mine" && "$exe" predict "$mariner" -o . -q 2>"$dir/err"); code=$?
[ "$code" -eq 3 ] || fail "-o .: expected exit 3, got $code"
grep -q 'it is the current directory' "$dir/err" || fail "-o .: no clear message: $(cat "$dir/err")"
[ "$(ls -A "$dir/mine")" = notes.txt ] || fail "-o . changed the directory"
# As root permissions do not stop writes: a path whose parent is a file cannot be created.
touch "$dir/afile"
"$exe" predict "$mariner" -o "$dir/afile/out" -q 2>"$dir/err"; code=$?
[ "$code" -eq 3 ] || fail "output under a file: expected exit 3, got $code"
grep -q 'cannot create output directory' "$dir/err" || fail "no clear message: $(cat "$dir/err")"
echo "outputs ok"
