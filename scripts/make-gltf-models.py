#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes the glTF 2.0 models of issue 21, all the project's own:

  tests/data/gltf-models/
    cube.gltf/.bin, checker.png   the cube [-1, 1]^3, 24 vertices with face normals and uvs,
                             its base colour the checker (metallic 0, roughness 0.5)
    cube.glb                 the same cube as one binary file, the image in a buffer view
    hierarchy.gltf           two nodes, "base" (a matrix) and its child "top" (translation,
                             rotation, scale), each a red or blue cube; the buffer is a data: URI
    sphere.bin               a UV sphere (32 x 16), positions, normals and uvs
    metal-sphere.gltf        gold, metallic 1, roughness 0.35
    rough-sphere.gltf        brick red, metallic 0, roughness 0.9
    lights.gltf              the rough sphere with KHR_lights_punctual lights on two nodes (a
                             point "lamp" at (0, 2, 2) and a directional "sun" turned -90 degrees
                             about x, so it shines down) and a camera node at (0, 0, 5)
  and hostile ones, each refused with one line:
    escape.gltf              a buffer uri "../escape.bin"
    absolute.gltf            a buffer uri "/etc/hostname"
    devzero.gltf             a buffer uri "/dev/zero"
    big-data-uri.gltf        a 20 000-character data: URI (over the limit when the file-size
                             budget is 64 KiB, as the test sets it)
    bad-accessor.gltf        an accessor of 100 positions in a 36-byte buffer view
    bad-index.gltf           index 7 of a triangle of 3 vertices
    two-parents.gltf         a node that two nodes list as their child
    deep.gltf                a chain of 300 nodes, each the child of the one before
    image-outside.glb        an image whose buffer view runs 64 KiB past its buffer (tinygltf
                             2.7 hands such a view to the image callback unchecked)
  scenes/models/gem.glb      the built-in `models` scene's glTF sample: a metallic sphere
  tests/fuzz/corpus/gltf/    the self-contained ones as seeds of fuzz_gltf
  tests/fuzz/regressions/gltf/  image-outside.glb, replayed by fuzz.replay.gltf

    scripts/make-gltf-models.py            (rerun after a change here; commit what it writes)
    scripts/make-gltf-models.py --check    (exit 1 if the committed files are not what this writes)
"""
import base64
import importlib.util
import json
import math
import pathlib
import struct
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
TESTS = ROOT / "tests" / "data" / "gltf-models"
MODELS = ROOT / "scenes" / "models"
SEEDS = ROOT / "tests" / "fuzz" / "corpus" / "gltf"
REGRESSIONS = ROOT / "tests" / "fuzz" / "regressions" / "gltf"

# The PNG writer, the checker and the write-or-check of the OBJ models' script: the same
# texture, the same bytes, the same --check.
_spec = importlib.util.spec_from_file_location("obj_models", ROOT / "scripts" / "make-obj-models.py")
obj_models = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(obj_models)

FLOAT, USHORT = 5126, 5123


def cube():
    """24 vertices (4 a face, face normals), uvs in glTF's top-left convention, 36 indices."""
    positions, normals, uvs, indices = [], [], [], []
    for axis in range(3):
        for sign in (1, -1):
            n = [0, 0, 0]
            n[axis] = sign
            u = [0, 0, 0]
            u[(axis + 1) % 3] = 1
            v = [0, 0, 0]
            v[(axis + 2) % 3] = 1
            if sign < 0:
                u, v = v, u  # keep the corners counter-clockwise seen from outside
            base = len(positions)
            for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append([n[i] + a * u[i] + b * v[i] for i in range(3)])
                normals.append(n)
                uvs.append([(a + 1) / 2, 1 - (b + 1) / 2])
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, normals, uvs, indices


def sphere(slices=32, stacks=16):
    positions, normals, uvs, indices = [], [], [], []
    for j in range(stacks + 1):
        theta = math.pi * j / stacks
        for i in range(slices + 1):
            phi = 2 * math.pi * i / slices
            p = [math.sin(theta) * math.sin(phi), math.cos(theta), math.sin(theta) * math.cos(phi)]
            p = [round(c, 6) for c in p]
            positions.append(p)
            normals.append(p)
            uvs.append([i / slices, j / stacks])
    for j in range(stacks):
        for i in range(slices):
            a = j * (slices + 1) + i
            b = a + slices + 1
            if j != 0:
                indices += [a, b, a + 1]
            if j != stacks - 1:
                indices += [a + 1, b, b + 1]
    return positions, normals, uvs, indices


