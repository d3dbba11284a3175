# the mistake: a library figure of 257 bones (at most 256)
choreography: too_many_bones
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: centipede, figure: many_bones}
