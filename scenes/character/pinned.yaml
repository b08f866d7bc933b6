# docs/authoring.md, step 4, fixed: a position constraint pins the head joint's origin where the
# boss sees it; the head keeps the lackey's frontal look (paper Fig. 6b).
scene: character.glb
shot: pinned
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
    constraints:
      - name: head
        kind: position
        from: {node: Head}
        to: {node: Head}
