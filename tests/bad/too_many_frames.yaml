# the mistake: more frames than the limit of 10,000,000
choreography: too_many_frames
library: [library]
frames: 10000001
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
