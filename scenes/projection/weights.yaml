# The weights view (docs/views.md "Weights"): two lackeys on separate parts. `crate` (the boss
# turned 35° about the crate) moves only the crate, at weight 1, so it is seen more from the
# side where it stands; `ball` (CloseCam) the ball and the table around it, with
# a centre-of-interest falloff. Render with `--view weights`: the crate cyan, the ball
# magenta fading to grey across the table top, everything else grey.
scene: projection.glb
shot: weights
render:
  resolution: [320, 180]
  samples: 16
  background: [0.05, 0.05, 0.06]
camera: {node: BossCam}
illumination: boss
lackeys:
  - name: crate
    orbit: {node: Crate, yaw: 35}
    weights:
      select: [Crate]
  - name: ball
    node: CloseCam
    weights:
      select: [Ball, Table]
      centre_of_interest: {point: [0.3, 0.95, 0.05], inner: 0.3, outer: 0.9, falloff: smooth}
subdivision:
  - nodes: [Table]
    level: 2
    scheme: bilinear
# `--view overview:weights`: the undeformed scene from above the front right, tinted alike.
overview: {eye: [3.5, 4, 5.5], target: [0, 0.4, 0], fov: 45}
