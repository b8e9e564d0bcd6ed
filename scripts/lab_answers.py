#!/usr/bin/env python3
"""Runs every exercise of docs/lab/README.md and writes its answers from pipediff's own output.

usage: lab_answers.py PIPEDIFF ANSWERS.md

Each exercise is a "## N. title" section whose ```sh blocks are its commands, run from the
repository's top folder with `pipediff` standing for PIPEDIFF and /tmp/lab for a folder of this
run's own. The answers are worked out here from what the commands wrote (lesson.json, report.json,
compare.json, stderr), so docs/lab/answers.md can be remade and checked: the lab.answers test
writes it afresh and fails when it differs from the one in the repository.
"""
import json
import math
import os
import re
import shlex
import subprocess
import sys
import tempfile

root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def exercises(text):
    """[(number, title, [command lines])] in the page's order."""
    found = []
    for match in re.finditer(r"^## (\d+)\. (.+?)$(.*?)(?=^## |\Z)", text, re.M | re.S):
        blocks = re.findall(r"```sh\n(.*?)```", match.group(3), re.S)
        lines = [line for block in blocks for line in block.splitlines() if line.strip()]
        found.append((int(match.group(1)), match.group(2), lines))
    return found


def run(pipediff, line, lab):
    words = shlex.split(line.replace("/tmp/lab", lab))
    assert words[0] == "pipediff", line
    for word in words:  # the folders that -o and --json name must exist, as a student's would
        if word.startswith(lab) and word.endswith((".png", ".json")):
            os.makedirs(os.path.dirname(word), exist_ok=True)
    done = subprocess.run([pipediff] + words[1:], cwd=root, capture_output=True, text=True,
                          timeout=600)
    if done.returncode not in (0, 1):  # compare exits 1 when the pictures differ: an answer
        sys.exit(f"lab: '{line}' failed ({done.returncode}): {done.stderr.strip()}")
    return done


def lesson(lab, n):
    return json.load(open(os.path.join(lab, str(n), "lesson.json")))


def changed(d):
    pixels = d["width"] * d["height"]
    c = d["causes"]
    return (f"{d['pixels_changed']} of {pixels} pixels change, by up to {d['max_abs']} steps of 255 "
            f"(causes: coverage {c['coverage']}, visibility {c['visibility']}, shading "
            f"{c['shading']})")


def answer_1(lab, _):
    d = lesson(lab, 1)
    c = d["causes"]
    return [changed(d) + ".",
            f"{c['coverage'] + c['visibility']} pixels along the edges change hands: drawn on one "
            "side only (coverage) or won by another triangle (visibility); they change whole, "
            f"which is where the largest changes are. The other {c['shading']} keep their triangle "
            "but change colour (shading): the rakes interpolate each row from its two ends, not at "
            "the pixel centres, so the insides change too, by less."]


def answer_2(lab, _):
    d = json.load(open(os.path.join(lab, "2", "report.json")))
    w = d["worst"]
    a, b = w["a"][:3], w["b"][:3]
    brighter = "Gouraud" if sum(a) > sum(b) else "Phong"
    channel = "red green blue".split()[max(range(3), key=lambda k: abs(a[k] - b[k]))]
    return [f"{d['pixels_differing']} pixels differ; the most, by {d['max_abs']} steps, is pixel "
            f"({w['x']}, {w['y']}): Gouraud {tuple(a)}, Phong {tuple(b)}.",
            f"{brighter} is brighter there, and {channel} changes most. Gouraud lights only the "
            "corners and blends their colours across the face, so a corner near the highlight "
            "carries its light over pixels whose own normals would reflect less of it; Phong "
            "lights each pixel with its own normal, so its highlight is where the normals put it."]


def answer_3(lab, _):
    d = lesson(lab, 3)
    return [changed(d) + ".",
            "Every lit pixel changes: an added term brightens each one, a floor lifts only those "
            "darker than the ambient level. The green triangle, which no light reaches, does not "
            "change at all: max(0, a) = 0 + a. The largest change is bounded by the ambient level "
            "times the material's colour: 0.15 x 0.8 x 255 = 30.6, so at most 31 steps."]


