#!/usr/bin/env python3
"""Usage: help_parity.py SHIPMAN docs/cli.md

Every subcommand's `--help` and docs/cli.md list the same options, both ways. The options
of `shipman SUB --help` are the names in its option lines (-o,--output -> -o, --output);
those of docs/cli.md are the backticked names that begin a cell of the first column of
the tables under the heading "## `shipman SUB`" (and "## `shipman`" for the top level).
-h/--help is left out of both (every command has it). Fails listing, per subcommand, the
names missing on each side."""
import re
import subprocess
import sys


def help_text(shipman, args):
    out = subprocess.run([shipman, *args, "--help"], capture_output=True, text=True, check=False)
    if out.returncode != 0:
        sys.exit(f"{shipman} {' '.join(args)} --help exited {out.returncode}:\n{out.stderr}")
    return out.stdout


def help_options(text):
    """Option names of CLI11's help: the lines of the Options section."""
    names, in_options = set(), False
    for line in text.splitlines():
        if re.match(r"^(Options|OPTIONS):", line):
            in_options = True
            continue
        if in_options and (not line.strip() or not line.startswith(" ")):
            in_options = False
        if in_options:
            m = re.match(r"^\s+(-[^\s]+)", line)
            if m:
                names.update(n for n in m.group(1).split(",") if n.startswith("-"))
    return names - {"-h", "--help"}


def help_subcommands(text):
    subs, in_subs = [], False
    for line in text.splitlines():
        if re.match(r"^(Subcommands|SUBCOMMANDS):", line):
            in_subs = True
            continue
        if in_subs and (not line.strip() or not line.startswith(" ")):
            in_subs = False
        if in_subs:
            subs.append(line.split()[0])
    return subs


def doc_sections(path):
    """{"predict": {"--classic", ...}, "": {...}} from the "## `shipman SUB`" sections."""
    sections, current = {}, None
    for line in open(path, encoding="utf-8"):
        m = re.match(r"^## `shipman( [a-z-]+)?`\s*$", line)
        if m:
            current = (m.group(1) or "").strip()
            sections.setdefault(current, set())
            continue
        if line.startswith("## "):
            current = None
            continue
        if current is None or not line.startswith("|"):
            continue
        cells = line.strip().replace("\\|", "\0").strip("|").split("|")  # "\|" is inside a cell
        first = cells[0] if cells else ""
        for span in re.findall(r"`([^`]*)`", first):
            word = span.split()[0] if span.split() else ""
            word = word.split("=")[0]
            if word.startswith("-"):
                sections[current].add(word)
    return {k: v - {"-h", "--help"} for k, v in sections.items()}


def main():
    shipman, doc = sys.argv[1], sys.argv[2]
    top = help_text(shipman, [])
    subs = help_subcommands(top)
    if not subs:
        sys.exit("no subcommands found in `shipman --help`")
    documented = doc_sections(doc)
    problems = []
    for sub in [""] + subs:
        shown = help_options(top if sub == "" else help_text(shipman, [sub]))
        label = f"shipman {sub}".strip()
        if sub not in documented:
            problems.append(f"{label}: no section \"## `{label}`\" in {doc}")
            continue
        before = len(problems)
        missing_in_doc = sorted(shown - documented[sub])
        missing_in_help = sorted(documented[sub] - shown)
        if missing_in_doc:
            problems.append(f"{label}: in --help but not in {doc}: {', '.join(missing_in_doc)}")
        if missing_in_help:
            problems.append(f"{label}: in {doc} but not in --help: {', '.join(missing_in_help)}")
        if len(problems) == before:
            print(f"{label}: {len(shown)} options, the same in --help and {doc}")
    for extra in sorted(set(documented) - set([""] + subs)):
        problems.append(f"shipman {extra}: a section in {doc} but no such subcommand")
    if problems:
        print("\n".join(problems))
        sys.exit(1)


main()
