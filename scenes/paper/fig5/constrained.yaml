# Fig. 5 with constraints: the table, floor, back wall and ceiling stay where the boss sees them (scenes/paper/fig5/README.md).
shot: fig5_constrained
scene: fig5.glb
render:
  resolution: [320, 180]
  samples: 16
  background: [0.05, 0.05, 0.06]
camera: {eye: [0, 1.6, 2.8], target: [0, 1.2, -1.5], fov: 55}
default_lights: off
lights:
  - {name: lamp, type: point, position: [0, 2.6, 0.5], intensity: 8196}
  - {name: fill, type: directional, direction: [0.3, -1, -0.6], intensity: 683}
illumination: boss
# A strong lackey: low on the left in front of the table, looking up across the room; weight 1
# on what it influences, the table, the back wall and the ceiling; the floor is the rest of the
# scene, undeformed (paper §2.1: they "cave into the rest of the undeformed scene").
lackeys:
  - name: low
    eye: [-1.6, 0.5, 1.6]
    target: [0.3, 1.2, -1.5]
    fov: 60
    weights: {select: [Table, BackWall*, Ceiling*]}
# Each constraint makes its frame, seen through the lackey, appear where the boss sees it. A
# constraint is affine in screen space and exact on its frame's origin and axis tips, so the
# back wall and the ceiling are each two triangles whose anchors span them: each
# triangle lands exactly on the boss's view of it. The table's anchor spans its top and legs.
constraints:
  - {name: table, objects: [Table], from: {node: TableAnchor}, to: {node: TableAnchor}}
  - {name: backWall_a, objects: [BackWallA], from: {node: BackWallAAnchor}, to: {node: BackWallAAnchor}}
  - {name: backWall_b, objects: [BackWallB], from: {node: BackWallBAnchor}, to: {node: BackWallBAnchor}}
  - {name: ceiling_a, objects: [CeilingA], from: {node: CeilingAAnchor}, to: {node: CeilingAAnchor}}
  - {name: ceiling_b, objects: [CeilingB], from: {node: CeilingBAnchor}, to: {node: CeilingBAnchor}}
