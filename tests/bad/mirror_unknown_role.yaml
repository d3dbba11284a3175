# the mistake: a mirror pair names the role r_lge, which the class does not have
choreography: mirror_unknown_role
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: mirror_unknown_role}
