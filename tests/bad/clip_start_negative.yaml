# the mistake: a clip that starts before the action's frame 0
choreography: clip_start_negative
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, clip: [-1, 10]}]
