"""``export_shot``: a Blender scene as ``NAME.glb`` (Blender's own glTF exporter) and the
matching ``NAME.yaml`` beside it.

Painted weights: Blender 3.4's glTF exporter does not write vertex groups (only as skin
weights of an armature), but with ``export_attributes`` it writes every generic mesh
attribute as ``'_' + name.upper()``. So for the duration of the export each mesh that has a
lackey's vertex group gets a float point attribute ``WEIGHT_<LACKEY>`` holding the group's
weights (0 where a vertex is not in the group), which the exporter writes as the
``_WEIGHT_<LACKEY>`` attribute the renderer reads as painted weights
(docs/scene-loading.md "custom"); the attributes are removed again afterwards.
"""

from __future__ import annotations

import contextlib
import os
from typing import Iterator, Optional

import bpy

from . import gather
from . import shot as shotfile
from .gather import ExportError


def _group_weights(obj: bpy.types.Object, group: bpy.types.VertexGroup) -> list:
    weights = [0.0] * len(obj.data.vertices)
    index = group.index
    for v in obj.data.vertices:
        for g in v.groups:
            if g.group == index:
                weights[v.index] = g.weight
    return weights


@contextlib.contextmanager
def painted_attributes(scene: bpy.types.Scene, cams: gather.Cameras) -> Iterator[None]:
    """Adds, for each lackey with a vertex group, its ``WEIGHT_<LACKEY>`` attribute to every
    mesh that has the group; removes them on leaving."""
    added = []  # (mesh, attribute name)
    try:
        for lk in cams.lackeys:
            if not lk.attribute:
                continue
            name = lk.attribute[1:]  # the exporter adds the '_' back
            for obj in gather.mesh_objects(scene):
                group = obj.vertex_groups.get(lk.obj.ryanrender.vertex_group)
                mesh = obj.data
                if group is None or (mesh, name) in added:
                    continue
                if mesh.library is not None:
                    raise ExportError(f"mesh '{mesh.name}' of '{obj.name}' is linked from a "
                                      "library: its painted weights cannot be exported")
                clash = next((a.name for a in mesh.attributes
                              if "_" + a.name.upper() == lk.attribute), None)
                if clash is not None:
                    raise ExportError(f"mesh '{mesh.name}' already has an attribute "
                                      f"'{clash}', which glTF would also name "
                                      f"'{lk.attribute}'")
                attribute = mesh.attributes.new(name, "FLOAT", "POINT")
                added.append((mesh, name))
                attribute.data.foreach_set("value", _group_weights(obj, group))
                mesh.update()
        yield
    finally:
        for mesh, name in added:
            attribute = mesh.attributes.get(name)
            if attribute is not None:
                mesh.attributes.remove(attribute)
            mesh.update()


def export_gltf(scene: bpy.types.Scene, path: str) -> None:
    """``scene`` as a binary glTF, with the exporter's settings the renderer needs."""
    override = {"scene": scene}
    if bpy.context.scene != scene:
        override["view_layer"] = scene.view_layers[0]
    with bpy.context.temp_override(**override):
        bpy.ops.export_scene.gltf(
            filepath=path, export_format="GLB", use_active_scene=True, use_selection=False,
            use_renderable=True, export_cameras=True, export_lights=True,
            export_attributes=True, export_apply=True, export_yup=True,
            export_animations=True, export_frame_range=True, export_extras=False,
            # The spec's photometric units (cd, lux): docs/shot-format.md "lights".
            convert_lighting_mode="SPEC", will_save_settings=False)


def _warnings(scene: bpy.types.Scene, cams: gather.Cameras) -> list:
    """What the export cannot carry over, said once each."""
    out = []
    areas = sorted(o.name for o in scene.objects if o.type == "LIGHT" and o.data.type == "AREA")
    if areas:
        out.append("area lights are not exported by glTF: " + ", ".join(areas))
    for obj in [cams.boss] + [lk.obj for lk in cams.lackeys]:
        if obj.data.shift_x or obj.data.shift_y:
            out.append(f"camera '{obj.name}': lens shift is not exported by glTF")
    view = scene.view_settings
    if view.view_transform not in ("Standard", *gather.VIEW_TRANSFORMS):
        out.append(f"view transform '{view.view_transform}' is not ryanrender's: the PNG "
                   "preview uses standard")
    if view.look != "None":
        out.append(f"look '{view.look}' is not exported: the PNG preview has none")
    return out


def export_shot(scene: bpy.types.Scene, directory: str,
                warnings: Optional[list] = None) -> tuple:
    """Writes ``scene`` as ``DIRECTORY/NAME.glb`` and ``DIRECTORY/NAME.yaml`` (NAME from
    the scene's name) and returns their paths ``(glb_path, shot_path)``. ``directory`` may
    be Blender-relative (``//ryanrender/``). What cannot be exported is appended to
    ``warnings``; a scene that cannot become a shot raises :class:`ExportError`."""
    directory = os.path.abspath(bpy.path.abspath(directory))
    os.makedirs(directory, exist_ok=True)
    cams = gather.shot_cameras(scene)
    name = shotfile.shot_name(scene.name)
    glb_path = os.path.join(directory, name + ".glb")
    shot_path = os.path.join(directory, name + ".yaml")
    with painted_attributes(scene, cams):
        export_gltf(scene, glb_path)
    doc = gather.gather_shot(scene, cams, os.path.basename(glb_path), name)
    source = os.path.basename(bpy.data.filepath) or "an unsaved .blend"
    pairs = ", ".join(f"{lk.name} = camera {lk.obj.name}" for lk in cams.lackeys) or "none"
    comment = (f"Written by the ryanrender Blender add-on from {source}, scene '{scene.name}'.\n"
               "Positions are glTF's (Y up): Blender (x, y, z) is (x, z, -y).\n"
               f"Lackeys: {pairs}.")
    shotfile.write(shot_path, shotfile.dump(doc, comment))
    if warnings is not None:
        warnings.extend(_warnings(scene, cams))
    return glb_path, shot_path
