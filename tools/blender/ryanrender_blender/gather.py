"""A Blender scene as the dict of a ryanrender shot (docs/shot-format.md).

The glTF exporter writes the scene itself (meshes, cameras, lights, their animation); the
shot names the boss and lackey cameras by their glTF nodes (the objects' names) and holds
what glTF cannot carry: the lackey settings of ``obj.ryanrender``. Values that Blender can
animate (the add-on's floats, an empty's position, a camera's lens) are sampled at every
frame of the scene's range and written as keys (:func:`shot.curve`).

Positions are converted to glTF's axes as the exporter converts them (``export_yup``):
Blender ``(x, y, z)`` is glTF ``(x, z, -y)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Optional

import bpy

from . import shot as shotfile

FULL_FILMBOX = (0.0, 0.0, 1.0, 1.0)


class ExportError(Exception):
    """The scene cannot become a shot (no boss, a lackey without its empty, ...)."""


def to_gltf(v: Any) -> tuple:
    """A Blender world position in glTF's axes (Y up)."""
    return (float(v[0]), float(v[2]), -float(v[1]))


@dataclass
class Lackey:
    """A lackey camera of the shot: its object, its name in the shot, and the glTF
    attribute of its painted weights (None without a vertex group)."""

    obj: bpy.types.Object
    name: str
    attribute: Optional[str] = None


@dataclass
class Cameras:
    boss: bpy.types.Object
    lackeys: list = field(default_factory=list)

    def lackey_of(self, obj: bpy.types.Object) -> Optional[Lackey]:
        return next((lk for lk in self.lackeys if lk.obj == obj), None)


def exported(obj: bpy.types.Object) -> bool:
    """Whether the glTF export writes ``obj``: it exports renderable objects only
    (``use_renderable``), as Blender renders them (an imported deformed scene is not)."""
    return not obj.hide_render and not all(c.hide_render for c in obj.users_collection)


def mesh_objects(scene: bpy.types.Scene,
                 collection: Optional[bpy.types.Collection] = None) -> list:
    """The scene's exported mesh objects (those of ``collection`` when given), by name."""
    objects = collection.all_objects if collection else scene.objects
    in_scene = set(scene.objects)
    return sorted((o for o in objects if o.type == "MESH" and o in in_scene and exported(o)),
                  key=lambda o: o.name)


def shot_cameras(scene: bpy.types.Scene) -> Cameras:
    """The boss (the camera marked boss, else the scene camera) and the lackey cameras
    (sorted by name, which is the shot's lackey order), checked."""
    cameras = sorted((o for o in scene.objects if o.type == "CAMERA" and exported(o)),
                     key=lambda o: o.name)
    bosses = [o for o in cameras if o.ryanrender.role == "BOSS"]
    if len(bosses) > 1:
        raise ExportError("more than one boss camera: " + ", ".join(f"'{o.name}'" for o in bosses))
    boss = bosses[0] if bosses else scene.camera
    if boss is None or boss.type != "CAMERA":
        raise ExportError("no boss camera: mark a camera as Boss (camera properties, "
                          "ryanrender panel) or set the scene camera")
    if not exported(boss):
        raise ExportError(f"boss camera '{boss.name}' is disabled in renders, so it is not "
                          "exported")
    if boss.data.type == "PANO":
        raise ExportError(f"boss camera '{boss.name}' is panoramic; ryanrender needs a "
                          "perspective or orthographic camera")
    objs = [o for o in cameras if o.ryanrender.role == "LACKEY" and o != boss]
    for o in objs:
        if o.data.type != "PERSP":
            raise ExportError(f"lackey camera '{o.name}' is {o.data.type.lower()}; "
                              "a lackey must be a perspective camera")
    names = shotfile.unique_names([o.name for o in objs])
    attributes = set()
    result = Cameras(boss)
    for o, name in zip(objs, names):
        attribute = None
        group = o.ryanrender.vertex_group
        if group:
            meshes = mesh_objects(scene, o.ryanrender.select)
            if not any(m.vertex_groups.get(group) for m in meshes):
                select = o.ryanrender.select
                where = f" in collection '{select.name}'" if select else ""
                raise ExportError(f"lackey camera '{o.name}': no mesh{where} has a vertex "
                                  f"group '{group}'")
            attribute = shotfile.weight_attribute(name)
            while attribute in attributes:  # 'Side' and 'side' would share one
                attribute += "_"
            attributes.add(attribute)
        result.lackeys.append(Lackey(o, name, attribute))
    return result


_OMIT = object()


