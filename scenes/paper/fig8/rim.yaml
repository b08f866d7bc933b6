# Fig. 8: rim lighting by two shade-only lackeys with facing-ratio weights (scenes/paper/fig8/README.md).
shot: fig8_rim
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
# Two shade-only lackeys (deform: false: no geometry moves) at the figure's sides. A point's
# weight for a lackey rises with how squarely its normal faces that lackey's eye, so the
# figure's silhouette edges (as the boss sees them) are shaded from the side eyes, which see
# the side lights' highlights there: a rim light.
lackeys:
  - name: left
    eye: [-3.5, 1, 0]
    target: [0, 0.9, 0]
    deform: false
    weights:
      facing: {low: 0.5, high: 0.9, relative_to: eye}
  - name: right
    eye: [3.5, 1, 0]
    target: [0, 0.9, 0]
    deform: false
    weights:
      facing: {low: 0.5, high: 0.9, relative_to: eye}
