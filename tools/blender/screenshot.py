"""The screenshot of the add-on's lackey panel in docs/blender.md, made without a display:

    xvfb-run -a -s "-screen 0 1400x1000x24" blender --factory-startup -noaudio \
        --python tools/blender/screenshot.py -- OUT.png [--render RYANRENDER]

(Debian: apt-get install xvfb.) The add-on is enabled from this checkout. The script builds
a small scene (a box, a ball with a painted vertex group, a boss and a lackey camera whose
centre of interest is an empty), splits the 3D viewport to open a Properties editor on the
lackey's camera data, scrolls to the ryanrender panel and saves the window as OUT.png.
With ``--render``, it also renders the frame through the ``ryanrender.render`` operator as
a user does (in the background, from its timer), which shows the result in an Image
Editor under the viewport, so the picture shows that too.
"""

import argparse
import math
import os
import sys
import tempfile

import addon_utils
import bpy
from mathutils import Vector

HERE = os.path.dirname(os.path.abspath(__file__))
ARGS = argparse.Namespace()


def look_at(obj: bpy.types.Object, target: tuple) -> None:
    obj.rotation_euler = (Vector(target) - obj.location).to_track_quat("-Z", "Y").to_euler()


def paint(obj: bpy.types.Object, rgb: tuple) -> None:
    m = bpy.data.materials.new(obj.name)
    m.use_nodes = True
    m.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (*rgb, 1.0)
    obj.data.materials.append(m)


def build_scene() -> bpy.types.Object:
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = 320, 180
    scene.ryanrender.samples = 8
    scene.ryanrender.directory = tempfile.mkdtemp(prefix="ryanrender-screenshot-")
    bpy.ops.mesh.primitive_plane_add(size=8)
    bpy.ops.mesh.primitive_cube_add(size=1, location=(-1.2, 0, 0.5))
    bpy.context.active_object.name = "Box"
    paint(bpy.context.active_object, (0.8, 0.2, 0.1))
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.6, location=(1, 0, 0.6))
    ball = bpy.context.active_object
    ball.name = "Ball"
    paint(ball, (0.2, 0.7, 0.3))
    bpy.ops.object.shade_smooth()
    group = ball.vertex_groups.new(name="face")
    for v in ball.data.vertices:
        group.add([v.index], max(0.0, min(1.0, (v.co.z + 0.2) / 0.6)), "REPLACE")
    bpy.ops.object.light_add(type="SUN", rotation=(0.6, 0.2, 0.0))
    # 3 W/m2, as in Cycles: the exporter writes 2049 lux and ryanrender reads that back.
    bpy.context.active_object.data.energy = 3.0
    bpy.ops.object.empty_add(location=(1, 0, 0.9))
    focus = bpy.context.active_object
    focus.name = "Focus"
    bpy.ops.object.camera_add(location=(0, -7, 2.5))
    boss = bpy.context.active_object
    boss.name = "Boss"
    look_at(boss, (0, 0, 0.6))
    boss.ryanrender.role = "BOSS"
    scene.camera = boss
    bpy.ops.object.camera_add(location=(3, -3.5, 1.4))
    lackey = bpy.context.active_object
    lackey.name = "Closeup"
    lackey.data.lens = 50
    look_at(lackey, (1, 0, 0.7))
    s = lackey.ryanrender
    s.role = "LACKEY"
    s.vertex_group = "face"
    s.use_centre_of_interest = True
    s.coi_object = focus
    s.coi_inner, s.coi_outer = 0.3, 1.2
    s.use_direction = True
    s.direction_inner, s.direction_outer = math.radians(8), math.radians(20)
    return lackey


def window_and_areas():
    win = bpy.context.window_manager.windows[0]
    return win, {a.type: a for a in win.screen.areas}


def split(area: bpy.types.Area, direction: str, factor: float) -> None:
    win, _ = window_and_areas()
    region = next(r for r in area.regions if r.type == "WINDOW")
    with bpy.context.temp_override(window=win, screen=win.screen, area=area, region=region):
        bpy.ops.screen.area_split(direction=direction, factor=factor)


