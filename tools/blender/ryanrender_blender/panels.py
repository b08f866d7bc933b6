"""The add-on's panels: ``ryanrender`` in a camera's Object Data properties (the role and,
for a lackey, its settings in sub-panels), in the Render properties (the shot's settings
and the buttons), and in a mesh's Object properties (its illumination mode)."""

from __future__ import annotations

import bpy


def _shot_buttons(layout: bpy.types.UILayout, camera: str = "") -> None:
    row = layout.row(align=True)
    row.operator("ryanrender.export_shot", icon="EXPORT")
    row.operator("ryanrender.import_deformed", text="Import Deformed", icon="IMPORT")
    row = layout.row(align=True)
    row.operator("ryanrender.render", text="Render Frame", icon="RENDER_STILL").animation = False
    row.operator("ryanrender.render", text="Render Animation",
                 icon="RENDER_ANIMATION").animation = True
    row = layout.row(align=True)
    row.operator("ryanrender.render", text="Overview", icon="CAMERA_DATA").view = "OVERVIEW"
    row.operator("ryanrender.render", text="Linear", icon="VIEW_CAMERA").view = "LINEAR"
    if camera:
        op = row.operator("ryanrender.render", text="Lackey View", icon="HIDE_OFF")
        op.view = "LACKEY"
        op.camera = camera


class _CameraPanel:
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "data"

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        return context.camera is not None and context.object is not None


class _LackeyPanel(_CameraPanel):
    bl_parent_id = "RYANRENDER_PT_camera"

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        return super().poll(context) and context.object.ryanrender.role == "LACKEY"


class RYANRENDER_PT_camera(_CameraPanel, bpy.types.Panel):
    bl_label = "ryanrender"

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        s = context.object.ryanrender
        layout.row().prop(s, "role", expand=True)
        if s.role == "NONE":
            return
        col = layout.column()
        col.use_property_split = True
        col.prop(context.scene.ryanrender, "illumination", text="Shot Illumination")
        _shot_buttons(layout, context.object.name if s.role == "LACKEY" else "")


class RYANRENDER_PT_lackey_projection(_LackeyPanel, bpy.types.Panel):
    bl_label = "Projection"

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        layout.use_property_split = True
        s = context.object.ryanrender
        layout.prop(s, "filmbox")
        row = layout.row(heading="Depth Range")
        row.prop(s, "use_depth_range", text="")
        sub = row.row()
        sub.active = s.use_depth_range
        sub.prop(s, "depth_range", text="")
        layout.prop(s, "deform")
        layout.prop(s, "blend")
        layout.prop(s, "parent")
        layout.prop(s, "inbetweens")


class RYANRENDER_PT_lackey_weights(_LackeyPanel, bpy.types.Panel):
    bl_label = "Weights"

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        layout.use_property_split = True
        s = context.object.ryanrender
        layout.prop(s, "gain")
        layout.prop(s, "select")
        layout.prop(s, "vertex_group", icon="GROUP_VERTEX")


class _WeightTermPanel(_LackeyPanel):
    bl_parent_id = "RYANRENDER_PT_lackey_weights"
    toggle = ""

    def draw_header(self, context: bpy.types.Context) -> None:
        self.layout.prop(context.object.ryanrender, self.toggle, text="")

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        layout.use_property_split = True
        s = context.object.ryanrender
        layout.active = getattr(s, self.toggle)
        self.draw_term(layout, s)


class RYANRENDER_PT_lackey_coi(_WeightTermPanel, bpy.types.Panel):
    bl_label = "Centre of Interest"
    toggle = "use_centre_of_interest"

    def draw_term(self, layout: bpy.types.UILayout, s) -> None:
        layout.prop(s, "coi_source")
        if s.coi_source == "EMPTY":
            layout.prop(s, "coi_object")
        col = layout.column(align=True)
        col.prop(s, "coi_inner")
        col.prop(s, "coi_outer")
        layout.prop(s, "coi_falloff")


class RYANRENDER_PT_lackey_direction(_WeightTermPanel, bpy.types.Panel):
    bl_label = "Direction Cone"
    toggle = "use_direction"

    def draw_term(self, layout: bpy.types.UILayout, s) -> None:
        col = layout.column(align=True)
        col.prop(s, "direction_inner")
        col.prop(s, "direction_outer")
        layout.prop(s, "direction_falloff")


class RYANRENDER_PT_lackey_facing(_WeightTermPanel, bpy.types.Panel):
    bl_label = "Facing Ratio"
    bl_options = {"DEFAULT_CLOSED"}
    toggle = "use_facing"

    def draw_term(self, layout: bpy.types.UILayout, s) -> None:
        col = layout.column(align=True)
        col.prop(s, "facing_low")
        col.prop(s, "facing_high")
        layout.prop(s, "facing_relative_to")
        layout.prop(s, "facing_falloff")


class RYANRENDER_PT_lackey_constraint(_LackeyPanel, bpy.types.Panel):
    bl_label = "Constraint"
    bl_options = {"DEFAULT_CLOSED"}

    def draw_header(self, context: bpy.types.Context) -> None:
        self.layout.prop(context.object.ryanrender, "use_constraint", text="")

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        layout.use_property_split = True
        s = context.object.ryanrender
        layout.active = s.use_constraint
        layout.prop(s, "constraint_from")
        layout.prop(s, "constraint_to")
        layout.prop(s, "constraint_objects")


class RYANRENDER_PT_render(bpy.types.Panel):
    bl_label = "ryanrender"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    def draw(self, context: bpy.types.Context) -> None:
        layout = self.layout
        layout.use_property_split = True
        s = context.scene.ryanrender
        layout.prop(s, "directory")
        layout.prop(s, "samples")
        row = layout.row(heading="Formats")
        row.prop(s, "write_exr")
        row.prop(s, "write_png")
        layout.prop(s, "aovs")
        layout.prop(s, "illumination")
        layout.prop(s, "normalize")
        layout.prop(s, "shadows")
        layout.prop(s, "max_bounces")
        layout.prop(s, "world_ambient")
        layout.prop(s, "overview_camera")
        layout.use_property_split = False
        _shot_buttons(layout)


class RYANRENDER_PT_object(bpy.types.Panel):
    bl_label = "ryanrender"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "object"

    @classmethod
    def poll(cls, context: bpy.types.Context) -> bool:
        return context.object is not None and context.object.type == "MESH"

    def draw(self, context: bpy.types.Context) -> None:
        self.layout.use_property_split = True
        self.layout.prop(context.object.ryanrender, "illumination")


CLASSES = (RYANRENDER_PT_camera, RYANRENDER_PT_lackey_projection, RYANRENDER_PT_lackey_weights,
           RYANRENDER_PT_lackey_coi, RYANRENDER_PT_lackey_direction, RYANRENDER_PT_lackey_facing,
           RYANRENDER_PT_lackey_constraint, RYANRENDER_PT_render, RYANRENDER_PT_object)
