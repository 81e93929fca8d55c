#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes tests/data/obj-quirks/ (and the same as seeds tests/fuzz/corpus/obj/quirk-*): small OBJ files, one for each exporter quirk that mainstream
loaders (tinyobjloader, assimp) read and shadelab must read too (issue 21).

    scripts/make-obj-quirks.py            (rerun after a change here; commit what it writes)
    scripts/make-obj-quirks.py --check    (exit 1 if the committed files are not what this writes)

Every file is a flat shape in the z = 0 plane facing +z, inside [-1, 1]^2, so a test can render
it head-on and know what it must cover:

  dangling-vn.obj    a 2 x 2 grid of quads written v/vt/vn with no vn lines (OpenSubdiv's shapes)
  nan-vn.obj         two quads, the second using `vn nan nan nan` (scanned data)
  dangling-vt.obj    a quad whose vt index points past the file's texture coordinates
  cr-only.obj        a quad and a triangle with old-Mac CR line endings
  bom-crlf.obj       a quad after a UTF-8 byte-order mark, with Windows CRLF line endings
  utf16.obj          a triangle saved as UTF-16 (little-endian, with its mark): refused clearly
  concave-7gon.obj   one concave 7-gon face, and concave-7gon-known.obj: the same polygon as
                     the five triangles of a triangulation worked out by hand
  polygon-100.obj    one 100-gon face (a 50-pointed star), and polygon-100-known.obj: the star
                     as a fan of 100 triangles around its centre
"""
import math
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "tests" / "data" / "obj-quirks"
# The same files, as seeds of the OBJ fuzz target (named quirk-NAME there).
SEEDS = ROOT / "tests" / "fuzz" / "corpus" / "obj"

HEADER = "# written by scripts/make-obj-quirks.py; do not edit\n"

# The 7-gon A..G (file vertices 1..7) and its hand triangulation: BCD, DEF, FGA are ears, and
# ABDF is a convex quad split along AD. Its area is 8.4 (shoelace), 1.512 once scaled.
SEVEN = [(0, 0), (4, 0), (4, 3), (2, 1.2), (0, 3), (1, 1.5), (-1, 1.5)]
SEVEN_TRIANGLES = [(2, 3, 4), (4, 5, 6), (6, 7, 1), (1, 2, 4), (1, 4, 6)]


def number(x):
    text = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def vertex(x, y):
    return f"v {number(x)} {number(y)} 0\n"


def grid_quads():
    """A 2 x 2 grid of quads over [-1, 1]^2: 9 vertices, 4 faces, each corner's index k as
    v/vt/vn k/k/k (vt lines given, vn lines not)."""
    text = ""
    for j in range(3):
        for i in range(3):
            text += vertex(i - 1, j - 1)
    for j in range(3):
        for i in range(3):
            text += f"vt {number(i / 2)} {number(j / 2)}\n"
    for j in range(2):
        for i in range(2):
            a = j * 3 + i + 1
            corners = [a, a + 1, a + 4, a + 3]
            text += "f " + " ".join(f"{k}/{k}/{k}" for k in corners) + "\n"
    return text


def nan_vn():
    text = vertex(-1, -1) + vertex(0, -1) + vertex(1, -1) + vertex(-1, 1) + vertex(0, 1)
    text += vertex(1, 1) + "vn 0 0 1\nvn nan nan nan\n"
    return text + "f 1//1 2//1 5//1 4//1\nf 2//2 3//2 6//2 5//2\n"


def dangling_vt():
    text = vertex(-1, -1) + vertex(1, -1) + vertex(1, 1) + vertex(-1, 1)
    text += "vt 0 0\nvt 1 0\nvt 1 1\n"
    return text + "f 1/1 2/2 3/3 4/9\n"


def quad_and_triangle():
    return (vertex(-1, -1) + vertex(0, -1) + vertex(0, 1) + vertex(-1, 1) + vertex(0.2, -1) +
            vertex(1, -1) + vertex(1, 1) + "f 1 2 3 4\nf 5 6 7\n")


def scaled(points):
    """The 7-gon fitted into [-1, 1]^2: x from -1..4 and y from 0..3 to about -0.9..0.9."""
    return [((x - 1.5) * 0.36, (y - 1.5) * 0.5) for x, y in points]


def seven_gon():
    text = "".join(vertex(x, y) for x, y in scaled(SEVEN))
    return text, text + "f " + " ".join(str(k + 1) for k in range(7)) + "\n"


def seven_known():
    text, _ = seven_gon()
    return text + "".join(f"f {a} {b} {c}\n" for a, b, c in SEVEN_TRIANGLES)


def star():
    points = []
    for k in range(100):
        r = 0.9 if k % 2 == 0 else 0.55
        a = k * math.pi / 50
        points.append((r * math.cos(a), r * math.sin(a)))
    return "".join(vertex(x, y) for x, y in points)


def files():
    _, seven = seven_gon()
    return {
        "dangling-vn.obj": (HEADER + grid_quads()).encode(),
        "nan-vn.obj": (HEADER + nan_vn()).encode(),
        "dangling-vt.obj": (HEADER + dangling_vt()).encode(),
        "cr-only.obj": (HEADER + quad_and_triangle()).replace("\n", "\r").encode(),
        "bom-crlf.obj": b"\xef\xbb\xbf" + (HEADER + quad_and_triangle()).replace("\n", "\r\n").encode(),
        "utf16.obj": (HEADER + vertex(0, 0) + vertex(1, 0) + vertex(0, 1) + "f 1 2 3\n").encode("utf-16"),
        "concave-7gon.obj": (HEADER + seven).encode(),
        "concave-7gon-known.obj": (HEADER + seven_known()).encode(),
        "polygon-100.obj": (HEADER + star() + "f " + " ".join(str(k + 1) for k in range(100)) + "\n").encode(),
        "polygon-100-known.obj": (HEADER + star() + vertex(0, 0) +
                                  "".join(f"f 101 {k + 1} {(k + 1) % 100 + 1}\n" for k in range(100))).encode(),
    }


def main():
    check = "--check" in sys.argv[1:]
    stale = []
    OUT.mkdir(parents=True, exist_ok=True)
    for name, data in files().items():
        for path in (OUT / name, SEEDS / ("quirk-" + name)):
            if check:
                if not path.exists() or path.read_bytes() != data:
                    stale.append(str(path.relative_to(ROOT)))
            else:
                path.write_bytes(data)
    if stale:
        print("make-obj-quirks: stale: " + ", ".join(stale) + "; run scripts/make-obj-quirks.py",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
