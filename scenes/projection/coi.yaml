# A centre-of-interest lackey: the ball and the table top are seen as CloseCam sees them,
# the rest of the scene as the boss does, with a smooth falloff between.
scene: projection.glb
shot: coi
render:
  resolution: [320, 180]
  samples: 16
  background: [0.05, 0.05, 0.06]
camera: {node: BossCam}
# Shaded from the boss alone: the golden references predate blended illumination.
illumination: boss
lackeys:
  - name: close
    node: CloseCam
    weights:
      centre_of_interest: {point: [0.3, 0.95, 0.05], inner: 0.35, outer: 1.2, falloff: smooth}
subdivision:
  - nodes: [Table, Floor]
    level: 2
    scheme: bilinear
