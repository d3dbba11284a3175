# the mistake: the camera tracks 'head', but robo's head is its bone robo_head,
# in whose place substitution puts the figure robo_head (robo_head/dome ...)
choreography: track_substituted_bone
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 10, look_at: {character: robo, bone: head}}
characters:
  - {name: robo, figure: robo}
