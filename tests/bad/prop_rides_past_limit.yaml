# the mistake: a prop far out (9e8 times the square root of 2 from the axis),
# riding a character that turns from frame 10 on: 9 degrees at frame 11 take
# a coordinate past 1e9; the run would have written frames 0 to 10 first
choreography: prop_rides_past_limit
library: [library]
frames: 24
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    path:
      keys:
        - {frame: 0, at: [0, 0, 0], heading: 0}
        - {frame: 10, heading: 0}
        - {frame: 20, heading: 90}
    scripts:
      sticky: [wave]
props:
  - name: sign
    shape: Ball
    at: [9e8, 0, 9e8]
    attach:
      - {frame: 0, character: stan}
