#!/usr/bin/env python3
"""Usage: include_graph.py REPO [--print]

The layers of shipman depend one way (docs/conventions.md, "Layers"): the component
include graph has no cycle. A component is a layer: the folder src/X/ with its public
headers include/shipman/X/; the top-level files src/*.cpp and include/shipman/*.hpp are one
more component, "top". An edge A -> B is an #include "..." line in a file of A that names
a file of B: a public header ("shipman/X/name.hpp", "shipman/name.hpp") or a private header
under src/ ("X/name.hpp" relative to src/, or "name.hpp" beside the including file).
Only src/ and include/ are read: the CLI (apps/) and the Python binding (python/) sit
above every layer.

Fails, naming each cycle and one #include line (FILE:LINE) for each of its edges, when the
graph has one. --print also prints every edge with its number of #include lines."""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCE_EXTENSIONS = (".hpp", ".cpp", ".inc", ".h")


def component_of(relative):
    """The component of a repository path under include/shipman/ or src/, else None."""
    parts = relative.split("/")
    if parts[0] == "include" and len(parts) >= 3 and parts[1] == "shipman":
        return parts[2] if len(parts) > 3 else "top"
    if parts[0] == "src" and len(parts) >= 2:
        return parts[1] if len(parts) > 2 else "top"
    return None


def resolve(repo, including, target):
    """The repository path an #include "target" of file `including` names, or None."""
    if target.startswith("shipman/"):
        candidates = ["include/" + target]
    else:
        candidates = [os.path.normpath(os.path.join(os.path.dirname(including), target)),
                      "src/" + target]
    for candidate in candidates:
        if os.path.isfile(os.path.join(repo, candidate)):
            return candidate
    return None


def source_files(repo):
    for top in ("include", "src"):
        for directory, _, names in os.walk(os.path.join(repo, top)):
            for name in sorted(names):
                if name.endswith(SOURCE_EXTENSIONS):
                    yield os.path.relpath(os.path.join(directory, name), repo)


def edges_of(repo):
    """{(from, to): [FILE:LINE: text, ...]} over every include between two components."""
    edges = {}
    unresolved = []
    for relative in sorted(source_files(repo)):
        source = component_of(relative)
        with open(os.path.join(repo, relative), encoding="utf-8") as f:
            for number, line in enumerate(f, 1):
                match = INCLUDE.match(line)
                if not match:
                    continue
                target = resolve(repo, relative, match.group(1))
                if target is None:
                    if match.group(1).startswith("shipman/"):
                        unresolved.append(f"{relative}:{number}: {line.strip()}")
                    continue
                destination = component_of(target)
                if destination is None or destination == source:
                    continue
                edges.setdefault((source, destination), []).append(
                    f"{relative}:{number}: {line.strip()}")
    return edges, unresolved


def strongly_connected(nodes, successors):
    """Tarjan's strongly connected components, each a sorted list, in a stable order."""
    index, low, on_stack, stack, result = {}, {}, set(), [], []

    def visit(node):
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for following in successors.get(node, []):
            if following not in index:
                visit(following)
                low[node] = min(low[node], low[following])
            elif following in on_stack:
                low[node] = min(low[node], index[following])
        if low[node] == index[node]:
            members = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                members.append(member)
                if member == node:
                    break
            result.append(sorted(members))

    for node in nodes:
        if node not in index:
            visit(node)
    return result


def cycle_in(members, successors):
    """One cycle through the first member of a strongly connected component (breadth first,
    so the shortest back to it), as a list of nodes that starts and ends with that member."""
    inside = set(members)
    start = members[0]
    previous = {start: None}
    queue = [start]
    while queue:
        node = queue.pop(0)
        for following in successors.get(node, []):
            if following not in inside:
                continue
            if following == start:
                path = [node]
                while previous[path[-1]] is not None:
                    path.append(previous[path[-1]])
                return list(reversed(path)) + [start]
            if following not in previous:
                previous[following] = node
                queue.append(following)
    return [start]


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    repo = argv[1]
    edges, unresolved = edges_of(repo)
    successors = {}
    for source, destination in sorted(edges):
        successors.setdefault(source, []).append(destination)
    nodes = sorted({node for edge in edges for node in edge})
    if "--print" in argv:
        for (source, destination), lines in sorted(edges.items()):
            print(f"{source} -> {destination} ({len(lines)} include lines)")
    problems = 0
    for line in unresolved:
        print(f"{line}: names no file under include/")
        problems += 1
    for members in strongly_connected(nodes, successors):
        if len(members) < 2:
            continue
        problems += 1
        path = cycle_in(members, successors)
        print(f"include_graph: cycle {' -> '.join(path)} "
              f"(components that include each other: {', '.join(members)})")
        for source, destination in zip(path, path[1:]):
            lines = edges[(source, destination)]
            more = f" (and {len(lines) - 1} more)" if len(lines) > 1 else ""
            print(f"  {source} -> {destination}: {lines[0]}{more}")
    if problems:
        print(f"include_graph: FAIL: {problems} problem(s) above; layers must include one way "
              "(docs/conventions.md, \"Layers\")", file=sys.stderr)
        return 1
    print(f"include_graph: OK: {len(nodes)} components, {len(edges)} edges, no cycle")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
