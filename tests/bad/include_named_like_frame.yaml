# the mistake: an include named like frame 3, which the run would write over it
choreography: include_named_like_frame
library: [library]
frames: 10
include: [include_named_like_frame_0003.pov]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
