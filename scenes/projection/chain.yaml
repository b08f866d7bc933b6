# A two-link chain: boss -> side (a path point, one generated in-between) -> close. close's
# centre-of-interest weight walks the whole path: w = 1 at the ball (CloseCam's view), w = 0.5
# at SideCam's view, w = 0 far away (the boss's).
scene: projection.glb
shot: chain
render:
  resolution: [320, 180]
  samples: 16
  background: [0.05, 0.05, 0.06]
camera: {node: BossCam}
# Shaded from the boss alone: the golden references predate blended illumination.
illumination: boss
lackeys:
  - name: side
    node: SideCam
    inbetweens: 1
  - name: close
    parent: side
    node: CloseCam
    weights:
      centre_of_interest: {point: [0.3, 0.95, 0.05], inner: 0.3, outer: 1.5, falloff: linear}
subdivision:
  - nodes: [Table, Floor]
    level: 2
    scheme: bilinear
