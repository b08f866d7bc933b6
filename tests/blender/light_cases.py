"""Light cases of the add-on's tests (cases.py runs them): Blender lights against Cycles.

``light-units``: a point, a spot, a sun and emissive quads as bright as in Cycles;
``spot-cone``: a spot's cone ring by ring; ``exposure``: Film and Color Management's
exposure and view transform, and the Cryptomatte AOV, in the shot and the frame. They use
cases.py's helpers, bound by :func:`bind`.
"""

import math
import os

import bpy
import numpy as np

A = check = run = fresh_scene = mesh = camera = link = image_pixels = luminance = None


def bind(cases) -> None:
    """Takes the helpers of the running cases.py (it is Blender's __main__ script)."""
    global A, check, run, fresh_scene, mesh, camera, link, image_pixels, luminance
    A, check, run, fresh_scene = cases.A, cases.check, cases.run, cases.fresh_scene
    mesh, camera, link = cases.mesh, cases.camera, cases.link
    image_pixels, luminance = cases.image_pixels, cases.luminance


def cycles_render(scene: bpy.types.Scene, path: str) -> str:
    """``path``: a Cycles render of ``scene``, direct light only (no bounces), few samples, no
    denoising, a linear EXR."""
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 16
    scene.cycles.use_denoising = False
    scene.cycles.max_bounces = 0
    scene.render.image_settings.file_format = "OPEN_EXR"
    scene.render.image_settings.color_depth = "32"
    scene.render.filepath = path
    bpy.ops.render.render(write_still=True)
    return path


def cycles_luminance(scene: bpy.types.Scene, path: str) -> float:
    """Mean luminance of cycles_render's image."""
    return luminance(image_pixels(cycles_render(scene, path)))


def grey_ground_scene(width: int, height: int) -> bpy.types.Scene:
    """One frame of a black world with a grey (0.8) diffuse ground, 20 m wide, at z = 0:
    16 samples, EXR only."""
    scene = fresh_scene()
    scene.render.resolution_x, scene.render.resolution_y = width, height
    scene.frame_start = scene.frame_end = 1
    scene.world.color = (0, 0, 0)
    scene.ryanrender.samples = 16
    scene.ryanrender.write_png = False
    ground = mesh("plane", "Ground", (0.8, 0.8, 0.8), size=20)
    ground.data.materials[0].node_tree.nodes["Principled BSDF"].inputs["Roughness"] \
        .default_value = 1.0
    return scene


def _ratio(scene: bpy.types.Scene, kind: str) -> float:
    """ryanrender / Cycles mean luminance of ``scene`` as it is (printed)."""
    import ryanrender_blender as rb
    cycles = cycles_luminance(scene, os.path.join(A.work, f"cycles-{kind}.exr"))
    files = rb.render(scene, os.path.join(A.work, kind), frames=1)
    ryan = luminance(image_pixels(files[0]))
    print(f"{kind}: mean luminance ryanrender {ryan:.6g}, Cycles {cycles:.6g}, "
          f"ratio {ryan / cycles:.4g}")
    return ryan / cycles


def _light(scene: bpy.types.Scene, kind: str, type_: str, power: float, location: tuple,
           rotation: tuple = (0, 0, 0)) -> bpy.types.Object:
    """A Blender light of ``power`` W (sun: W/m²), sharp as glTF's: a point source, a
    sun of no angle, a spot with a hard edge."""
    data = bpy.data.lights.new(kind, type_)
    data.energy = power
    if type_ != "SUN":
        data.shadow_soft_size = 0.0  # a point, as glTF's
    else:
        data.angle = 0.0
    if type_ == "SPOT":
        data.spot_size = math.radians(70)
        data.spot_blend = 0.0  # glTF inner = outer: a hard edge in both
    light = link(scene, bpy.data.objects.new(kind, data))
    light.location, light.rotation_euler = location, rotation
    return light


def _emissive_quad(name: str, colour: tuple, strength: float, location: tuple):
    """A 0.8 m quad lying just above the ground, facing up (so it lights the ground at
    grazing angles only, where ryanrender, whose emission lights nothing, and Cycles,
    whose emissive meshes are lights, differ), with a black base colour: it shows its
    emission alone. The exporter writes emissiveFactor × KHR_materials_emissive_strength."""
    quad = mesh("plane", name, (0.0, 0.0, 0.0), size=0.8, location=location)
    bsdf = quad.data.materials[0].node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Emission"].default_value = (*colour, 1.0)
    bsdf.inputs["Emission Strength"].default_value = strength
    return quad


