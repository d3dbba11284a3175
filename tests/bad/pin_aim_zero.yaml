# the mistake: an aim pin whose axis has no direction
choreography: pin_aim_zero
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - {bone: upper, aim: [0, 0, 0], target: [0, 0, 1]}
