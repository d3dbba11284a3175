# the mistake: one include file listed twice
choreography: include_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
include: [stage.inc, props.inc, stage.inc]
