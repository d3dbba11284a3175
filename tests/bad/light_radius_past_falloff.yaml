# the mistake: a spotlight's radius wider than its falloff (default 45)
choreography: light_radius_past_falloff
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5], point_at: [0, 0, 0], radius: 50}
