# The cafeteria shot without the hero chain's constraints (paper Fig. 5): compare with
# shot.yaml. Nothing holds the tables, chairs, floor and walls near the figure, so they are
# drawn as HeroCam sees them and fly out of their places. Otherwise identical to shot.yaml.
scene: cafeteria.glb
shot: cafeteria_unconstrained
frames: 1
render:
  resolution: [640, 360]
  samples: 8
  background: [0.05, 0.05, 0.06]
  ambient: [0.05, 0.05, 0.05]
camera: {node: BossCam}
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
subdivision:
  - nodes: [Fig*]
    level: 1
    scheme: loop
  - nodes: [Counter, BackWall, Floor]
    level: 1
    scheme: bilinear
