# the mistake: a character name with a space
choreography: bad_character_name
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan laurel, figure: sticky}
