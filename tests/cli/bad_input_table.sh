#!/usr/bin/env bash
# Prints docs/bad-input.md's tables from the program's actual messages:
#   tests/cli/bad_input_table.sh build/shipman > docs/bad-input.table.md
# Each row is also a test in tests/CMakeLists.txt (cli.bad.*, cli.bad_*, cli.warn_*).
set -u
exe=$1
cd "$(dirname "$0")/../.."
row() {  # what, command...
  local what=$1; shift
  local out code
  out=$("$@" 2>&1); code=$?
  out=$(printf '%s' "$out" | grep -v '^shipman: bad input:$' | sed 's/|/\\|/g' | sed 's/$/<br>/' | tr -d '\n' | sed 's/<br>$//')
  local cmd="$*"
  printf '| %s | `shipman %s` | %s | %s |\n' "$what" "${cmd#"$exe "}" "$code" "$out"
}
echo "| bad input | command | exit | message |"
echo "|---|---|---|---|"
for f in tests/cli/bad/*.toml; do
  case $f in *divergent*|*warn_*) continue ;; esac
  name=$(basename "$f" .toml)
  row "${name//_/ }" "$exe" predict "$f"
done
echo
echo "| suspicious input | command | exit | warning |"
echo "|---|---|---|---|"
for f in tests/cli/bad/warn_*.toml; do
  row "$(basename "$f" .toml | sed 's/warn_//; s/_/ /g')" "$exe" check "$f"
done
echo
echo "| bad study file | command | exit | message |"
echo "|---|---|---|---|"
for f in tests/study/bad/*.toml; do
  row "$(basename "$f" .toml | sed 's/_/ /g')" "$exe" study "$f" -o /tmp/shipman-bad-study-table
done
rm -rf /tmp/shipman-bad-study-table
echo
echo "| bad option | command | exit | message |"
echo "|---|---|---|---|"
m=data/ships/mariner.toml
row "zig-zag syntax" "$exe" predict $m --zigzag 20x20
row "zig-zag side" "$exe" predict $m --zigzag 20/20/sideways
row "spiral angles" "$exe" predict $m --spiral-dsm 25,0,-25
row "spiral steps" "$exe" predict $m --spiral-dsmd 4,1,5
row "rudder beyond the gear" "$exe" predict $m --turning-rudders 50
row "pull-out at 0" "$exe" predict $m --pull-out 0
row "reverse spiral step" "$exe" predict $m --reverse-spiral -0.5,0.5,0
row "tolerance" "$exe" predict $m --rtol 0
row "history interval" "$exe" predict $m --history-interval often
row "history interval, classic" "$exe" predict $m --classic --history-interval 2.5
row "not a finite number" "$exe" predict $m --pull-out nan
row "beyond a double" "$exe" predict $m --turning-circle 1e400
row "zig-zag heading" "$exe" predict $m --zigzag 20/inf
row "zig-zag empty field" "$exe" predict $m --zigzag 20/20/port/
row "too much memory (step)" "$exe" predict $m --classic --step 0.001
row "too much memory (duration)" "$exe" predict $m --zigzag 20/20/port/1e7
row "unknown option" "$exe" predict $m --frobnicate
row "missing file" "$exe" predict /nonexistent.toml
row "--set value" "$exe" predict $m "--set=steering.rate=-2 deg/s"
row "--set key" "$exe" predict $m --set coefficients.NRDTO=70
row "--set form" "$exe" predict $m --set coefficients.NRDOT
row "--set index" "$exe" predict $m "--set=maneuvers.zigzag[5].rudder_deg=10"
row "--set option" "$exe" predict $m --set options.rtol=0
row "--maneuvers name" "$exe" predict $m --maneuvers turning,zigzg
row "--maneuvers and --no-*" "$exe" predict $m --maneuvers spiral --no-spiral
row "--maneuvers without a family's option" "$exe" predict $m --maneuvers turning --zigzag 10/10
row "mistyped subcommand" "$exe" predct $m
row "mistyped option" "$exe" predict $m --rtl 1e-6
echo
echo "| numerical fault | command | exit | message |"
echo "|---|---|---|---|"
row "diverging ship (a wrong-sign coefficient)" "$exe" predict tests/cli/bad/divergent.toml --no-spiral --no-imo -o /tmp/shipman-bad-input-table
row "diverging ship, checked" "$exe" check tests/cli/bad/divergent.toml
row "a coefficient of 1e308" "$exe" predict tests/cli/bad/divergent_huge.toml -o /tmp/shipman-bad-input-table
row "a coefficient of 1e308, checked" "$exe" check tests/cli/bad/divergent_huge.toml
rm -rf /tmp/shipman-bad-input-table
