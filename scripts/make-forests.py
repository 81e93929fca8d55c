#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes scenes/forest.json and scenes/forest-night.json: one forest, by day and by night.

    scripts/make-forests.py          (rerun after a change here; commit the JSON it writes)

The trees and bushes are placed by a fixed-seed generator of our own (a 32-bit xorshift), not
Python's `random`, so the files are the same on every machine and Python version. Both scenes
share the placement, so the night forest is the day forest in the dark.
"""
import json
import math
import pathlib

SEED = 2026
TREES = 64
BUSHES = 64
HALF = 28.0  # the ground is [-HALF - 2, HALF + 2] square; plants stay inside HALF
CLEARING = (0.0, 6.0, 4.0)  # x, z, radius: kept free in front of the camera


class XorShift:
    def __init__(self, seed):
        self.state = seed & 0xFFFFFFFF or 1

    def next(self):  # in [0, 1)
        x = self.state
        x ^= (x << 13) & 0xFFFFFFFF
        x ^= x >> 17
        x ^= (x << 5) & 0xFFFFFFFF
        self.state = x
        return x / 4294967296.0

    def between(self, low, high):
        return low + (high - low) * self.next()


def r(value):
    return round(value, 3)


def place(rng, count, spacing, taken):
    """`count` points at least `spacing` from each other and from `taken`, off the clearing."""
    points = []
    while len(points) < count:
        x, z = rng.between(-HALF, HALF), rng.between(-HALF, HALF)
        cx, cz, radius = CLEARING
        if math.hypot(x - cx, z - cz) < radius:
            continue
        if all(math.hypot(x - px, z - pz) >= spacing for px, pz, _ in taken + points):
            points.append((x, z, spacing))
    return points


def plants():
    rng = XorShift(SEED)
    trees = place(rng, TREES, 2.6, [])
    bushes = place(rng, BUSHES, 1.2, trees)
    objects = []
    for i, (x, z, _) in enumerate(trees):
        size = rng.between(1.1, 2.0)  # the tree is 2 tall on y = -1: height 2 * size
        seed = 1 + int(rng.next() * 24)
        turn = rng.between(0, 360)
        objects.append({"name": f"tree-{i + 1}", "mesh": {"type": "tree", "seed": seed},
                        "material": "plant",
                        "transform": [{"translate": [r(x), r(size), r(z)]},
                                      {"rotate": {"axis": [0, 1, 0], "degrees": r(turn)}},
                                      {"scale": r(size)}]})
    for i, (x, z, _) in enumerate(bushes):
        size = rng.between(0.35, 0.7)
        seed = 1 + int(rng.next() * 24)
        turn = rng.between(0, 360)
        objects.append({"name": f"bush-{i + 1}", "mesh": {"type": "bush", "seed": seed},
                        "material": "shrub",
                        "transform": [{"translate": [r(x), r(size), r(z)]},
                                      {"rotate": {"axis": [0, 1, 0], "degrees": r(turn)}},
                                      {"scale": r(size)}]})
    return objects


def ground(night):
    # By day the ground casts no shadow: it lies under every caster, and drawn into the sun's
    # map it would cover every texel of it (docs/performance.md, "Shadows").
    shadowless = {} if night else {"castsShadows": False}
    return {"name": "ground", "mesh": "plane", "material": "ground", **shadowless,
            "transform": [{"scale": [HALF + 2, 1, HALF + 2]}]}


# The ground is the generator's tileable grass (tools/TextureGenerator.cpp, `make textures`);
# trees and bushes share its bark-and-leaves atlas: the lower half of plant.png (trunk, v in
# [1/16, 7/16]) is bark, the upper half (leaves) foliage.
def materials(night):
    return {
        "ground": {"model": "lambert", "shading": "phong", "uvScale": [HALF + 2, HALF + 2],
                   "texture": {"file": "textures/ground.png"}},
        "plant": {"model": "lambert", "shading": "phong",
                  "texture": {"file": "textures/plant.png"}},
        "shrub": {"model": "blinn", "shading": "phong", "rs": 0.08, "h": 12,
                  "texture": {"file": "textures/plant.png"}},
        "glow": {"model": "constant", "rd": [1.0, 0.92, 0.45]},
    }


def firefly_path(cx, cy, cz, radius, lift, period):
    """A closed two-segment Bezier loop around (cx, cy, cz): P6 = P0, and P5, P0, P1 on one
    line, so the firefly turns smoothly where the loop closes."""
    k = radius * 4.0 / 3.0
    points = [[cx + radius, cy, cz], [cx + radius, cy + lift, cz + k],
              [cx - radius, cy - lift, cz + k], [cx - radius, cy, cz],
              [cx - radius, cy + lift, cz - k], [cx + radius, cy - lift, cz - k],
              [cx + radius, cy, cz]]
    return {"points": [[r(v) for v in p] for p in points], "period": period, "loop": True,
            "align": True}


FIREFLIES = [(-2.5, 1.2, 5.0, 1.6, 0.5, 7), (2.8, 0.9, 4.0, 1.2, 0.4, 9),
             (0.5, 1.6, 1.5, 2.2, 0.6, 11), (-4.5, 0.8, 0.5, 1.0, 0.3, 6),
             (4.5, 1.4, 7.5, 1.4, 0.5, 8)]


def forest(night):
    scene = {
        "format": 1,
        "name": "forest-night" if night else "forest",
        "description": ("the forest by night: the flashlight and five fireflies on Bezier loops, "
                        "each carrying its light") if night else
                       ("a forest of 64 trees and 64 bushes on a textured ground, a sun casting "
                        "the trees' shadows, the flashlight and a sky"),
        "size": [1280, 720],
        "background": [0.01, 0.01, 0.03] if night else [0.6, 0.75, 0.9],
        "colorSpace": "srgb",
        "ambient": 0.04 if night else 0.3,
        "camera": {"eye": [0, 2.2, 16], "target": [0, 1.4, 0], "fovY": 55, "far": 120},
        "lights": [],
        "materials": materials(night),
        "objects": [ground(night)] + plants(),
        "sky": {"gradient": {"zenith": [0.005, 0.01, 0.04], "horizon": [0.03, 0.04, 0.08],
                             "nadir": [0.01, 0.01, 0.01]}} if night else
               {"gradient": {"zenith": [0.18, 0.38, 0.8], "horizon": [0.75, 0.83, 0.92],
                             "nadir": [0.3, 0.3, 0.28]}},
    }
    if night:
        scene["lights"] = [
            {"type": "directional", "direction": [0.3, -1, 0.5], "color": [0.05, 0.06, 0.1]},
            {"type": "flashlight", "color": 1.4, "attenuation": [1, 0, 0.01],
             "innerDegrees": 12, "outerDegrees": 18}]
        for i, (x, y, z, radius, lift, period) in enumerate(FIREFLIES):
            name = f"firefly-{i + 1}"
            scene["objects"].append({"name": name, "mesh": {"type": "icosphere", "subdivisions": 1},
                                     "material": "glow",
                                     "transform": [{"bezier": firefly_path(x, y, z, radius, lift,
                                                                           period)},
                                                   {"scale": 0.07}]})
            scene["lights"].append({"type": "point", "attachedTo": name,
                                    "color": [1.2, 1.0, 0.45], "attenuation": [1, 0, 1.2]})
    else:
        scene["lights"] = [
            {"type": "directional", "direction": [-0.5, -1, -0.35], "color": [1.0, 0.95, 0.85],
             "castsShadows": True},
            {"type": "flashlight", "color": 0.5, "attenuation": [1, 0, 0.02],
             "innerDegrees": 12, "outerDegrees": 18}]
    return scene


def write(scene, path):
    # One object per line keeps diffs of the generated files readable.
    lines = ["{"]
    keys = list(scene)
    for i, key in enumerate(keys):
        end = "," if i + 1 < len(keys) else ""
        if key in ("objects", "lights"):
            items = ",\n".join("    " + json.dumps(item) for item in scene[key])
            lines.append(f'  "{key}": [\n{items}\n  ]{end}')
        elif key == "materials":
            items = ",\n".join(f"    {json.dumps(name)}: {json.dumps(m)}"
                               for name, m in scene[key].items())
            lines.append(f'  "{key}": {{\n{items}\n  }}{end}')
        else:
            lines.append(f"  {json.dumps(key)}: {json.dumps(scene[key])}{end}")
    lines.append("}")
    path.write_text("\n".join(lines) + "\n")


def main():
    scenes = pathlib.Path(__file__).resolve().parent.parent / "scenes"
    write(forest(False), scenes / "forest.json")
    write(forest(True), scenes / "forest-night.json")


if __name__ == "__main__":
    main()
