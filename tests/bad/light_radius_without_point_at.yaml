# the mistake: a spotlight's radius on a light without point_at
choreography: light_radius_without_point_at
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5], radius: 20}
