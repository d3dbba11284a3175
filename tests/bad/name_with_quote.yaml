# the mistake: a character name with a quote in it
choreography: name_with_quote
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: "stan'", figure: sticky}
