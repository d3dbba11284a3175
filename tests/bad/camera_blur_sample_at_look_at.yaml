# the mistake: between frames 4 and 5 the camera passes through its look_at,
# where a sample of frame 4's motion blur poses it
choreography: camera_blur_sample_at_look_at
library: [library]
frames: 10
motion_blur: {samples: 3, shutter: 1}
camera:
  keys:
    - {frame: 0, location: [0, 1, -4.5], look_at: [0, 1, 0]}
    - {frame: 9, location: [0, 1, 4.5]}
