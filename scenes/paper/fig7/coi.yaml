# Fig. 7, camera weight computation: the centre-of-interest term: a point's weight falls with
# its distance from the figure's head, 1 within 0.3 m, 0 beyond 1.3 m (a ball around the head,
# reaching the wall behind it) (scenes/paper/fig7/README.md). See it with `--view weights`.
scene: fig7.glb
shot: fig7_coi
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
      centre_of_interest: {point: [0, 1.33, 0], inner: 0.3, outer: 1.3, falloff: smooth}
