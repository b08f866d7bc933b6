# Imported by the scripts tests/e2e/exr_compositor_test.cpp runs inside Blender (headless):
# blender_exr_passes.py and blender_cryptomatte.py. What both need: an empty compositor tree
# with a Composite node, and the render settings that write its result as a float EXR at
# the frame's size, linear in and linear out.
import bpy


def compositor(width, height, color_mode):
    """Empties the scene's compositor tree and returns (tree, composite node, render
    settings): renders go to an uncompressed 32-bit EXR in `color_mode` ("RGB" or "RGBA") of
    width x height, with no view transform or look between the composite and the file."""
    scene = bpy.context.scene
    scene.use_nodes = True
    tree = scene.node_tree
    for node in list(tree.nodes):
        tree.nodes.remove(node)
    composite = tree.nodes.new("CompositorNodeComposite")
    composite.use_alpha = color_mode == "RGBA"

    render = scene.render
    render.resolution_x, render.resolution_y = int(width), int(height)
    render.resolution_percentage = 100
    settings = render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    settings.color_mode = color_mode
    settings.exr_codec = "NONE"
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    return tree, composite, render