def views() -> list:
    win, _ = window_and_areas()
    return [a for a in win.screen.areas if a.type == "VIEW_3D"]


def layout() -> None:
    """The viewport split in two, side by side (the sizes settle at the next redraw)."""
    split(views()[0], "VERTICAL", 0.45)


def layout_left() -> None:
    """A Properties editor on the left half; the right half split again, top and bottom."""
    left, right = sorted(views(), key=lambda a: a.x)
    left.type = "PROPERTIES"
    if ARGS.render:
        split(right, "HORIZONTAL", 0.45)


def properties_area() -> bpy.types.Area:
    win, _ = window_and_areas()
    return min((a for a in win.screen.areas if a.type == "PROPERTIES"), key=lambda a: a.x)


def camera_data() -> None:
    """The lackey's camera data in the Properties editor; an Image Editor under the viewport."""
    properties_area().spaces.active.context = "DATA"
    if ARGS.render:
        min(views(), key=lambda a: a.y).type = "IMAGE_EDITOR"


def scroll() -> None:
    """Down to the ryanrender panel (it follows Blender's own camera panels)."""
    win, _ = window_and_areas()
    area = properties_area()
    region = next(r for r in area.regions if r.type == "WINDOW")
    with bpy.context.temp_override(window=win, screen=win.screen, area=area, region=region):
        for _ in range(ARGS.scroll):
            bpy.ops.view2d.scroll_down(deltay=40)


def render() -> None:
    """As a user clicks Render Frame: the operator runs in the background, from a timer."""
    win, _ = window_and_areas()
    with bpy.context.temp_override(window=win, screen=win.screen, area=views()[0]):
        bpy.ops.ryanrender.render("INVOKE_DEFAULT")


def fit_image() -> None:
    win, areas = window_and_areas()
    area = areas["IMAGE_EDITOR"]
    region = next(r for r in area.regions if r.type == "WINDOW")
    with bpy.context.temp_override(window=win, screen=win.screen, area=area, region=region):
        bpy.ops.image.view_all(fit_view=True)


def redraw() -> None:
    win, _ = window_and_areas()
    for area in win.screen.areas:
        area.tag_redraw()


def save() -> None:
    win, _ = window_and_areas()
    with bpy.context.temp_override(window=win, screen=win.screen, area=win.screen.areas[0]):
        bpy.ops.screen.screenshot(filepath=os.path.abspath(ARGS.out))
    print(f"screenshot: {os.path.abspath(ARGS.out)}")
    bpy.ops.wm.quit_blender()


def steps():
    """Each UI step in its own timer tick, so the window redraws in between."""
    yield layout
    yield layout_left
    yield camera_data
    yield scroll
    if ARGS.render:
        yield render
        while bpy.types.RYANRENDER_OT_render.running:
            yield None
        yield fit_image
    yield redraw
    yield save


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("out")
    p.add_argument("--render", help="the ryanrender executable: render the frame first")
    p.add_argument("--scroll", type=int, default=11, help="scroll steps to the panel")
    p.parse_args(sys.argv[sys.argv.index("--") + 1:], namespace=ARGS)
    bpy.context.preferences.view.show_splash = False
    sys.path.insert(0, HERE)
    addon_utils.enable("ryanrender_blender", default_set=True)
    if ARGS.render:
        prefs = bpy.context.preferences.addons["ryanrender_blender"].preferences
        prefs.executable = ARGS.render
    lackey = build_scene()
    for obj in bpy.context.view_layer.objects:
        obj.select_set(obj == lackey)
    bpy.context.view_layer.objects.active = lackey
    todo = steps()

    def tick():
        try:
            step = next(todo, None)
            if step is not None:
                step()
        except Exception:  # a timer's exception would leave Blender open
            import traceback
            traceback.print_exc()
            os._exit(1)
        return 1.0

    bpy.app.timers.register(tick, first_interval=1.5)


main()
