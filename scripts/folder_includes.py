#!/usr/bin/env python3
"""Folder-level include graph of the C++ tree, and its cycles.

Usage: scripts/folder_includes.py [--dot] [ROOT]

A folder is the directory of a file (solvers/riccati/care, models/quadrotor,
...). An edge a -> b means a file in a includes a project header in b. Prints
the edges, then every cycle between folders; exits 1 if there is one. --dot
prints the graph in Graphviz dot instead (docs/architecture.md shows it).
"""
import os
import re
import sys

LIBRARY_ROOTS = ("solvers", "models", "experiments")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_graph(root):
    edges = {}
    for top in LIBRARY_ROOTS:
        for directory, _, files in os.walk(os.path.join(root, top)):
            for name in files:
                if not name.endswith((".hpp", ".cpp")):
                    continue
                source = os.path.relpath(directory, root)
                with open(os.path.join(directory, name), encoding="utf-8") as f:
                    for header in INCLUDE.findall(f.read()):
                        target = os.path.dirname(header)
                        if target.split("/")[0] in LIBRARY_ROOTS and target != source:
                            edges.setdefault(source, set()).add(target)
    return edges


def cycles(edges):
    """Strongly connected components with more than one folder (Tarjan)."""
    index, low, stack, on_stack, found = {}, {}, [], set(), []
    counter = [0]

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on_stack.add(v)
        for w in sorted(edges.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    nodes = set(edges) | {w for ws in edges.values() for w in ws}
    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return found


def main(argv):
    dot = "--dot" in argv
    rest = [a for a in argv if a != "--dot"]
    root = rest[0] if rest else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    edges = folder_graph(root)
    if dot:
        print("digraph folders {\n  rankdir=BT;")
        for a in sorted(edges):
            for b in sorted(edges[a]):
                print(f'  "{a}" -> "{b}";')
        print("}")
        return 0
    for a in sorted(edges):
        print(f"{a} -> {', '.join(sorted(edges[a]))}")
    found = cycles(edges)
    for component in found:
        print("include cycle between folders: " + " <-> ".join(component), file=sys.stderr)
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
