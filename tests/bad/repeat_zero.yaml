# the mistake: an action repeated 0 times
choreography: repeat_zero
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [{action: wave, repeat: 0}]
