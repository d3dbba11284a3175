# the mistake: a clip of 7.5 action frames with no frames given for the entry
choreography: clip_fractional_without_frames
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, clip: [2, 9.5]}]
