# the mistake: the same key twice in one mapping
choreography: duplicate_key
library: [library]
fps: 24
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
fps: 25
