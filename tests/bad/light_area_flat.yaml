# the mistake: an area light's panel with a zero side
choreography: light_area_flat
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: key, location: [-4, 6, -5], area: [1, 0]}
