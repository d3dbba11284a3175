# the mistake: a tracking location without its character
choreography: track_without_character
library: [library]
camera: {location: {offset: [0, 1, -4]}, look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: sticky}
