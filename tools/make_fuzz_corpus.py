#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpus (docs/testing.md, "Fuzzing") into OUT/<target>/.

Every seed is made here, from code or from the repository's own files (the bundled shots and
the YAML examples of docs/shot-format.md): nothing is fetched and nothing is committed.

  gltf/   small .gltf files (data-URI buffers and images) and .glb files, one feature each
  glb/    the glb target's input: a glTF's JSON, a NUL byte, then its BIN chunk
  shot/   shot files naming scene.gltf (the shot target's folder has one)
  curve/  byte strings for the curve target's FuzzedDataProvider

usage: make_fuzz_corpus.py OUT
"""

import base64
import hashlib
import json
import random
import re
import struct
import sys
import zlib
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

FLOAT, UBYTE, USHORT, UINT, SHORT, BYTE = 5126, 5121, 5123, 5125, 5122, 5120


def png(width, height, colour_type=6, pixel=b"\x80\x40\x20\xff"):
    """A PNG of one repeated pixel (colour type 6 RGBA, 2 RGB, 0 grey)."""
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))
    row = b"\0" + pixel * width
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) +
            chunk(b"IDAT", zlib.compress(row * height)) + chunk(b"IEND", b""))


class Gltf:
    """A glTF under construction: JSON plus one binary buffer."""

    def __init__(self):
        self.j = {"asset": {"version": "2.0"}}
        self.bin = bytearray()

    def add(self, key, value):
        self.j.setdefault(key, []).append(value)
        return len(self.j[key]) - 1

    def view(self, data, stride=None):
        while len(self.bin) % 4:
            self.bin.append(0)
        v = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if stride:
            v["byteStride"] = stride
        self.bin += data
        return self.add("bufferViews", v)

    def accessor(self, values, ctype, kind, extra=None):
        comps = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[kind]
        fmt = {FLOAT: "f", UBYTE: "B", USHORT: "H", UINT: "I", SHORT: "h", BYTE: "b"}[ctype]
        a = {"bufferView": self.view(struct.pack("<%d%s" % (len(values), fmt), *values)),
             "componentType": ctype, "count": len(values) // comps, "type": kind}
        if kind in ("VEC3",) and ctype == FLOAT:
            xs = [values[i::3] for i in range(3)]
            a["min"] = [min(x) for x in xs]
            a["max"] = [max(x) for x in xs]
        a.update(extra or {})
        return self.add("accessors", a)

    def triangle_mesh(self, attrs=None, indices=None, mode=4, material=None):
        prim = {"attributes": {"POSITION": self.accessor(
            [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0], FLOAT, "VEC3")}, "mode": mode}
        prim["attributes"].update(attrs or {})
        if indices is not None:
            prim["indices"] = indices
        if material is not None:
            prim["material"] = material
        return self.add("meshes", {"primitives": [prim], "name": "tri"})

    def node(self, n, root=True):
        i = self.add("nodes", n)
        if root:
            self.j.setdefault("scenes", [{"nodes": []}])[0]["nodes"].append(i)
            self.j["scene"] = 0
        return i

    def gltf(self):
        out = dict(self.j)
        if self.bin:
            out["buffers"] = [{"byteLength": len(self.bin), "uri":
                               "data:application/octet-stream;base64," +
                               base64.b64encode(bytes(self.bin)).decode()}]
        return json.dumps(out).encode()

    def glb_parts(self):
        out = dict(self.j)
        if self.bin:
            out["buffers"] = [{"byteLength": len(self.bin)}]
        return json.dumps(out).encode(), bytes(self.bin)

    def glb(self):
        js, b = self.glb_parts()
        js += b" " * (-len(js) % 4)
        b += b"\0" * (-len(b) % 4)
        total = 12 + 8 + len(js) + (8 + len(b) if b else 0)
        out = struct.pack("<III", 0x46546C67, 2, total) + struct.pack("<II", len(js), 0x4E4F534A)
        out += js
        if b:
            out += struct.pack("<II", len(b), 0x004E4942) + b
        return out


def models():
    """(name, Gltf): one glTF feature each, all small."""
    out = []

    g = Gltf()
    g.node({"mesh": g.triangle_mesh()})
    out.append(("triangle", g))

    for ctype, name in ((UBYTE, "u8"), (USHORT, "u16"), (UINT, "u32")):
        g = Gltf()
        idx = g.accessor([0, 1, 2, 1, 3, 2], ctype, "SCALAR")
        g.node({"mesh": g.triangle_mesh(indices=idx)})
        out.append(("indexed_" + name, g))

    for mode in (0, 1, 5, 6):
        g = Gltf()
        g.node({"mesh": g.triangle_mesh(mode=mode)})
        out.append(("mode%d" % mode, g))

    g = Gltf()
    n = g.accessor([0, 0, 1] * 4, FLOAT, "VEC3")
    t = g.accessor([1, 0, 0, 1] * 4, FLOAT, "VEC4")
    uv = g.accessor([0, 0, 1, 0, 0, 1, 1, 1], FLOAT, "VEC2")
    uv1 = g.accessor([0, 0, 255, 0, 0, 255, 255, 255], UBYTE, "VEC2", {"normalized": True})
    col = g.accessor([255, 0, 0, 255] * 4, UBYTE, "VEC4", {"normalized": True})
    w = g.accessor([0.5, 1, 0, 0.25], FLOAT, "SCALAR")
    g.node({"mesh": g.triangle_mesh({"NORMAL": n, "TANGENT": t, "TEXCOORD_0": uv,
                                     "TEXCOORD_1": uv1, "COLOR_0": col, "_WEIGHT_TABLE": w})})
    out.append(("attributes", g))

    g = Gltf()
    q = g.accessor([0, 0, 0, 32767, 0, 0, 0, 32767, 0, 32767, 32767, 0], SHORT, "VEC3",
                   {"normalized": True})
    g.j["extensionsUsed"] = ["KHR_mesh_quantization"]
    g.j["extensionsRequired"] = ["KHR_mesh_quantization"]
    g.node({"mesh": g.add("meshes", {"primitives": [{"attributes": {"POSITION": q}}]})})
    out.append(("quantized", g))

    g = Gltf()
    base = g.accessor([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0], FLOAT, "VEC3")
    si = g.view(struct.pack("<2H", 1, 3))
    sv = g.view(struct.pack("<6f", 2, 0, 0, 2, 2, 0))
    g.j["accessors"][base]["sparse"] = {
        "count": 2, "indices": {"bufferView": si, "componentType": USHORT},
        "values": {"bufferView": sv}}
    zero = g.add("accessors", {"componentType": FLOAT, "count": 4, "type": "VEC3",
                               "sparse": {"count": 1,
                                          "indices": {"bufferView": g.view(struct.pack("<B", 2)),
                                                      "componentType": UBYTE},
                                          "values": {"bufferView":
                                                     g.view(struct.pack("<3f", 0, 1, 0))}}})
    g.node({"mesh": g.add("meshes", {"primitives": [{"attributes": {"POSITION": base}},
                                                    {"attributes": {"POSITION": zero}}]})})
    out.append(("sparse", g))

    g = Gltf()
    img_view = g.view(png(2, 2))
    g.add("images", {"bufferView": img_view, "mimeType": "image/png"})
    tiny = base64.b64encode(png(1, 1, 2, b"\x10\x20\x30")).decode()
    g.add("images", {"uri": "data:image/png;base64," + tiny})
    g.add("samplers", {"wrapS": 33071, "wrapT": 33648, "magFilter": 9728, "minFilter": 9987})
    g.add("textures", {"source": 0, "sampler": 0})
    g.add("textures", {"source": 1})
    tt = {"KHR_texture_transform": {"offset": [0.5, 0], "rotation": 0.3, "scale": [2, 2],
                                    "texCoord": 0}}
    g.add("materials", {
        "name": "m", "pbrMetallicRoughness": {
            "baseColorFactor": [1, 0.5, 0.5, 1], "baseColorTexture": {"index": 0, "extensions": tt},
            "metallicFactor": 0.2, "roughnessFactor": 0.7,
            "metallicRoughnessTexture": {"index": 1}},
        "normalTexture": {"index": 1, "scale": 0.5}, "occlusionTexture": {"index": 0,
                                                                          "strength": 0.8},
        "emissiveTexture": {"index": 0}, "emissiveFactor": [1, 1, 0],
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 3}},
        "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True})
    g.j["extensionsUsed"] = ["KHR_texture_transform", "KHR_materials_emissive_strength"]
    uv = g.accessor([0, 0, 1, 0, 0, 1, 1, 1], FLOAT, "VEC2")
    g.node({"mesh": g.triangle_mesh({"TEXCOORD_0": uv}, material=0)})
    out.append(("materials", g))

    g = Gltf()
    m = g.triangle_mesh()
    child = g.node({"mesh": m, "translation": [1, 2, 3], "rotation": [0, 0.7071, 0, 0.7071],
                    "scale": [1, -1, 1]}, root=False)
    g.node({"name": "parent", "children": [child],
            "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 5, 0, 0, 1]})
    g.add("cameras", {"type": "perspective", "perspective": {"yfov": 0.7, "znear": 0.1,
                                                             "zfar": 100, "aspectRatio": 1.5}})
    g.add("cameras", {"type": "orthographic", "orthographic": {"xmag": 2, "ymag": 1,
                                                               "znear": 0.1, "zfar": 10}})
    g.node({"name": "cam", "camera": 0, "translation": [0, 1, 5]})
    g.node({"name": "ortho", "camera": 1})
    g.j["extensions"] = {"KHR_lights_punctual": {"lights": [
        {"type": "point", "color": [1, 1, 1], "intensity": 5, "range": 10},
        {"type": "spot", "spot": {"innerConeAngle": 0.2, "outerConeAngle": 0.5}},
        {"type": "directional", "intensity": 2}]}}
    for k in range(3):
        g.node({"extensions": {"KHR_lights_punctual": {"light": k}}})
    g.j["extensionsUsed"] = ["KHR_lights_punctual"]
    out.append(("nodes_cameras_lights", g))

    g = Gltf()
    tr = g.accessor([0, 0, 0, 2, 0, 0], FLOAT, "VEC3")
    ro = g.accessor([0, 0, 0, 1, 0, 0, 0.7071, 0.7071], FLOAT, "VEC4")
    sc = g.accessor([1, 1, 1, 2, 2, 2], FLOAT, "VEC3")
    g.node({"mesh": g.triangle_mesh(), "extensions": {"EXT_mesh_gpu_instancing": {
        "attributes": {"TRANSLATION": tr, "ROTATION": ro, "SCALE": sc}}}})
    g.j["extensionsUsed"] = ["EXT_mesh_gpu_instancing"]
    out.append(("instancing", g))

    g = Gltf()
    n = g.node({"mesh": g.triangle_mesh(), "name": "moving"})
    times = g.accessor([0, 0.5, 1], FLOAT, "SCALAR")
    move = g.accessor([0, 0, 0, 1, 0, 0, 2, 0, 0], FLOAT, "VEC3")
    turn = g.accessor([0, 0, 0, 1, 0, 0.3827, 0, 0.9239, 0, 0.7071, 0, 0.7071], FLOAT, "VEC4")
    cubic = g.accessor([0] * 3 + [0, 0, 0] + [0] * 3 + [0] * 3 + [1, 1, 1] + [0] * 3 +
                       [0] * 3 + [2, 2, 2] + [0] * 3, FLOAT, "VEC3")
    g.add("animations", {"name": "go", "samplers": [
        {"input": times, "output": move, "interpolation": "LINEAR"},
        {"input": times, "output": turn, "interpolation": "STEP"},
        {"input": times, "output": cubic, "interpolation": "CUBICSPLINE"}],
        "channels": [{"sampler": 0, "target": {"node": n, "path": "translation"}},
                     {"sampler": 1, "target": {"node": n, "path": "rotation"}},
                     {"sampler": 2, "target": {"node": n, "path": "scale"}}]})
    out.append(("animation", g))

    g = Gltf()
    joints = g.accessor([0, 1, 0, 0] * 4, UBYTE, "VEC4")
    weights = g.accessor([0.5, 0.5, 0, 0] * 4, FLOAT, "VEC4")
    ibm = g.accessor([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] * 2, FLOAT, "MAT4")
    j0 = g.node({"name": "j0", "children": [1]}, root=True)
    g.node({"name": "j1", "translation": [0, 1, 0]}, root=False)
    g.add("skins", {"joints": [j0, 1], "inverseBindMatrices": ibm, "skeleton": j0})
    g.node({"mesh": g.triangle_mesh({"JOINTS_0": joints, "WEIGHTS_0": weights}), "skin": 0})
    times = g.accessor([0, 1], FLOAT, "SCALAR")
    rot = g.accessor([0, 0, 0, 1, 0, 0, 0.7071, 0.7071], FLOAT, "VEC4")
    g.add("animations", {"samplers": [{"input": times, "output": rot}],
                         "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}]})
    out.append(("skin", g))

    g = Gltf()
    delta = g.accessor([0, 0, 1] * 4, FLOAT, "VEC3")
    mesh = g.triangle_mesh()
    g.j["meshes"][mesh]["primitives"][0]["targets"] = [{"POSITION": delta}, {"POSITION": delta}]
    g.j["meshes"][mesh]["weights"] = [0.5, 0]
    n = g.node({"mesh": mesh})
    times = g.accessor([0, 1], FLOAT, "SCALAR")
    ws = g.accessor([0, 1, 1, 0], FLOAT, "SCALAR")
    g.add("animations", {"samplers": [{"input": times, "output": ws}],
                         "channels": [{"sampler": 0, "target": {"node": n, "path": "weights"}}]})
    out.append(("morph", g))

    g = Gltf()
    g.node({"mesh": g.triangle_mesh(), "extras": {"a": [1, {"b": [2, [3]]}], "s": "[{"}})
    g.j["extensionsUsed"] = ["EXT_unknown"]
    g.j["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    out.append(("extensions_extras", g))
    return out


def shots():
    """(name, text): the repository's shots and shot-format examples, naming scene.gltf."""
    out = []
    for f in sorted((ROOT / "scenes").rglob("*.yaml")):
        out.append((f.stem, f.read_text()))
    doc = (ROOT / "docs" / "shot-format.md").read_text()
    for k, block in enumerate(re.findall(r"```yaml\n(.*?)```", doc, re.S)):
        out.append(("doc%02d" % k, block))
    out += [
        ("keyed_all", """scene: scene.gltf
frames: {start: 1, end: 10, fps: 24}
camera:
  eye: {keys: [[1, [0, 1, 5]], [5, [1, 1, 5], {in: [0, 0, 0], out: [1, 0, 0]}], [10, [2, 1, 4]]],
        interp: bezier}
  target: {keys: [[1, [0, 0, 0]], [10, [0, 1, 0]]], interp: step}
  fov: {keys: [[1, 30], [10, 60]], interp: smooth}
ghosts:
  - offset: -2
    opacity: 0.5
"""),
        ("output_pattern", 'scene: scene.gltf\nrender: {output: "{shot}_{frame:06}/x"}\n'),
        ("flow", "{a: [1, {b: c}], d: e}"),
        ("anchors", "scene: &s scene.gltf\nshot: *s\n"),
    ]
    return [(n, re.sub(r"^scene:.*$", "scene: scene.gltf", t, flags=re.M)) for n, t in out]


def write(folder, name, data):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / name).write_bytes(data)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = Path(sys.argv[1])
    for name, g in models():
        write(out / "gltf", name + ".gltf", g.gltf())
        write(out / "gltf", name + ".glb", g.glb())
        js, b = g.glb_parts()
        write(out / "glb", name, js + b"\0" + b)
    for name, text in shots():
        write(out / "shot", name + ".yaml", text.encode())
    rng = random.Random(14)
    for k in range(32):
        data = bytes(rng.randrange(256) for _ in range(rng.randrange(8, 200)))
        write(out / "curve", hashlib.sha1(data).hexdigest()[:12], data)
    counts = {d.name: len(list(d.iterdir())) for d in sorted(out.iterdir()) if d.is_dir()}
    print("make_fuzz_corpus: " + ", ".join("%s %d" % kv for kv in counts.items()))


if __name__ == "__main__":
    main()
