"""ryanrender for Blender (docs/blender.md): boss and lackey cameras as Blender cameras,
painted weights as vertex groups, export to glTF + a shot file, render with ryanrender.

The scripting surface, for pipelines and tests::

    import ryanrender_blender
    obj.ryanrender.role = 'LACKEY'              # 'NONE', 'BOSS', 'LACKEY'
    obj.ryanrender.vertex_group = 'face'        # painted weights
    glb, shot = ryanrender_blender.export_shot(scene, '/tmp/out')
    files = ryanrender_blender.render(scene, '/tmp/out', frames=1)
    collection = ryanrender_blender.import_deformed(scene, '/tmp/out', frame=1)

and the operators ``bpy.ops.ryanrender.export_shot``, ``bpy.ops.ryanrender.render`` and
``bpy.ops.ryanrender.import_deformed``.

The modules ``shot`` and ``job`` are plain Python (no bpy), importable outside Blender.
"""

bl_info = {
    "name": "ryanrender",
    "author": "the ryanrender authors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Camera / Render > ryanrender",
    "description": "Boss and lackey cameras (RYAN non-linear projection), "
                   "export and render with ryanrender",
    "category": "Render",
}

try:
    import bpy
except ModuleNotFoundError:  # outside Blender: only the plain-Python modules are usable
    bpy = None

if bpy is not None:
    from . import operators, panels, properties
    from .export import export_shot
    from .gather import ExportError
    from .job import RenderError
    from .rendering import import_deformed, render

    __all__ = ["export_shot", "render", "import_deformed", "ExportError", "RenderError"]

    def register() -> None:
        properties.register()
        for cls in operators.CLASSES + panels.CLASSES:
            bpy.utils.register_class(cls)

    def unregister() -> None:
        for cls in reversed(operators.CLASSES + panels.CLASSES):
            bpy.utils.unregister_class(cls)
        properties.unregister()
