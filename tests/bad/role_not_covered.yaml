# the mistake: a library figure that leaves a role of its class out
choreography: role_not_covered
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: role_missing}
