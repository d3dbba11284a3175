# Props (choreo(5) "A prop") for test_props.c, on the worked arm of choreos/arm.yaml:
# `arm` lifts its arm over frames 0-20 on a path from x = 2 to x = 4; `other` stands at
# the origin and turns from heading 0 to 90 over frames 0-40. The box is keyed
# (it moves and turns by itself until frame 4), rides arm's forearm from
# frame 5, is let go at 10, rides other's path frame (no bone) from 15 and
# arm's upper arm from 25. The plate is a prop that never rides.
choreography: props
library: [library]
frames: 41
camera: {location: [2, 1, -4], look_at: [2, 1, 0]}
characters:
  - name: arm
    figure: arm
    path:
      keys:
        - {frame: 0, at: [2, 0, 0], heading: 90}
        - {frame: 20, at: [4, 0, 0]}
    scripts: {arm: [[lift, 20]]}
  - name: other
    figure: arm
    path:
      keys:
        - {frame: 0, heading: 0}
        - {frame: 40, heading: 90}
props:
  - name: box
    shape: Box
    keys:
      - {frame: 0, at: [1, 1, 1], rotate: {tilt: 0}, scale: 0.1}
      - {frame: 4, at: [2, 0.5, 0.2], rotate: [{tilt: 40}, {roll: 20}], scale: [0.1, 0.2, 0.1]}
    attach:
      - {frame: 5, character: arm, bone: fore}
      - {frame: 10}
      - {frame: 15, character: other}
      - {frame: 25, character: arm, bone: arm/upper}
  - name: plate
    shape: Disc
    at: [0, 0.01, 0]
    scale: [0.2, 0.01, 0.2]
