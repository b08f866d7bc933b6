# Keyframes (docs/shot-format.md "Keyframes"): six frames in which the boss camera dollies to
# the right on a smooth curve while the `close` lackey fades in and out with linear gain keys
# (0 at frame 1: the plain linear view; 1 at frame 3; 0 again at frame 6), and its centre of
# interest drifts along the table.
scene: projection.glb
shot: keyed
frames: {start: 1, end: 6}
render:
  resolution: [320, 180]
  samples: 4
  background: [0.05, 0.05, 0.06]
camera:
  eye: {keys: [[1, [0.0, 1.6, 6.0]], [6, [2.0, 1.4, 5.5]]], interp: smooth}
  target: [0.2, 0.8, 0]
  fov: 40
lackeys:
  - name: close
    node: CloseCam
    weights:
      gain: {keys: [[1, 0], [3, 1], [6, 0]], interp: linear}
      centre_of_interest:
        point: {keys: [[1, [0.3, 0.95, 0.05]], [6, [-0.2, 0.95, 0.05]]]}
        inner: 0.35
        outer: 1.2
        falloff: smooth
