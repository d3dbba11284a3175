# the mistake: a bone's radius pair with a zero half-width
choreography: radius_flat
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
characters:
  - {name: stan, figure: radius_flat}
