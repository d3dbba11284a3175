# the mistake: a radius of three half-widths (it is a number or [x, z])
choreography: radius_three
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: t, figure: radius_three}
