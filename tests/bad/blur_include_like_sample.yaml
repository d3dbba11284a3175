# the mistake: an include named like a motion blur sample of frame 3
choreography: blur_include_like_sample
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
frames: 10
motion_blur: {samples: 4}
include: [blur_include_like_sample_0003_s2.pov]
