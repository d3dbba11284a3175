# the mistake: choreo_shapes.inc listed in include, though choreo always
# includes it first
choreography: include_choreo_shapes
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
include: [choreo_shapes.inc]
