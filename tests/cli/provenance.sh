#!/usr/bin/env bash
# Usage: provenance.sh SHIPMAN SHIP
# Every output of `predict -o` records the version, the date, the ship file with its
# SHA-256, the command line and the integrator (docs/results.md section 3.0); with
# SOURCE_DATE_EPOCH set, two runs with the same command write identical files.
set -u
exe=$1; ship=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail() { printf 'FAIL: %s\n' "$1"; exit 1; }
export SOURCE_DATE_EPOCH=1700000000
for run in a b; do
  "$exe" predict "$ship" --no-pull-out -o "$dir/$run" -q 2>/dev/null || fail "predict -o exited $?"
done
# The second run is into its own directory: the command lines differ there only.
for f in results.json report.txt; do
  diff -q -I '"command_line":' -I '^  COMMAND ' "$dir/a/$f" "$dir/b/$f" >/dev/null || fail "$f differs between two runs"
done
sha=$(sha256sum "$ship" | cut -d' ' -f1)
version=$("$exe" --version | sed 's/^shipman //')
j=$dir/a/results.json
grep -q "\"ship_file_sha256\": \"$sha\"" "$j" || fail "results.json: no ship_file_sha256 $sha"
grep -q "\"ship_file\": \"$ship\"" "$j" || fail "results.json: no ship_file"
grep -q "\"shipman_version\": \"$version\"" "$j" || fail "results.json: no shipman_version $version"
grep -q '"date_utc": "2023-11-14T22:13:20Z"' "$j" || fail "results.json: date ignores SOURCE_DATE_EPOCH"
grep -q '"command_line": ".*predict .* -o .*/a -q"' "$j" || fail "results.json: no command_line"
grep -q '"rel_tol":' "$j" || fail "results.json: no tolerance"
r=$dir/a/report.txt
grep -q "^  SHA-256         $sha\$" "$r" || fail "report.txt: no SHA-256"
grep -q "^  SHIPMAN         $version\$" "$r" || fail "report.txt: no version"
grep -q "^  INTEGRATOR      adaptive Dormand-Prince 5(4), rel_tol" "$r" || fail "report.txt: no integrator"
h=$dir/a/report.html
grep -q '<section id="provenance">' "$h" || fail "report.html: no provenance section"
grep -q "$sha" "$h" || fail "report.html: no SHA-256"
exit 0
