# the mistake: a camera looking straight down with the default sky, +y
choreography: camera_sky_along_view
library: [library]
camera: {location: [0, 10, 0], look_at: [0, 0, 0]}
