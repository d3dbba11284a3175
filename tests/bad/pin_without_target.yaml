# the mistake: a pin without a target
choreography: pin_without_target
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - {bone: fore, pole: [0, 1, 1]}
