# the mistake: the second key moves the camera onto the point it looks at
choreography: camera_key_at_look_at
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 10, location: [0, 1, 0]}
