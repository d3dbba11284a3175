# the mistake: a library figure with a shape in lower case (limb for Limb)
choreography: shape_lower_case
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: shape_lower_case}
