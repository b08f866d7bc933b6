# Fig. 5 without constraints: the table flies off, wall and ceiling cave in (scenes/paper/fig5/README.md).
shot: fig5_unconstrained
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
