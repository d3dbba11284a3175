# the mistake: a character name with a NUL byte in it
choreography: name_with_nul
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: "stan\0laurel", figure: sticky}
