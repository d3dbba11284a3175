# the mistake: a bone's radius positive but below the scene text's 6 decimals
choreography: radius_tiny
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: radius_tiny}
