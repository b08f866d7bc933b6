"""Runs inside Blender (bench/run_blender.py starts it): turns the bench glTF scene into a
.blend that Cycles renders as the same picture as ryanrender (bench/run_blender.py's shot):

* the glTF's camera, 1280x720, N samples per pixel, a fixed thread count;
* the glTF's lights in the units ryanrender reads them with: Blender's glTF importer in its
  standard mode (KHR_lights_punctual candela x 4 pi / 683 -> W, lux / 683 -> W/m^2; docs/
  rendering-model.md "Light units"), as points (no radius) and a sun of no angle, since
  punctual lights cast hard shadows;
* direct light only (no bounces), a black world (the shot sets ryanrender's ambient to 0),
  no denoising or adaptive sampling, a pixel filter of one pixel (ryanrender's film averages
  the samples inside each pixel), a linear 32-bit EXR.

Blender imports the 200 spheres as instances of the glTF's four meshes (Cycles builds an
instanced BVH); ryanrender flattens them into one.

blender -b --factory-startup --python bench/blender_scene.py -- SCENE.glb OUT.blend SPP THREADS
"""
import sys

import bpy
import numpy

# Blender 3.4's glTF importer still uses `numpy.bool`, which numpy 1.24 removed (Debian 12
# pairs the two): give it the alias back.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

WIDTH, HEIGHT = 1280, 720


def punctual_lights(scene: bpy.types.Scene) -> None:
    """Hard-edged lights, as KHR_lights_punctual's: no radius, no sun angle."""
    for obj in scene.objects:
        if obj.type != "LIGHT":
            continue
        light = obj.data
        if light.type == "SUN":
            light.angle = 0.0
        else:
            light.shadow_soft_size = 0.0
        light.cycles.max_bounces = 0


def black_world(scene: bpy.types.Scene) -> None:
    world = bpy.data.worlds.new("Black")
    world.color = (0.0, 0.0, 0.0)
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Strength"].default_value = 0.0
    scene.world = world


def cycles_settings(scene: bpy.types.Scene, spp: int, threads: int) -> None:
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = spp
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    # Direct light only, as the renderer's direct light + shadows (no indirect bounces).
    scene.cycles.max_bounces = 0
    scene.cycles.caustics_reflective = scene.cycles.caustics_refractive = False
    scene.cycles.filter_width = 1.0
    scene.render.film_transparent = False
    scene.render.resolution_x, scene.render.resolution_y = WIDTH, HEIGHT
    scene.render.resolution_percentage = 100
    scene.render.threads_mode = "FIXED"
    scene.render.threads = threads
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.exposure = 0.0
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    settings.color_mode = "RGBA"
    scene.frame_start = scene.frame_end = 1


def main() -> None:
    scene_file, blend_file, spp, threads = sys.argv[sys.argv.index("--") + 1:][:4]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=scene_file, convert_lighting_mode="SPEC")
    scene = bpy.context.scene
    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if not cameras:
        sys.exit(f"blender_scene: {scene_file} has no camera")
    scene.camera = cameras[0]
    punctual_lights(scene)
    black_world(scene)
    cycles_settings(scene, int(spp), int(threads))
    lights = ", ".join(f"{o.data.type.lower()} {o.data.energy:.4g}" for o in scene.objects
                       if o.type == "LIGHT")
    meshes = {o.data.name for o in scene.objects if o.type == "MESH"}
    objects = sum(o.type == "MESH" for o in scene.objects)
    print(f"blender_scene: {objects} mesh objects sharing {len(meshes)} meshes; lights "
          f"(W, W/m^2): {lights}")
    bpy.ops.wm.save_as_mainfile(filepath=blend_file)


main()
