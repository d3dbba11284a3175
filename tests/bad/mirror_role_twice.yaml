# the mistake: r_leg is in two mirror pairs
choreography: mirror_role_twice
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: mirror_role_twice}
