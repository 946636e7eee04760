#!/usr/bin/env bash
# Usage: expect.sh EXIT_CODE REGEX COMMAND...
# Runs COMMAND; passes when it exits with EXIT_CODE and its stdout+stderr match REGEX
# (grep -E). Prints the output on failure.
set -u
want=$1; pattern=$2; shift 2
out=$("$@" 2>&1); code=$?
if [ "$code" -ne "$want" ]; then
  printf 'expected exit %s, got %s from: %s\n%s\n' "$want" "$code" "$*" "$out"; exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -- "$pattern"; then
  printf 'output does not match /%s/:\n%s\n' "$pattern" "$out"; exit 1
fi
printf '%s\n' "$out" | head -5
exit 0
