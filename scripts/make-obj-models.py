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
    unused-maps.obj/.mtl     a material with map_Ka and disp (not drawn yet: a warning) and d 0.5
    maps.obj/.mtl            a strip of quads, one material each, one per map of docs/scene-format.md's "OBJ maps" (norm with
                             -bm, a grey map_Bump, map_Ks, map_Ns with -imfchan, map_d from
                             luminance and from alpha, options not drawn, a missing image)
    maps-panel.obj/.mtl      the panel with maps: "bumped" on the left (a height map_Bump -bm 2,
                             map_Ks), "cut" on the right (map_Kd, map_d, map_Ns); and
    plain-panel.obj/.mtl     the same panel and materials without the maps
    tilt.png, heights.png, spec.png, mask.png, leaf.png, ramp.png   their images
    bad-bm.obj/.mtl, bad-option.obj/.mtl, escape-map.obj/.mtl   a -bm out of range, a
                             malformed option and a map outside the folder: refused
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
import math
import pathlib
import struct
import sys
import zlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests" / "data" / "obj-models"
MODELS = ROOT / "scenes" / "models"
SEEDS = ROOT / "tests" / "fuzz" / "corpus"

HEADER = "# written by scripts/make-obj-models.py; do not edit\n"


def png(width, height, pixel, channels=3):
    """An 8-bit RGB PNG (RGBA with channels=4); pixel(x, y) gives (r, g, b[, a])."""
    raw = b"".join(b"\x00" + bytes(c for x in range(width) for c in pixel(x, y))
                   for y in range(height))
    colour_type = 6 if channels == 4 else 2

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 0)) + chunk(b"IEND", b""))


def checker(x, y):
    return (235, 225, 200) if (x // 2 + y // 2) % 2 == 0 else (60, 90, 140)


def planks(x, y):
    """Vertical planks with dark seams and a little grain, warm brown."""
    seam = x % 8 == 0
    grain = ((x * 7 + y * 3) % 11) * 3
    base = (150 + grain, 100 + grain // 2, 55)
    return (60, 40, 25) if seam else base


def byte(unit):
    return max(0, min(255, round(255 * unit)))


def grey(value):
    return (byte(value),) * 3


def tilt(x, y):
    """A normal tilted towards +u everywhere: n = (0.6, 0, 0.8)."""
    return (byte(0.8), 128, byte(0.9))


def heights(x, y):
    """Gentle bumps, one period across the 16 texels each way."""
    return grey(0.5 + 0.4 * math.sin(2 * math.pi * (x + 0.5) / 16) *
                math.cos(2 * math.pi * (y + 0.5) / 16))


def spec(x, y):
    """Warm and dark squares of 2 x 2 texels: a specular colour that varies."""
    return (255, 200, 110) if (x // 2 + y // 2) % 2 == 0 else (40, 40, 40)


def mask(x, y):
    """A soft disc: opaque within 4 texels of the centre, clear beyond 7."""
    r = math.hypot(x + 0.5 - 8, y + 0.5 - 8)
    return grey(min(1, max(0, (7 - r) / 3)))


def leaf(x, y):
    """Green, with alpha 255 on the left half and 0 on the right."""
    return (40, 160, 60, 255 if x < 4 else 0)


def ramp(x, y):
    """Grey from 0.2 on the left to 1 on the right."""
    return grey(0.2 + 0.8 * x / 7)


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


def strip(materials, mtllib):
    """[-1, 1]^2 cut into one upright quad per material, left to right, each its own group
    named after its material and mapping the whole image (uv [0, 1]^2)."""
    n = len(materials)
    text = HEADER + f"mtllib {mtllib}\no strip\n"
    for k in range(n + 1):
        for y in (-1, 1):
            text += f"v {number(-1 + 2 * k / n)} {y} 0\n"
    text += "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
    for k, material in enumerate(materials):
        a, b, c, d = 2 * k + 1, 2 * k + 3, 2 * k + 4, 2 * k + 2
        text += f"g {material}\nusemtl {material}\n"
        text += f"f {a}/1/1 {b}/2/1 {c}/3/1 {d}/4/1\n"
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


MAPS_MTL = HEADER + """newmtl normals
Kd 0.8 0.8 0.8
map_Kd checker.png
norm -bm 0.5 tilt.png

newmtl heights
map_Bump -clamp on heights.png

newmtl shiny
Ks 1
Ns 40
map_Ks spec.png
map_Ns -imfchan g spec.png

newmtl grey-exponent
Ns 40
map_Ns ramp.png

newmtl cutout
map_Kd checker.png
map_d mask.png

newmtl leaf
Kd 0.5 0.5 0.5
map_d leaf.png

newmtl options
map_Kd -o 0.5 0 0 -mm 0 0.5 -bm 2 checker.png
map_Ks -imfchan r -s 1 1 1 spec.png

newmtl missing
map_Bump nowhere.png

newmtl replaced
map_Bump heights.png
norm tilt.png
"""

MAPS_PANEL_MTL = HEADER + """newmtl bumped
Kd 0.7 0.5 0.3
Ks 0.6
Ns 30
map_Bump -bm 2 heights.png
map_Ks spec.png

newmtl cut
Kd 0.9 0.9 0.9
Ks 1
Ns 60
map_Kd checker.png
map_d mask.png
map_Ns ramp.png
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
        TESTS / "unused-maps.mtl": HEADER + "newmtl glass\nKd 0.6 0.7 0.8\nd 0.5\nmap_Ka a.png\ndisp h.png\n",
        TESTS / "maps.obj": strip([line.split()[1] for line in MAPS_MTL.splitlines()
                                   if line.startswith("newmtl")], "maps.mtl"),
        TESTS / "maps.mtl": MAPS_MTL,
        TESTS / "maps-panel.obj": panel(("left", "bumped"), ("right", "cut"), "maps-panel.mtl"),
        TESTS / "maps-panel.mtl": MAPS_PANEL_MTL,
        TESTS / "plain-panel.obj": panel(("left", "bumped"), ("right", "cut"), "plain-panel.mtl"),
        TESTS / "plain-panel.mtl": HEADER + "".join(
            line + "\n" for line in MAPS_PANEL_MTL.splitlines()[1:] if "map_" not in line),
        TESTS / "bad-bm.obj": panel(("left", "a"), ("right", "a"), "bad-bm.mtl"),
        TESTS / "bad-bm.mtl": HEADER + "newmtl a\nKd 1\nnorm -bm 9 tilt.png\n",
        TESTS / "bad-option.obj": panel(("left", "a"), ("right", "a"), "bad-option.mtl"),
        TESTS / "bad-option.mtl": HEADER + "newmtl a\nmap_Ks -clamp maybe spec.png\n",
        TESTS / "escape-map.obj": panel(("left", "a"), ("right", "a"), "escape-map.mtl"),
        TESTS / "escape-map.mtl": HEADER + "newmtl a\nmap_Ns ../outside.png\n",
        TESTS / "tilt.png": png(8, 8, tilt),
        TESTS / "heights.png": png(16, 16, heights),
        TESTS / "spec.png": png(8, 8, spec),
        TESTS / "mask.png": png(16, 16, mask),
        TESTS / "leaf.png": png(8, 8, leaf, channels=4),
        TESTS / "ramp.png": png(8, 8, ramp),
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
