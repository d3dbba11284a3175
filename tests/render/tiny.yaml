# The render tests' choreography: 8 frames at 64x48 of the short man starting
# to walk, on a checkered floor from an include file of its own (tiny_floor.inc,
# which the farm must send to every host with the frames).
choreography: tiny
library: [../../choreos/library]
fps: 8
frames: 8
image: {width: 64, height: 48}
background: [0.6, 0.75, 0.9]
include: [tiny_floor.inc]
camera: {location: [0.3, 1.1, -3.6], look_at: [0, 0.78, 0], angle: 45}
lights:
  - {name: sun, location: [-4, 8, -6]}
characters:
  - name: short
    figure: short_man
    path:
      keys:
        - {frame: 0, at: [-0.3, 0, 0], heading: 90}
        - {frame: 7, at: [0.1, 0, 0]}
    scripts:
      short_man: [[walkstart, 8]]
