# the mistake: a tracking look_at with a misspelled key
choreography: track_key_misspelled
library: [library]
camera: {location: [0, 1, -4], look_at: {character: stan, ofset: [0, 1, 0]}}
characters:
  - {name: stan, figure: sticky}
