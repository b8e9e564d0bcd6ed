#!/usr/bin/env python3
"""Writes the built-in scenes' models into scenes/: the Cornell box from its published
measurements (Cornell University Program of Computer Graphics, "Cornell Box Data"), a textured
variant, and a UV sphere with smooth normals. Run from the repository root; the outputs are
committed, so this runs only when the models change.

Units are millimetres as published; cornell.json scales them to metres. Every polygon is wound
counter-clockwise as seen from the side that faces the room (the camera), so that the notes'
cross product gives normals pointing into the box and out of the blocks.
"""
import math
import os

# (name, material, corners) as published. The ceiling is cut into four pieces around the light,
# as the real box has a hole for its lamp, so the light is not coplanar with a ceiling face.
LIGHT = [(343.0, 548.8, 227.0), (343.0, 548.8, 332.0), (213.0, 548.8, 332.0), (213.0, 548.8, 227.0)]
ROOM = [
    ("floor", "white", [(552.8, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0, 559.2), (549.6, 0.0, 559.2)]),
    ("ceiling_front", "white", [(556.0, 548.8, 0.0), (0.0, 548.8, 0.0), (0.0, 548.8, 227.0), (556.0, 548.8, 227.0)]),
    ("ceiling_back", "white", [(556.0, 548.8, 332.0), (0.0, 548.8, 332.0), (0.0, 548.8, 559.2), (556.0, 548.8, 559.2)]),
    ("ceiling_left", "white", [(556.0, 548.8, 227.0), (343.0, 548.8, 227.0), (343.0, 548.8, 332.0), (556.0, 548.8, 332.0)]),
    ("ceiling_right", "white", [(213.0, 548.8, 227.0), (0.0, 548.8, 227.0), (0.0, 548.8, 332.0), (213.0, 548.8, 332.0)]),
    ("back_wall", "white", [(549.6, 0.0, 559.2), (0.0, 0.0, 559.2), (0.0, 548.8, 559.2), (556.0, 548.8, 559.2)]),
    ("right_wall", "green", [(0.0, 0.0, 559.2), (0.0, 0.0, 0.0), (0.0, 548.8, 0.0), (0.0, 548.8, 559.2)]),
    ("left_wall", "red", [(552.8, 0.0, 0.0), (549.6, 0.0, 559.2), (556.0, 548.8, 559.2), (556.0, 548.8, 0.0)]),
    ("light", "light", LIGHT),
]
ROOM_CENTRE = (278.0, 274.4, 279.6)

SHORT_BLOCK = [
    [(130.0, 165.0, 65.0), (82.0, 165.0, 225.0), (240.0, 165.0, 272.0), (290.0, 165.0, 114.0)],
    [(290.0, 0.0, 114.0), (290.0, 165.0, 114.0), (240.0, 165.0, 272.0), (240.0, 0.0, 272.0)],
    [(130.0, 0.0, 65.0), (130.0, 165.0, 65.0), (290.0, 165.0, 114.0), (290.0, 0.0, 114.0)],
    [(82.0, 0.0, 225.0), (82.0, 165.0, 225.0), (130.0, 165.0, 65.0), (130.0, 0.0, 65.0)],
    [(240.0, 0.0, 272.0), (240.0, 165.0, 272.0), (82.0, 165.0, 225.0), (82.0, 0.0, 225.0)],
]
TALL_BLOCK = [
    [(423.0, 330.0, 247.0), (265.0, 330.0, 296.0), (314.0, 330.0, 456.0), (472.0, 330.0, 406.0)],
    [(423.0, 0.0, 247.0), (423.0, 330.0, 247.0), (472.0, 330.0, 406.0), (472.0, 0.0, 406.0)],
    [(472.0, 0.0, 406.0), (472.0, 330.0, 406.0), (314.0, 330.0, 456.0), (314.0, 0.0, 456.0)],
    [(314.0, 0.0, 456.0), (314.0, 330.0, 456.0), (265.0, 330.0, 296.0), (265.0, 0.0, 296.0)],
    [(265.0, 0.0, 296.0), (265.0, 330.0, 296.0), (423.0, 330.0, 247.0), (423.0, 0.0, 247.0)],
]

