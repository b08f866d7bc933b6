"""Rendering a Blender scene with ryanrender, seeing the result, and importing the deformed
scene of a frame (``--export-deformed``, docs/views.md) back into Blender."""

from __future__ import annotations

import contextlib
import math
import os
from typing import Iterator, Optional

import bpy

from . import export, gather, job, properties
from .job import Frames, RenderError


def view_arguments(view: str = "boss") -> list:
    """``--view`` for ``boss``, ``linear``, ``overview`` or ``lackey:NAME``."""
    return [] if view in ("", "boss") else ["--view", view]


def start(scene: bpy.types.Scene, directory: str, frames: Frames = None, view: str = "boss",
          extra: tuple = (), warnings: Optional[list] = None) -> job.RenderJob:
    """Exports the shot into ``directory`` and starts ryanrender on it, writing the frames
    there too; the caller polls or waits on the returned job."""
    glb_path, shot_path = export.export_shot(scene, directory, warnings)
    cams = gather.shot_cameras(scene)
    executable = job.find_executable(properties.executable_preference())
    return job.RenderJob(executable, shot_path, os.path.dirname(shot_path), frames,
                         [*view_arguments(view), *extra],
                         [lk.obj.name for lk in cams.lackeys]).start()


def render(scene: bpy.types.Scene, directory: str, frames: Frames = None,
           view: str = "boss") -> list:
    """Renders ``frames`` of ``scene`` (None: the scene's frame range; a frame number; a
    ``range``) with ryanrender into ``directory`` and returns the files written, frame by
    frame (``NAME.0001.exr``, ``NAME.0001.png``, ...). ``view`` is ryanrender's ``--view``.
    Waits for the renderer; the ``ryanrender.render`` operator runs it in the background.
    A renderer error raises :class:`job.RenderError` with its message (a shot error with
    its line and key, and the lackey's camera)."""
    return start(scene, directory, frames, view).wait()


def _small_resolution(scene: bpy.types.Scene) -> str:
    """A resolution of the image's exact aspect, small: the export of the deformed scene
    needs the boss's aspect (lackeys depend on it), not its pixels."""
    r = scene.render
    w = r.resolution_x * r.resolution_percentage // 100
    h = r.resolution_y * r.resolution_percentage // 100
    g = math.gcd(w, h)
    w, h = w // g, h // g
    k = max(1, 64 // max(w, h))
    return f"{w * k}x{h * k}" if w * k <= 4096 else f"{w}x{h}"


def export_deformed(scene: bpy.types.Scene, directory: str, frame: int) -> str:
    """Runs ryanrender with ``--export-deformed`` on ``frame`` and returns the glb written
    (``DIRECTORY/deformed/NAME.FRAME.glb``); the tiny image it renders alongside is
    discarded."""
    glb_path, shot_path = export.export_shot(scene, directory)
    cams = gather.shot_cameras(scene)
    out = os.path.join(os.path.dirname(shot_path), "deformed")
    run = job.RenderJob(job.find_executable(properties.executable_preference()), shot_path,
                        out, frame,
                        ["--export-deformed", out, "--resolution", _small_resolution(scene),
                         "--spp", "1", "--format", "png"],
                        [lk.obj.name for lk in cams.lackeys]).start()
    for f in run.wait():
        os.unlink(f)
    exported = run.exported()
    if not exported or not os.path.exists(exported[0]):
        raise RenderError(f"ryanrender wrote no deformed scene for frame {frame} in {out}")
    return exported[0]


@contextlib.contextmanager
def _numpy_bool_alias() -> Iterator[None]:
    """Blender 3.4's glTF importer uses ``np.bool`` (gltf2_blender_mesh.py), an alias that
    numpy 1.24 (Debian 12's) removed, so it fails on every mesh; the alias is put back for
    the duration of the import."""
    import numpy
    missing = "bool" not in numpy.__dict__
    if missing:
        numpy.bool = bool
    try:
        yield
    finally:
        if missing:
            del numpy.bool


def import_deformed(scene: bpy.types.Scene, directory: str,
                    frame: Optional[int] = None) -> bpy.types.Collection:
    """Imports the deformed scene of ``frame`` (default: the current frame) as a new
    collection ``ryanrender deformed NNNN`` of ``scene`` (replacing one of the same name),
    so the deformed geometry is seen in the viewport beside the original."""
    frame = scene.frame_current if frame is None else frame
    glb = export_deformed(scene, directory, frame)
    name = f"ryanrender deformed {frame:04}"
    old = bpy.data.collections.get(name)
    if old is not None:
        for obj in list(old.objects):
            bpy.data.objects.remove(obj, do_unlink=True)
        bpy.data.collections.remove(old)
    collection = bpy.data.collections.new(name)
    # For the viewport only: not rendered, so not exported into the next shot either.
    collection.hide_render = True
    scene.collection.children.link(collection)
    before = set(bpy.data.objects)
    with bpy.context.temp_override(scene=scene), _numpy_bool_alias():
        bpy.ops.import_scene.gltf(filepath=glb)
    # Blender 3.4's importer links every object into the scene's own collection.
    for obj in set(bpy.data.objects) - before:
        for owner in list(obj.users_collection):
            owner.objects.unlink(obj)
        collection.objects.link(obj)
    return collection


def _frame_image(files: list) -> Optional[str]:
    """The file to show: the last frame's EXR when it has AOV layers, else its PNG, else
    its EXR."""
    if not files:
        return None
    last = os.path.splitext(files[-1])[0]
    exr, png = last + ".exr", last + ".png"
    aovs = bpy.context.scene.ryanrender.aovs
    if os.path.exists(exr) and (aovs or not os.path.exists(png)):
        return exr
    return png if os.path.exists(png) else files[-1]


def show_image(files: list) -> Optional[bpy.types.Image]:
    """Loads the rendered frame (see :func:`_frame_image`) as an image (reloaded when it
    was loaded before) and shows it in an Image Editor: an open one, else the render
    window. Returns the image (None when nothing was written)."""
    path = _frame_image(files)
    if path is None:
        return None
    image = bpy.data.images.load(path, check_existing=True)
    image.reload()
    wm = bpy.context.window_manager
    editors = [a for w in wm.windows for a in w.screen.areas if a.type == "IMAGE_EDITOR"]
    if not editors and not bpy.app.background:
        bpy.ops.render.view_show("INVOKE_DEFAULT")
        editors = [a for w in wm.windows for a in w.screen.areas if a.type == "IMAGE_EDITOR"]
    for area in editors[:1]:
        area.spaces.active.image = image
        area.tag_redraw()
    return image
