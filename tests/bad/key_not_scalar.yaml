# the mistake: a mapping key that is a list
choreography: key_not_scalar
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
[fps, frames]: 24