class Track:
    """A value sampled at every frame; :meth:`value` is what the shot writes."""

    def __init__(self, get: Callable[[], Any], step: bool = False, default: Any = _OMIT,
                 keyed_only: bool = False, requires: Optional["Track"] = None) -> None:
        self.get, self.step, self.default = get, step, default
        self.keyed_only, self.requires = keyed_only, requires
        self.samples: list = []
        self.result: Any = _OMIT

    def value(self) -> Any:
        """The constant or :class:`shot.Keys`; ``_OMIT`` where the shot leaves the key out
        (the constant is the default, only keys are wanted, or the track it goes with
        is left out)."""
        if self.requires is not None and self.requires.result is _OMIT:
            return _OMIT
        value = shotfile.curve(self.samples, self.step)
        if not isinstance(value, shotfile.Keys):
            if self.keyed_only or (self.default is not _OMIT
                                   and shotfile.same(value, self.default)):
                return _OMIT
        self.result = value
        return value


def _number(value: Any) -> Any:
    if isinstance(value, (int, float)):
        return float(value)
    return tuple(float(v) for v in value)


def _animated(id_block: Optional[bpy.types.ID], path: str = "") -> bool:
    """Whether an F-Curve or driver of ``id_block`` drives ``path`` (any, when empty)."""
    ad = getattr(id_block, "animation_data", None)
    if ad is None:
        return False
    curves = list(ad.drivers) + (list(ad.action.fcurves) if ad.action else [])
    if not path:
        return bool(curves) or bool(ad.nla_tracks)
    return bool(ad.nla_tracks) or any(fc.data_path == path for fc in curves)


def _moves(obj: Optional[bpy.types.Object]) -> bool:
    """Whether ``obj``'s world matrix may change with the frame."""
    while obj is not None:
        if _animated(obj) or obj.constraints:
            return True
        obj = obj.parent
    return False


class Sampler:
    """Collects :class:`Track`\\ s, then evaluates them all at each frame of the range
    (one ``frame_set`` per frame, only when something they read is animated)."""

    def __init__(self, scene: bpy.types.Scene) -> None:
        self.scene = scene
        self.tracks: list = []
        self.animated = False

    def track(self, get: Callable[[], Any], animated: bool, **kwargs: Any) -> Track:
        t = Track(get, **kwargs)
        self.tracks.append(t)
        self.animated |= animated
        return t

    def setting(self, obj: bpy.types.Object, name: str, convert: Callable = _number,
                **kwargs: Any) -> Track:
        """``obj.ryanrender.<name>``, ``step`` when all its keyframes are constant."""
        path = f"ryanrender.{name}"
        ad = obj.animation_data
        curves = [fc for fc in ad.action.fcurves if fc.data_path == path] \
            if ad is not None and ad.action else []
        step = bool(curves) and all(k.interpolation == "CONSTANT"
                                    for fc in curves for k in fc.keyframe_points)
        settings = obj.ryanrender
        return self.track(lambda: convert(getattr(settings, name)), _animated(obj, path),
                          step=step, **kwargs)

    def world_point(self, obj: bpy.types.Object) -> Track:
        return self.track(lambda: to_gltf(obj.matrix_world.translation), _moves(obj))

    def run(self) -> None:
        scene = self.scene
        current = (scene.frame_current, scene.frame_subframe)
        frames = range(scene.frame_start, scene.frame_end + 1) if self.animated else [current[0]]
        try:
            for f in frames:
                if self.animated:
                    scene.frame_set(f)
                for t in self.tracks:
                    t.samples.append((f, t.get()))
        finally:
            if self.animated:
                scene.frame_set(current[0], subframe=current[1])


def resolve(value: Any) -> Any:
    """``value`` with every :class:`Track` replaced by what the shot writes, and map
    entries of left-out tracks (and maps left empty by them) dropped."""
    if isinstance(value, Track):
        return value.value()
    if isinstance(value, dict):
        out = {}
        for key, item in value.items():
            item = resolve(item)
            if item is not _OMIT and item != {}:
                out[key] = item
        return out
    if isinstance(value, list):
        return [resolve(v) for v in value]
    return value


def boss_aspect(scene: bpy.types.Scene) -> float:
    """The image's aspect, as the exporter writes a camera's ``aspectRatio``."""
    r = scene.render
    return (r.resolution_x * r.pixel_aspect_x) / (r.resolution_y * r.pixel_aspect_y)


def yfov_degrees(camera: bpy.types.Camera, aspect: float) -> float:
    """The vertical field of view the glTF exporter computes from a Blender camera."""
    fit = camera.sensor_fit
    horizontal = fit == "HORIZONTAL" or (fit == "AUTO" and aspect >= 1.0)
    angle = camera.angle
    if horizontal:
        angle = 2.0 * math.atan(math.tan(angle * 0.5) / aspect)
    return math.degrees(angle)


