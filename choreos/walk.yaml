# The demo vignette: four seconds on a small paved square. Three people of
# three sizes walk together from left to right (heading 90: they face +x),
# stop and turn to the camera, and Bobby, in front, waves and says "bye".
#
# One walk for all: the same libraried walkstart, walk and walkend play on
# a short man (pelvis 0.13 m), Bobby (0.15, the walk's reference size) and a
# tall man (0.17). The walk's translations (the pelvis bob) scale with each
# figure's pelvis; key-frame timing keeps them abreast: the short man takes
# a cycle (two steps) in 21 frames, Bobby in 24, the tall man in 27.
# Their paths are the absolute motion that matches each stride, so that the
# planted foot does not slide: one walk cycle carries a figure 1.3124 m at
# the reference size (the walk's advance) times pelvis / 0.15; walkstart and
# walkend 0.327 and 0.334 times the same, keyed every 4 frames.
#
# Bobby's head is the library figure bobby_head, substituted for his head
# bone: it blinks, says "hello", blinks, and says "bye" on a script of its
# own while his body walks, stops and waves.
#
# The camera follows them and zooms from 28 mm to 45 mm.
choreography: walk
library: [library]
fps: 24
frames: 96
image: {width: 640, height: 480}
background: [0.62, 0.75, 0.9]
include: [choreo_stage.inc]
camera:
  keys:
    - {frame: 0, location: [1.0, 1.4, -5.8], look_at: [-2.0, 1.2, 0.1], focal_length: 28}
    - {frame: 96, location: [2.7, 1.4, -4.8], look_at: [0.95, 1.05, 0.1], focal_length: 45, ease: 1}
lights:
  - {name: sun, location: [-6, 10, -8], color: [1, 0.96, 0.88]}
  - {name: fill, location: [7, 4, -6], color: [0.32, 0.36, 0.44]}
  - {name: sky, location: [0, 14, 12], color: [0.22, 0.24, 0.28]}
characters:
  - name: tall
    figure: tall_man
    path:                        # k = 0.17 / 0.15 = 1.1333
      keys:
        - {frame: 0, at: [-2.6239, 0, 1.2], heading: 90}
        - {frame: 4, at: [-2.5888, 0, 1.2]}
        - {frame: 8, at: [-2.4686, 0, 1.2]}
        - {frame: 12, at: [-2.2533, 0, 1.2]}
        - {frame: 66, at: [0.7215, 0, 1.2]}
        - {frame: 70, at: [0.9459, 0, 1.2]}
        - {frame: 74, at: [1.0649, 0, 1.2]}
        - {frame: 78, at: [1.1, 0, 1.2]}
        - {frame: 80, heading: 90}
        - {frame: 92, heading: 135, ease: 1}
    scripts:
      tall_man: [walkstart, {action: walk, frames: 27, repeat: 2}, walkend, stand]
  - name: bobby
    figure: bobby
    path:                        # k = 1: Bobby is the walk's reference size
      keys:
        - {frame: 0, at: [-2.6858, 0, -0.8], heading: 90}
        - {frame: 4, at: [-2.6548, 0, -0.8]}
        - {frame: 8, at: [-2.5488, 0, -0.8]}
        - {frame: 12, at: [-2.3588, 0, -0.8]}
        - {frame: 60, at: [0.266, 0, -0.8]}
        - {frame: 64, at: [0.464, 0, -0.8]}
        - {frame: 68, at: [0.569, 0, -0.8]}
        - {frame: 72, at: [0.6, 0, -0.8]}
        - {frame: 78, heading: 90}
        - {frame: 88, heading: 140, ease: 1}
    scripts:
      bobby: [walkstart, {action: walk, repeat: 2}, walkend, wave]
      bobby_head: [[blink, 8, 4], hello, [blink, 8, 16], bye]
  - name: short
    figure: short_man
    path:                        # k = 0.13 / 0.15 = 0.8667
      keys:
        - {frame: 0, at: [-0.8477, 0, 0], heading: 90}
        - {frame: 4, at: [-0.8208, 0, 0]}
        - {frame: 8, at: [-0.729, 0, 0]}
        - {frame: 12, at: [-0.5643, 0, 0]}
        - {frame: 54, at: [1.7105, 0, 0]}
        - {frame: 58, at: [1.8821, 0, 0]}
        - {frame: 62, at: [1.9731, 0, 0]}
        - {frame: 66, at: [2, 0, 0]}
        - {frame: 68, heading: 90}
        - {frame: 80, heading: 150, ease: 1}
    scripts:
      short_man: [walkstart, {action: walk, frames: 21, repeat: 2}, walkend, stand]
