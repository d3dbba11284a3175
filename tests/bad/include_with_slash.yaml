# the mistake: an include file given with a path
choreography: include_with_slash
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
include: [../../shapes/choreo_stage.inc]
