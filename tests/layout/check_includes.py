#!/usr/bin/env python3
"""The arrows of docs/architecture.md's layout, checked on every quoted #include of the tree.

Each folder may include only from the folders listed for it: src/ by concept (base, image,
scene, pipeline, compare) never reaches reference/ or gl/; only the registry and the app see
both; reference/ never sees GL (nor its system headers), gl/ never sees reference/. Within
reference/, raster/ and raytrace/ see shading/ and shading/ sees neither; within gl/, the
platform is seen by all and sees none of the rest.
Usage: check_includes.py ROOT. Prints one line per stray include and exits 1 if there is one.
"""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1]).resolve()
core = ["src/base", "src/image", "src/scene", "src/pipeline", "src/compare"]
# folder -> the folders its files may include from (besides their own folder).
allowed = {
    "src/base": [],
    "src/image": ["src/base"],
    "src/scene": ["src/base", "src/image"],
    "src/pipeline": ["src/base", "src/image", "src/scene"],
    "src/compare": ["src/base", "src/image", "src/scene", "src/pipeline"],
    "src/registry": core + ["reference/shading", "reference/raster", "reference/raytrace", "gl",
                            "gl/platform", "gl/shader", "gl/fixed"],
    "src/sweep": core + ["src/registry"],
    "src/session": core + ["src/registry"],
    "src/suite": core + ["src/registry", "src/sweep", "src/session"],
    "src/app": core + ["src/registry", "src/sweep", "src/session", "src/suite"],
    "src/view": core + ["src/registry", "src/sweep", "src/session"],
    # reference/ by folder: shading (notes 5) under both the rasteriser and the ray caster.
    "reference/shading": core[:4],
    "reference/raster": core[:4] + ["reference/shading"],
    "reference/raytrace": core[:4] + ["reference/shading"],
    # gl/ by folder: the platform (contexts, functions, framebuffers) under the scene upload,
    # both under the two pipelines.
    "gl/platform": core[:4],
    "gl": core[:4] + ["gl/platform"],
    "gl/shader": core[:4] + ["gl", "gl/platform"],
    "gl/fixed": core[:4] + ["gl", "gl/platform"],
}
include_roots = {"src/": root / "src", "reference": root / "reference", "gl": root / "gl"}
gl_system = re.compile(r"#include\s*<(GL|EGL|GLES\d?|KHR)/")
quoted = re.compile(r'#include\s*"([^"]+)"')

def folder_of(path: pathlib.Path) -> str:
    rel = path.relative_to(root).as_posix()
    for folder in sorted(allowed, key=len, reverse=True):
        if rel.startswith(folder + "/"):
            return folder
    return ""

def resolve(path: pathlib.Path, name: str):
    """The folder (a key of allowed) the include names, or None if it is not in the tree."""
    for candidate in [path.parent / name, root / "src" / name, root / "reference" / name,
                      root / "gl" / name]:
        if candidate.is_file():
            return folder_of(candidate.resolve()), candidate.resolve()
    return None, None

strays = 0
files = [p for d in ("src", "reference", "gl") for p in (root / d).rglob("*") if p.suffix in (".h", ".cpp")]
for path in sorted(files):
    folder = folder_of(path)
    for number, line in enumerate(path.read_text().splitlines(), 1):
        where = f"{path.relative_to(root)}:{number}"
        if folder.startswith("reference") and gl_system.search(line):
            print(f"{where}: reference/ includes a GL header: {line.strip()}")
            strays += 1
        match = quoted.search(line)
        if not match:
            continue
        target, resolved = resolve(path, match.group(1))
        if target is None:
            continue  # generated (shader_sources.cpp) or a system header in quotes
        if target != folder and target not in allowed[folder]:
            print(f"{where}: {folder}/ may not include {resolved.relative_to(root)}")
            strays += 1
print(f"checked {len(files)} files: {strays} stray includes")
sys.exit(1 if strays else 0)
