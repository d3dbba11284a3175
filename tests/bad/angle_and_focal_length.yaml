# the mistake: a camera with both an angle and a focal length
choreography: angle_and_focal_length
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0], angle: 40}
    - {frame: 24, focal_length: 50}
