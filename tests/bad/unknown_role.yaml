# the mistake: a library figure whose bone plays a misspelled role (as: haed)
choreography: unknown_role
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: role_misspelled}
