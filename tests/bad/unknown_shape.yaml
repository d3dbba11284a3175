# the mistake: a library figure with a misspelled shape (Limbb for Limb)
choreography: unknown_shape
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: shape_misspelled}
