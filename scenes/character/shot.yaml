# docs/authoring.md, step 2: the character (make_character) from a three-quarter boss camera.
# No lights in the file: the default rig lights it (docs/rendering.md "Default light rig").
scene: character.glb
shot: shot
frames: {start: 1, end: 1}
render:
  resolution: [480, 360]
  samples: 16
  formats: [png]
  background: [0.08, 0.08, 0.09]
camera: {eye: [1.9, 1.65, 3.4], target: [0, 1.15, 0], fov: 35}
