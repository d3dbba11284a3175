# the mistake: l_leg is paired with itself
choreography: mirror_with_itself
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: mirror_with_itself}
