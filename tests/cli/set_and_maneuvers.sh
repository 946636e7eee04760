#!/usr/bin/env bash
# Usage: set_and_maneuvers.sh SHIPMAN MARINER
# `--set KEY=VALUE` gives the same results as the ship file edited by hand (predict and
# imo; a scalar, a quantity without TOML quotes, a table that sets only the keys it names,
# an array element); `--maneuvers` runs exactly the families named, a family named but
# absent from the file runs its 1965 standard set, and the old --no-* flags still work.
set -u
exe=$1; mariner=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail() { printf 'FAIL: %s\n' "$1"; exit 1; }
# Two results.json alike but for their provenance (the file's name and SHA-256, the
# command line and the date differ by design: docs/results.md section 3.0) and where their
# warnings place a value (the file's line, or --set).
same_json() {
  python3 -c 'import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
for d in (a, b):
    d.pop("provenance", None)
    d["warnings"] = [w.split(": ", 1)[-1] for w in d.get("warnings", [])]
sys.exit(0 if a == b else 1)' "$1" "$2"
}
quick=(--maneuvers turning,zigzag,pull-out --turning-rudders 35)

# A quantity, unquoted for TOML: the same as editing the file.
sed 's#^rate = "3.0 deg/s"#rate = "1.5 deg/s"#' "$mariner" > "$dir/slow.toml"
cmp -s "$mariner" "$dir/slow.toml" && fail "sed did not change steering.rate"
"$exe" predict "$mariner" "${quick[@]}" --json --set 'steering.rate=1.5 deg/s' > "$dir/set.json" || fail "predict --set exited $?"
"$exe" predict "$dir/slow.toml" "${quick[@]}" --json > "$dir/edited.json" || fail "predict (edited) exited $?"
sed -i 's#'"$dir"'/slow.toml#'"$mariner"'#g' "$dir/edited.json"  # the file's name, if it is recorded
same_json "$dir/set.json" "$dir/edited.json" || fail "--set steering.rate differs from the edited file"
"$exe" predict "$mariner" "${quick[@]}" --json > "$dir/plain.json"
same_json "$dir/set.json" "$dir/plain.json" && fail "--set steering.rate changed nothing"

# A table value sets the keys it names and leaves the rest of the section.
sed -e 's#^NRDOT = 82.9#NRDOT = 75.0#' -e 's#^NV  *= .*#NV = -300.0#' "$mariner" > "$dir/coef.toml"
grep -q '^NRDOT = 75.0' "$dir/coef.toml" && grep -q '^NV = -300.0' "$dir/coef.toml" || fail "sed did not change the coefficients"
"$exe" predict "$mariner" "${quick[@]}" --json --set 'coefficients={ NRDOT = 75.0, NV = -300.0 }' > "$dir/set.json" || fail "table --set exited $?"
"$exe" predict "$dir/coef.toml" "${quick[@]}" --json > "$dir/edited.json"
sed -i 's#'"$dir"'/coef.toml#'"$mariner"'#g' "$dir/edited.json"
same_json "$dir/set.json" "$dir/edited.json" || fail "--set coefficients={...} differs from the edited file"

# imo takes --set too.
"$exe" imo "$mariner" --json --set 'steering.rate="1.5 deg/s"' > "$dir/imo_set.json" || fail "imo --set exited $?"
"$exe" imo "$dir/slow.toml" --json > "$dir/imo_edited.json"
same_json "$dir/imo_set.json" "$dir/imo_edited.json" || fail "imo --set differs from the edited file"

# --maneuvers: exactly the families named.
families() {  # results.json on stdin -> "turning zigzag ..." of the families that ran
  python3 -c '
import json, sys
d = json.load(sys.stdin)
ran = [("turning", bool(d["turning_parameters"] or d["turning_circles"])), ("zigzag", bool(d["zigzags"])),
       ("spiral", d.get("spiral") is not None), ("reverse-spiral", d.get("reverse_spiral") is not None),
       ("pull-out", bool(d["pull_outs"])), ("imo", d.get("imo") is not None)]
print(" ".join(n for n, r in ran if r))'
}
got=$("$exe" predict "$mariner" --maneuvers turning,zigzag,spiral --json | families)
[ "$got" = "turning zigzag spiral" ] || fail "--maneuvers turning,zigzag,spiral ran: $got"
got=$("$exe" predict "$mariner" --maneuvers reverse-spiral,pull-out,imo --json | families)
[ "$got" = "reverse-spiral pull-out imo" ] || fail "--maneuvers reverse-spiral,pull-out,imo ran: $got"
# The same as the seven flags it replaces.
"$exe" predict "$mariner" --turning-rudders 35 --turning-circle 35 --no-spiral --no-imo --no-pull-out --no-reverse-spiral --json | families > "$dir/flags.txt"
[ "$(cat "$dir/flags.txt")" = "turning zigzag" ] || fail "the --no-* flags ran: $(cat "$dir/flags.txt")"
# A family named but absent from the maneuvers runs its 1965 standard set: a file whose
# [maneuvers] holds imo = false alone (set with --set) runs nothing, and with --maneuvers
# spiral the spiral of a file without [maneuvers] (the standard set's).
sed '/^\[maneuvers\]/,$d' "$mariner" > "$dir/standard.toml"
grep -q maneuvers "$dir/standard.toml" && fail "sed left [maneuvers]"
got=$("$exe" predict "$dir/standard.toml" --set maneuvers.imo=false --json | families)
[ -z "$got" ] || fail "[maneuvers] imo = false alone ran: $got"
"$exe" predict "$dir/standard.toml" --set maneuvers.imo=false --maneuvers spiral --json > "$dir/spiral.json"
[ "$(families < "$dir/spiral.json")" = "spiral" ] || fail "--maneuvers spiral over an empty [maneuvers] ran: $(families < "$dir/spiral.json")"
"$exe" predict "$dir/standard.toml" --maneuvers spiral --json > "$dir/spiral_standard.json"
same_json "$dir/spiral.json" "$dir/spiral_standard.json" || fail "the filled-in spiral is not the standard set's"
echo "ok"
