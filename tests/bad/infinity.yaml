# the mistake: infinite frames per second
choreography: infinity
library: [library]
fps: .inf
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
