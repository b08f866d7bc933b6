# Fig. 9: shadows from deformed geometry (scenes/paper/fig9/README.md).
scene: fig9.glb
shot: fig9_deformed
render:
  resolution: [320, 180]
  samples: 16
  background: [0.25, 0.3, 0.4]
camera: {eye: [0, 2.2, 5], target: [0, 0.7, 0], fov: 35}
default_lights: off
lights:
  - {name: sun, type: directional, direction: [-1, -0.8, -0.3], intensity: 2049}
# The lackey zooms on the tower from the right (fov 26); weight 1 on the tower alone, so
# through the boss the tower appears as the lackey sees it: about 1.5 times as large, turned.
lackeys:
  - name: high
    eye: [1.5, 2.5, 3.5]
    target: [0, 0.8, 0]
    fov: 26
    weights: {select: Tower}
illumination: boss
shadows: deformed
