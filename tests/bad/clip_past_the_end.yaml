# the mistake: a clip that ends past the action's length of 20 frames
choreography: clip_past_the_end
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, clip: [4, 21]}]
