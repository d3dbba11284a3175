# the mistake: a key without its frame
choreography: key_without_frame
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {location: [2, 1, -4]}
