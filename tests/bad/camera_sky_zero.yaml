# the mistake: a sky of zero length
choreography: camera_sky_zero
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0], sky: [0, 0, 0]}
