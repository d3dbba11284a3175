# The motion blur tests' choreography (tests/blur.sh): 12 frames at 64x48 of
# the short man starting to walk fast across the picture, four samples a
# frame over a whole frame's shutter. He stops at frame 8 (his script and
# his path end there): from frame 9 on nothing moves between the samples.
choreography: blur
library: [../../choreos/library]
fps: 8
frames: 12
image: {width: 64, height: 48}
background: [0.6, 0.75, 0.9]
include: [tiny_floor.inc]
motion_blur: {samples: 4, shutter: 1}
camera: {location: [0.3, 1.1, -3.6], look_at: [0, 0.78, 0], angle: 45}
lights:
  - {name: sun, location: [-4, 8, -6]}
characters:
  - name: short
    figure: short_man
    path:
      keys:
        - {frame: 0, at: [-0.9, 0, 0], heading: 90}
        - {frame: 8, at: [0.7, 0, 0]}
    scripts:
      short_man: [[walkstart, 8]]
