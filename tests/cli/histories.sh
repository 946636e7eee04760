#!/usr/bin/env bash
# Usage: histories.sh SHIPMAN MARINER
# The CSV and results.json histories (docs/results.md section 5): one unit system per
# file, the step and phase columns of the spiral, pull-out and reverse-spiral files, the
# reverse spiral every 1 s by default, and --history-interval S|step, adaptive and classic.
set -u
exe=$1; mariner=$2
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail() { printf 'FAIL: %s\n' "$1"; exit 1; }
run() { "$exe" predict "$mariner" --no-plots -q --no-imo "$@" || fail "predict $* exited $?"; }

run -o "$dir/default"
run -o "$dir/i10" --history-interval 10
run -o "$dir/step" --history-interval step --no-spiral --no-pull-out
run -o "$dir/classic" --classic --no-spiral --no-reverse-spiral --no-pull-out
run -o "$dir/classic4" --classic --history-interval 4 --no-spiral --no-reverse-spiral --no-pull-out
python3 - "$dir" <<'PY' || fail "histories"
import csv, json, os, sys
d = sys.argv[1]
def rows(run, name):
    with open(os.path.join(d, run, name), newline="") as f:
        return list(csv.DictReader(f))
base = ["t [s]", "rudder [deg]", "advance [m]", "transfer [m]", "speed [m/s]", "heading [deg]",
        "yaw rate [deg/s]", "drift [deg]", "u [m/s]", "v [m/s]"]
def header(run, name):
    with open(os.path.join(d, run, name)) as f:
        return f.readline().rstrip("\n").split(",")
# One unit system per file: no knots beside metres per second.
for name, extra in [("turning_+35.0.csv", []), ("zigzag_20_20_starboard.csv", []), ("spiral.csv", ["step", "phase"]),
                    ("pull_out_+20.0.csv", ["phase"]), ("reverse_spiral.csv", ["step"])]:
    assert header("default", name) == base + extra, (name, header("default", name))
res = json.load(open(os.path.join(d, "default", "results.json")))
# Spiral: steps 1..53 in order, a "steady" window at the end of each steady step.
sp = rows("default", "spiral.csv")
steps = [int(r["step"]) for r in sp]
assert steps == sorted(steps) and steps[0] == 1 and steps[-1] == len(res["spiral"]["steps"]) == 53, steps[-1]
for k, s in enumerate(res["spiral"]["steps"], start=1):
    mine = [r for r in sp if int(r["step"]) == k]
    assert mine, k
    assert abs(float(mine[-1]["rudder [deg]"]) - s["rudder_deg"]) < 1e-9, (k, mine[-1]["rudder [deg]"], s["rudder_deg"])
    assert (mine[-1]["phase"] == "steady") == s["steady"], (k, mine[-1]["phase"])
    assert all(r["phase"] == "settling" for r in mine if float(r["t [s]"]) < float(mine[-1]["t [s]"]) - 10 - 1e-9), k
# Pull-out: "turn" until the release time, "release" after.
po = rows("default", "pull_out_+20.0.csv")
t_release = res["pull_outs"][0]["release_time_s"]
assert all((r["phase"] == "turn") == (float(r["t [s]"]) < t_release) for r in po)
assert po[0]["phase"] == "turn" and po[-1]["phase"] == "release"
# Reverse spiral: every 1 s by default, every step on request (larger), steps 1..N.
rv, rv_step = rows("default", "reverse_spiral.csv"), rows("step", "reverse_spiral.csv")
t = [float(r["t [s]"]) for r in rv]
assert all(abs(b - a - 1) < 1e-9 for a, b in zip(t, t[1:])), "not every 1 s"
assert len(rv_step) > 3 * len(rv), (len(rv_step), len(rv))
n_points = len(res["reverse_spiral"]["points"])
assert int(rv[0]["step"]) == 1 and int(rv[-1]["step"]) == n_points, (rv[-1]["step"], n_points)
# --history-interval 10: CSV and JSON at 0, 10, 20, ... to the end; the same values.
tc = rows("i10", "turning_+35.0.csv")
assert [float(r["t [s]"]) for r in tc] == [10.0 * k for k in range(len(tc))]
full = rows("default", "turning_+35.0.csv")
assert float(full[-1]["t [s]"]) - float(tc[-1]["t [s]"]) < 10
hist = json.load(open(os.path.join(d, "i10", "results.json")))["turning_circles"][0]["history"]
assert [h["t_s"] for h in hist] == [float(r["t [s]"]) for r in tc]
assert json.load(open(os.path.join(d, "i10", "results.json")))["options"]["history_interval_s"] == 10
# Where a recorded sample falls on the grid (t = 0), interval and full histories agree.
assert tc[0] == full[0]
# Classic: every 4th step, exactly the rows of the every-step history.
c1, c4 = rows("classic", "turning_+35.0.csv"), rows("classic4", "turning_+35.0.csv")
assert c4 == [r for r in c1 if float(r["t [s]"]) % 4 == 0], (len(c4), len(c1))
print("histories ok: spiral %d rows, reverse spiral %d rows (every step: %d)" % (len(sp), len(rv), len(rv_step)))
PY
echo "histories ok"
