# Fig. 6b: a pillar held by a position constraint (scenes/paper/fig6/README.md): it keeps the
# lackey's look and is moved over to F_t. `overlay: frames` draws F_t (full-bright axes) and
# F_f where the unconstrained pillar would have appeared (half-bright) in the boss view.
# `--view lackey:high` is Fig. 6a; `--view overview` the global view.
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
# Shaded from the lackey's view where it acts (weight 1): the pillar's top, which the boss
# cannot see, is lit as the lackey sees it.
illumination: blend
overlay: frames
# The lackey looks steeply down on the pillar from the right; weight 1 on the pillar alone. The
# position constraint takes F_f's origin (PillarFrom, on the pillar's axis), seen through the
# lackey, to where the boss sees F_t's (PillarTo, 0.8 m to the right): the pillar has the
# lackey's appearance, moved over to F_t.
lackeys:
  - name: high
    eye: [2.2, 4.4, 2.2]
    target: [0, 0.8, 0]
    fov: 40
    weights: {select: Pillar}
constraints:
  - name: hold
    kind: position
    objects: [Pillar]
    from: {node: PillarFrom}
    to: {node: PillarTo}
