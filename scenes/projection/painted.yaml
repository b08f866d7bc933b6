# Painted weights: the ball carries _WEIGHT_PAINT, 0 at its bottom and 1 at its top, so its
# top is seen from CloseCam and its bottom from the boss; nothing else moves.
scene: projection.glb
shot: painted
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
      select: [Ball]
      painted: _WEIGHT_PAINT
