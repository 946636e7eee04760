#!/usr/bin/env bash
# Usage: merge_forged.sh SHIPMAN STUDY
# `shipman merge` treats shards as untrusted input (issue 24 item 4; the fault trial of
# 2026-12-24, D11 and N11; docs/bad-input.md, "Shards and merge"). Three shards of STUDY
# (a Monte-Carlo of 8 samples) are forged one way at a time; each merge must exit 1 (bad
# input) or 3 (OUT refused) with a message naming the shard file and the case, and write
# no OUT. The genuine shards still merge.
set -u
exe=$1; study=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail() { printf 'FAIL: %s\n' "$1"; exit 1; }
for i in 0 1 2; do "$exe" study "$study" -o "$dir/s$i" --shard "$i/3" -q || fail "shard $i/3 exited $?"; done
cp -r "$dir/s1" "$dir/genuine"

# refused EXIT REGEX ARGS...: the merge exits EXIT, prints REGEX, and writes no $dir/out.
refused() {
  local code=$1 regex=$2; shift 2
  local out; out=$("$exe" merge "$@" 2>&1); local got=$?
  [ "$got" -eq "$code" ] || fail "merge $*: expected exit $code, got $got: $out"
  printf '%s\n' "$out" | grep -qE -- "$regex" || fail "merge $*: expected /$regex/, got: $out"
  [ -e "$dir/out" ] && fail "merge $*: a refused merge wrote $dir/out"
  return 0
}
# forge PYTHON: edits shard 1's study.json (j) afresh from the genuine one.
forge() {
  rm -rf "$dir/s1"; cp -r "$dir/genuine" "$dir/s1"
  python3 - "$dir/s1/study.json" "$1" <<'EOF'
import json, sys
path, code = sys.argv[1], sys.argv[2]
j = json.load(open(path))
exec(code)
json.dump(j, open(path, "w"), indent=1)
EOF
}
merge_plots() { refused "$1" "$2" "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/out" --plots svg -q; }
merge_no_plots() { refused "$1" "$2" "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/out" --no-plots -q; }

# D11: results_file out of the shard (it went into the merged study.json; with plots the
# merge opened /etc/passwd).
for path in ../../../../../../etc/passwd /etc/passwd cases/../../s0/study.json; do
  forge "j['cases'][0]['results_file'] = '$path'"
  merge_no_plots 1 "s1/study.json: cases\[0\].results_file: not a shipman study.json: expected \"cases/0001_sample_1/results.json\""
  merge_plots 1 "expected \"cases/0001_sample_1/results.json\""
done
# D11: bogus case indices (10^12, -1 and 1.5 merged with exit 0).
for index in 1000000000000 -1 1.5 9 '"1"'; do
  forge "j['cases'][0]['index'] = $index"
  merge_no_plots 1 "s1/study.json: cases\[0\].index: not a shipman study.json: expected a whole number from 0 to 8, found"
done
forge "j['cases'][0]['index'] = 2"
merge_no_plots 1 "case 2 is not in shard 1/3"
# A name or role that is not the study's case of that index.
forge "j['cases'][0]['name'] = 'sample 9'"
merge_no_plots 1 "cases\[0\]: not a shipman study.json: case 1 of this Monte-Carlo study \(8 samples per point\) is the sample \"sample 1\""
forge "j['cases'][0]['role'] = 'nominal'"
merge_no_plots 1 "found \"sample 1\" of role nominal"
# Every case once: a case dropped, a case twice (in the same shard).
forge "j['cases'].pop()"
merge_no_plots 1 "cases are missing \(7\)"
forge "j['cases'].append(j['cases'][0])"
merge_no_plots 1 "case 1 \(\"sample 1\"\) is also in .*s1/study.json"
# Bounds: a huge string, a case count past the study's, a deep nesting, a study.json too big
# to read is told by the file size (not tested: 1 GiB).
forge "j['cases'][0]['message'] = 'x' * 2000000"
merge_no_plots 1 "cases\[0\].message: not a shipman study.json: a string of 2000000 bytes; at most 1048576"
forge "j['total_cases'] = 10**7"
merge_no_plots 1 "total_cases: not a shipman study.json: expected a whole number from 0 to 1000000"
forge "v = []
for _ in range(100): v = [v]
j['title'] = v"
merge_no_plots 1 "s1/study.json: arrays and objects nested more than 64 deep"
# Symlinks out of the shard: a case's results.json, study.json itself.
forge "pass"
rm "$dir/s1/cases/0001_sample_1/results.json"
ln -s /etc/passwd "$dir/s1/cases/0001_sample_1/results.json"
merge_plots 1 "s1/cases/0001_sample_1/results.json: .*case 1 \"sample 1\".* names a file outside the shard directory"
merge_no_plots 1 "names a file outside the shard directory"
forge "pass"
rm "$dir/s1/study.json"
ln -s "$dir/genuine/study.json" "$dir/s1/study.json"
merge_no_plots 1 "s1/study.json: .*names a file outside the shard directory"
# D11: a shard without cases/ merged with --no-plots, exit 0.
forge "pass"
rm -r "$dir/s1/cases"
merge_no_plots 1 "s1/cases/0001_sample_1/results.json: cannot open: no such file"
# N11: OUT inside a shard (also through .. and a symlink), or holding one.
forge "pass"
refused 3 "cannot write .*s0/cases/x: it is inside the shard directory .*s0 being merged" \
  "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/s0/cases/x" --no-plots -q
[ -e "$dir/s0/cases/x" ] && fail "N11: a set was written inside shard 0"
refused 3 "it is inside the shard directory" "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/s2/../s0/cases" --no-plots -q
ln -s "$dir/s0/cases" "$dir/link"
refused 3 "it is inside the shard directory" "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/link/x" --no-plots -q
refused 3 "it is one of the shard directories" "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/s1" --no-plots -q
mkdir "$dir/all" && mv "$dir/s2" "$dir/all/s2"
refused 3 "it holds the shard directory" "$dir/s0" "$dir/s1" "$dir/all/s2" -o "$dir/all" --no-plots -q
mv "$dir/all/s2" "$dir/s2"
# The overlays' results.json are read within half SHIPMAN_MEMORY_LIMIT_GB (here 500 bytes).
SHIPMAN_MEMORY_LIMIT_GB=0.000001 refused 1 "results.json: the overlays of case 0 \"nominal\" would take the cases' results.json read for the plots past the bound" \
  "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/out" --plots svg -q
# A merged study.json names files of other directories: not a shard.
"$exe" merge "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/merged" --no-plots -q || fail "the genuine shards did not merge: exit $?"
"$exe" merge "$dir/s0" "$dir/s1" "$dir/s2" -o "$dir/merged2" --plots svg -q || fail "the genuine shards did not merge with plots"
refused 1 "merged study.json names the files of other directories: merge the shards themselves" "$dir/merged" -o "$dir/out" -q
exit 0
