# the mistake: a script that lasts more than 10,000,000 frames
choreography: script_too_long
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: wave, frames: 100, repeat: 100001}]
