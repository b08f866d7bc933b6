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

args = sys.argv[sys.argv.index("--") + 1:]
frame, width, height, out_dir = args[:4]
mattes = [a.split(":", 1) for a in args[4:]]

scene = bpy.context.scene
scene.use_nodes = True
tree = scene.node_tree
for node in list(tree.nodes):
    tree.nodes.remove(node)
crypto = tree.nodes.new("CompositorNodeCryptomatteV2")
crypto.source = "IMAGE"
crypto.image = bpy.data.images.load(frame)
composite = tree.nodes.new("CompositorNodeComposite")
composite.use_alpha = False
tree.links.new(crypto.outputs["Matte"], composite.inputs["Image"])

render = scene.render
render.resolution_x, render.resolution_y = int(width), int(height)
render.resolution_percentage = 100
settings = render.image_settings
settings.file_format = "OPEN_EXR"
settings.color_depth = "32"
settings.color_mode = "RGB"
settings.exr_codec = "NONE"
scene.view_settings.view_transform = "Standard"
scene.view_settings.look = "None"

layers = [i.identifier for i in crypto.bl_rna.properties["layer_name"].enum_items]
print("LAYERS " + " ".join(layers), flush=True)
for layer, name in mattes:
    crypto.layer_name = layer
    crypto.matte_id = name
    render.filepath = os.path.join(out_dir, f"{layer}_{name}.exr")
    bpy.ops.render.render(write_still=True)
    print(f"MATTE {layer} {name}", flush=True)
print("DONE", flush=True)
