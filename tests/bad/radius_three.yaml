# the mistake: a bone's radius of three numbers (one number or [x, z])
choreography: radius_three
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: radius_three}
