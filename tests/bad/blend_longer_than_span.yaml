# the mistake: blend over 13 frames of an entry that spans 12
choreography: blend_longer_than_span
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: sway, frames: 10, hold: 2, blend: 13}]
