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
# A dim key from the front, and a light in front of each side lackey (45° off the axis): from
# the boss their highlights sit near the middle of the body, from the lackeys near its edges.
lights:
  - {name: key, type: point, position: [0.5, 2, 3], intensity: 2049}
  - {name: side_left, type: point, position: [-2.5, 1.6, 2.5], intensity: 17075}
  - {name: side_right, type: point, position: [2.5, 1.6, 2.5], intensity: 17075}
illumination: blend
