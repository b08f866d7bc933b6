# Run by tests/e2e/exr_compositor_test.cpp inside Blender (headless):
#
#   blender -b --factory-startup --python-exit-code 1 --python blender_exr_passes.py -- \
#       FRAME.exr WIDTH HEIGHT OUT_DIR
#
# Loads FRAME.exr the way a compositor user does (an Image node in the compositor), and for
# every output of that node (one per pass Blender's EXR reader understood) renders the
# compositor with the output wired to the Composite node, into OUT_DIR/<output>.exr (float
# RGBA). Prints one line "PASS <output> <socket type>" per output, then "DONE", so the test
# can compare each pass's pixels with what OpenImageIO reads from FRAME.exr.
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_compositor import compositor  # noqa: E402

frame, width, height, out_dir = sys.argv[sys.argv.index("--") + 1:]

# Linear in, linear out: no view transform or look between the pass and the file.
tree, composite, render = compositor(width, height, "RGBA")
image = tree.nodes.new("CompositorNodeImage")
image.image = bpy.data.images.load(frame)

# With no Render Layers node the compositor runs alone: nothing of the 3D scene is rendered.
for output in image.outputs:
    if not output.enabled:
        continue
    tree.links.clear()
    tree.links.new(output, composite.inputs["Image"])
    render.filepath = os.path.join(out_dir, output.name + ".exr")
    bpy.ops.render.render(write_still=True)
    print(f"PASS {output.name} {output.type}", flush=True)
print("DONE", flush=True)
