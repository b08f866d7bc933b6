# A constraint pinning the pillar: SideCam moves everything (weight 1), but the pillar's
# frame (PillarTarget), seen through SideCam, is made to appear where the boss sees it. The
# pillar keeps its place in the boss image and shows SideCam's view of it.
scene: projection.glb
shot: constraint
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
constraints:
  - name: pin
    objects: [Pillar]
    from: {node: PillarTarget}
    to: {node: PillarTarget}
