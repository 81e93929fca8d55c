#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes scenes/models/vase.obj: a fluted vase turned on a lathe, the project's own sample model.

    scripts/make-vase.py            (rerun after a change here; commit the OBJ it writes)
    scripts/make-vase.py --check    (exit 1 if the committed file is not what this writes)

A profile r(y) (a Catmull-Rom curve through a few hand-picked points) is swept round the y axis,
with five flutes, r * (1 + FLUTE * cos(5 theta)), so a turn of the vase shows. The wall has a
thickness: the outer surface, a flat rim, the inner surface and two flat bottoms, so the rim and
the bottom edge are creases (90 degrees) that smooth normals with a 30 degree crease keep sharp.
The file has `v`, `vt` and quad `f` lines and no `vn`: the scene asks for "normals": "smooth".
It fits the cube [-1, 1]^3 like the built-in meshes, standing on y = -1.
"""
import math
import pathlib
import sys

SLICES = 40  # around the axis: 8 per flute
ROWS = 24  # along the profile
FLUTES = 5
FLUTE = 0.06
WALL = 0.05
# (y, r) of the outer profile, bottom to lip.
PROFILE = [(-1.0, 0.42), (-0.55, 0.66), (-0.05, 0.55), (0.45, 0.24), (0.8, 0.23), (1.0, 0.34)]


def catmull_rom(points, t):
    """The profile at t in [0, 1], through every point, with tangents from the neighbours."""
    n = len(points) - 1
    k = min(int(t * n), n - 1)
    u = t * n - k
    p = [points[max(k - 1, 0)], points[k], points[k + 1], points[min(k + 2, n)]]
    u2, u3 = u * u, u * u * u
    w = (-0.5 * u3 + u2 - 0.5 * u, 1.5 * u3 - 2.5 * u2 + 1, -1.5 * u3 + 2 * u2 + 0.5 * u,
         0.5 * u3 - 0.5 * u2)
    return tuple(sum(w[i] * p[i][c] for i in range(4)) for c in range(2))


def make():
    lines = ["# vase.obj: written by scripts/make-vase.py (shadelab's own sample model)",
             f"# {SLICES} slices, {ROWS} rows, {FLUTES} flutes; no vn: load it with smooth normals"]
    vertices, uvs, faces = [], [], []

    def ring(y, radius, v):
        """SLICES + 1 vertices round the axis (the last repeats the first with u = 1)."""
        first = len(vertices) + 1
        for s in range(SLICES + 1):
            theta = 2 * math.pi * (s % SLICES) / SLICES
            r = radius * (1 + FLUTE * math.cos(FLUTES * theta))
            vertices.append((r * math.sin(theta), y, r * math.cos(theta)))
            uvs.append((s / SLICES, v))
        return first

    def band(lower, upper, outward):
        """Quads between two rings, counter-clockwise seen from the side they face."""
        for s in range(SLICES):
            a, b, c, d = lower + s, lower + s + 1, upper + s + 1, upper + s
            faces.append((a, b, c, d) if outward else (a, d, c, b))

    def disc(y, radius, v, up):
        """A flat bottom: a fan from the centre to a ring."""
        edge = ring(y, radius, v)
        vertices.append((0.0, y, 0.0))
        uvs.append((0.5, v))
        centre = len(vertices)
        for s in range(SLICES):
            a, b = edge + s, edge + s + 1
            faces.append((centre, a, b) if up else (centre, b, a))

    outer = []
    for i in range(ROWS + 1):
        y, r = catmull_rom(PROFILE, i / ROWS)
        outer.append(ring(y, r, 0.5 * i / ROWS))
    for i in range(ROWS):
        band(outer[i], outer[i + 1], True)
    # The inner wall, from the lip down to an inner bottom 2 * WALL above the outer one: the
    # profile from t = 1 down to the t where it reaches that height (found by bisection).
    floor_y = PROFILE[0][0] + 2 * WALL
    low, high = 0.0, 1.0
    for _ in range(60):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if catmull_rom(PROFILE, mid)[0] < floor_y else (low, mid)
    t_floor = high
    inner = []
    for j in range(ROWS + 1):
        y, r = catmull_rom(PROFILE, 1 - (1 - t_floor) * j / ROWS)
        inner.append(ring(y, r - WALL, 0.5 + 0.5 * j / ROWS))
    for j in range(ROWS):
        band(inner[j + 1], inner[j], False)
    # The rim joins the outer lip to the inner one, facing up.
    band(inner[0], outer[ROWS], False)
    disc(PROFILE[0][0], PROFILE[0][1], 0.0, False)
    y, r = catmull_rom(PROFILE, t_floor)
    disc(y, r - WALL, 1.0, True)

    lines += [f"v {x:.5f} {y:.5f} {z:.5f}" for x, y, z in vertices]
    lines += [f"vt {u:.5f} {v:.5f}" for u, v in uvs]
    lines += ["f " + " ".join(f"{i}/{i}" for i in face) for face in faces]
    return "\n".join(lines) + "\n"


def main():
    target = pathlib.Path(__file__).resolve().parent.parent / "scenes" / "models" / "vase.obj"
    text = make()
    if "--check" in sys.argv[1:]:
        if not target.exists() or target.read_text() != text:
            print(f"{target} differs from what scripts/make-vase.py writes; rerun it")
            return 1
        return 0
    target.write_text(text)
    print(f"wrote {target} ({text.count(chr(10) + 'f ')} faces)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
