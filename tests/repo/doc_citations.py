#!/usr/bin/env python3
"""Usage: doc_citations.py REPO

Every citation of a docs page's section in the code names a heading the page has: each
"docs/FILE.md section N" (also "sections N, M and K", "sections N-M") in a comment under
src/, include/, apps/ or python/ must match a heading "## N. Title" or "### N.M Title" of
docs/FILE.md, and FILE.md must exist. A citation may run over a comment's line break.
Prints each wrong citation as PATH:LINE: CITATION: why, and fails when there is one."""
import os
import re
import sys

FOLDERS = ("src", "include", "apps", "python")
EXTENSIONS = (".cpp", ".hpp", ".h", ".inc", ".py")
HEADING = re.compile(r"^#{1,6}\s+(\d+(?:\.\d+)*)\.?\s", re.M)
NUMBER = r"\d+(?:\.\d+)*"
CITATION = re.compile(
    r"docs/([A-Za-z0-9_-]+\.md),?\s+(sections?)\s+(" + NUMBER + r"(?:\s*(?:,|-|–|and|to)\s*(?:and\s+)?" + NUMBER + r")*)")
# A comment's continuation: newline, indentation and the comment marker.
CONTINUATION = re.compile(r"\n[ \t]*(?:///?|#|\*)?[ \t]*")


def headings(repo, page, cache):
    if page not in cache:
        path = os.path.join(repo, "docs", page)
        if not os.path.isfile(path):
            cache[page] = None
        else:
            with open(path, encoding="utf-8") as f:
                cache[page] = set(HEADING.findall(f.read()))
    return cache[page]


def check_text(text, path, repo, cache, problems):
    """Appends (path, line, citation, why) for each wrong citation in `text`."""
    # Join comment lines so that a citation broken over two lines is read whole; keep a map
    # from the joined text's offsets back to line numbers.
    joined, line_at = [], []
    line, pos = 1, 0
    for m in CONTINUATION.finditer(text):
        joined.append(text[pos:m.start()])
        line_at.extend([line] * (m.start() - pos))
        joined.append(" ")
        line_at.append(line)
        line += 1
        pos = m.end()
    joined.append(text[pos:])
    line_at.extend([line] * (len(text) - pos))
    flat = "".join(joined)
    for m in CITATION.finditer(flat):
        page, numbers = m.group(1), re.findall(NUMBER, m.group(3))
        known = headings(repo, page, cache)
        where = line_at[m.start()] if m.start() < len(line_at) else line
        if known is None:
            problems.append((path, where, m.group(0), f"docs/{page} does not exist"))
            continue
        for n in numbers:
            if n.rstrip(".") not in known:
                problems.append((path, where, m.group(0),
                                 f"docs/{page} has no section {n} (its sections: {', '.join(sorted(known, key=sort_key))})"))


def sort_key(number):
    return [int(p) for p in number.split(".")]


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    repo = argv[1]
    cache, problems, citations = {}, [], 0
    for folder in FOLDERS:
        for directory, _, names in os.walk(os.path.join(repo, folder)):
            for name in sorted(names):
                if not name.endswith(EXTENSIONS):
                    continue
                path = os.path.join(directory, name)
                with open(path, encoding="utf-8", errors="replace") as f:
                    text = f.read()
                citations += len(CITATION.findall(CONTINUATION.sub(" ", text)))
                check_text(text, os.path.relpath(path, repo), repo, cache, problems)
    for path, line, citation, why in problems:
        print(f"{path}:{line}: \"{citation}\": {why}")
    if problems:
        print(f"{len(problems)} wrong citation(s) of {citations}")
        return 1
    print(f"{citations} citations of docs sections, each names an existing heading")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
