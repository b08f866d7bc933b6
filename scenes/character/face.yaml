# docs/authoring.md, step 3: an orbit lackey on the head joint shows the face 40 degrees more
# frontal, a little closer, without moving it; only the head (its joint and below) follows it.
scene: character.glb
shot: face
frames: {start: 1, end: 1}
render:
  resolution: [480, 360]
  samples: 16
  formats: [png]
  background: [0.08, 0.08, 0.09]
camera: {eye: [1.9, 1.65, 3.4], target: [0, 1.15, 0], fov: 35}
lackeys:
  - name: face
    orbit: {joint: Head, yaw: -40, dolly: 0.9, zoom: 1.25}
    weights:
      joints: {names: [Head]}
