# the mistake: motion blur of more than 64 samples
choreography: blur_too_many_samples
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
motion_blur: {samples: 65}
