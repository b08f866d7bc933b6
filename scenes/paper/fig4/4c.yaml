# Fig. 4c: illumination: virtual (scenes/paper/fig4/README.md).
shot: fig4c
scene: fig4.glb
render:
  resolution: [320, 180]
  samples: 16
  background: [0.02, 0.02, 0.03]
  ambient: 0.02
camera: {eye: [0, 0, 4], target: [0, 0, 0], fov: 22}
default_lights: off
# spot1 from the left side, spot2 from up right; both aimed at the ball.
lights:
  - {name: spot1, type: spot, position: [-4.5, 0, 1.6], target: [0, 0, 0], intensity: 40980, outer_cone: 20}
  - {name: spot2, type: spot, position: [0, 3.2, 3.2], target: [0, 0, 0], intensity: 40980, outer_cone: 20}
# The lackey looks at the ball from the right; weight 0.5 everywhere: the ball appears as if
# seen halfway from the lackey.
lackeys:
  - name: lackey
    eye: [3.76, 0, 1.37]
    target: [0, 0, 0]
    fov: 22
    weights: {gain: 0.5}
illumination: virtual