def pack(mesh):
    """The mesh's bytes (positions, normals, uvs, indices; each part 4-aligned) and the
    bufferViews and accessors that describe them, for buffer 0."""
    positions, normals, uvs, indices = mesh
    parts = [(b"".join(struct.pack("<3f", *p) for p in positions), "VEC3", FLOAT, len(positions), 34962),
             (b"".join(struct.pack("<3f", *n) for n in normals), "VEC3", FLOAT, len(normals), 34962),
             (b"".join(struct.pack("<2f", *t) for t in uvs), "VEC2", FLOAT, len(uvs), 34962),
             (struct.pack("<%dH" % len(indices), *indices), "SCALAR", USHORT, len(indices), 34963)]
    data, views, accessors = b"", [], []
    for k, (raw, kind, component, count, target) in enumerate(parts):
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(raw), "target": target})
        accessor = {"bufferView": k, "componentType": component, "count": count, "type": kind}
        if k == 0:
            accessor["min"] = [min(p[i] for p in positions) for i in range(3)]
            accessor["max"] = [max(p[i] for p in positions) for i in range(3)]
        accessors.append(accessor)
        data += raw + b"\0" * (-len(raw) % 4)
    return data, views, accessors


PRIMITIVE = {"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3}


def material(name, color, metallic, roughness, texture=None):
    pbr = {"baseColorFactor": color + [1.0], "metallicFactor": metallic, "roughnessFactor": roughness}
    if texture is not None:
        pbr["baseColorTexture"] = {"index": texture}
    return {"name": name, "pbrMetallicRoughness": pbr}


def gltf(buffer, views, accessors, materials, nodes, meshes=None, **extra):
    document = {"asset": {"version": "2.0", "generator": "scripts/make-gltf-models.py"},
                "scene": 0, "scenes": [{"nodes": [0]}], "nodes": nodes,
                "meshes": meshes or [{"name": "mesh", "primitives": [dict(PRIMITIVE, material=0)]}],
                "materials": materials, "buffers": [buffer], "bufferViews": views,
                "accessors": accessors}
    document.update(extra)
    return json.dumps(document, indent=1) + "\n"


def glb(document, binary):
    text = json.dumps(document, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = (struct.pack("<I", len(text)) + b"JSON" + text +
              struct.pack("<I", len(binary)) + b"BIN\0" + binary)
    return b"glTF" + struct.pack("<II", 2, 12 + len(chunks)) + chunks


def binary_model(name, mesh, mat, image=None):
    """A .glb of one node `name`, one mesh and one material; `image` (PNG bytes) goes into a
    buffer view."""
    data, views, accessors = pack(mesh)
    document = json.loads(gltf({}, views, accessors, [mat], [{"name": name, "mesh": 0}]))
    if image is not None:
        views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(image)})
        data += image + b"\0" * (-len(image) % 4)
        document["images"] = [{"bufferView": len(views) - 1, "mimeType": "image/png"}]
        document["textures"] = [{"source": 0}]
        document["bufferViews"] = views
    document["buffers"] = [{"byteLength": len(data)}]
    return glb(document, data)


def hostile(uri=None, **change):
    """A triangle whose buffer is `uri`, or a data: URI, with `change` applied to the document."""
    raw = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 0, 1, 2) + b"\0\0"
    buffer = {"byteLength": len(raw),
              "uri": uri or "data:application/octet-stream;base64," + base64.b64encode(raw).decode()}
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
             {"buffer": 0, "byteOffset": 36, "byteLength": 6}]
    accessors = [{"bufferView": 0, "componentType": FLOAT, "count": 3, "type": "VEC3"},
                 {"bufferView": 1, "componentType": USHORT, "count": 3, "type": "SCALAR"}]
    meshes = [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}]
    document = json.loads(gltf(buffer, views, accessors, [material("m", [0.5, 0.5, 0.5], 0, 0.5)],
                               [{"mesh": 0}], meshes))
    for path, value in change.items():
        *head, last = path.split(".")
        target = document
        for key in head:
            target = target[int(key)] if isinstance(target, list) else target[key]
        if isinstance(target, list):
            target[int(last)] = value
        else:
            target[last] = value
    return json.dumps(document, indent=1) + "\n"