def answer_4(lab, _):
    d = lesson(lab, 4)
    return [changed(d) + ".",
            "Under the notes' rule the strip that runs behind the camera is culled whole, so the "
            "bottom rows show background; clipped, they show the floor. The changed pixels are "
            "coverage: drawn on one side only."]


def answer_5(lab, _):
    d = lesson(lab, 5)
    return [changed(d) + ".",
            "Every pixel of a lit face changes by the same amount (a flat face is one colour); a "
            "face whose last vertex is nearer the light than its centroid gets brighter."]


def answer_6(lab, _):
    d = lesson(lab, 6)
    return [changed(d) + ".",
            "None of the green triangle is left: every one of its pixels is culled. Most changed "
            "pixels are coverage (the background shows); a pixel where culling it uncovers "
            "another triangle is visibility."]


def shown(value):
    """A share as pipediff's terminal prints it: tenths, half away from zero, thousands apart."""
    tenths = math.copysign(math.floor(abs(value) * 10.0 + 0.5), value) / 10.0
    if tenths == 0:
        return "0"
    return f"{int(tenths):+,}" if tenths == int(tenths) else f"{tenths:+,.1f}"


def answer_7(lab, _):
    lines = []
    asked = ["colour=round-even", "falloff=gl", "ambient=add"]
    for folder, measure in (("7", "abs"), ("7-pixels", "pixels")):
        d = json.load(open(os.path.join(lab, folder, "report.json")))
        shares = {r["rule"]: r["share"][measure] for r in d["shares"]["rules"]}
        ranked = [r for r in d["ranking"] if r in asked]
        meaning = "the summed absolute difference" if measure == "abs" else "pixels differing"
        lines.append(f"By {measure} ({meaning}): " +
                     ", then ".join(f"{r} ({shown(shares[r])})" for r in ranked) + ".")
    d = json.load(open(os.path.join(lab, "7", "report.json")))
    step = {s["rule"]: s for s in d["steps"] if "change" in s}
    ambient = step["ambient=add"]
    lines.append(f"ambient=add by abs: share {shown(ambient['share']['abs'])}, step "
                 f"{shown(ambient['change']['abs'])}, alone {shown(ambient['alone']['abs'])}.")
    lines.append("A rule's effect depends on the rules already switched. Alone, ambient=add adds "
                 "light to a box that the notes' falloff already lights past GL's, so it moves "
                 "cpu-raster further from gl-shader; as a step it comes after falloff=gl, which has "
                 "dimmed the box, and brings it closer. The share averages the rule's change over "
                 "every order the rules can be switched in, so it is the fair figure to rank by; "
                 "ranked by how many pixels differ, colour=round-even's one-step changes on many "
                 "pixels look large, by how much they are small.")
    return lines


def answer_8(lab, done):
    warning = next((l for l in done[0].stderr.splitlines() if "drew nothing" in l), "")
    assert warning, done[0].stderr
    return ["A black picture, and pipediff says why:",
            "`" + warning.replace(lab, "/tmp/lab") + "`",
            "A camera given only a position looks along -z; from behind the triangles that is "
            "away from them. Give `camera.look_at` the model's centre."]


def main():
    pipediff, answers = os.path.abspath(sys.argv[1]), sys.argv[2]
    page = open(os.path.join(root, "docs", "lab", "README.md")).read()
    out = ["# Lab answers", "",
           "Made by `scripts/lab_answers.py` from pipediff's own output (the `lab.answers` test "
           "checks that it still matches). The questions: [README.md](README.md).", ""]
    with tempfile.TemporaryDirectory() as lab:
        for number, title, commands in exercises(page):
            print(f"lab: exercise {number}: {title}", file=sys.stderr)
            done = [run(pipediff, line, lab) for line in commands]
            out += [f"## {number}. {title}", ""]
            out += [line + "\n" for line in globals()[f"answer_{number}"](lab, done)]
    with open(answers + ".tmp", "w") as f:
        f.write("\n".join(out).rstrip() + "\n")
    os.replace(answers + ".tmp", answers)


if __name__ == "__main__":
    main()
