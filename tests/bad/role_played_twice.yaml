# the mistake: a library figure in which two bones play one role
choreography: role_played_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: role_twice}
