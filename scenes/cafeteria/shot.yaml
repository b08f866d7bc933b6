# The cafeteria shot (docs/demo-scenes.md), after the paper's Figure 11: the boss looks into
# the room from the front right; three lackeys push parts of it around and constraints keep
# the furniture and walls where the boss sees them (paper Fig. 5).
scene: cafeteria.glb
shot: cafeteria
frames: {start: 1, end: 24, fps: 24}
render:
  resolution: [640, 360]
  samples: 8
  background: [0.05, 0.05, 0.06]
  ambient: [0.05, 0.05, 0.05]
# The boss (BossCam's pose at frame 1) pushes in slowly over the 24 frames: keyed, like every
# number under camera and lackeys (docs/shot-format.md "Keyframes").
camera:
  eye: {keys: [[1, [2.9, 1.7, 2.7]], [24, [2.55, 1.62, 2.25]]], interp: smooth}
  target: [-0.6, 1.0, -1.5]
  fov: 55
  near: 0.05
  far: 50
# --view overview: from high in the front-left corner, inside the room (framed automatically the
# camera would land outside and the walls would hide everything), looking past the figure at
# the cameras by the front-right corner, so every frustum and filmbox shows.
overview: {eye: [-3.8, 2.85, 2.8], target: [1.6, 1.1, 0.6], fov: 65}
default_lights: off
illumination: virtual
normalize: true
lackeys:
  # The figure's face, seen from 2.5x nearer and a little more from the front: the head
  # grows where the boss sees it (FaceCam is aimed so the head keeps its pixel).
  - name: face
    node: FaceCam
    weights:
      select: [FigHead*, FigEye*, FigNose, FigNeck*]
      # The head swells, shrinks back most of the way by frame 12 and swells again.
      gain: {keys: [[1, 1], [12, 0.3], [24, 1]], interp: smooth}
      centre_of_interest: {point: [0.530, 1.656, -0.448], inner: 0.15, outer: 0.4, falloff: smooth}
  # The counter, seen more square on from the middle of the room, inside a direction cone
  # around CounterCam's axis: it bends towards the viewer.
  - name: counter
    node: CounterCam
    weights:
      select: [Counter*]
      direction: {inner: 10, outer: 30, falloff: smooth}
  # A chain: the boss -> `aisle` (a high view, one generated in-between) -> `hero` (low,
  # looking up at the figure). A wide centre of interest on the figure's pelvis drives it.
  - name: aisle
    node: AisleCam
    inbetweens: 1
  - name: hero
    parent: aisle
    node: HeroCam
    inbetweens: 1
    weights:
      centre_of_interest: {point: [0.500, 0.970, -0.500], inner: 0.5, outer: 2.5, falloff: smooth}
    # The hero chain reaches the tables and the walls: pin each where the boss sees it.
    constraints:
      - {name: table_a, objects: [TableA*], from: {node: TableATarget}, to: {node: TableATarget}}
      - {name: table_b, objects: [TableB*], from: {node: TableBTarget}, to: {node: TableBTarget}}
      - {name: table_c, objects: [TableC*], from: {node: TableCTarget}, to: {node: TableCTarget}}
      - {name: left_wall, objects: [LeftWall], from: {node: LeftWallTarget}, to: {node: LeftWallTarget}}
      - {name: ceiling, objects: [Ceiling], from: {node: CeilingTarget}, to: {node: CeilingTarget}}
      - {name: floor, objects: [Floor], from: {node: FloorTarget}, to: {node: FloorTarget}}
      - {name: door, objects: [Door*], from: {node: DoorTarget}, to: {node: DoorTarget}}
subdivision:
  - nodes: [Fig*]
    level: 1
    scheme: loop
  - nodes: [Counter, BackWall, Floor]
    level: 1
    scheme: bilinear
