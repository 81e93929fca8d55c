#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the OBJ models with materials and groups of issue 21, all the project's own:

  tests/data/obj-models/   test files, each a flat shape in the z = 0 plane facing +z inside
                           [-1, 1]^2 (so a test can render it head-on and know what it covers):
    two-materials.obj/.mtl   a panel: its left half "paint" (Kd, Ks, Ns), its right half
                             "tiles" textured with checker.png (map_Kd), groups left and right
    checker.png              8 x 8 squares, 16 x 16 texels
    groups.obj               two groups, one material (none named): two named parts
    missing-mtl.obj          names a library that is not there (a warning, not an error)
    undefined-usemtl.obj     uses a material its library does not define (a warning)
    unused-maps.obj/.mtl     a material with map_Bump (not drawn yet: a warning) and d 0.5
    glass.obj/.mtl           "clear" (d 0.25) on the left, "smoked" (Tr 0.5) on the right:
                             both blended (alphaMode blend, docs/lighting.md "Transparency")
    bad-kd.obj/.mtl          Kd -0.5: out of rd's range (an error naming the .mtl)
    escape.obj, absolute.obj mtllib ../escape.mtl and mtllib /dev/zero: refused
    illum.obj/.mtl           illum 0 (constant) on the left, illum 1 (lambert) on the right
  scenes/models/crate.obj/.mtl/.png   the built-in `models` scene's crate: a cube whose sides
                           are planks (map_Kd crate.png) and whose lid and base are "iron"

    scripts/make-obj-models.py            (rerun after a change here; commit what it writes)
    scripts/make-obj-models.py --check    (exit 1 if the committed files are not what this writes)

PNGs are written with stored (uncompressed) deflate blocks, so the bytes do not depend on the
zlib version. They are small on purpose: the tests draw them magnified, where the CPU
reference's bilinear lookup is what the GPU does (reference/TextureSampling.h).
"""
import pathlib
import struct
import sys
import zlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests" / "data" / "obj-models"
MODELS = ROOT / "scenes" / "models"
SEEDS = ROOT / "tests" / "fuzz" / "corpus"

HEADER = "# written by scripts/make-obj-models.py; do not edit\n"


def png(width, height, pixel):
    """An 8-bit RGB PNG; pixel(x, y) gives (r, g, b)."""
    raw = b"".join(b"\x00" + bytes(c for x in range(width) for c in pixel(x, y))
                   for y in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 0)) + chunk(b"IEND", b""))


def checker(x, y):
    return (235, 225, 200) if (x // 2 + y // 2) % 2 == 0 else (60, 90, 140)


def planks(x, y):
    """Vertical planks with dark seams and a little grain, warm brown."""
    seam = x % 8 == 0
    grain = ((x * 7 + y * 3) % 11) * 3
    base = (150 + grain, 100 + grain // 2, 55)
    return (60, 40, 25) if seam else base


def number(x):
    text = f"{x:.6f}".rstrip("0").rstrip(".")
    return "0" if text == "-0" else text


def panel(left, right, mtllib=None, named=True):
    """The panel [-1, 1]^2 as two halves, each two triangles as one quad: left uses
    `left` (group, material), right `right`; material None writes no usemtl."""
    text = HEADER + (f"mtllib {mtllib}\n" if mtllib else "") + "o panel\n"
    for y in (-1, 1):
        for x in (-1, 0, 1):
            text += f"v {x} {y} 0\n"
    for y in (0, 1):
        for x in (0, 0.5, 1):
            text += f"vt {number(x * 2)} {number(y)}\n"
    text += "vn 0 0 1\n"
    for (group, material), (a, b, c, d) in ((left, (1, 2, 5, 4)), (right, (2, 3, 6, 5))):
        if named:
            text += f"g {group}\n"
        if material:
            text += f"usemtl {material}\n"
        text += "f " + " ".join(f"{k}/{k}/1" for k in (a, b, c, d)) + "\n"
    return text


TWO_MATERIALS_MTL = HEADER + """newmtl paint
Ka 0.1 0.05 0.05
Kd 0.8 0.25 0.2
Ks 0.4 0.4 0.4
Ns 24
illum 2

