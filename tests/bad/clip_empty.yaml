# the mistake: a clip of no frames, its start at its end
choreography: clip_empty
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, clip: [8, 8]}]
