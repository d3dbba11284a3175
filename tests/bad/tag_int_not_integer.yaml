# the mistake: !!int on 2.5
choreography: tag_int_not_integer
library: [library]
fps: !!int 2.5
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
