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
# A dim key from above the boss, and two level directional lights from 20° either side of
# the boss's axis: the boss sees their highlights near the middle of the body; a lackey behind
# the figure on the same side sees the edges they light, against the light: a rim.
lights:
  - {name: key, type: point, position: [0.5, 2, 3], intensity: 2049}
  - {name: front_left, type: directional, direction: [0.342, 0, -0.94], intensity: 1500}
  - {name: front_right, type: directional, direction: [-0.342, 0, -0.94], intensity: 1500}
illumination: blend
# Two shade-only lackeys (deform: false: no geometry moves) behind the figure, 130° round
# from the boss on either side, level with its middle. A point's weight for a lackey rises
# with how squarely its normal faces that lackey's eye (N.V from 0.1 to 0.6), so the surfaces
# the boss sees edge-on, the figure's silhouette, are shaded from the lackey behind them,
# which sees the front light's highlight there: a rim light.
lackeys:
  - name: left
    eye: [-4.6, 0.85, -3.86]
    target: [0, 0.85, 0]
    deform: false
    weights:
      facing: {low: 0.1, high: 0.6, relative_to: eye}
  - name: right
    eye: [4.6, 0.85, -3.86]
    target: [0, 0.85, 0]
    deform: false
    weights:
      facing: {low: 0.1, high: 0.6, relative_to: eye}
