# Run by tests/e2e/exr_compositor_test.cpp inside Blender (headless):
#
#   blender -b --factory-startup --python-exit-code 1 --python blender_cryptomatte.py -- \
#       FRAME.exr WIDTH HEIGHT OUT_DIR LAYER:NAME...
#
# Loads FRAME.exr into a Cryptomatte node (source: Image), as a compositor user picking
# objects does, prints "LAYERS <name>..." (the Cryptomatte layers Blender found in the file's
# metadata), then for each LAYER:NAME sets the node's layer and matte id to NAME (Blender
# hashes the name itself) and renders the node's Matte output into OUT_DIR/LAYER_NAME.exr.
# Prints "MATTE LAYER NAME" per matte, then "DONE".
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from blender_compositor import compositor  # noqa: E402

args = sys.argv[sys.argv.index("--") + 1:]
frame, width, height, out_dir = args[:4]
mattes = [a.split(":", 1) for a in args[4:]]

tree, composite, render = compositor(width, height, "RGB")
crypto = tree.nodes.new("CompositorNodeCryptomatteV2")
crypto.source = "IMAGE"
crypto.image = bpy.data.images.load(frame)
tree.links.new(crypto.outputs["Matte"], composite.inputs["Image"])

layers = [i.identifier for i in crypto.bl_rna.properties["layer_name"].enum_items]
print("LAYERS " + " ".join(layers), flush=True)
for layer, name in mattes:
    crypto.layer_name = layer
    crypto.matte_id = name
    render.filepath = os.path.join(out_dir, f"{layer}_{name}.exr")
    bpy.ops.render.render(write_still=True)
    print(f"MATTE {layer} {name}", flush=True)
print("DONE", flush=True)
