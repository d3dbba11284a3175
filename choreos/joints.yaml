# Joints of two rotations (choreo(5) "A SubAction") on the worked example's arm:
# each angle a channel, slerped (the action `reach`). Seen from the front right.
choreography: joints
library: [library]
fps: 24
frames: 26
image: {width: 320, height: 240}
background: [0.55, 0.7, 0.9]
camera:
  location: [1.8, 1.5, -2.4]
  look_at: [0, 0.75, -0.2]
  angle: 55
lights:
  - {name: key, location: [-4, 6, -5], color: [1, 1, 1]}
  - {name: fill, location: [5, 3, -4], color: [0.4, 0.4, 0.45]}
characters:
  - name: reacher
    figure: arm
    path: {at: [0, 0, 0], heading: 0}
    scripts:
      arm: [reach]
