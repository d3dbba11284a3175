# the mistake: a clip whose end is not after its start
choreography: clip_end_before_start
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, clip: [12, 8]}]
