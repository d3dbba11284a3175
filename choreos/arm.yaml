# A worked example, used by the tests to check the numbers:
# at frame 5 the upper arm's pivot is <2,1,0> and its end <1.80866,0.53806,0>,
# the forearm's end <1.57038,0.21678,0>; from frame 20 on the ends are
# <1.5,1,0> and <1.5,1.4,0>.
choreography: arm
library: [library]
fps: 24
frames: 24
image: {width: 320, height: 240}
background: [0.55, 0.7, 0.9]
camera:
  location: [2, 1, -3]
  look_at: [2, 0.8, 0]
  angle: 50
lights:
  - {name: key, location: [-4, 6, -5], color: [1, 1, 1]}
  - {name: fill, location: [5, 3, -4], color: [0.4, 0.4, 0.45]}
characters:
  - name: arm
    figure: arm
    path: {at: [2, 0, 0], heading: 90}
    scripts:
      arm: [[lift, 20]]
