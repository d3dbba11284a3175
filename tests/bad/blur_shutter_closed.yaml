# the mistake: a motion blur shutter of 0
choreography: blur_shutter_closed
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
motion_blur: {samples: 4, shutter: 0}
