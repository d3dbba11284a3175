# the mistake: a word where a number goes
choreography: wrong_type_number
library: [library]
fps: fast
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
