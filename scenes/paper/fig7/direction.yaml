# Fig. 7, camera weight computation: the direction term: a point's weight falls with the angle
# between P − eye and the lackey's optical axis, 1 within 6°, 0 beyond 16° (a cone about the
# lackey's view of the figure's chest) (scenes/paper/fig7/README.md). See it with `--view
# weights`.
scene: fig7.glb
shot: fig7_direction
render:
  resolution: [320, 180]
  samples: 16
  background: [0.05, 0.05, 0.06]
camera: {eye: [0, 1.2, 4.5], target: [0, 0.95, 0], fov: 32}
default_lights: off
lights:
  - {name: sun, type: directional, direction: [-0.4, -1, -0.6], intensity: 1707.5}
  - {name: fill, type: point, position: [-1.5, 2.5, 3.5], intensity: 5464}
illumination: boss
# One lackey, the same camera in the three shots (front right, level with the chest); only
# its weight term differs.
lackeys:
  - name: side
    eye: [2.2, 1.4, 3.2]
    target: [0, 1.0, 0]
    fov: 35
    weights:
      direction: {inner: 6, outer: 16, falloff: smooth}
