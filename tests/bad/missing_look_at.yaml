# the mistake: a camera without look_at
choreography: missing_look_at
library: [library]
camera:
  location: [0, 1, -4]
  angle: 40
