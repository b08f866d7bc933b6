# docs/authoring.md, step 5: the finished shot. The file's "Look" animation turns the head; the
# orbit lackey follows the head joint, and its gain is keyed from 0 (the plain boss view) at
# frame 1 to 1 at frame 24, so the face eases round to the camera as the head turns.
scene: character.glb
shot: keyed
frames: {start: 1, end: 24, fps: 24}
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
      gain: {keys: [[1, 0], [24, 1]], interp: smooth}