def case_light_units() -> None:
    """A Blender light of P watts renders as bright in ryanrender as in Cycles (mean
    luminance within 10 %, direct light only): point, spot and sun, one at a time, over a
    grey diffuse plane seen from above, and emissive quads lit by a point light (issue
    11's fourth scene). Needs the light-unit conversion of issue 11 (glTF's candela and lux
    back to Blender's watts); prints the ratios either way."""
    scene = grey_ground_scene(64, 36)
    cam = camera(scene, "Cam", (0, -1.5, 4), (0, 0, 0))
    cam.ryanrender.role = "BOSS"
    scene.camera = cam  # Cycles renders the scene camera
    lights = {
        "point": ("POINT", 100.0, (0.5, 0.3, 2.0), (0, 0, 0)),
        "spot": ("SPOT", 200.0, (0.0, 0.0, 2.5), (0, 0, 0)),
        "sun": ("SUN", 3.0, (0, 0, 5), (0.5, 0.2, 0)),
    }
    ratios = {}
    for kind, (type_, power, location, rotation) in lights.items():
        light = _light(scene, kind, type_, power, location, rotation)
        ratios[kind] = _ratio(scene, kind)
        bpy.data.objects.remove(light)
    quads = [_emissive_quad("Warm", (1.0, 0.35, 0.1), 3.0, (-0.9, 0.2, 0.01)),
             _emissive_quad("Cool", (0.2, 0.5, 1.0), 2.0, (0.8, -0.3, 0.01))]
    _light(scene, "point", "POINT", 60.0, (0.0, 0.5, 1.8))
    ratios["emissive quads + point"] = _ratio(scene, "quads")
    for quad in quads:
        bpy.data.objects.remove(quad)
    bad = {k: r for k, r in ratios.items() if not 0.9 <= r <= 1.1}
    check(not bad, "ryanrender / Cycles mean luminance outside [0.9, 1.1]: " +
          ", ".join(f"{k} {r:.4g}" for k, r in bad.items()))


def ring_profile(pixels: np.ndarray, half_width: float, height: float, rings: list) -> list:
    """Mean luminance of ``pixels`` (a camera ``height`` above the ground looking straight
    down, seeing ``half_width`` either side of the centre) over each ring of angles
    ``(a, b)`` in degrees from a spot straight above the centre at the same height."""
    h, w = pixels.shape[:2]
    lum = pixels[..., 0] * 0.2126 + pixels[..., 1] * 0.7152 + pixels[..., 2] * 0.0722
    u = ((np.arange(w) + 0.5) / w * 2 - 1) * half_width
    v = ((np.arange(h) + 0.5) / h * 2 - 1) * half_width * h / w
    theta = np.degrees(np.arctan(np.hypot(u[None, :], v[:, None]) / height))
    return [float(np.mean(lum[(theta >= a) & (theta < b)])) for a, b in rings]


def case_spot_cone() -> None:
    """A Blender spot (60°, blend 0.3) straight above a grey plane: its cone, ring by ring
    (normalised on the axis), as Cycles renders it and as ryanrender does with
    ``lights.spot_falloff: gltf`` and ``blender``. The ``blender`` cone is within 5 % of
    Cycles' on every ring Cycles lights at 5 % of the axis or more; prints all three."""
    import ryanrender_blender as rb
    scene = grey_ground_scene(96, 96)
    height = 2.0
    cam = camera(scene, "Cam", (0, 0, height), (0, 0, 0))
    cam.rotation_euler = (0, 0, 0)  # straight down, image x along world x
    cam.ryanrender.role = "BOSS"
    scene.camera = cam
    half_width = height * 18.0 / cam.data.lens  # Blender's 36 mm sensor, fitted to width
    data = bpy.data.lights.new("spot", "SPOT")
    data.energy, data.shadow_soft_size = 200.0, 0.0
    data.spot_size, data.spot_blend = math.radians(60), 0.3
    link(scene, bpy.data.objects.new("spot", data)).location = (0, 0, height)
    rings = [(a, a + 3) for a in range(0, 33, 3)]
    cycles = ring_profile(image_pixels(cycles_render(scene, os.path.join(A.work, "cycles.exr"))),
                          half_width, height, rings)
    _, exported = rb.export_shot(scene, os.path.join(A.work, "shot"))
    written = open(exported).read()
    check(written.count("spot_falloff: blender") == 1, "the add-on did not write "
          "lights.spot_falloff: blender")
    profiles = {}
    for falloff in ("gltf", "blender"):
        shot = exported.replace(".yaml", f"-{falloff}.yaml")  # beside it: the same scene path
        with open(shot, "w") as f:
            f.write(written.replace("spot_falloff: blender", f"spot_falloff: {falloff}"))
        out = os.path.join(A.work, falloff)
        r = run([A.cli, shot, "-o", out, "--format", "exr", "--quiet"])
        check(r.returncode == 0, r.stderr)
        exr = [os.path.join(out, n) for n in os.listdir(out) if n.endswith(".exr")][0]
        profiles[falloff] = ring_profile(image_pixels(exr), half_width, height, rings)
    print("ring (deg)   Cycles   gltf/Cycles   blender/Cycles   (normalised on the axis)")
    for i, (a, b) in enumerate(rings):
        rel = [profiles[k][i] / profiles[k][0] / (cycles[i] / cycles[0])
               if cycles[i] > 0 else float("nan") for k in ("gltf", "blender")]
        print(f"{a:2d}-{b:2d}      {cycles[i] / cycles[0]:6.3f}   {rel[0]:10.3f}   {rel[1]:12.3f}")
    bad = [f"{a}-{b}" for i, (a, b) in enumerate(rings) if cycles[i] >= 0.05 * cycles[0] and
           abs(profiles["blender"][i] / profiles["blender"][0] / (cycles[i] / cycles[0]) - 1)
           > 0.05]
    check(not bad, "spot_falloff: blender is more than 5 % off Cycles' cone on rings " +
          ", ".join(bad))


