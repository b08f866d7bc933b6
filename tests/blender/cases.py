"""The add-on's tests inside a headless Blender (started by blender_test.py):

    blender -b --factory-startup --python-exit-code 1 --python cases.py -- CASE \
        --cli RYANRENDER --source SOURCE_DIR --work WORK_DIR

Each case builds its scene by script, enables the add-on (linked into the add-ons folder
of BLENDER_USER_SCRIPTS by blender_test.py) and checks what it writes. A failed check
raises, and Blender exits with code 1.
"""

import argparse
import json
import math
import os
import re
import struct
import subprocess
import sys

import addon_utils
import bpy
from mathutils import Vector, kdtree

try:
    import numpy as np
except ModuleNotFoundError:
    sys.exit("numpy is missing: Blender's glTF exporter needs it (Debian: apt-get install "
             "python3-numpy; tools/install-deps.sh installs it)")

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import light_cases  # noqa: E402  (beside this script, which Blender runs as __main__)

A = argparse.Namespace()
RESOLUTION = (96, 54)


def check(cond: bool, what: str) -> None:
    if not cond:
        raise AssertionError(what)


def run(cmd: list) -> subprocess.CompletedProcess:
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run([str(c) for c in cmd], capture_output=True, text=True, timeout=300)


# --- building scenes --------------------------------------------------------------------

