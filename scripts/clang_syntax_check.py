#!/usr/bin/env python3
"""Checks that clang compiles every translation unit of a build that the build did not compile
itself: each command of compile_commands.json whose object file is missing runs again with
-fsyntax-only (parsed and checked, no code made), two at a time. The fuzz build compiles only
what the fuzzers link; this makes it the check that clang builds the whole project as well, at
a fraction of the time that instrumented code generation takes.
Usage: clang_syntax_check.py BUILD_DIR   Exits 1 naming each file clang refuses."""
import json
import os
import shlex
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor


def check(entry):
    words = shlex.split(entry["command"])
    # Drop "-o OBJECT" and the dependency-file options: nothing is written.
    kept, skip = [], False
    for w in words:
        if skip:
            skip = False
            continue
        if w in ("-o", "-MF", "-MT"):
            skip = True
            continue
        if w == "-MD":
            continue
        kept.append(w)
    run = subprocess.run(kept + ["-fsyntax-only"], cwd=entry["directory"],
                         capture_output=True, text=True)
    return entry["file"], run.returncode, run.stderr


def object_of(entry):
    words = shlex.split(entry["command"])
    return entry.get("output") or words[words.index("-o") + 1]


def main():
    build = sys.argv[1]
    with open(os.path.join(build, "compile_commands.json")) as f:
        entries = json.load(f)
    # Sources the build makes (the embedded shaders) exist only once it has made them: skipped.
    todo = [e for e in entries
            if not os.path.exists(os.path.join(e["directory"], object_of(e)))
            and os.path.exists(os.path.join(e["directory"], e["file"]))]
    jobs = os.cpu_count() or 2
    with ThreadPoolExecutor(max_workers=jobs) as pool:
        results = list(pool.map(check, todo))
    failed = [(f, err) for f, rc, err in results if rc != 0]
    for f, err in failed:
        print(err.strip()[:3000])
        print(f"clang_syntax_check: clang refuses {f}")
    print(f"clang_syntax_check: {len(todo) - len(failed)} of {len(todo)} other files compile "
          "under clang")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
