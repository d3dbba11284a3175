# the mistake: a spotlight whose point_at is its location (no direction to shine in)
choreography: light_point_at_location
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [0, 5, 0], point_at: [0, 5, 0]}
