# The demo shot (scenes/demo/README.md): one frame of the cafeteria corner from BossCam.
# Render it with `./dev demo`, or `build/release/ryanrender scenes/demo/shot.yaml -o frames/`.
scene: demo.glb
shot: demo
frames: {start: 1, end: 1, fps: 24}
render:
  resolution: [640, 360]
  samples: 32
  tile_size: 16
  output: "{shot}.{frame:04}"
  formats: [exr, png]
  aovs: [depth, normal, albedo, object_id]
  background: [0.05, 0.05, 0.06]
  ambient: [0.03, 0.03, 0.03]
camera: {node: BossCam}
default_lights: auto
