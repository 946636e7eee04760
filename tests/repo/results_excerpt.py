#!/usr/bin/env python3
"""Usage: results_excerpt.py SHIPMAN docs/results.md [--write]

The "Excerpt" of docs/results.md is results.json of a real run, shortened: arrays of
objects to their first element, `coefficients` to its first three keys, arrays of numbers
whole on one line. This makes it from `shipman predict data/ships/mariner.toml --classic`
and compares it with the document (keys everywhere; numbers and booleans to 1e-9; strings
that name the run, like a path or a date, only by key). Fails listing what differs;
--write puts the new excerpt into the document instead."""
import json
import math
import os
import subprocess
import sys
import tempfile

START, FENCE = "### Excerpt", "```json\n"


def shorten(v, key=""):
    if isinstance(v, dict):
        items = list(v.items())[:3] if key == "coefficients" else v.items()
        return {k: shorten(x, k) for k, x in items}
    if isinstance(v, list):
        return [shorten(v[0])] if v and isinstance(v[0], (dict, list)) else v
    return v


def text(v, indent=0):
    pad = " " * (indent + 1)
    if isinstance(v, dict):
        if not v:
            return "{}"
        inner = ",\n".join(f"{pad}{json.dumps(k)}: {text(x, indent + 1)}" for k, x in v.items())
        return "{\n" + inner + "\n" + " " * indent + "}"
    if isinstance(v, list):
        if v and isinstance(v[0], (dict, list)):
            inner = ",\n".join(pad + text(x, indent + 1) for x in v)
            return "[\n" + inner + "\n" + " " * indent + "]"
        return "[" + ", ".join(json.dumps(x) for x in v) + "]"
    return json.dumps(v)


def differences(doc, real, path="$"):
    out = []
    if isinstance(real, dict):
        if not isinstance(doc, dict):
            return [f"{path}: a {type(doc).__name__} in the document, an object in the run"]
        for k in real.keys() - doc.keys():
            out.append(f"{path}.{k}: in the run, not in the document")
        for k in doc.keys() - real.keys():
            out.append(f"{path}.{k}: in the document, not in the run")
        for k in doc.keys() & real.keys():
            out += differences(doc[k], real[k], f"{path}.{k}")
    elif isinstance(real, list):
        if not isinstance(doc, list):
            return [f"{path}: a {type(doc).__name__} in the document, an array in the run"]
        if len(doc) != len(real):
            out.append(f"{path}: {len(doc)} elements in the document, {len(real)} in the run")
        for i, (d, r) in enumerate(zip(doc, real)):
            out += differences(d, r, f"{path}[{i}]")
    elif isinstance(real, bool) or isinstance(doc, bool):
        if doc is not real:
            out.append(f"{path}: {doc} in the document, {real} in the run")
    elif isinstance(real, (int, float)):
        if not isinstance(doc, (int, float)) or not math.isclose(doc, real, rel_tol=1e-9, abs_tol=1e-12):
            out.append(f"{path}: {doc} in the document, {real} in the run")
    elif type(doc) is not type(real):
        out.append(f"{path}: {doc!r} in the document, {real!r} in the run")
    return out


def main():
    shipman, doc_path = sys.argv[1], sys.argv[2]
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([shipman, "predict", "data/ships/mariner.toml", "--classic", "-o", tmp, "-q", "--no-plots"],
                       cwd=root, check=True)
        with open(os.path.join(tmp, "results.json"), encoding="utf-8") as f:
            real = shorten(json.load(f))
    doc = open(doc_path, encoding="utf-8").read()
    start = doc.index(FENCE, doc.index(START)) + len(FENCE)
    end = doc.index("```", start)
    if "--write" in sys.argv:
        open(doc_path, "w", encoding="utf-8").write(doc[:start] + text(real) + "\n" + doc[end:])
        print(f"wrote the excerpt into {doc_path}")
        return
    diff = differences(json.loads(doc[start:end]), real)
    if diff:
        print(f"{doc_path}: the excerpt differs from a run (regenerate it: {sys.argv[0]} SHIPMAN {doc_path} --write):")
        print("\n".join(sorted(diff)))
        sys.exit(1)
    print(f"{doc_path}: the excerpt is the run's results.json, shortened")


main()
