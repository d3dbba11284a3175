# the mistake: motion blur without its samples
choreography: blur_no_samples
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
motion_blur: {shutter: 0.5}
