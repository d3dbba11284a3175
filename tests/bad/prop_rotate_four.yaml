# the mistake: a prop's rotate with four triples (at most three)
choreography: prop_rotate_four
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
props:
  - name: cup
    shape: Ball
    keys:
      - {frame: 0, rotate: {tilt: 10}}
      - {frame: 4, rotate: [{tilt: 1}, {roll: 2}, {swivel: 3}, {tilt: 4}]}
