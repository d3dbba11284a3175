# the mistake: a clip of one number instead of [A, B]
choreography: clip_not_a_pair
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, clip: [4]}]
