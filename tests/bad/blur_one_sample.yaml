# the mistake: motion blur of a single sample
choreography: blur_one_sample
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
motion_blur: {samples: 1, shutter: 0.5}
