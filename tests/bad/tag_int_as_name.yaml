# the mistake: a character name tagged as an integer
choreography: tag_int_as_name
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: !!int stan, figure: sticky}
