# the mistake: a library figure with a shape in upper case (BALL for Ball)
choreography: shape_upper_case
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: shape_upper_case}
