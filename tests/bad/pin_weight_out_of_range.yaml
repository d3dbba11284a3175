# the mistake: a pin's weight past 1 (a fraction of each correction's angle)
choreography: pin_weight_out_of_range
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: arm
    figure: arm
    pins:
      - bone: fore
        keys:
          - {frame: 0, target: [0.3, 0.5, 0], weight: 0}
          - {frame: 10, weight: 1.5}
