# the mistake: frames: 024, which YAML 1.1 reads as octal 20
choreography: leading_zero_frames
library: [library]
frames: 024
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
