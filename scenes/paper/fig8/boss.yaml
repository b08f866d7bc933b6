# Fig. 8 without the lackeys: the boss alone (scenes/paper/fig8/README.md).
shot: fig8_boss
scene: fig8.glb
render:
  resolution: [320, 180]
  samples: 16
  background: [0.02, 0.02, 0.03]
  ambient: 0.02
camera: {eye: [0, 1.1, 4], target: [0, 0.85, 0], fov: 22}
default_lights: off
# A dim key from above the boss, and two level directional lights from 20° either side of
# the boss's axis: the boss sees their highlights near the middle of the body; a lackey behind
# the figure on the same side sees the edges they light, against the light: a rim.
lights:
  - {name: key, type: point, position: [0.5, 2, 3], intensity: 2049}
  - {name: front_left, type: directional, direction: [0.342, 0, -0.94], intensity: 1500}
  - {name: front_right, type: directional, direction: [-0.342, 0, -0.94], intensity: 1500}
illumination: blend
