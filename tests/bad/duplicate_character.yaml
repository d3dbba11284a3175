# the mistake: two characters of one name
choreography: duplicate_character
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: sticky}
  - {name: stan, figure: loner}
