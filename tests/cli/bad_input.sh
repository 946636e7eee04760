#!/usr/bin/env bash
# Usage: bad_input.sh SHIPMAN FILE REGEX [COMMAND]
# The bad ship file (COMMAND predict, the default) or study file (COMMAND study) must fail
# with exit 1 and a message matching REGEX before anything runs, and write nothing: no
# output directory is created.
set -u
exe=$1; file=$2; regex=$3; command=${4:-predict}
out_dir=$(mktemp -d); trap 'rm -rf "$out_dir"' EXIT
out=$("$exe" "$command" "$file" -o "$out_dir/out" 2>&1); code=$?
fail() { printf '%s\n--- output:\n%s\n' "$1" "$out"; exit 1; }
[ "$code" -eq 1 ] || fail "expected exit 1, got $code"
printf '%s\n' "$out" | grep -Eq -- "$regex" || fail "message does not match /$regex/"
[ ! -e "$out_dir/out" ] || fail "an output directory was created for bad input"
printf '%s\n' "$out"
exit 0
