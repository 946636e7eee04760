#!/usr/bin/env python3
"""Kills `predict -o DIR` and `study -o DIR` at random instants (docs/faults.md).

Usage: random_kill.py SHIPMAN MARINER STUDY_TEMPLATE TRIALS [SEED]

Two known-good sets of each command are made from different inputs (A and B). Then, over
TRIALS trials per command, DIR holding one of them, a run writing the other is started and
sent SIGKILL or SIGINT (alternately) after a random delay: for half the trials anywhere
in a run's duration, for the other half around its end, where the swap happens. After each trial DIR must hold exactly set A or set B, complete (every entry its
manifest lists, nothing else; JSON files parse; the CSV files byte for byte as in the
reference), and its parent nothing but DIR, the lock file and leftovers of the killed
run, which the next run must remove. How many trials left the old set and how many the
new one is printed (both should occur).
"""
import hashlib
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import time

shipman, mariner, study_template, trials = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
rng = random.Random(int(sys.argv[5]) if len(sys.argv) > 5 else None)
work = tempfile.mkdtemp(prefix="shipman-random-kill-")
failures = []


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def entries(d):
    out = []
    for root, dirs, files in os.walk(d):
        rel = os.path.relpath(root, d)
        for n in dirs:
            out.append(os.path.normpath(os.path.join(rel, n)) + "/")
        for n in files:
            out.append(os.path.normpath(os.path.join(rel, n)))
    return sorted(out)


def signature(d, deterministic):
    """What must match a reference: every entry's name, and the bytes of the files whose
    content does not depend on when the run was made."""
    sig = []
    for e in entries(d):
        if e.endswith("/") or not deterministic(e):
            sig.append(e)
        else:
            with open(os.path.join(d, e), "rb") as f:
                sig.append(e + " " + hashlib.md5(f.read()).hexdigest())
    return sig


def check_complete(d):
    """DIR is a whole set: its manifest lists exactly what it holds; files are complete."""
    manifest = os.path.join(d, ".shipman-output")
    if not os.path.isfile(manifest):
        return "no manifest"
    with open(manifest) as f:
        lines = f.read().splitlines()
    if not lines or lines[0] != "shipman output set" or "entries:" not in lines:
        return "manifest incomplete"
    listed = sorted(lines[lines.index("entries:") + 1:])
    present = [e for e in entries(d) if e != ".shipman-output"]
    if listed != present:
        return "holds %s, manifest lists %s" % (sorted(set(present) - set(listed)), sorted(set(listed) - set(present)))
    for e in present:
        if e.endswith(".json"):
            try:
                with open(os.path.join(d, e)) as f:
                    json.load(f)
            except ValueError as x:
                return "%s is not whole JSON: %s" % (e, x)
        if e.endswith(".html"):
            with open(os.path.join(d, e), "rb") as f:
                if not f.read().rstrip().endswith(b"</html>"):
                    return e + " is cut short"
    return None


def leftovers(parent, name):
    allowed = {name, "." + name + ".lock"}
    extra = [n for n in os.listdir(parent) if n not in allowed]
    bad = [n for n in extra if not (n.startswith("." + name + ".staging-") or n.startswith("." + name + ".old-"))]
    return extra, bad


def run_to_end(args):
    r = subprocess.run([shipman] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        fail("%s exited %d: %s" % (" ".join(args), r.returncode, r.stderr))


def trial_series(label, command_a, command_b, deterministic):
    parent = os.path.join(work, label)
    os.mkdir(parent)
    target = os.path.join(parent, "out")
    refs = {}
    durations = []
    for key, command in (("A", command_a), ("B", command_b)):
        ref = os.path.join(work, label + "-ref-" + key)
        start = time.monotonic()
        run_to_end(command + ["-o", ref])
        durations.append(time.monotonic() - start)
        refs[key] = signature(ref, deterministic)
    if refs["A"] == refs["B"]:
        fail(label + ": the two reference sets are not told apart")
    start = time.monotonic()
    run_to_end(command_a + ["-o", target])
    durations.append(time.monotonic() - start)
    duration = sorted(durations)[1]  # the median of three
    holds = "A"
    outcomes = {"old": 0, "new": 0}
    for k in range(trials):
        nxt = "B" if holds == "A" else "A"
        sig = signal.SIGKILL if k % 2 == 0 else signal.SIGINT
        # Half the kills anywhere in the run, half around its end, where the swap is.
        # (a run's duration varies on a loaded machine: the second window is wide).
        delay = rng.uniform(0, duration) if k % 4 < 2 else rng.uniform(0.7 * duration, 1.8 * duration)
        p = subprocess.Popen([shipman] + (command_b if nxt == "B" else command_a) + ["-o", target],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        p.send_signal(sig)
        code = p.wait()
        what = "%s trial %d (%s after %.3f s, exit %d)" % (label, k, signal.Signals(sig).name, delay, code)
        problem = check_complete(target) if os.path.isdir(target) else "DIR is missing"
        if problem:
            fail(what + ": " + problem)
        now = signature(target, deterministic)
        if now == refs[holds]:
            outcomes["old"] += 1
        elif now == refs[nxt]:
            outcomes["new"] += 1
            holds = nxt
        else:
            fail(what + ": DIR holds neither set A nor set B")
        if code == 0 and now != refs[nxt]:
            fail(what + ": the run exited 0 but DIR does not hold its set")
        _, bad = leftovers(parent, "out")
        if bad:
            fail(what + ": unexpected entries beside DIR: %s" % bad)
    # The next complete run removes what the killed ones left.
    run_to_end((command_b if holds == "A" else command_a) + ["-o", target])
    extra, _ = leftovers(parent, "out")
    if extra:
        fail(label + ": the next run left %s beside DIR" % extra)
    print("%s: %d trials, %.2f s a run: %d left the previous set, %d the new one" %
          (label, trials, duration, outcomes["old"], outcomes["new"]))
    if outcomes["old"] == 0 or outcomes["new"] == 0:
        print("note: %s: the kills did not land on both sides of the swap this time" % label)


def study_file(name, seed):
    with open(study_template) as f:
        text = f.read()
    text = text.replace('base = "../../data/ships/mariner.toml"', 'base = "%s"' % mariner)
    text = text.replace("seed = 42", "seed = %d" % seed).replace("count = 8", "count = 4")
    text = text.replace("plots = []", 'plots = ["svg"]')
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


try:
    quick = ["--no-spiral", "--no-reverse-spiral", "--no-pull-out", "--no-imo", "-q"]
    trial_series("predict",
                 ["predict", mariner, "--turning-circle", "35"] + quick,
                 ["predict", mariner, "--turning-circle", "20", "--turning-rudders", "20"] + quick,
                 lambda e: e.endswith(".csv"))
    trial_series("study",
                 ["study", study_file("a.toml", 1), "-q", "-j", "1"],
                 ["study", study_file("b.toml", 2), "-q", "-j", "1"],
                 lambda e: e in ("summary.csv", "statistics.csv"))
finally:
    subprocess.run(["rm", "-rf", work])
print("random kills ok")
