# the mistake: a library action with an empty rotations list
choreography: rotations_empty
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [rotations_empty]
