#!/usr/bin/env python3
"""The figures a contributor's map needs: function lengths and which modules have a test.

usage: code_stats.py [--long N] [--json FILE]

Function lengths: every function body in src/, reference/ and gl/ (.cpp and .h), from the line of
its opening brace to the line of its closing one, found by matching braces after a line that ends
a signature (a ')' or a qualifier before the '{'); lambdas and class bodies are not counted as
functions of their own. Prints how many there are, how many exceed N lines (80 by default) per
folder, and the longest.

Module coverage: a module is a .cpp file (or a header with no .cpp) of src/, reference/ or gl/; it
has a test when some file under tests/ is named after it (MODULE_test.cpp), or names it in its
first comment lines ("(session/explain.h)"). Prints the share per top folder and the modules
without one.
"""
import json
import os
import re
import sys

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
code_folders = ["src", "reference", "gl"]

signature_end = re.compile(r"\)\s*(const|override|noexcept|final|\s|->\s*[\w:<>, &*]+)*\{\s*$")
control = re.compile(r"^\s*(if|for|while|switch|catch|else|do|return|\}|case)\b")


def source_files():
    for folder in code_folders:
        for dirpath, _, names in os.walk(os.path.join(root, folder)):
            for name in sorted(names):
                if name.endswith((".cpp", ".h")):
                    yield os.path.relpath(os.path.join(dirpath, name), root)


def strip_strings(line):
    line = re.sub(r'"(\\.|[^"\\])*"', '""', line)
    line = re.sub(r"'(\\.|[^'\\])'", "''", line)
    return line.split("//")[0]


def functions(path):
    """[(name, first_line, length)] of the function bodies in one file."""
    lines = open(os.path.join(root, path), errors="replace").read().splitlines()
    found = []
    i = 0
    while i < len(lines):
        line = strip_strings(lines[i])
        if signature_end.search(line) and not control.match(line) and "[" not in line.split("(")[0]:
            # The signature may start on an earlier line: take the name before the first '('.
            start = i
            while start > 0 and "(" not in strip_strings(lines[start]):
                start -= 1
            head = strip_strings(lines[start])
            name_match = re.search(r"([~\w:]+)\s*\(", head)
            name = name_match.group(1) if name_match else "?"
            depth, j = 0, i
            while j < len(lines):
                text = strip_strings(lines[j])
                depth += text.count("{") - text.count("}")
                if depth <= 0:
                    break
                j += 1
            found.append((name, i + 1, j - i + 1))
            i = j + 1
            continue
        i += 1
    return found


def modules():
    files = list(source_files())
    cpp = {f[:-4] for f in files if f.endswith(".cpp")}
    headers_alone = {f[:-2] for f in files if f.endswith(".h") and f[:-2] not in cpp}
    return sorted(cpp | headers_alone)


def test_texts():
    texts = {}
    for dirpath, _, names in os.walk(os.path.join(root, "tests")):
        for name in names:
            if name.endswith((".cpp", ".sh", ".py")):
                path = os.path.join(dirpath, name)
                head = "".join(open(path, errors="replace").readlines()[:12])
                texts[os.path.relpath(path, root)] = head
    return texts


def has_test(module, tests):
    base = os.path.basename(module)
    short = module.split("/", 1)[1] if module.startswith("src/") else module
    for path, head in tests.items():
        if os.path.basename(path).startswith(base + "_test."):
            return True
        if re.search(r"\b" + re.escape(short) + r"\.(h|cpp)\b", head):
            return True
    return False


def main():
    args = sys.argv[1:]
    long_limit = int(args[args.index("--long") + 1]) if "--long" in args else 80
    all_functions = [(path, name, first, length)
                     for path in source_files() for name, first, length in functions(path)]
    tests = test_texts()
    coverage = {m: has_test(m, tests) for m in modules()}

    print(f"functions: {len(all_functions)} in {len(set(f[0] for f in all_functions))} files")
    by_folder = {}
    for path, _, _, length in all_functions:
        folder = "/".join(path.split("/")[:2]) if path.startswith("src/") else path.split("/")[0]
        count, over = by_folder.get(folder, (0, 0))
        by_folder[folder] = (count + 1, over + (length > long_limit))
    for folder, (count, over) in sorted(by_folder.items()):
        print(f"  {folder:<18} {count:5} functions, {over:3} over {long_limit} lines")
    print(f"longest:")
    for path, name, first, length in sorted(all_functions, key=lambda f: -f[3])[:15]:
        print(f"  {length:4} lines  {path}:{first}  {name}")

    tested = sum(coverage.values())
    print(f"\nmodules with a test: {tested} of {len(coverage)}")
    for top in ["src", "reference", "gl"]:
        mods = [m for m in coverage if m.startswith(top + "/")]
        print(f"  {top:<10} {sum(coverage[m] for m in mods):3} of {len(mods)}")
    untested = [m for m, t in coverage.items() if not t]
    print("without one: " + ", ".join(untested))

    if "--json" in args:
        with open(args[args.index("--json") + 1], "w") as f:
            json.dump({"functions": [{"file": p, "name": n, "line": l, "length": k}
                                     for p, n, l, k in all_functions],
                       "modules": coverage}, f, indent=1)


if __name__ == "__main__":
    main()
