# the mistake: a camera whose look_at is off the straight-down view by less
# than the scene text's 6 decimals: written, it looks along its sky, +y
choreography: camera_rounds_to_degenerate
library: [library]
camera: {location: [0, 10, 0], look_at: [3e-7, 0, 2e-7]}
