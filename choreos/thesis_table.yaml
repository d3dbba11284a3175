# The script table of the thesis (section 4.1), played by one figure:
#
#       FRAMES  HOLD
#   1 walk        12     0
#   2 walkend      2     6
#   3 walkstart    2     0
#   4 walk        12     0
#   5 walk        12     0
#
# Frame 37 falls in the fifth entry, 37 - (12 + 2 + 6 + 2 + 12) = 3 frames
# into it. The walk (24 frames at natural timing) plays at double speed in
# 12; walkend and walkstart (12 frames each) are squeezed into 2, and the
# 6 hold frames keep walkend's last pose, standing. The path carries Bobby
# (the walks' reference size) the distance each action covers: 1.3124 m per
# walk, 0.334 m per walkend, 0.327 m per walkstart.
choreography: thesis_table
library: [library]
fps: 24
frames: 48
image: {width: 640, height: 480}
background: [0.62, 0.75, 0.9]
include: [choreo_stage.inc]
camera:
  keys:
    - {frame: 0, location: [0.6, 1.3, -5.2], look_at: [0.6, 0.9, 0], angle: 50}
    - {frame: 47, location: [4.0, 1.3, -5.2], look_at: [4.0, 0.9, 0], ease: 1}
lights:
  - {name: sun, location: [-6, 10, -8], color: [1, 0.96, 0.88]}
  - {name: fill, location: [7, 4, -6], color: [0.32, 0.36, 0.44]}
characters:
  - name: bobby
    figure: bobby
    path:
      keys:
        - {frame: 0, at: [0, 0, 0], heading: 90}     # walk 12/0
        - {frame: 12, at: [1.3124, 0, 0]}            # walkend 2/6
        - {frame: 14, at: [1.6464, 0, 0]}
        - {frame: 20, at: [1.6464, 0, 0]}            # walkstart 2/0
        - {frame: 22, at: [1.9734, 0, 0]}            # walk 12/0
        - {frame: 34, at: [3.2858, 0, 0]}            # walk 12/0
        - {frame: 46, at: [4.5982, 0, 0]}
    scripts:
      bobby: [[walk, 12], [walkend, 2, 6], [walkstart, 2], [walk, 12], [walk, 12]]
