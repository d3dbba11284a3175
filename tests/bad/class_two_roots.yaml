# the mistake: a library class with two root roles
choreography: class_two_roots
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: of_two_roots}
