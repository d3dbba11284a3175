# the mistake: figures that substitute each other: ping has a bone pong, and
# pong has a bone ping
choreography: substitution_cycle
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: pip, figure: ping}