def _lens(sampler: Sampler, obj: bpy.types.Object, aspect: float) -> dict:
    """fov, near, far as keys when the camera's lens or clipping is animated (the glTF
    exporter writes a camera's lens once); else the node's, left out."""
    cam = obj.data
    animated = _animated(cam)
    if cam.type != "PERSP":
        return {}
    return {
        "fov": sampler.track(lambda: yfov_degrees(cam, aspect), animated, keyed_only=True),
        "near": sampler.track(lambda: float(cam.clip_start), animated, keyed_only=True),
        "far": sampler.track(lambda: float(cam.clip_end), animated, keyed_only=True),
    }


def _falloff(enum: str) -> Any:
    return enum.lower() if enum != "SMOOTH" else _OMIT


def _weights(sampler: Sampler, scene: bpy.types.Scene, lk: Lackey) -> dict:
    obj, s = lk.obj, lk.obj.ryanrender
    weights: dict = {"gain": sampler.setting(obj, "gain", default=1.0)}
    if s.select:
        names = [o.name for o in mesh_objects(scene, s.select)]
        if not names:
            raise ExportError(f"lackey camera '{obj.name}': collection '{s.select.name}' "
                              "holds no mesh of the scene")
        weights["select"] = names
    if s.use_centre_of_interest:
        if s.coi_source == "CURSOR":
            point: Any = to_gltf(scene.cursor.location)
        elif s.coi_object is None:
            raise ExportError(f"lackey camera '{obj.name}': the centre of interest needs an "
                              "empty (or use the 3D cursor)")
        else:
            point = sampler.world_point(s.coi_object)
        weights["centre_of_interest"] = {
            "point": point,
            "inner": sampler.setting(obj, "coi_inner"),
            "outer": sampler.setting(obj, "coi_outer"),
            "falloff": _falloff(s.coi_falloff),
        }
    if s.use_direction:
        weights["direction"] = {
            "inner": sampler.setting(obj, "direction_inner", math.degrees),
            "outer": sampler.setting(obj, "direction_outer", math.degrees),
            "falloff": _falloff(s.direction_falloff),
        }
    if s.use_facing:
        weights["facing"] = {
            "low": sampler.setting(obj, "facing_low"),
            "high": sampler.setting(obj, "facing_high"),
            "relative_to": s.facing_relative_to.lower(),
            "falloff": _falloff(s.facing_falloff),
        }
    if lk.attribute:
        weights["painted"] = lk.attribute
    return weights


def _constraint(scene: bpy.types.Scene, obj: bpy.types.Object) -> dict:
    s = obj.ryanrender
    if s.constraint_from is None or s.constraint_to is None:
        raise ExportError(f"lackey camera '{obj.name}': the constraint needs two objects "
                          "(From, To)")
    for o in (s.constraint_from, s.constraint_to):
        if o.name not in scene.objects or not exported(o):
            raise ExportError(f"lackey camera '{obj.name}': constraint object '{o.name}' "
                              "is not in the scene or is disabled in renders")
    c: dict = {"name": shotfile.shot_name(obj.name) + "_constraint"}
    if s.constraint_objects:
        c["objects"] = [o.name for o in mesh_objects(scene, s.constraint_objects)]
    c["from"] = {"node": s.constraint_from.name}
    c["to"] = {"node": s.constraint_to.name}
    return c


def _lackey(sampler: Sampler, scene: bpy.types.Scene, cams: Cameras, lk: Lackey) -> dict:
    obj, s = lk.obj, lk.obj.ryanrender
    aspect = boss_aspect(scene)
    d: dict = {"name": lk.name, "node": obj.name}
    d.update(_lens(sampler, obj, aspect))
    filmbox = sampler.setting(obj, "filmbox", default=FULL_FILMBOX)
    d["filmbox"] = filmbox
    # The glTF camera's aspectRatio is the image's; in a filmbox of another shape the
    # lackey's image keeps its proportions only with the box's own aspect.
    settings = obj.ryanrender
    d["aspect"] = sampler.track(lambda: aspect * settings.filmbox[2] / settings.filmbox[3],
                                _animated(obj, "ryanrender.filmbox"),
                                step=filmbox.step, requires=filmbox)
    if s.use_depth_range:
        d["depth_range"] = sampler.setting(obj, "depth_range")
    if not s.deform:
        d["deform"] = False
    if s.blend == "LOG":
        d["blend"] = "log"
    if s.parent is not None:
        parent = cams.lackey_of(s.parent)
        if parent is None:
            raise ExportError(f"lackey camera '{obj.name}': chain parent '{s.parent.name}' "
                              "is not a lackey of this scene")
        d["parent"] = parent.name
    if s.inbetweens:
        d["inbetweens"] = s.inbetweens
    d["weights"] = _weights(sampler, scene, lk)
    if s.use_constraint:
        d["constraints"] = [_constraint(scene, obj)]
    return d


