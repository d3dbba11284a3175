# the mistake: a field both beside keys and in them
choreography: field_beside_keys
library: [library]
camera:
  look_at: [0, 1, 0]
  keys:
    - {frame: 0, location: [0, 1, -4]}
    - {frame: 24, location: [2, 1, -4]}
