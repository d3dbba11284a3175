# the mistake: an area light's panel positive but narrower than the scene text's 6 decimals hold
choreography: light_area_tiny
library: [library]
camera: {location: [0, 1, -4], look_at: [0, 1, 0]}
lights:
  - {name: panel, location: [0, 5, 0], area: [1, 0.0000009]}