def world_colour(scene: bpy.types.Scene) -> tuple:
    """The world's background radiance: the Background node's colour times strength, or
    the world colour without nodes (black without a world)."""
    world = scene.world
    if world is None:
        return (0.0, 0.0, 0.0)
    if world.use_nodes and world.node_tree:
        for node in world.node_tree.nodes:
            if node.type == "BACKGROUND":
                colour, strength = node.inputs["Color"], node.inputs["Strength"]
                rgb = colour.default_value[:3] if not colour.is_linked else world.color[:]
                return tuple(float(c) * float(strength.default_value) for c in rgb)
    return tuple(float(c) for c in world.color[:3])


def _illumination(scene: bpy.types.Scene) -> Any:
    mode = scene.ryanrender.illumination.lower()
    overrides = {o.name: o.ryanrender.illumination.lower() for o in mesh_objects(scene)
                 if o.ryanrender.illumination != "DEFAULT"}
    if overrides:
        return {"default": mode, "objects": overrides}
    return mode if mode != "blend" else _OMIT


# Blender's view transforms that the renderer has (render.view_transform); the default,
# Standard, is left out of the shot.
VIEW_TRANSFORMS = {"Filmic": "filmic"}


def exposure_stops(scene: bpy.types.Scene) -> float:
    """The exposure Blender applies before the view transform, in stops: Color Management's
    Exposure (stops) plus Cycles' Film Exposure (a linear factor; 1 without Cycles)."""
    stops = float(scene.view_settings.exposure)
    film = getattr(getattr(scene, "cycles", None), "film_exposure", 1.0)
    return stops + math.log2(film) if film > 0 else stops


def _exposure(sampler: Sampler, scene: bpy.types.Scene) -> Track:
    """``render.exposure`` (keyed when either exposure is animated; left out at 0)."""
    animated = _animated(scene, "view_settings.exposure") or \
        _animated(scene, "cycles.film_exposure")
    return sampler.track(lambda: round(exposure_stops(scene), 6), animated, default=0.0)


def _render(scene: bpy.types.Scene, sampler: Sampler) -> dict:
    r, s = scene.render, scene.ryanrender
    formats = [f for f, on in (("exr", s.write_exr), ("png", s.write_png)) if on]
    if not formats:
        raise ExportError("no output format: tick EXR or PNG (ryanrender render settings)")
    render: dict = {
        "resolution": [r.resolution_x * r.resolution_percentage // 100,
                       r.resolution_y * r.resolution_percentage // 100],
        "samples": s.samples,
        "formats": formats,
    }
    aovs = [a for a in ("depth", "normal", "albedo", "object_id", "weights", "displacement",
                        "cryptomatte") if a in s.aovs]
    if aovs:
        render["aovs"] = aovs
    if s.world_ambient:
        render["background"] = list(world_colour(scene))
        render["ambient"] = list(world_colour(scene))
    if s.max_bounces != 1:
        render["max_bounces"] = s.max_bounces
    # Film and Color Management, as Cycles applies them: the exposure scales the linear
    # colour (EXR and PNG), the view transform maps only the PNG preview.
    render["exposure"] = _exposure(sampler, scene)
    view = VIEW_TRANSFORMS.get(scene.view_settings.view_transform)
    if view is not None:
        render["view_transform"] = view
    return render


def gather_shot(scene: bpy.types.Scene, cams: Cameras, glb_name: str, name: str) -> dict:
    """The shot of ``scene`` whose glTF is ``glb_name`` (beside the shot file)."""
    fps = scene.render.fps
    sampler = Sampler(scene)
    doc: dict = {
        "scene": glb_name,
        "shot": name,
        # The exporter writes frame f at f / fps seconds: frame `start` is time start / fps.
        "frames": {"start": scene.frame_start, "end": scene.frame_end, "fps": fps,
                   "time_offset": scene.frame_start / fps},
        "render": _render(scene, sampler),
        "camera": {"node": cams.boss.name, **_lens(sampler, cams.boss, boss_aspect(scene))},
    }
    if scene.ryanrender.overview_camera is not None:
        doc["overview"] = {"node": scene.ryanrender.overview_camera.name}
    # Blender renders what its lights and world light: no extra rig. Its spots fade as in
    # Cycles (the exporter writes their blend as glTF's inner cone).
    doc["lights"] = {"spot_falloff": "blender"}
    doc["default_lights"] = "off"
    if cams.lackeys:
        doc["lackeys"] = [_lackey(sampler, scene, cams, lk) for lk in cams.lackeys]
    if scene.ryanrender.normalize:
        doc["normalize"] = True
    doc["illumination"] = _illumination(scene)
    if scene.ryanrender.shadows == "DEFORMED":
        doc["shadows"] = "deformed"
    sampler.run()
    return resolve(doc)
