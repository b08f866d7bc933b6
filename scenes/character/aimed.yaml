# docs/authoring.md, step 4, before the fix: a lackey aimed by hand at the face from the front.
# The head takes the lackey's look, and also its place in the lackey's image: it leaves the neck.
scene: character.glb
shot: aimed
frames: {start: 1, end: 1}
render:
  resolution: [480, 360]
  samples: 16
  formats: [png]
  background: [0.08, 0.08, 0.09]
camera: {eye: [1.9, 1.65, 3.4], target: [0, 1.15, 0], fov: 35}
lackeys:
  - name: front
    eye: [0, 1.8, 3.9]
    target: [0, 1.76, 0]
    fov: 35
    weights:
      joints: {names: [Head]}
