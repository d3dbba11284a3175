# choreo(5) "A script entry", more ways to play an entry, on the library's bipeds:
#  - lefty waves with his left hand: the right-handed wave, mirrored (the
#    biped class names its left and right pairs);
#  - righty walks in place one cycle, then blends over 10 frames from the
#    walk's last pose into the wave, so that nothing pops;
#  - the tall man walks in place starting half-way into the cycle (phase:
#    the right foot forward first), twice, then plays walkend backwards,
#    blended over 6 frames.
choreography: plays
library: [library]
fps: 24
frames: 66
image: {width: 640, height: 360}
background: [0.62, 0.75, 0.9]
include: [choreo_stage.inc]
camera:
  location: [0, 1.3, -5.2]
  look_at: [0, 1, 0]
  focal_length: 30
lights:
  - {name: sun, location: [-6, 10, -8], color: [1, 0.96, 0.88]}
  - {name: fill, location: [7, 4, -6], color: [0.32, 0.36, 0.44]}
characters:
  - name: lefty
    figure: short_man
    path: {at: [1.4, 0, 0], heading: 180}
    scripts:
      short_man: [{action: stand, frames: 12}, {action: wave, mirror: true, blend: 6}]
  - name: righty
    figure: bobby
    path: {at: [0, 0, 0], heading: 180}
    scripts:
      bobby: [{action: walk, frames: 24}, {action: wave, blend: 10}]
  - name: tall
    figure: tall_man
    path: {at: [-1.5, 0, 0.6], heading: 150}
    scripts:
      tall_man: [{action: walk, phase: 0.5, repeat: 2}, {action: walkend, reverse: true, blend: 6}]
