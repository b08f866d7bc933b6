# Fig. 3: ghosting, a figure running to the right trails three fading copies of itself, each
# bent by the lackey as it was 2, 4 and 6 frames earlier (scenes/paper/fig3/README.md).
scene: fig3.glb
shot: fig3
# Frame 1 is 0.6 s into the run (x = 0.6); frames 1-6 follow it for 0.25 s.
frames: {start: 1, end: 6, fps: 24, time_offset: 0.6}
render:
  resolution: [320, 180]
  samples: 16
  background: [0.05, 0.05, 0.06]
camera: {eye: [0, 1.3, 5], target: [0, 0.8, 0], fov: 40}
default_lights: off
lights:
  - {name: sun, type: directional, direction: [-0.3, -1, -0.4], intensity: 1707.5}
  - {name: fill, type: point, position: [-1, 2.5, 3.5], intensity: 5464}
illumination: boss
# The lackey looks down on the figure from the front right; its painted weight (0 at the
# feet, 1 at the head) bends the upper body towards the lackey's view.
lackeys:
  - name: high
    eye: [2.5, 3.5, 3.5]
    target: [0, 0.8, 0]
    fov: 40
    weights: {select: Runner, painted: _WEIGHT, gain: 0.8}
# The trail: the runner as it was 2, 4 and 6 frames earlier, fading.
ghosts:
  - {name: trail2, offset: -2, opacity: 0.5, objects: [Runner]}
  - {name: trail4, offset: -4, opacity: 0.3, objects: [Runner]}
  - {name: trail6, offset: -6, opacity: 0.15, objects: [Runner]}
