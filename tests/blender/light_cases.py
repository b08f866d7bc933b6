"""Light cases of the add-on's tests (cases.py runs them): Blender lights against Cycles.

``light-units``: a point, a spot and a sun as bright as in Cycles; ``spot-cone``: a spot's
cone ring by ring. They use cases.py's helpers, bound by :func:`bind`.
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


def case_light_units() -> None:
    """A Blender light of P watts renders as bright in ryanrender as in Cycles (mean
    luminance within 10 %, direct light only): point, spot and sun, one at a time, over a
    grey diffuse plane seen from above. Needs the light-unit conversion of issue 11 (glTF's
    candela and lux back to Blender's watts); prints the ratios either way."""
    import ryanrender_blender as rb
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
        cycles = cycles_luminance(scene, os.path.join(A.work, f"cycles-{kind}.exr"))
        files = rb.render(scene, os.path.join(A.work, kind), frames=1)
        ryan = luminance(image_pixels(files[0]))
        ratios[kind] = ryan / cycles
        print(f"{kind} light of {power} {'W/m2' if type_ == 'SUN' else 'W'}: mean luminance "
              f"ryanrender {ryan:.6g}, Cycles {cycles:.6g}, ratio {ratios[kind]:.4g}")
        bpy.data.objects.remove(light)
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
