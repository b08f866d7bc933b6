# One lackey with weight 1 everywhere, shaded from the virtual eye (the lackey's, at w = 1):
# the boss render should match `--view lackey:side` (tests/e2e/projection_test.cpp).
scene: projection.glb
shot: full
render:
  resolution: [320, 180]
  samples: 8
  background: [0.05, 0.05, 0.06]
camera: {node: BossCam}
illumination: virtual
lackeys:
  - name: side
    node: SideCam
