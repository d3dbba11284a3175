# the mistake: the camera tracks a character that is not there
choreography: track_unknown_character
library: [library]
camera: {location: [0, 1, -4], look_at: {character: Stan}}
characters:
  - {name: stan, figure: sticky}
