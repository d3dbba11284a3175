# the mistake: a library action with four rotation triples on a SubAction
choreography: rotations_four
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - name: stan
    figure: sticky
    scripts:
      sticky: [rotations_four]
