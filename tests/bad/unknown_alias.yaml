# the mistake: an alias to an anchor that was never set
choreography: unknown_alias
library: [library]
camera: {location: *start, look_at: [0, 1, 0]}
