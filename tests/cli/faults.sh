#!/usr/bin/env bash
# Usage: faults.sh MODE SHIPMAN MARINER STUDY_FILE
# The faults of docs/faults.md, one mode per ctest:
#   stdout      predict (text, --json), imo, check and study --list into /dev/full and into
#               a closed standard output: a message and exit 3
#   concurrent  a second run into a directory that a run is writing: refused, exit 3, the
#               first run's set whole
#   full_disk   predict -o and study -o on a full filesystem (a small tmpfs): exit 3, the
#               previous set unchanged, no staging directory left
#   read_only   predict -o into a set on a read-only filesystem (tmpfs remounted): exit 3
# full_disk and read_only mount a tmpfs, which needs root (or CAP_SYS_ADMIN); without it
# they are skipped (exit 77).
set -u
mode=$1; exe=$2; mariner=$3; study=$4
dir=$(mktemp -d)
cleanup() { mountpoint -q "$dir/mnt" 2>/dev/null && umount "$dir/mnt"; rm -rf "$dir"; }
trap cleanup EXIT
fail() { printf 'FAIL: %s\n' "$1"; exit 1; }
snapshot() { (cd "$1" && find . -print0 | sort -z | xargs -0 -I{} sh -c 'if [ -f "{}" ]; then md5sum "{}"; else echo "{}"; fi'); }
quick="--no-spiral --no-reverse-spiral --no-pull-out --no-imo"
small_tmpfs() {  # small_tmpfs SIZE: a tmpfs at $dir/mnt, or skip
  mkdir -p "$dir/mnt"
  if ! mount -t tmpfs -o size="$1" tmpfs "$dir/mnt" 2>"$dir/mount.err"; then
    echo "SKIP: cannot mount a tmpfs here (needs root or CAP_SYS_ADMIN): $(cat "$dir/mount.err")"
    exit 77
  fi
}
study_copy() {  # a copy of the study file whose base ship file is found from anywhere
  sed "s|^base = .*|base = \"$mariner\"|" "$study" >"$dir/study.toml"
}

case $mode in
stdout)
  for args in "predict $mariner $quick" "predict $mariner $quick --json" "imo $mariner" "imo $mariner --json" \
              "check $mariner" "study $study --list"; do
    # shellcheck disable=SC2086
    "$exe" $args >/dev/full 2>"$dir/err"; code=$?
    [ "$code" -eq 3 ] || fail "$args > /dev/full: expected exit 3, got $code"
    grep -q 'cannot write standard output: No space left on device' "$dir/err" || fail "$args > /dev/full: $(cat "$dir/err")"
    # shellcheck disable=SC2086
    "$exe" $args >&- 2>"$dir/err"; code=$?
    [ "$code" -eq 3 ] || fail "$args >&-: expected exit 3, got $code"
    grep -q 'cannot write standard output: Bad file descriptor' "$dir/err" || fail "$args >&-: $(cat "$dir/err")"
    # shellcheck disable=SC2086
    "$exe" $args >/dev/null 2>"$dir/err" || fail "$args > /dev/null exited $?: $(cat "$dir/err")"
  done
  ;;
concurrent)
  # A long run (tiny steps) holds the directory from its start; a second is refused.
  "$exe" predict "$mariner" $quick -q -o "$dir/p/out" || fail "first run exited $?"
  before=$(snapshot "$dir/p/out")
  "$exe" predict "$mariner" --max-step 0.05 --no-spiral --no-reverse-spiral --no-plots -q -o "$dir/p/out" &
  first=$!
  for _ in $(seq 100); do ls -A "$dir/p" | grep -q '^\.out\.staging-' && break; sleep 0.05; done
  "$exe" predict "$mariner" $quick -q -o "$dir/p/out" 2>"$dir/err"; code=$?
  [ "$code" -eq 3 ] || fail "second run: expected exit 3, got $code"
  grep -q 'another shipman run is writing it' "$dir/err" || fail "second run: no clear message: $(cat "$dir/err")"
  [ "$(snapshot "$dir/p/out")" = "$before" ] || fail "the refused run changed the set"
  wait "$first" || fail "the first run exited $?"
  [ -s "$dir/p/out/pull_out_+20.0.csv" ] || fail "the first run's set is not in place"
  [ "$(ls -A "$dir/p")" = "$(printf '.out.lock\nout')" ] || fail "left beside the set: $(ls -A "$dir/p")"
  ;;
full_disk)
  small_tmpfs 6m
  "$exe" predict "$mariner" $quick --no-plots -q -o "$dir/mnt/out" || fail "first run exited $?"
  before=$(snapshot "$dir/mnt/out")
  "$exe" predict "$mariner" -q -o "$dir/mnt/out" 2>"$dir/err"; code=$?
  [ "$code" -eq 3 ] || fail "predict on a full disk: expected exit 3, got $code"
  grep -q 'No space left on device' "$dir/err" || fail "predict: no clear message: $(cat "$dir/err")"
  grep -q 'nothing was replaced' "$dir/err" || fail "predict: does not say nothing was replaced: $(cat "$dir/err")"
  grep -q 'staging' "$dir/err" && fail "predict: the message names the staging directory: $(cat "$dir/err")"
  [ "$(snapshot "$dir/mnt/out")" = "$before" ] || fail "predict: the previous set changed"
  [ "$(ls -A "$dir/mnt")" = "$(printf '.out.lock\nout')" ] || fail "predict: left: $(ls -A "$dir/mnt")"
  # A study that fills the disk while its cases run.
  study_copy
  umount "$dir/mnt" && mount -t tmpfs -o size=300k tmpfs "$dir/mnt" || fail "remount"
  sed -i 's/^histories = false/histories = true/' "$dir/study.toml"
  "$exe" study "$dir/study.toml" -q -j 1 -o "$dir/mnt/st" 2>"$dir/err"; code=$?
  [ "$code" -eq 3 ] || fail "study on a full disk: expected exit 3, got $code: $(cat "$dir/err")"
  grep -q 'No space left on device' "$dir/err" || fail "study: no clear message: $(cat "$dir/err")"
  [ "$(ls -A "$dir/mnt")" = ".st.lock" ] || fail "study: left: $(ls -A "$dir/mnt")"
  ;;
read_only)
  small_tmpfs 20m
  "$exe" predict "$mariner" $quick --no-plots -q -o "$dir/mnt/out" || fail "first run exited $?"
  before=$(snapshot "$dir/mnt/out")
  mount -o remount,ro "$dir/mnt" || fail "remount read-only"
  "$exe" predict "$mariner" $quick -q -o "$dir/mnt/out" 2>"$dir/err"; code=$?
  [ "$code" -eq 3 ] || fail "read-only: expected exit 3, got $code"
  grep -q 'Read-only file system' "$dir/err" || fail "read-only: no clear message: $(cat "$dir/err")"
  [ "$(snapshot "$dir/mnt/out")" = "$before" ] || fail "read-only: the set changed"
  ;;
*) fail "unknown mode $mode" ;;
esac
echo "$mode ok"
