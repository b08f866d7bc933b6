# The bathroom shot (docs/demo-scenes.md), after the paper's Figure 12: the figure at the
# sink in a tiled bathroom; the boss looks at the back wall from the front right. The mirror
# is a smooth metallic plane: it reflects once the renderer traces reflections.
scene: bathroom.glb
shot: bathroom
frames: {start: 1, end: 24, fps: 24}
render:
  resolution: [640, 360]
  samples: 8
  background: [0.05, 0.05, 0.06]
  ambient: [0.06, 0.06, 0.06]
# The boss (BossCam's pose at frame 1) drifts towards the sink over the 24 frames (keyed:
# docs/shot-format.md "Keyframes").
camera:
  eye: {keys: [[1, [1.5, 1.65, 1.35]], [24, [1.3, 1.6, 1.1]]], interp: smooth}
  target: [-0.4, 1.05, -1.2]
  fov: 62
  near: 0.05
  far: 50
# --view overview: from high in the front-left corner, inside the room (framed automatically the
# camera would land outside and the walls would hide everything), looking past the figure at
# the cameras by the front-right corner, so every frustum and filmbox shows.
overview: {eye: [-1.7, 2.5, 1.4], target: [0.9, 1.3, 0.0], fov: 70}
default_lights: off
illumination: virtual
normalize: true
lackeys:
  # The figure's face, seen from 1.8x nearer and a little more from the front: the head
  # grows where the boss sees it.
  - name: face
    node: FaceCam
    weights:
      select: [FigHead*, FigEye*, FigNose, FigNeck*]
      centre_of_interest: {point: [0.384, 1.656, -0.601], inner: 0.15, outer: 0.4, falloff: smooth}
  # The mirror and the sink seen square on, inside a direction cone around MirrorCam's
  # axis: the mirror turns towards the boss; the sink is pinned where the boss sees it.
  - name: mirror
    node: MirrorCam
    weights:
      select: [Mirror*, Sink*]
      # The mirror turns towards the boss over the first half, then settles half way back.
      gain: {keys: [[1, 1], [12, 1], [24, 0.5]], interp: smooth}
      direction: {inner: 12, outer: 30, falloff: smooth}
    constraints:
      - {name: sink, objects: [Sink*], from: {node: SinkTarget}, to: {node: SinkTarget}}
  # A chain: the boss -> `high` (path point, one in-between) -> `tub` (from above the rim,
  # one in-between). The bathtub opens up so the boss sees into it.
  - name: high
    node: HighCam
    inbetweens: 1
  - name: tub
    parent: high
    node: TubCam
    inbetweens: 1
    weights:
      select: [Bathtub*]
      centre_of_interest: {point: [-1.395, 0.3, -0.620], inner: 0.6, outer: 1.6, falloff: smooth}
subdivision:
  - nodes: [Fig*]
    level: 1
    scheme: loop
  - nodes: [Bathtub, Sink]
    level: 2
    scheme: bilinear
