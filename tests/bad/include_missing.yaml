# the mistake: an include file that does not exist
choreography: include_missing
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
include: [backdrop.inc]
