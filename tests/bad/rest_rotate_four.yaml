# the mistake: a figure's rest rotate lists four triples
choreography: rest_rotate_four
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: rest_four}
