#!/usr/bin/env python3
"""Usage: file_lengths.py REPO [--limit N]

No source file of the library, the CLI or the Python package is longer than N lines
(600 unless told): every file under src/, include/, apps/ and python/ whose name ends in
.cpp, .hpp, .h, .inc or .py. A longer file does more than one job; split it by job
(docs/conventions.md). Prints each offender as FILE: LINES lines (limit N) and fails when
there is one."""
import os
import sys

FOLDERS = ("src", "include", "apps", "python")
EXTENSIONS = (".cpp", ".hpp", ".h", ".inc", ".py")


def line_count(path):
    with open(path, "rb") as f:
        return sum(1 for _ in f)


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    repo = argv[1]
    limit = int(argv[argv.index("--limit") + 1]) if "--limit" in argv else 600
    checked, offenders = 0, []
    for folder in FOLDERS:
        for directory, _, names in os.walk(os.path.join(repo, folder)):
            for name in sorted(names):
                if not name.endswith(EXTENSIONS):
                    continue
                path = os.path.join(directory, name)
                checked += 1
                lines = line_count(path)
                if lines > limit:
                    offenders.append((os.path.relpath(path, repo), lines))
    for path, lines in sorted(offenders):
        print(f"{path}: {lines} lines (limit {limit})")
    if offenders:
        print(f"file_lengths: FAIL: {len(offenders)} of {checked} source files are over {limit} lines",
              file=sys.stderr)
        return 1
    print(f"file_lengths: OK: {checked} source files, none over {limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
