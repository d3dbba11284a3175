# Pins and props (choreo(5) "A pin", "A prop"), two seconds: Bobby holds a cup out and
# hands it to the short man, who takes it and draws it in; a ball lies at
# their feet. Nobody's arm is keyed by hand: each hand is pinned.
#
# Bobby's left arm is a two-bone pin (upper arm and forearm) whose weight
# rises from 0 to 1 as his hand goes to a point between them, and falls back
# once he has let go; `keep` holds his hand's world rotation, so the cup in
# it stays upright. The short man, listed after Bobby, pins his right
# hand to Bobby's hand as Bobby's pin leaves it, and his head aims at Bobby's
# head. The cup rides Bobby's hand from frame 0 and the short man's from frame
# 24, keeping where it was each time (it never jumps).
choreography: handover
library: [library]
fps: 24
frames: 48
image: {width: 640, height: 480}
background: [0.62, 0.75, 0.9]
camera: {location: [0.3, 1.35, -2.6], look_at: [0, 0.95, 0.1], angle: 45}
lights:
  - {name: sun, location: [-6, 10, -8], color: [1, 0.96, 0.88]}
  - {name: fill, location: [7, 4, -6], color: [0.32, 0.36, 0.44]}
characters:
  - name: bobby
    figure: bobby
    path: {at: [0.35, 0, 0], heading: -90}
    scripts:
      bobby: [stand]
    pins:
      - bone: l_forearm
        keep: true
        keys:
          - {frame: 0, target: [0.35, 0.855, -0.185], pole: [0.5, 0.9, -1.0], weight: 0}
          - {frame: 16, target: [0, 1.05, -0.15], weight: 1, ease: 1}
          - {frame: 26, weight: 1}
          - {frame: 38, weight: 0, ease: 1}
  - name: short
    figure: short_man
    path: {at: [-0.35, 0, 0], heading: 90}
    scripts:
      short_man: [stand]
    pins:
      - bone: r_forearm
        keep: true
        keys:
          - frame: 10
            target: {character: bobby, bone: l_hand, offset: [0.005, 0.0, 0.05]}
            pole: [-0.5, 0.8, -1.0]
            weight: 0
          - {frame: 22, weight: 1, ease: 1}
          - {frame: 26, target: {character: bobby, bone: l_hand, offset: [0.005, 0.0, 0.05]}}
          - {frame: 42, target: [-0.2, 1.0, -0.25], ease: 1}
      - bone: head
        aim: [0, 0, 1]
        target: {character: bobby, bone: neck, offset: [0, 0.12, 0]}
        weight: 0.8
props:
  - name: cup
    shape: Cup
    color: [0.95, 0.95, 0.9]
    specular: 0.3
    at: [0.35, 0.7, -0.19]
    attach:
      - {frame: 0, character: bobby, bone: l_hand}
      - {frame: 24, character: short, bone: r_hand}
  - name: ball
    shape: Play_Ball
    color: [0.85, 0.25, 0.2]
    at: [0.15, 0, -0.45]
    rotate: [{tilt: 20}, {swivel: 10}]
