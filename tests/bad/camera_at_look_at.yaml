# the mistake: a camera whose location is its look_at
choreography: camera_at_look_at
library: [library]
camera: {location: [1, 2, 3], look_at: [1, 2, 3]}