# Reflectances: the published spectra averaged to RGB (a common approximation).
MATERIALS = {
    "white": (0.73, 0.71, 0.68),
    "red": (0.63, 0.065, 0.05),
    "green": (0.14, 0.45, 0.091),
    "light": (1.0, 1.0, 1.0),
}


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def centre(points):
    return tuple(sum(c) / len(points) for c in zip(*points))


def facing(corners, towards):
    """Winds the polygon so that its normal points towards `towards` (a point)."""
    n = cross(sub(corners[1], corners[0]), sub(corners[2], corners[0]))
    return corners if dot(n, sub(towards, corners[0])) > 0 else corners[::-1]


def away_from(corners, point):
    n = cross(sub(corners[1], corners[0]), sub(corners[2], corners[0]))
    return corners if dot(n, sub(corners[0], point)) > 0 else corners[::-1]


def cornell_polygons():
    polygons = [(name, mat, facing(c, ROOM_CENTRE)) for name, mat, c in ROOM]
    # The light faces down, into the room.
    polygons[-1] = ("light", "light", facing(LIGHT, (278.0, 0.0, 279.5)))
    for name, block in (("short_block", SHORT_BLOCK), ("tall_block", TALL_BLOCK)):
        middle = centre([p for face in block for p in face])
        middle = (middle[0], middle[1] * 0.5, middle[2])
        for face in block:
            polygons.append((name, "white", away_from(face, middle)))
    return polygons


def uv_of(name, p):
    """Texture coordinates for the textured variant: floor and back wall, 0..1 over the box."""
    if name == "floor":
        return (p[0] / 556.0, p[2] / 559.2)
    if name == "back_wall":
        return (1.0 - p[0] / 556.0, p[1] / 548.8)
    return None


def write_cornell(directory, textured):
    stem = "cornell-textured" if textured else "cornell"
    obj, mtl = [f"# The Cornell box, from its published measurements (millimetres).\n"
                f"# Made by scripts/make_scenes.py.\nmtllib {stem}.mtl\n"], []
    materials = dict(MATERIALS)
    if textured:
        materials["checker_floor"] = (1.0, 1.0, 1.0)
        materials["brick_wall"] = (1.0, 1.0, 1.0)
    vertex_count = uv_count = 0
    current = None
    for name, mat, corners in cornell_polygons():
        uvs = [uv_of(name, p) for p in corners] if textured else [None] * len(corners)
        if textured and name == "floor":
            mat = "checker_floor"
        if textured and name == "back_wall":
            mat = "brick_wall"
        obj.append(f"o {name}\n" if name != current else "")
        current = name
        obj.append(f"usemtl {mat}\n")
        for p in corners:
            obj.append("v %g %g %g\n" % p)
        corner_tokens = []
        for k, uv in enumerate(uvs):
            vertex_count += 1
            if uv is None:
                corner_tokens.append(f"{vertex_count}")
            else:
                uv_count += 1
                obj.append("vt %.6g %.6g\n" % uv)
                # The course's own models write faces as `f 1/1/ 2/2/ 3/3/`: keep that form here.
                corner_tokens.append(f"{vertex_count}/{uv_count}/")
        obj.append("f " + " ".join(corner_tokens) + "\n")
    for name, kd in materials.items():
        mtl.append(f"newmtl {name}\nKd {kd[0]} {kd[1]} {kd[2]}\nKs 0 0 0\nNs 1\n")
        if name == "checker_floor":
            mtl.append("map_Kd textures/checker.ppm\n")
        if name == "brick_wall":
            mtl.append("map_Kd textures/bricks.ppm\n")
        mtl.append("\n")
    with open(os.path.join(directory, f"{stem}.obj"), "w") as f:
        f.write("".join(obj))
    with open(os.path.join(directory, f"{stem}.mtl"), "w") as f:
        f.write("# Materials of the Cornell box. Made by scripts/make_scenes.py.\n" + "".join(mtl))


