# the mistake: a library figure whose bone hangs from the wrong parent
choreography: wrong_parent
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: wrong_parent}
