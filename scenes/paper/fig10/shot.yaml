# Fig. 10: dual reflections under blended illumination (scenes/paper/fig10/README.md).
scene: fig10.glb
shot: fig10
render:
  resolution: [320, 180]
  samples: 16
  background: [0.25, 0.3, 0.4]
  ambient: 0.05
camera: {eye: [-2.6, 1.4, 4.6], target: [0, 0.6, 0], fov: 26}
default_lights: off
lights:
  - {name: key, type: point, position: [0, 2.2, 0.9], intensity: 8196}
  - {name: sky, type: directional, direction: [0.3, -1, -0.4], intensity: 1024.5}
# The lackey looks at the sphere from the other side of the figure. Weight 0.5 on the sphere
# alone: the sphere is shaded (and its reflection traced) from both eyes and mixed half and
# half, so it shows the figure twice: once as the boss sees it reflected, once as the lackey.
lackeys:
  - name: lackey
    eye: [2.6, 1.4, 4.6]
    target: [0, 0.6, 0]
    fov: 26
    weights: {gain: 0.5, select: Sphere}
illumination: blend
