#!/usr/bin/env python3
"""docs/architecture.md, the map of the code, names only files and folders that exist.

usage: check_architecture.py ROOT

Every path-like word of the page that starts with one of the repository's top folders (src/,
reference/, gl/, tests/, scripts/, docs/, bench/, fuzz/, examples/, scenes/) must name a file or
a folder; a word may leave out the top folder where the page says which it is in (as
"session/explain.h" for src/, "shading/lighting.cpp" for reference/, "shader/gl_shader.cpp" for
gl/), and may name a module without its extension ("session/render_options"), so a word is found
when ROOT/word exists under ROOT, src/, reference/ or gl/, as it is or with .h or .cpp. Words with
"..." or "*" are patterns and skipped. A bare file name ("cpu_raster.cpp") must be the name of
some file of the repository. Prints each missing one with its line; exit 1 if any.
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]).resolve()
page = root / "docs" / "architecture.md"
tops = ["src", "reference", "gl", "tests", "scripts", "docs", "bench", "fuzz", "examples", "scenes"]
inner = ["src", "reference", "gl"]
sub_folders = sorted({p.name for top in inner for p in (root / top).iterdir() if p.is_dir()})
starts = "|".join(tops + sub_folders)
word = re.compile(r"(?<![\w./-])((?:" + starts + r")/[\w./+-]*[\w/])")

bare = re.compile(r"(?<![\w./-])([\w-]+\.(?:h|cpp|py|sh|glsl|vert|frag|json|cmake))\b")
names = {p.name for top in tops + ["CMakeLists.txt"] if (root / top).exists()
         for p in ([root / top] if (root / top).is_file() else (root / top).rglob("*"))}
names |= {p.name for p in root.iterdir()}
missing, checked = [], 0
for number, line in enumerate(page.read_text().splitlines(), 1):
    for match in word.finditer(line):
        path = match.group(1).rstrip("/")
        if "..." in path or "*" in path:
            continue
        checked += 1
        places = [root] + [root / top for top in inner]
        if not any((place / (path + end)).exists() for place in places for end in ("", ".h", ".cpp")):
            missing.append(f"docs/architecture.md:{number}: {path} does not exist")
        line = line.replace(match.group(1), "")
    for match in bare.finditer(line):
        checked += 1
        if match.group(1) not in names:
            missing.append(f"docs/architecture.md:{number}: no file is named {match.group(1)}")
for m in missing:
    print(m)
print(f"docs/architecture.md: {checked} paths named, {len(missing)} missing")
sys.exit(1 if missing else 0)
