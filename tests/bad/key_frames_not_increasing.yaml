# the mistake: key frames out of order
choreography: key_frames_not_increasing
library: [library]
camera:
  keys:
    - {frame: 0, location: [0, 1, -4], look_at: [0, 1, 0]}
    - {frame: 48, location: [2, 1, -4]}
    - {frame: 24, location: [1, 1, -4]}
