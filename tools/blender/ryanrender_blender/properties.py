"""The add-on's settings, stored in the .blend as property groups:

- ``Object.ryanrender`` (:class:`ObjectSettings`): a camera's role (boss, lackey) and every
  lackey setting the shot format holds (docs/shot-format.md "lackeys"); on a mesh object,
  its illumination mode. Float settings are animatable: Blender keyframes them and the
  export writes them as shot keys.
- ``Scene.ryanrender`` (:class:`SceneSettings`): what applies to the whole shot.
- The add-on preferences: the ``ryanrender`` executable.
"""


import math

import bpy
from bpy.props import (BoolProperty, EnumProperty, FloatProperty, FloatVectorProperty,
                       IntProperty, PointerProperty, StringProperty)

ROLES = [
    ("NONE", "None", "Not part of the ryanrender shot (other than as a glTF camera)"),
    ("BOSS", "Boss", "The camera whose image ryanrender renders"),
    ("LACKEY", "Lackey", "A camera that deforms the scene as the boss sees it"),
]
FALLOFFS = [
    ("SMOOTH", "Smooth", "Smoothstep between inner and outer"),
    ("LINEAR", "Linear", "A straight ramp between inner and outer"),
    ("GAUSSIAN", "Gaussian", "A Gaussian fall-off between inner and outer"),
]
ILLUMINATION = [
    ("BLEND", "Blend", "Shade from the boss's and each weighting lackey's eye, mixed by weight"),
    ("BOSS", "Boss", "Shade from the boss's eye alone"),
    ("VIRTUAL", "Virtual", "Shade from the weight-interpolated eye"),
]
AOVS = [
    ("depth", "Depth", "Z: eye-space distance"),
    ("normal", "Normal", "N: world-space normal"),
    ("albedo", "Albedo", "Base colour"),
    ("object_id", "Object ID", "1-based object id"),
    ("weights", "Weights", "Each lackey's weight"),
    ("displacement", "Displacement", "How far the projection moved the point"),
    ("cryptomatte", "Cryptomatte", "CryptoObject and CryptoMaterial layers with their "
     "manifests, for the compositor's Cryptomatte node"),
]


def _is_lackey(_self, obj: bpy.types.Object) -> bool:
    return obj.type == "CAMERA" and obj.ryanrender.role == "LACKEY"


def _is_empty(_self, obj: bpy.types.Object) -> bool:
    return obj.type == "EMPTY"


def _is_camera(_self, obj: bpy.types.Object) -> bool:
    return obj.type == "CAMERA"