def write_checker(path, size=64, squares=8):
    """A P6 PPM checkerboard with a comment line, maxval 255."""
    cell = size // squares
    rows = []
    for y in range(size):
        for x in range(size):
            on = ((x // cell) + (y // cell)) % 2 == 0
            rows.append(bytes((235, 225, 200) if on else (40, 50, 90)))
    with open(path, "wb") as f:
        f.write(b"P6\n# checkerboard, made by scripts/make_scenes.py\n%d %d\n255\n" % (size, size))
        f.write(b"".join(rows))


def write_bricks(path, width=64, height=32):
    """A P3 (ASCII) PPM brick pattern with maxval 15 and comment lines between rows."""
    lines = ["P3", "# bricks, made by scripts/make_scenes.py", f"{width} {height}", "15"]
    for y in range(height):
        row = []
        course = y // 8
        for x in range(width):
            shifted = x + (8 if course % 2 else 0)
            mortar = y % 8 == 7 or shifted % 16 == 15
            row.append("12 12 11" if mortar else ("11 4 3" if (shifted // 16 + course) % 3 else "9 3 2"))
        lines.append(" ".join(row))
        if y % 8 == 7:
            lines.append(f"# end of course {course}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_sphere(path, stacks=32, slices=48):
    """A UV sphere of radius 1 with smooth normals (vn equal to the position)."""
    out = ["# A UV sphere with smooth normals. Made by scripts/make_scenes.py.\nmtllib sphere.mtl\n"
           "o sphere\nusemtl glossy\n"]
    for i in range(stacks + 1):
        theta = math.pi * i / stacks
        for j in range(slices + 1):
            phi = 2 * math.pi * j / slices
            p = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            out.append("v %.6f %.6f %.6f\n" % p)
            out.append("vn %.6f %.6f %.6f\n" % p)
            out.append("vt %.6f %.6f\n" % (j / slices, 1 - i / stacks))
    def index(i, j):
        return i * (slices + 1) + j + 1
    for i in range(stacks):
        for j in range(slices):
            a, b, c, d = index(i, j), index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)
            # Counter-clockwise seen from outside; the poles' degenerate halves are left out.
            if i != 0:
                out.append(f"f {a}/{a}/{a} {b}/{b}/{b} {d}/{d}/{d}\n")
            if i != stacks - 1:
                out.append(f"f {b}/{b}/{b} {c}/{c}/{c} {d}/{d}/{d}\n")
    with open(path, "w") as f:
        f.write("".join(out))
    with open(os.path.join(os.path.dirname(path), "sphere.mtl"), "w") as f:
        f.write("# Made by scripts/make_scenes.py.\nnewmtl glossy\nKd 0.2 0.35 0.8\nKs 0.6 0.6 0.6\nNs 40\n\n"
                "newmtl floor\nKd 0.7 0.7 0.7\nKs 0 0 0\nNs 1\n")


def write_floor(path):
    with open(path, "w") as f:
        f.write("# A floor square under the sphere. Made by scripts/make_scenes.py.\nmtllib sphere.mtl\n"
                "o floor\nusemtl floor\nv -3 0 -3\nv -3 0 3\nv 3 0 3\nv 3 0 -3\nvn 0 1 0\n"
                "f 1//1 2//1 3//1 4//1\n")


def main():
    directory = "scenes"
    os.makedirs(os.path.join(directory, "textures"), exist_ok=True)
    write_cornell(directory, textured=False)
    write_cornell(directory, textured=True)
    write_checker(os.path.join(directory, "textures", "checker.ppm"))
    write_bricks(os.path.join(directory, "textures", "bricks.ppm"))
    write_sphere(os.path.join(directory, "sphere.obj"))
    write_floor(os.path.join(directory, "floor.obj"))


if __name__ == "__main__":
    main()
