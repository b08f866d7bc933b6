# Fig. 6: a pillar held by a position constraint (scenes/paper/fig6/README.md). Render with
# `--view overview` for the global view with the constraint's frames F_f and F_t.
scene: fig6.glb
shot: fig6
render:
  resolution: [320, 180]
  samples: 16
  background: [0.05, 0.05, 0.06]
camera: {eye: [0, 1.4, 4], target: [0.3, 0.8, 0], fov: 40}
# The third-person camera of --view overview: high on the left, seeing both cameras.
overview: {eye: [-2.2, 2.4, 3.2], target: [0.4, 0.8, 0], fov: 45}
default_lights: off
lights:
  - {name: sun, type: directional, direction: [-0.4, -1, -0.5], intensity: 1707.5}
  - {name: fill, type: point, position: [1, 2.5, 3], intensity: 4098}
illumination: boss
# The lackey looks down on the pillar from the right; weight 1 on the pillar alone. The
# constraint makes F_f (PillarFrom, on the pillar's axis), seen through the lackey, appear
# where the boss sees F_t (PillarTo, 0.8 m to the right): the pillar has the lackey's
# appearance, moved over to F_t.
lackeys:
  - name: high
    eye: [2.5, 3, 2.5]
    target: [0, 0.8, 0]
    fov: 40
    weights: {select: Pillar}
constraints:
  - name: hold
    objects: [Pillar]
    from: {node: PillarFrom}
    to: {node: PillarTo}