class ObjectSettings(bpy.types.PropertyGroup):
    """``obj.ryanrender``: a camera's role and lackey settings; a mesh's illumination."""

    role: EnumProperty(name="Role", items=ROLES, default="NONE",
                       description="What this camera is in the ryanrender shot")

    # Projection (docs/shot-format.md "lackeys").
    deform: BoolProperty(name="Deform", default=True,
                         description="Move the geometry (off: shade-only, it only lights)")
    blend: EnumProperty(name="Blend", default="LINEAR",
                        items=[("LINEAR", "Linear", "Blend points linearly by weight"),
                               ("LOG", "Log", "Blend in log space")])
    filmbox: FloatVectorProperty(name="Filmbox", size=4, default=(0.0, 0.0, 1.0, 1.0),
                                 description="The lackey's rectangle in the boss image: "
                                 "x0, y0 (bottom-left), width, height, in 0..1")
    use_depth_range: BoolProperty(name="Depth Range", default=False,
                                  description="Map canonical depth 0..1 to a range of its own")
    depth_range: FloatVectorProperty(name="Depth Range", size=2, default=(0.0, 1.0))
    parent: PointerProperty(name="Chain Parent", type=bpy.types.Object, poll=_is_lackey,
                            description="The previous lackey of a chain (empty: the boss)")
    inbetweens: IntProperty(name="In-betweens", default=0, min=0, max=64,
                            description="Cameras generated between the parent and this lackey")

    # Weights (docs/shot-format.md "lackeys[i].weights").
    gain: FloatProperty(name="Gain", default=1.0, min=0.0, soft_max=2.0,
                        description="The weight is gain times the terms, clamped to 0..1")
    select: PointerProperty(name="Objects", type=bpy.types.Collection,
                            description="Only the meshes of this collection (empty: all)")
    use_centre_of_interest: BoolProperty(name="Centre of Interest", default=False)
    coi_source: EnumProperty(name="Centre", default="EMPTY",
                             items=[("EMPTY", "Empty", "An empty's world position"),
                                    ("CURSOR", "3D Cursor", "The 3D cursor's position")])
    coi_object: PointerProperty(name="Empty", type=bpy.types.Object, poll=_is_empty)
    coi_inner: FloatProperty(name="Inner", default=0.0, min=0.0, subtype="DISTANCE",
                             description="Full weight within this distance of the centre")
    coi_outer: FloatProperty(name="Outer", default=1.0, min=0.0, subtype="DISTANCE",
                             description="No weight beyond this distance of the centre")
    coi_falloff: EnumProperty(name="Falloff", items=FALLOFFS, default="SMOOTH")
    use_direction: BoolProperty(name="Direction Cone", default=False)
    direction_inner: FloatProperty(name="Inner", default=0.2, min=0.0, max=math.pi,
                                   subtype="ANGLE",
                                   description="Full weight within this angle of the axis")
    direction_outer: FloatProperty(name="Outer", default=0.4, min=0.0, max=math.pi,
                                   subtype="ANGLE",
                                   description="No weight beyond this angle of the axis")
    direction_falloff: EnumProperty(name="Falloff", items=FALLOFFS, default="SMOOTH")
    use_facing: BoolProperty(name="Facing Ratio", default=False)
    facing_low: FloatProperty(name="Low", default=0.0, min=-1.0, max=1.0,
                              description="No weight where the facing ratio is at or below")
    facing_high: FloatProperty(name="High", default=1.0, min=-1.0, max=1.0,
                               description="Full weight where the facing ratio is at or above")
    facing_relative_to: EnumProperty(
        name="Relative To", default="AXIS",
        items=[("AXIS", "Axis", "The ratio of the normal and the lackey's axis"),
               ("EYE", "Eye", "The ratio of the normal and the direction to the eye")])
    facing_falloff: EnumProperty(name="Falloff", items=FALLOFFS, default="SMOOTH")
    vertex_group: StringProperty(
        name="Vertex Group",
        description="Painted weights: the vertex group of this name on each mesh "
        "(a mesh without it has weight 0 for this lackey; empty: no painted term)")

    # One constraint of this lackey (docs/shot-format.md "Constraints").
    use_constraint: BoolProperty(name="Constraint", default=False)
    constraint_from: PointerProperty(name="From", type=bpy.types.Object,
                                     description="F_f: the frame as seen through the lackey")
    constraint_to: PointerProperty(name="To", type=bpy.types.Object,
                                   description="F_t: where the boss sees it")
    constraint_objects: PointerProperty(name="Objects", type=bpy.types.Collection,
                                        description="Only these meshes (empty: all)")

    # On a mesh object.
    illumination: EnumProperty(
        name="Illumination", default="DEFAULT",
        items=[("DEFAULT", "Shot Default", "The shot's illumination mode")] + ILLUMINATION)


class SceneSettings(bpy.types.PropertyGroup):
    """``scene.ryanrender``: the settings of the whole shot."""

    directory: StringProperty(name="Directory", default="//ryanrender/", subtype="DIR_PATH",
                              description="Where the glb, the shot and the frames go")
    samples: IntProperty(name="Samples", default=16, min=1, max=4096)
    write_exr: BoolProperty(name="EXR", default=True)
    write_png: BoolProperty(name="PNG", default=True)
    aovs: EnumProperty(name="AOVs", items=AOVS, options={"ENUM_FLAG"}, default=set())
    illumination: EnumProperty(name="Illumination", items=ILLUMINATION, default="BLEND")
    normalize: BoolProperty(name="Normalize", default=False,
                            description="Scale lackey weights that sum past 1 to sum to 1")
    shadows: EnumProperty(name="Shadows", default="UNDEFORMED",
                          items=[("UNDEFORMED", "Undeformed", "Shadows do not move (right)"),
                                 ("DEFORMED", "Deformed", "Shadows of the deformed scene "
                                  "(wrong, for comparison)")])
    max_bounces: IntProperty(name="Mirror Bounces", default=1, min=0, max=2)
    world_ambient: BoolProperty(name="World as Ambient", default=True,
                                description="The world colour as background and ambient light")
    overview_camera: PointerProperty(name="Overview Camera", type=bpy.types.Object,
                                     poll=_is_camera,
                                     description="The camera of the overview (empty: framed)")


class Preferences(bpy.types.AddonPreferences):
    bl_idname = __package__

    executable: StringProperty(name="ryanrender", subtype="FILE_PATH",
                               description="The ryanrender executable (empty: from PATH)")

    def draw(self, _context: bpy.types.Context) -> None:
        self.layout.prop(self, "executable")


CLASSES = (ObjectSettings, SceneSettings, Preferences)


def register() -> None:
    for cls in CLASSES:
        bpy.utils.register_class(cls)
    bpy.types.Object.ryanrender = PointerProperty(type=ObjectSettings)
    bpy.types.Scene.ryanrender = PointerProperty(type=SceneSettings)


def unregister() -> None:
    del bpy.types.Scene.ryanrender
    del bpy.types.Object.ryanrender
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)


def executable_preference() -> str:
    addon = bpy.context.preferences.addons.get(__package__)
    return addon.preferences.executable if addon else ""