def fresh_scene(source: str = "") -> bpy.types.Scene:
    """An empty scene with the add-on enabled; it must come from ``source`` (default: the
    checkout)."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    mod = addon_utils.enable("ryanrender_blender", default_set=True)
    check(mod is not None, "the add-on did not enable")
    source = os.path.realpath(source or A.source)
    check(os.path.realpath(mod.__file__).startswith(source),
          f"the add-on came from {mod.__file__}, not from {source}")
    bpy.context.preferences.addons["ryanrender_blender"].preferences.executable = A.cli
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = RESOLUTION
    scene.render.resolution_percentage = 100
    scene.frame_start, scene.frame_end = 1, 3
    scene.ryanrender.samples = 4
    world = bpy.data.worlds.new("World")
    world.use_nodes = False
    world.color = (0.3, 0.3, 0.3)
    scene.world = world
    return scene


def link(scene: bpy.types.Scene, obj: bpy.types.Object) -> bpy.types.Object:
    scene.collection.objects.link(obj)
    return obj


def look_at(obj: bpy.types.Object, target: tuple) -> None:
    direction = Vector(target) - obj.location
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()


def camera(scene, name: str, location: tuple, target: tuple, lens: float = 35.0):
    obj = link(scene, bpy.data.objects.new(name, bpy.data.cameras.new(name)))
    obj.location = location
    obj.data.lens = lens
    look_at(obj, target)
    return obj


def empty(scene, name: str, location: tuple):
    obj = link(scene, bpy.data.objects.new(name, None))
    obj.location = location
    return obj


def material(name: str, rgb: tuple) -> bpy.types.Material:
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*rgb, 1.0)
    bsdf.inputs["Roughness"].default_value = 0.8
    return m


def mesh(kind: str, name: str, colour: tuple, **kwargs):
    getattr(bpy.ops.mesh, f"primitive_{kind}_add")(**kwargs)
    obj = bpy.context.active_object
    obj.name = obj.data.name = name
    obj.data.materials.append(material(name, colour))
    return obj


def paint_ball(ball: bpy.types.Object) -> dict:
    """A vertex group 'paint' on the ball: weight rising with height, on the vertices of
    its +x half only (the others are not in the group). Returns {vertex index: weight}."""
    group = ball.vertex_groups.new(name="paint")
    weights = {}
    for v in ball.data.vertices:
        if v.co.x > -0.2:
            weights[v.index] = min(1.0, max(0.0, (v.co.z + 0.6) / 1.2))
            group.add([v.index], weights[v.index], "REPLACE")
    return weights


def build_scene(chain: bool = False) -> bpy.types.Scene:
    """Ground, a box and a painted ball; a sun; a boss and two lackeys ('Side': painted
    weights, a direction cone and keyed gain; 'Top Cam': centre of interest from an empty,
    facing ratio, a filmbox and a constraint from two empties). ``chain``: a third
    lackey 'Detail' whose chain parent is Side."""
    scene = fresh_scene()
    mesh("plane", "Ground", (0.6, 0.6, 0.6), size=8)
    box = mesh("cube", "Box", (0.8, 0.2, 0.1), size=1, location=(-1.2, 0, 0.5))
    ball = mesh("uv_sphere", "Ball", (0.2, 0.7, 0.3), radius=0.6, location=(1, 0, 0.6),
                segments=24, ring_count=12)
    bpy.ops.object.shade_smooth()
    paint_ball(ball)
    sun = link(scene, bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN")))
    sun.data.energy = 0.003
    sun.rotation_euler = (0.6, 0.2, 0.0)

    boss = camera(scene, "Boss", (0, -7, 2.5), (0, 0, 0.6))
    boss.ryanrender.role = "BOSS"

    side = camera(scene, "Side", (3.5, -4, 1.5), (1, 0, 0.6))
    s = side.ryanrender
    s.role = "LACKEY"
    s.vertex_group = "paint"
    s.use_direction = True
    s.direction_inner, s.direction_outer = math.radians(10), math.radians(30)
    s.direction_falloff = "LINEAR"
    s.gain = 1.0
    s.keyframe_insert("gain", frame=1)
    s.gain = 0.0
    s.keyframe_insert("gain", frame=3)
    for k in side.animation_data.action.fcurves[0].keyframe_points:
        k.interpolation = "CONSTANT"

    top = camera(scene, "Top Cam", (-1.2, -2.5, 3.5), (-1.2, 0, 0.5), lens=50)
    t = top.ryanrender
    t.role = "LACKEY"
    t.use_centre_of_interest = True
    t.coi_object = empty(scene, "Focus", (-1.2, 0, 0.5))
    t.coi_inner, t.coi_outer = 0.3, 1.5
    t.use_facing = True
    t.facing_low, t.facing_high, t.facing_relative_to = 0.1, 0.9, "EYE"
    t.filmbox = (0.05, 0.3, 0.45, 0.6)
    t.use_constraint = True
    t.constraint_from = empty(scene, "PinFrom", (-1.2, 0, 0))
    t.constraint_to = empty(scene, "PinTo", (-1.2, 0, 0))
    pinned = bpy.data.collections.new("Pinned")  # a set of objects, not in the scene
    pinned.objects.link(box)
    t.constraint_objects = pinned
    scene.ryanrender.illumination = "VIRTUAL"
    ball.ryanrender.illumination = "BLEND"

    if chain:
        detail = camera(scene, "Detail", (1.5, -2, 1.2), (1, 0, 0.6), lens=60)
        d = detail.ryanrender
        d.role = "LACKEY"
        d.parent = side
        d.inbetweens = 2
        d.gain = 0.5
    return scene


# --- reading files ----------------------------------------------------------------------

def read_glb(path: str) -> tuple:
    data = open(path, "rb").read()
    check(data[:4] == b"glTF", f"{path} is not a binary glTF")
    length = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + length])
    offset = 20 + length
    binary = data[offset + 8:offset + 8 + struct.unpack_from("<I", data, offset)[0]]
    return doc, binary


def accessor(doc: dict, binary: bytes, index: int) -> np.ndarray:
    acc = doc["accessors"][index]
    view = doc["bufferViews"][acc["bufferView"]]
    check(acc["componentType"] == 5126, f"accessor {index} is not float")
    width = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}[acc["type"]]
    stride = view.get("byteStride", 4 * width)
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    rows = [np.frombuffer(binary, np.float32, width, start + i * stride)
            for i in range(acc["count"])]
    return np.array(rows).reshape(acc["count"], width)


def image_pixels(path: str) -> np.ndarray:
    image = bpy.data.images.load(path)
    w, h = image.size
    pixels = np.array(image.pixels[:], dtype=np.float64).reshape(h, w, 4)
    bpy.data.images.remove(image)
    return pixels


def luminance(pixels: np.ndarray) -> float:
    return float(np.mean(pixels[..., 0] * 0.2126 + pixels[..., 1] * 0.7152 +
                         pixels[..., 2] * 0.0722))


def operator_error(op, **kwargs) -> str:
    """The error an operator reports (from a script, Blender raises it as RuntimeError)."""
    try:
        result = op(**kwargs)
    except RuntimeError as e:
        return str(e)
    raise AssertionError(f"{op.idname_py()} did not fail (returned {result})")


def idiff(a: str, b: str) -> tuple:
    """The golden-image threshold (docs/testing.md): idiff --fail 0.016 --failpercent 1.
    Returns (passed, failed, idiff's report): idiff exits 0 (same), 1 (a warning: some
    pixels differ, within the thresholds), 2 (over the thresholds), more (no comparison)."""
    r = run(["idiff", "-fail", "0.016", "-failpercent", "1", a, b])
    check(r.returncode <= 2, f"idiff could not compare {a} and {b}:\n{r.stdout}{r.stderr}")
    return r.returncode <= 1, r.returncode == 2, r.stdout + r.stderr


# --- cases ------------------------------------------------------------------------------

def case_export() -> None:
    import ryanrender_blender as rb
    scene = build_scene(chain=True)
    out = os.path.join(A.work, "out")
    warnings = []
    glb, shot = rb.export_shot(scene, out, warnings)
    check((glb, shot) == (os.path.join(out, "Scene.glb"), os.path.join(out, "Scene.yaml")),
          f"export_shot returned {glb}, {shot}")
    check(warnings == [], f"unexpected warnings {warnings}")
    text = open(shot).read()
    print(text)

    # The glTF holds what the scene holds.
    doc, _ = read_glb(glb)
    nodes = {n["name"]: n for n in doc["nodes"]}
    for name in ("Ground", "Box", "Ball", "Sun", "Boss", "Side", "Top Cam", "Detail",
                 "Focus", "PinFrom", "PinTo"):
        check(name in nodes, f"the glb has no node '{name}' (nodes: {sorted(nodes)})")
    for name in ("Boss", "Side", "Top Cam", "Detail"):
        check("camera" in nodes[name], f"node '{name}' carries no camera")
    check("KHR_lights_punctual" in nodes["Sun"].get("extensions", {}), "the sun is not a light")
    meshes = {m["name"]: m for m in doc["meshes"]}
    check("_WEIGHT_SIDE" in meshes["Ball"]["primitives"][0]["attributes"],
          f"Ball has no _WEIGHT_SIDE: {meshes['Ball']['primitives'][0]['attributes']}")
    for name in ("Box", "Ground"):
        check("_WEIGHT_SIDE" not in meshes[name]["primitives"][0]["attributes"],
              f"{name} has a _WEIGHT_SIDE though it has no vertex group")
    for obj in scene.objects:
        if obj.type == "MESH":
            check(not [a.name for a in obj.data.attributes if a.name.startswith("WEIGHT_")],
                  f"{obj.name} kept the export's temporary attributes")

    # The shot names them, with the add-on's settings.
    for line in ("scene: Scene.glb", "shot: Scene",
                 "frames: {start: 1, end: 3, fps: 24, time_offset: 0.041666667}",
                 "camera: {node: Boss}", 'node: "Top Cam"', "name: Top_Cam", "name: Side",
                 "painted: _WEIGHT_SIDE", "gain: {keys: [[1, 1], [3, 0]], interp: step}",
                 "direction: {inner: 10, outer: 30, falloff: linear}",
                 "facing: {low: 0.1, high: 0.9, relative_to: eye}",
                 "point: [-1.2, 0.5, 0]", "inner: 0.3", "outer: 1.5",
                 "filmbox: [0.05, 0.3, 0.45, 0.6]", "aspect: 1.333333",
                 "from: {node: PinFrom}", "to: {node: PinTo}", "objects: [Box]",
                 "parent: Side", "inbetweens: 2", "gain: 0.5",
                 "illumination:", "default: virtual", "objects: {Ball: blend}",
                 "resolution: [96, 54]", "samples: 4", "background: [0.3, 0.3, 0.3]"):
        check(line in text, f"the shot lacks '{line}'")

    # ryanrender takes it: every lackey by its name, at each frame of the range.
    stats = os.path.join(A.work, "stats.json")
    r = run([A.cli, shot, "-o", os.path.join(A.work, "frames"), "--frames", "1-3",
             "--spp", "1", "--format", "png", "--stats", stats])
    check(r.returncode == 0, f"ryanrender refused the shot:\n{r.stderr}")
    frames = json.load(open(stats))["frames"]
    check(len(frames) == 3, f"{len(frames)} frames rendered")
    names = [c["name"] for c in frames[0]["cameras"]]
    check(names == ["boss", "Detail", "Side", "Top_Cam"], f"cameras {names}")
    for lackey in ("Side", "Top_Cam", "Detail"):
        r = run([A.cli, shot, "-o", os.path.join(A.work, "views"), "--frame", "1",
                 "--spp", "1", "--format", "png", "--view", f"lackey:{lackey}"])
        check(r.returncode == 0, f"--view lackey:{lackey}:\n{r.stderr}")

    # The settings live in the .blend: saved and opened again, the same shot comes out.
    blend = os.path.join(A.work, "saved.blend")
    bpy.ops.wm.save_as_mainfile(filepath=blend)
    bpy.ops.wm.open_mainfile(filepath=blend)
    scene = bpy.context.scene
    _, again = rb.export_shot(scene, os.path.join(A.work, "reopened"))
    # (but for the first line of the header, which names the .blend)
    check(open(again).read().split("\n", 1)[1] == text.split("\n", 1)[1],
          "the shot of the saved and reopened .blend differs")

    # A scene that cannot become a shot says why.
    scene.objects["Side"].ryanrender.vertex_group = "nope"
    try:
        rb.export_shot(scene, out)
        check(False, "an unknown vertex group exported")
    except rb.ExportError as e:
        check("'Side'" in str(e) and "'nope'" in str(e), f"message: {e}")
    scene.objects["Side"].ryanrender.vertex_group = "paint"
    scene.objects["Boss"].ryanrender.role = "NONE"
    scene.camera = None
    try:
        rb.export_shot(scene, out)
        check(False, "a scene without a boss exported")
    except rb.ExportError as e:
        check("no boss camera" in str(e), f"message: {e}")
    message = operator_error(bpy.ops.ryanrender.export_shot, directory=out)
    check("no boss camera" in message, f"the operator reported {message}")
    scene.camera = scene.objects["Boss"]
    check(bpy.ops.ryanrender.export_shot(directory=out) == {"FINISHED"},
          "the operator failed with the scene camera as boss")


def case_render() -> None:
    import ryanrender_blender as rb
    from ryanrender_blender import job, rendering
    scene = build_scene()
    scene.ryanrender.aovs = {"depth", "weights"}
    out = os.path.join(A.work, "out")
    files = rb.render(scene, out, frames=1)
    expected = [os.path.join(out, "Scene.0001.exr"), os.path.join(out, "Scene.0001.png")]
    check(files == expected, f"render returned {files}")
    for f in files:
        check(os.path.getsize(f) > 0, f"{f} is empty")
    # (Blender's Python gives no pixels of a multi-layer EXR: oiiotool reads it.)
    r = run(["oiiotool", "--info", "-v", files[0]])
    check(re.search(rf"\b{RESOLUTION[0]} x +{RESOLUTION[1]}\b", r.stdout) is not None,
          f"EXR size:\n{r.stdout}")
    for channel in ("Z", "weight_Side.V", "weight_Top_Cam.V"):
        check(channel in r.stdout, f"EXR lacks channel {channel}:\n{r.stdout}")

    # The operator (blocking when run from a script) renders the overview into an image.
    check(bpy.ops.ryanrender.render(view="OVERVIEW", directory=out) == {"FINISHED"},
          "the overview render failed")
    check(any(os.path.basename(i.filepath) == "Scene.0001.exr" for i in bpy.data.images),
          f"no rendered image loaded: {[i.filepath for i in bpy.data.images]}")

    # A range, with the job's progress.
    ranged = rendering.start(scene, out, frames=range(2, 4))
    files = ranged.wait()
    check([os.path.basename(f) for f in files] ==
          ["Scene.0002.exr", "Scene.0002.png", "Scene.0003.exr", "Scene.0003.png"],
          f"range rendered {files}")
    progress = ranged.progress
    check((progress.frame, progress.done, progress.total) == (3, 2, 2), f"progress {progress}")

    # The deformed scene of frame 1, as a collection of its own.
    collection = rb.import_deformed(scene, out, frame=1)
    check(collection.name == "ryanrender deformed 0001", f"collection {collection.name}")
    imported = {o.name.split(".")[0]: o for o in collection.objects if o.type == "MESH"}
    check({"Ground", "Box", "Ball"} <= set(imported), f"imported {sorted(imported)}")
    moved = max((imported["Ball"].matrix_world @ v.co - scene.objects["Ball"].location).length
                for v in imported["Ball"].data.vertices)
    check(moved > 0.7, f"the deformed ball is not deformed (max distance {moved})")
    count = len(collection.objects)
    again = rb.import_deformed(scene, out, frame=1)
    check([c.name for c in bpy.data.collections if c.name.startswith("ryanrender")] ==
          ["ryanrender deformed 0001"] and len(again.objects) == count,
          "re-importing the same frame did not replace the collection: "
          f"{[c.name for c in bpy.data.collections]}, {len(again.objects)} objects, not {count}")

    # A renderer error comes back with the shot's line and key, and the camera.
    scene.objects["Top Cam"].ryanrender.coi_inner = 2.0
    try:
        rb.render(scene, out, frames=1)
        check(False, "an inner radius past the outer one rendered")
    except rb.RenderError as e:
        message = str(e)
        print("error:", message)
        where = job.shot_error_location(message)
        check(where is not None and where[0] == os.path.join(out, "Scene.yaml"), message)
        check(where[2] == "lackeys[1].weights.centre_of_interest.outer", message)
        line = open(where[0]).read().splitlines()[where[1] - 1]
        check("outer: 1.5" in line, f"line {where[1]} of the shot is '{line}'")
        check(message.endswith("(camera 'Top Cam')"), message)
    message = operator_error(bpy.ops.ryanrender.render, directory=out)
    check("key 'lackeys[1].weights.centre_of_interest.outer'" in message,
          f"the operator reported {message}")


def case_lackey_view() -> None:
    """A lackey with weight 1 everywhere makes the boss image the lackey's own view
    (docs/views.md), within the golden threshold."""
    import ryanrender_blender as rb
    scene = build_scene()
    for name in ("Side", "Top Cam"):
        scene.objects[name].ryanrender.role = "NONE"
    full = camera(scene, "Full", (2.5, -5, 2.2), (0, 0, 0.5), lens=40)
    full.ryanrender.role = "LACKEY"
    scene.ryanrender.illumination = "VIRTUAL"
    scene.objects["Ball"].ryanrender.illumination = "DEFAULT"
    scene.ryanrender.samples = 16
    scene.ryanrender.write_exr = False
    out = os.path.join(A.work, "out")
    boss = rb.render(scene, os.path.join(out, "boss"), frames=1)[0]
    lackey = rb.render(scene, os.path.join(out, "lackey"), frames=1, view="lackey:Full")[0]
    linear = rb.render(scene, os.path.join(out, "linear"), frames=1, view="linear")[0]
    same, _, report = idiff(boss, lackey)
    check(same, f"the full-weight boss image differs from --view lackey:Full:\n{report}")
    print(report)
    _, differs, report = idiff(boss, linear)
    check(differs, f"the lackey did not change the image (boss == linear):\n{report}")


def case_roundtrip() -> None:
    """The exported _WEIGHT_<LACKEY> is the vertex group's weight at every vertex the
    exporter writes (it splits vertices at UV seams and sharp edges), matched by position."""
    import ryanrender_blender as rb
    scene = fresh_scene()
    ball = mesh("uv_sphere", "Ball", (0.5, 0.5, 0.5), radius=0.6, location=(1, 2, 0.6),
                segments=16, ring_count=8)
    bpy.ops.object.shade_flat()  # flat: every face its own normals, so vertices split
    weights = paint_ball(ball)
    box = mesh("cube", "Box", (0.5, 0.5, 0.5), size=1, location=(-1, 0, 0.5))
    group = box.vertex_groups.new(name="paint")
    box_weights = {i: 0.125 * (i + 1) for i in range(0, 8, 2)}
    for i, w in box_weights.items():
        group.add([i], w, "REPLACE")
    cam = camera(scene, "Cam", (0, -6, 2), (0, 0, 0.5))
    cam.ryanrender.role = "BOSS"
    lackey = camera(scene, "Paint Cam", (2, -4, 2), (1, 0, 0.6))
    lackey.ryanrender.role = "LACKEY"
    lackey.ryanrender.vertex_group = "paint"
    glb, shot = rb.export_shot(scene, os.path.join(A.work, "out"))
    check("painted: _WEIGHT_PAINT_CAM" in open(shot).read(), "the shot does not name the attribute")
    doc, binary = read_glb(glb)
    meshes = {m["name"]: m for m in doc["meshes"]}
    for obj, expected in ((ball, weights), (box, box_weights)):
        prim = meshes[obj.name]["primitives"][0]["attributes"]
        positions = accessor(doc, binary, prim["POSITION"])
        painted = accessor(doc, binary, prim["_WEIGHT_PAINT_CAM"])[:, 0]
        verts = obj.data.vertices
        check(len(positions) > len(verts),
              f"{obj.name}: {len(positions)} glTF vertices for {len(verts)} Blender ones: "
              "the exporter split none, so the test proves nothing about splitting")
        tree = kdtree.KDTree(len(verts))
        for v in verts:
            tree.insert(Vector((v.co.x, v.co.z, -v.co.y)), v.index)  # glTF's axes
        tree.balance()
        seen = set()
        for p, w in zip(positions, painted):
            _, index, distance = tree.find(Vector(p.tolist()))
            check(distance < 1e-5, f"{obj.name}: glTF vertex {p} is no Blender vertex")
            want = expected.get(index, 0.0)
            check(abs(w - want) < 1e-6, f"{obj.name} vertex {index}: exported {w}, group {want}")
            seen.add(index)
        check(len(seen) == len(verts), f"{obj.name}: {len(verts) - len(seen)} vertices lost")
        print(f"{obj.name}: {len(positions)} glTF vertices, {len(verts)} Blender vertices, "
              f"{len(expected)} in the group: weights equal")


def case_zip_install() -> None:
    """The zip that ./dev blender-addon builds installs through Blender's own add-on
    installer (Preferences > Add-ons > Install...) and works from there."""
    addons = os.path.join(A.work, "scripts", "addons")
    bpy.ops.preferences.addon_install(filepath=os.path.join(A.work, "ryanrender_blender.zip"))
    check(os.path.isfile(os.path.join(addons, "ryanrender_blender", "__init__.py")),
          f"the zip did not install into {addons}: {os.listdir(addons)}")
    scene = fresh_scene(source=addons)
    camera(scene, "Cam", (0, -5, 2), (0, 0, 0)).ryanrender.role = "BOSS"
    bpy.ops.mesh.primitive_cube_add()
    check(bpy.ops.ryanrender.render(directory=os.path.join(A.work, "out")) == {"FINISHED"},
          "the installed add-on did not render")
    check(os.path.exists(os.path.join(A.work, "out", "Scene.0001.png")), "no frame written")


CASES = {"export": case_export, "render": case_render, "lackey-view": case_lackey_view,
         "roundtrip": case_roundtrip, "zip-install": case_zip_install,
         "light-units": light_cases.case_light_units,
         "spot-cone": light_cases.case_spot_cone, "exposure": light_cases.case_exposure}


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("case", choices=sorted(CASES))
    p.add_argument("--cli", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    p.parse_args(sys.argv[sys.argv.index("--") + 1:], namespace=A)
    light_cases.bind(sys.modules[__name__])
    CASES[A.case]()
    print(f"PASSED: {A.case}")


main()
