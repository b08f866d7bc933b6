"""The operators: ``ryanrender.export_shot``, ``ryanrender.render`` and
``ryanrender.import_deformed``. Each calls the scripting functions (export.export_shot,
rendering.render, rendering.import_deformed) and turns their errors into Blender reports."""


from typing import Optional

import bpy
from bpy.props import EnumProperty, StringProperty

from . import export, gather, rendering
from .gather import ExportError
from .job import RenderError

VIEWS = [
    ("BOSS", "Boss", "The non-linear projection: the shot's image"),
    ("LINEAR", "Linear", "The boss camera with the projection off"),
    ("OVERVIEW", "Overview", "A third-person view with every camera's frustum drawn"),
    ("LACKEY", "Lackey", "One lackey's camera alone (the camera named in 'camera')"),
]


def _directory(op_directory: str, scene: bpy.types.Scene) -> str:
    return op_directory or scene.ryanrender.directory


def _report_warnings(op: bpy.types.Operator, warnings: list) -> None:
    for w in warnings:
        op.report({"WARNING"}, w)


class RYANRENDER_OT_export_shot(bpy.types.Operator):
    """Write the scene as glTF and the matching ryanrender shot file"""

    bl_idname = "ryanrender.export_shot"
    bl_label = "Export Shot"

    directory: StringProperty(name="Directory", subtype="DIR_PATH",
                              description="Where to write (empty: the scene's setting)")

    def execute(self, context: bpy.types.Context) -> set:
        warnings: list = []
        try:
            glb, shot = export.export_shot(context.scene,
                                           _directory(self.directory, context.scene), warnings)
        except ExportError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        _report_warnings(self, warnings)
        self.report({"INFO"}, f"ryanrender: wrote {glb} and {shot}")
        return {"FINISHED"}


class RYANRENDER_OT_render(bpy.types.Operator):
    """Render with ryanrender in the background and show the result in an Image Editor"""

    bl_idname = "ryanrender.render"
    bl_label = "Render with ryanrender"

    animation: bpy.props.BoolProperty(name="Animation", default=False,
                                      description="The scene's frame range (else the "
                                      "current frame)")
    view: EnumProperty(name="View", items=VIEWS, default="BOSS")
    camera: StringProperty(name="Camera", description="The lackey camera of the Lackey view")
    directory: StringProperty(name="Directory", subtype="DIR_PATH",
                              description="Where to write (empty: the scene's setting)")

    # Plain class attributes, not annotations: Blender reads an operator's annotations as
    # its properties.
    _job = None  # the RenderJob being followed
    _timer = None
    running = False  # one background render at a time

    @classmethod
    def poll(cls, _context: bpy.types.Context) -> bool:
        return not cls.running

    def _view(self, scene: bpy.types.Scene) -> str:
        if self.view != "LACKEY":
            return self.view.lower()
        cams = gather.shot_cameras(scene)
        lackey = next((lk for lk in cams.lackeys if lk.obj.name == self.camera), None)
        if lackey is None:
            raise ExportError(f"'{self.camera}' is not a lackey camera of this scene")
        return f"lackey:{lackey.name}"

    def _frames(self, scene: bpy.types.Scene):
        return None if self.animation else scene.frame_current

    def execute(self, context: bpy.types.Context) -> set:
        """Blocking (scripts, background Blender): renders, then shows the image."""
        scene = context.scene
        try:
            files = rendering.render(scene, _directory(self.directory, scene),
                                     self._frames(scene), self._view(scene))
        except (ExportError, RenderError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        rendering.show_image(files)
        self.report({"INFO"}, f"ryanrender: wrote {len(files)} file(s)")
        return {"FINISHED"}

    def invoke(self, context: bpy.types.Context, _event: bpy.types.Event) -> set:
        """From the UI: exports, starts the renderer and follows it from a timer."""
        scene = context.scene
        warnings: list = []
        try:
            self._job = rendering.start(scene, _directory(self.directory, scene),
                                        self._frames(scene), self._view(scene),
                                        warnings=warnings)
        except (ExportError, RenderError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        _report_warnings(self, warnings)
        wm = context.window_manager
        self._timer = wm.event_timer_add(0.25, window=context.window)
        wm.modal_handler_add(self)
        wm.progress_begin(0, 100)
        type(self).running = True
        self._status(context, "ryanrender: rendering...")
        return {"RUNNING_MODAL"}

    def _status(self, context: bpy.types.Context, text: Optional[str]) -> None:
        if context.workspace is not None:
            context.workspace.status_text_set(text)

    def _finish(self, context: bpy.types.Context) -> None:
        wm = context.window_manager
        wm.event_timer_remove(self._timer)
        wm.progress_end()
        self._status(context, None)
        type(self).running = False

    def modal(self, context: bpy.types.Context, event: bpy.types.Event) -> set:
        job = self._job
        if event.type == "ESC":
            job.cancel()
            self._finish(context)
            self.report({"WARNING"}, "ryanrender: render cancelled")
            return {"CANCELLED"}
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        p = job.progress
        if p.total:
            context.window_manager.progress_update(100 * p.done // p.total)
            self._status(context, f"ryanrender: frame {p.frame} written ({p.done}/{p.total}), "
                         "Esc to cancel")
        if job.poll():
            return {"PASS_THROUGH"}
        self._finish(context)
        try:
            files = job.files()
        except RenderError as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        rendering.show_image(files)
        self.report({"INFO"}, f"ryanrender: wrote {len(files)} file(s)")
        return {"FINISHED"}


class RYANRENDER_OT_import_deformed(bpy.types.Operator):
    """Import the current frame's deformed scene (ryanrender --export-deformed) as a
    collection of its own"""

    bl_idname = "ryanrender.import_deformed"
    bl_label = "Import Deformed Scene"

    directory: StringProperty(name="Directory", subtype="DIR_PATH",
                              description="Where to write (empty: the scene's setting)")

    def execute(self, context: bpy.types.Context) -> set:
        scene = context.scene
        try:
            collection = rendering.import_deformed(scene, _directory(self.directory, scene))
        except (ExportError, RenderError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, f"ryanrender: imported '{collection.name}' "
                    f"({len(collection.objects)} objects)")
        return {"FINISHED"}


CLASSES = (RYANRENDER_OT_export_shot, RYANRENDER_OT_render, RYANRENDER_OT_import_deformed)