newmtl tiles
Ka 0.1 0.1 0.1
Ks 0.2
Ns 8
illum 2
map_Kd -s 1 1 1 checker.png
"""


def cube(mtllib):
    """The cube [-1, 1]^3: four sides "planks" (textured, one plank texture across each) in
    group sides, top and bottom "iron" in group lid."""
    text = HEADER + f"mtllib {mtllib}\no crate\n"
    corners = [(x, y, z) for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)]
    for x, y, z in corners:
        text += f"v {x} {y} {z}\n"
    text += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    normals = [(1, 0, 0), (-1, 0, 0), (0, 0, 1), (0, 0, -1), (0, 1, 0), (0, -1, 0)]
    for n in normals:
        text += "vn " + " ".join(str(c) for c in n) + "\n"

    def index(x, y, z):
        return corners.index((x, y, z)) + 1

    # Each face counter-clockwise seen from outside, starting bottom-left in its own view.
    faces = {
        1: [(1, -1, 1), (1, -1, -1), (1, 1, -1), (1, 1, 1)],
        2: [(-1, -1, -1), (-1, -1, 1), (-1, 1, 1), (-1, 1, -1)],
        3: [(-1, -1, 1), (1, -1, 1), (1, 1, 1), (-1, 1, 1)],
        4: [(1, -1, -1), (-1, -1, -1), (-1, 1, -1), (1, 1, -1)],
        5: [(-1, 1, 1), (1, 1, 1), (1, 1, -1), (-1, 1, -1)],
        6: [(-1, -1, -1), (1, -1, -1), (1, -1, 1), (-1, -1, 1)],
    }
    for group, material, which in (("sides", "planks", (1, 2, 3, 4)), ("lid", "iron", (5, 6))):
        text += f"g {group}\nusemtl {material}\n"
        for n in which:
            text += "f " + " ".join(f"{index(*p)}/{k + 1}/{n}" for k, p in enumerate(faces[n])) + "\n"
    return text


CRATE_MTL = HEADER + """newmtl planks
Ka 0.3 0.3 0.3
Ks 0.15 0.15 0.15
Ns 12
illum 2
map_Kd crate.png

newmtl iron
Ka 0.05 0.05 0.05
Kd 0.18 0.19 0.21
Ks 0.8 0.8 0.8
Ns 90
illum 2
"""


def files():
    out = {
        TESTS / "two-materials.obj": panel(("left", "paint"), ("right", "tiles"), "two-materials.mtl"),
        TESTS / "two-materials.mtl": TWO_MATERIALS_MTL,
        TESTS / "checker.png": png(16, 16, checker),
        TESTS / "groups.obj": panel(("top", None), ("bottom", None)),
        TESTS / "missing-mtl.obj": panel(("left", "paint"), ("right", "tiles"), "nowhere.mtl"),
        TESTS / "undefined-usemtl.obj": panel(("left", "paint"), ("right", "lacquer"), "two-materials.mtl"),
        TESTS / "unused-maps.obj": panel(("left", "glass"), ("right", "glass"), "unused-maps.mtl"),
        TESTS / "unused-maps.mtl": HEADER + "newmtl glass\nKd 0.6 0.7 0.8\nd 0.5\nmap_Bump -bm 0.5 bumps.png\n",
        TESTS / "glass.obj": panel(("left", "clear"), ("right", "smoked"), "glass.mtl"),
        TESTS / "glass.mtl": HEADER + "newmtl clear\nKd 0.6 0.8 0.9\nd 0.25\n\nnewmtl smoked\nKd 0.3 0.3 0.3\nTr 0.5\n",
        TESTS / "bad-kd.obj": panel(("left", "bad"), ("right", "bad"), "bad-kd.mtl"),
        TESTS / "bad-kd.mtl": HEADER + "newmtl bad\nKd -0.5 0.2 0.2\n",
        TESTS / "escape.obj": panel(("left", "paint"), ("right", "paint"), "../escape.mtl"),
        TESTS / "absolute.obj": panel(("left", "paint"), ("right", "paint"), "/dev/zero"),
        TESTS / "illum.obj": panel(("left", "flat"), ("right", "matte"), "illum.mtl"),
        TESTS / "illum.mtl": HEADER + "newmtl flat\nKd 0.9 0.6 0.1\nillum 0\n\nnewmtl matte\nKd 0.2 0.6 0.9\nKs 1\nillum 1\n",
        MODELS / "crate.obj": cube("crate.mtl"),
        MODELS / "crate.mtl": CRATE_MTL,
        MODELS / "crate.png": png(32, 32, planks),
    }
    # Seeds of the fuzz targets: the OBJ files for fuzz_obj, the libraries for fuzz_mtl.
    for path in list(out):
        if path.suffix in (".obj", ".mtl") and path.parent == TESTS:
            target = "obj" if path.suffix == ".obj" else "mtl"
            out[SEEDS / target / ("model-" + path.name)] = out[path]
    out[SEEDS / "mtl" / "model-crate.mtl"] = CRATE_MTL
    return {path: data if isinstance(data, bytes) else data.encode() for path, data in out.items()}


def write_or_check(written, script):
    """Writes `written` ({path: bytes}), or with --check lists the files that differ from it;
    `script` is the script's name for the message. Shared by make-gltf-models.py."""
    check = "--check" in sys.argv[1:]
    stale = []
    for path, data in written.items():
        if check:
            if not path.exists() or path.read_bytes() != data:
                stale.append(str(path.relative_to(ROOT)))
        else:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)
    if stale:
        print(script + ": stale: " + ", ".join(stale) + "; run scripts/" + script + ".py",
              file=sys.stderr)
        return 1
    return 0


def main():
    return write_or_check(files(), "make-obj-models")


if __name__ == "__main__":
    sys.exit(main())
