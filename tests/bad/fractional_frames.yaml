# the mistake: frames is a whole number
choreography: fractional_frames
library: [library]
frames: 2.5
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
