# the mistake: a library figure of a misspelled class (stik for stick)
choreography: unknown_class
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: class_misspelled}
