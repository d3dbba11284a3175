# the mistake: a character name with a newline in it
choreography: name_with_newline
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: "stan\nlaurel", figure: sticky}
