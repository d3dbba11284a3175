# the mistake: a choreography of 0 frames
choreography: zero_frames
library: [library]
frames: 0
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
