# the mistake: a library action that scales a bone to 0
choreography: scale_zero
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [scale_zero]
