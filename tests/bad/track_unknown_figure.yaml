# the mistake: the camera tracks a bone of a figure the character does not have
choreography: track_unknown_figure
library: [library]
camera: {location: {character: stan, bone: stiky/spine, offset: [0, 1, -4]}, look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: sticky}
