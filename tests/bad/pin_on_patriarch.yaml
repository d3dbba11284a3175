# the mistake: a two-bone pin on the patriarch, which has no parent to bend
choreography: pin_on_patriarch
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - {bone: upper, target: [0.3, 0.5, 0]}
