# the mistake: a motion blur shutter longer than a frame
choreography: blur_shutter_past_frame
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
motion_blur: {samples: 4, shutter: 1.5}