def files():
    out = {}
    checker = obj_models.png(16, 16, obj_models.checker)
    out[TESTS / "checker.png"] = checker
    cube_data, cube_views, cube_accessors = pack(cube())
    out[TESTS / "cube.bin"] = cube_data
    textured = dict(material("checker", [1.0, 1.0, 1.0], 0.0, 0.5, texture=0))
    out[TESTS / "cube.gltf"] = gltf({"uri": "cube.bin", "byteLength": len(cube_data)}, cube_views,
                                    cube_accessors, [textured], [{"name": "cube", "mesh": 0}],
                                    images=[{"uri": "checker.png"}], textures=[{"source": 0}])
    out[TESTS / "cube.glb"] = binary_model("cube", cube(), textured, checker)
    # Node "base": scale 0.5 then move by (-0.6, -0.3, 0), as a column-major matrix.
    base = [0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, -0.6, -0.3, 0, 1]
    half = math.radians(45) / 2
    top = {"name": "top", "mesh": 1, "translation": [2.4, 1.2, 0],
           "rotation": [0, 0, round(math.sin(half), 7), round(math.cos(half), 7)], "scale": [0.6, 0.6, 0.6]}
    uri = "data:application/octet-stream;base64," + base64.b64encode(cube_data).decode()
    out[TESTS / "hierarchy.gltf"] = gltf(
        {"uri": uri, "byteLength": len(cube_data)}, cube_views, cube_accessors,
        [material("red", [0.8, 0.15, 0.1], 0.0, 0.6), material("blue", [0.1, 0.3, 0.8], 0.0, 0.6)],
        [{"name": "base", "mesh": 0, "matrix": base, "children": [1]}, top],
        [{"name": "red cube", "primitives": [dict(PRIMITIVE, material=0)]},
         {"name": "blue cube", "primitives": [dict(PRIMITIVE, material=1)]}])
    sphere_data, sphere_views, sphere_accessors = pack(sphere())
    out[TESTS / "sphere.bin"] = sphere_data
    for name, mat in (("metal-sphere", material("gold", [1.0, 0.78, 0.34], 1.0, 0.35)),
                      ("rough-sphere", material("brick", [0.8, 0.2, 0.15], 0.0, 0.9))):
        out[TESTS / (name + ".gltf")] = gltf({"uri": "sphere.bin", "byteLength": len(sphere_data)},
                                             sphere_views, sphere_accessors, [mat],
                                             [{"name": "sphere", "mesh": 0}])
    # Alpha: a blended glass (alpha 0.4), a mask at cutoff 0.3, and an opaque material whose
    # alpha of 0.5 the specification says to ignore.
    for name, mode, extra in (("glass-sphere", "BLEND", {}), ("mask-sphere", "MASK", {"alphaCutoff": 0.3}),
                              ("opaque-alpha-sphere", "OPAQUE", {})):
        mat = material("alpha " + mode.lower(), [0.6, 0.8, 0.9], 0.0, 0.2)
        mat["pbrMetallicRoughness"]["baseColorFactor"][3] = 0.4 if mode != "OPAQUE" else 0.5
        mat.update(alphaMode=mode, **extra)
        out[TESTS / (name + ".gltf")] = gltf({"uri": "sphere.bin", "byteLength": len(sphere_data)},
                                             sphere_views, sphere_accessors, [mat],
                                             [{"name": "sphere", "mesh": 0}])
    lit = json.loads(out[TESTS / "rough-sphere.gltf"])
    lit["scenes"] = [{"nodes": [0, 1, 2, 3]}]
    quarter = round(math.sin(math.radians(-45)), 7), round(math.cos(math.radians(-45)), 7)
    lit["nodes"] += [
        {"name": "lamp", "translation": [0, 2, 2], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "sun", "rotation": [quarter[0], 0, 0, quarter[1]],
         "extensions": {"KHR_lights_punctual": {"light": 1}}},
        {"name": "eye", "translation": [0, 0, 5], "camera": 0}]
    lit["extensionsUsed"] = ["KHR_lights_punctual"]
    lit["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"name": "lamp", "type": "point", "color": [1, 0.9, 0.8], "intensity": 6.283185},
        {"name": "sun", "type": "directional", "intensity": 1.570796}]}}
    lit["cameras"] = [{"type": "perspective", "perspective": {"yfov": 0.6, "znear": 0.1, "zfar": 50}}]
    out[TESTS / "lights.gltf"] = json.dumps(lit, indent=1) + "\n"
    out[TESTS / "escape.gltf"] = hostile("../escape.bin")
    out[TESTS / "absolute.gltf"] = hostile("/etc/hostname")
    out[TESTS / "devzero.gltf"] = hostile("/dev/zero")
    out[TESTS / "big-data-uri.gltf"] = hostile(
        "data:application/octet-stream;base64," + "A" * 20000)
    out[TESTS / "bad-accessor.gltf"] = hostile(**{"accessors.0.count": 100})
    out[TESTS / "bad-index.gltf"] = hostile(
        **{"buffers.0.uri": "data:application/octet-stream;base64," + base64.b64encode(
            struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<3H", 0, 1, 7) + b"\0\0").decode()})
    out[TESTS / "two-parents.gltf"] = hostile(
        **{"nodes": [{"children": [2]}, {"children": [2]}, {"mesh": 0}],
           "scenes": [{"nodes": [0, 1]}]})
    outside = binary_model("cube", cube(), textured, checker)
    document = json.loads(outside[20:20 + struct.unpack("<I", outside[12:16])[0]])
    document["bufferViews"][-1]["byteLength"] += 65536
    binary = outside[20 + struct.unpack("<I", outside[12:16])[0] + 8:]
    out[TESTS / "image-outside.glb"] = glb(document, binary)
    out[REGRESSIONS / "image-outside.glb"] = out[TESTS / "image-outside.glb"]
    chain = [{"children": [k + 1]} for k in range(299)] + [{"mesh": 0}]
    out[TESTS / "deep.gltf"] = hostile(**{"nodes": chain})
    out[MODELS / "gem.glb"] = binary_model("gem", sphere(), material("gold", [1.0, 0.78, 0.34], 1.0, 0.3))
    for name in ("hierarchy.gltf", "cube.glb", "bad-accessor.gltf", "bad-index.gltf",
                 "two-parents.gltf", "deep.gltf"):
        out[SEEDS / ("model-" + name)] = out[TESTS / name]
    return {path: data if isinstance(data, bytes) else data.encode() for path, data in out.items()}


def main():
    return obj_models.write_or_check(files(), "make-gltf-models")


if __name__ == "__main__":
    sys.exit(main())
