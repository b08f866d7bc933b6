"""Runs inside Blender (bench/run_blender.py starts it): turns the bench glTF scene into a
.blend that Cycles renders as ryanrender does: the glTF camera, 1280x720, N samples, direct
light only (no bounces), no denoising or adaptive sampling, a fixed thread count, PNG out.

blender -b --factory-startup --python bench/blender_scene.py -- SCENE.glb OUT.blend SPP THREADS
"""
import sys

import bpy
import numpy

# Blender 3.4's glTF importer still uses `numpy.bool`, which numpy 1.24 removed (Debian 12
# pairs the two): give it the alias back.
if not hasattr(numpy, "bool"):
    numpy.bool = bool


def main():
    scene_file, blend_file, spp, threads = sys.argv[sys.argv.index("--") + 1:][:4]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=scene_file)
    scene = bpy.context.scene
    cameras = [o for o in scene.objects if o.type == "CAMERA"]
    if not cameras:
        sys.exit(f"blender_scene: {scene_file} has no camera")
    scene.camera = cameras[0]
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = int(spp)
    scene.cycles.use_adaptive_sampling = False
    scene.cycles.use_denoising = False
    # Direct light only, as the renderer's direct light + shadows (no indirect bounces).
    scene.cycles.max_bounces = 0
    scene.render.resolution_x, scene.render.resolution_y = 1280, 720
    scene.render.resolution_percentage = 100
    scene.render.threads_mode = "FIXED"
    scene.render.threads = int(threads)
    scene.render.image_settings.file_format = "PNG"
    scene.frame_start = scene.frame_end = 1
    bpy.ops.wm.save_as_mainfile(filepath=blend_file)


main()
