# the mistake: a number tagged as a string
choreography: tag_str_as_number
library: [library]
fps: !!str 24
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