def case_exposure() -> None:
    """Blender's exposure (Color Management's, in stops, plus Cycles' Film Exposure, a
    factor) becomes ``render.exposure`` and its Filmic view (a new scene's)
    ``render.view_transform: filmic``, Standard none; keyed exposure becomes keys; the
    frame is 2^exposure as bright; a view or look the renderer lacks is a warning; the
    Cryptomatte AOV writes its layers."""
    import ryanrender_blender as rb
    scene = grey_ground_scene(64, 36)
    cam = camera(scene, "Cam", (0, -1.5, 4), (0, 0, 0))
    cam.ryanrender.role = "BOSS"
    _light(scene, "point", "POINT", 100.0, (0.5, 0.3, 2.0))
    scene.ryanrender.write_png = True

    def shot_text(tag: str, warnings: list = None) -> str:
        _, shot = rb.export_shot(scene, os.path.join(A.work, tag), warnings)
        return open(shot).read()

    check(scene.view_settings.view_transform == "Filmic" and
          "view_transform: filmic" in shot_text("default"),
          "a new scene (Blender's default view, Filmic) did not write view_transform: filmic")
    scene.view_settings.view_transform = "Standard"
    plain = shot_text("plain")
    check("exposure" not in plain and "view_transform" not in plain,
          f"a scene at exposure 0, Standard, wrote exposure or a view transform:\n{plain}")
    before = luminance(image_pixels(rb.render(scene, os.path.join(A.work, "plain"),
                                              frames=1)[0]))

    scene.view_settings.exposure = -1.5
    scene.cycles.film_exposure = 0.5  # -1 stop
    scene.view_settings.view_transform = "Filmic"
    scene.ryanrender.aovs = {"cryptomatte"}
    warnings: list = []
    text = shot_text("exposed", warnings)
    print(text)
    for line in ("exposure: -2.5", "view_transform: filmic", "aovs: [cryptomatte]"):
        check(line in text, f"the shot lacks '{line}'")
    check(warnings == [], f"unexpected warnings {warnings}")
    files = rb.render(scene, os.path.join(A.work, "exposed"), frames=1)
    # (Blender's Python gives no pixels of a multi-layer EXR: the colour alone, by oiiotool.)
    colour = os.path.join(A.work, "exposed-rgba.exr")
    r = run(["oiiotool", files[0], "--ch", "R,G,B,A", "-o", colour])
    check(r.returncode == 0, r.stderr)
    after = luminance(image_pixels(colour))
    print(f"mean luminance at exposure 0: {before:.6g}, at -2.5: {after:.6g}, "
          f"ratio {after / before:.5g} (2^-2.5 = {2 ** -2.5:.5g})")
    check(abs(after / before / 2 ** -2.5 - 1) < 1e-3, "the frame is not 2^-2.5 as bright")
    r = run(["oiiotool", "--info", "-v", files[0]])
    for token in ("CryptoObject00.R", "CryptoMaterial00.R", "cryptomatte/"):
        check(token in r.stdout, f"the EXR lacks {token}:\n{r.stdout}")

    # Keyed: Color Management's exposure from -1.5 at frame 1 to 0.5 at frame 3.
    scene.frame_start, scene.frame_end = 1, 3
    scene.view_settings.keyframe_insert("exposure", frame=1)
    scene.view_settings.exposure = 0.5
    scene.view_settings.keyframe_insert("exposure", frame=3)
    for fc in scene.animation_data.action.fcurves:
        for k in fc.keyframe_points:
            k.interpolation = "LINEAR"
    text = shot_text("keyed")
    check("exposure: {keys: [[1, -2.5], [3, -0.5]], interp: linear}" in text,
          f"the keyed exposure was not written as keys:\n{text}")

    # What the renderer has no counterpart for is said, not silently dropped.
    scene.view_settings.look = "High Contrast"
    scene.view_settings.view_transform = "Filmic Log"
    warnings = []
    text = shot_text("other", warnings)
    check("view_transform" not in text, f"Filmic Log wrote a view transform:\n{text}")
    check(any("Filmic Log" in w for w in warnings) and any("look" in w for w in warnings),
          f"warnings {warnings}")
