# the mistake: a library action gives tilt beside rotations
choreography: rotations_beside_tilt
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [rotations_beside_tilt]
