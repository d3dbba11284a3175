# the mistake: the camera tracks a bone the figure does not have (misspelled)
choreography: track_unknown_bone
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 10, look_at: {character: stan, bone: noggn, offset: [0, 0.1, 0]}}
characters:
  - {name: stan, figure: sticky}
